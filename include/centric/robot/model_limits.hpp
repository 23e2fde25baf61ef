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

/// The limits at a fraction `speed` of the model's speed (a motion's speed): velocity times it,
/// acceleration times its square, jerk times its cube, so the motion is the full-speed one slowed
/// down in time.
inline std::vector<JointLimits> joint_limits(const RobotModel& model, double speed) {
  std::vector<JointLimits> out = joint_limits(model);
  for (JointLimits& l : out) {
    l.velocity *= speed;
    l.acceleration *= speed * speed;
    l.jerk *= speed * speed * speed;
  }
  return out;
}

inline std::vector<std::string> joint_names(const RobotModel& model) {
  std::vector<std::string> out;
  out.reserve(model.joints.size());
  for (const JointModel& j : model.joints) out.push_back(j.name);
  return out;
}

}  // namespace centric
