// The MuJoCo model of a cell, written as MJCF from the world model, with the names it gave the
// bodies, joints, actuators and welds of centric's objects.
#pragma once

#include "centric/control/physics_control.hpp"

#include <string>
#include <vector>

namespace centric::physics_detail {

/// Coulomb friction of every contact (MuJoCo's default is 1; 0.8 is closer to cardboard and
/// painted steel) and of parallel jaws on a piece.
constexpr double kFriction = 0.8;
/// Rotor inertia on every joint [kg m^2]. chosen: 0.1, the order of a geared drive's rotor
/// inertia seen at the joint (rotor 1e-5 kg m^2 through a 100:1 gear); it also keeps the light
/// wrists stiff.
constexpr double kArmature = 0.1;
/// A grip's weld as stiff as MuJoCo integrates stably: its time constant this many timesteps
/// (MuJoCo's rule: at least two). Its default, 20 ms, let a 4.7 kg box swing 5 mm in a vacuum
/// cup through a transfer, which the slip check then took for a slip; at 4 ms it moves 0.2 mm.
constexpr double kWeldTimeSteps = 2.0;
/// [kg/m^3] fills the shapes of a workpiece without mass data.
constexpr double kPieceDensity = 500.0;

struct RobotNames {
  const Robot* robot = nullptr;
  std::vector<std::string> joints, actuators;  // one per axis
  std::string last_link;                       // body the flange is fixed on
};

struct GripperNames {
  Gripper* gripper = nullptr;
  std::string body;  // its base body (on a robot's last link, or fixed in the world)
  std::string weld;  // the weld that holds a piece; its second body is set when it grips
  int robot = -1;    // index into robots, -1 if not on a registered robot
};

struct PieceNames {
  const PhysicalObject* object = nullptr;
  std::string body;  // a free body
};

struct PhysicsModel {
  std::string xml;
  std::vector<RobotNames> robots;
  std::vector<GripperNames> grippers;
  std::vector<PieceNames> pieces;
};

/// Writes the cell as it is now: robots at their joint positions are modelled at q = 0 (the
/// plant starts from the current positions), workpieces where they are, every fixture and
/// obstacle as static geometry, a floor under everything.
PhysicsModel write_physics_model(const World& world, const std::vector<const Robot*>& robots,
                                 const std::vector<Gripper*>& grippers, const PhysicsOptions& options);

}  // namespace centric::physics_detail
