// Manipulator: a robot with the tool on its flange, as the service directory offers it: what it
// can carry (the robot's rated payload minus the tool's mass, and no more than the tool holds),
// which tool kind it has, and where it can reach.
#pragma once

#include "centric/robot/gripper.hpp"
#include "centric/robot/reach.hpp"
#include "centric/robot/robot.hpp"

#include <memory>
#include <string>

namespace centric {

struct Manipulator {
  Robot* robot = nullptr;
  Gripper* gripper = nullptr;
  std::shared_ptr<const Reach> reach;  // IK queries for this robot
  Pose X_FT;                           // the TCP on the flange (the tool is mounted rigidly)

  /// "ur10e+gripper".
  std::string name() const { return robot->name() + "+" + gripper->name(); }
  /// Heaviest workpiece it may carry [kg]: min(rated payload - tool mass, tool's max payload);
  /// the tool's alone for a robot whose rated payload is not given (an imported URDF).
  double payload() const;
};

}  // namespace centric
