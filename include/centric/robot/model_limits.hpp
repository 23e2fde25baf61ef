// The limits and names of a model's joints in axis order: what plan_ptp(), validate() and the
// motion layer take for a robot (the names for their messages).
#pragma once

#include "centric/robot/robot_model.hpp"

#include <string>
#include <vector>

namespace centric {

inline std::vector<JointLimits> joint_limits(const RobotModel& model) {
  std::vector<JointLimits> out;
  out.reserve(model.joints.size());
  for (const JointModel& j : model.joints) out.push_back(j.limits);
  return out;
}

inline std::vector<std::string> joint_names(const RobotModel& model) {
  std::vector<std::string> out;
  out.reserve(model.joints.size());
  for (const JointModel& j : model.joints) out.push_back(j.name);
  return out;
}

}  // namespace centric
