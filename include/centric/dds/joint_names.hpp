// The names of robots' joints on the wire. centric's own are "<robot>_<joint>" (the scene's
// robot name and the model's joint name); a driver's (a vendor's ros2_control description) are
// given per robot by the scene's `joint_names`.
#pragma once

#include "centric/robot/robot.hpp"

#include <map>
#include <string>
#include <vector>

namespace centric::dds {

/// Per robot name, its joints' names on the wire, one per joint.
using JointNameMap = std::map<std::string, std::vector<std::string>>;

/// The map's names for `robot` if it has them (ControlError if not one per joint), else
/// "<robot>_<joint>".
std::vector<std::string> wire_joint_names(const Robot& robot, const JointNameMap& names = {});

}  // namespace centric::dds
