#include "centric/dds/joint_names.hpp"

#include "centric/control/robot_control.hpp"

namespace centric::dds {

std::vector<std::string> wire_joint_names(const Robot& robot, const JointNameMap& names) {
  if (const auto it = names.find(robot.name()); it != names.end() && !it->second.empty()) {
    if (static_cast<int>(it->second.size()) != robot.dof())
      throw ControlError("robot '" + robot.name() + "' has " + std::to_string(robot.dof()) + " joints, " +
                         std::to_string(it->second.size()) + " joint names given");
    return it->second;
  }
  std::vector<std::string> wire;
  for (const auto& j : robot.model().joints) wire.push_back(robot.name() + "_" + j.name);
  return wire;
}

}  // namespace centric::dds
