// DriveModel: what a control knows of one robot's drives before it executes a motion: the
// arm's dynamics with what hangs on its flange now (its tools, the piece its gripper holds or
// its share of one held together), the gravity in the robot's base frame and the share of every
// effort a planned motion must leave free (for the servo's corrections and the model's errors).
// A motion that would need more is slowed in time until it does not (torque_scaling.hpp), as a
// vendor's controller does with the load data it is given.
#pragma once

#include "centric/robot/inverse_dynamics.hpp"

#include <Eigen/Core>

namespace centric {

struct DriveModel {
  InverseDynamics dynamics;
  Eigen::Vector3d gravity_B{0.0, 0.0, -9.81};  // [m/s^2]
  double margin = 0.1;                          // [0, 1)
};

}  // namespace centric
