// Names of a motion's axes for its error messages: the joints' names where the caller has the
// robot's model (RobotModel::joint_names, model_limits.hpp); without them an axis is its index.
#pragma once

#include <span>
#include <string>

namespace centric {

using AxisNames = std::span<const std::string>;

/// "joint 'elbow_joint' (axis 2)" where `names` names the axis, else "axis 2".
inline std::string axis_label(int axis, AxisNames names) {
  const bool named = axis >= 0 && static_cast<std::size_t>(axis) < names.size() && !names[static_cast<std::size_t>(axis)].empty();
  std::string out = named ? "joint '" + names[static_cast<std::size_t>(axis)] + "' (axis " : "axis ";
  out += std::to_string(axis);
  if (named) out += ')';
  return out;
}

}  // namespace centric
