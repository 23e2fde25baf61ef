// The limits of a model's joints in axis order: what plan_ptp(), validate() and the motion layer
// take for a robot.
#pragma once

#include "centric/robot/robot_model.hpp"

#include <vector>

namespace centric {

inline std::vector<JointLimits> joint_limits(const RobotModel& model) {
  std::vector<JointLimits> out;
  out.reserve(model.joints.size());
  for (const JointModel& j : model.joints) out.push_back(j.limits);
  return out;
}

}  // namespace centric
