// Motions kept within the drives' efforts before they reach the control: where the control
// knows a robot's drives (RobotControl::drives), the motion is slowed in time until every drive
// keeps its margin at every control cycle. The robots of one execution are slowed alike, so
// motions made to run together (two robots carrying one piece) stay together.
#pragma once

#include "centric/control/robot_control.hpp"

#include <span>
#include <string>
#include <vector>

namespace centric {

struct DriveSlowing {
  double speed_fraction = 1.0;  // 1: at the planned speed
  std::string bound_by;         // "r1 joint 'shoulder_lift' at 0.420 s", empty at full speed
  /// " (slowed to 64 % of its planned speed for r1 joint 'shoulder_lift' at 0.420 s)", or empty.
  std::string note() const;
};

/// Slows `trajectories` (robots[r] along trajectories[r]) in place. ControlError naming the
/// motion, robot, joint, torque and limit where the static load alone is more than a drive
/// holds. A trajectory that does not start and end at rest is left as it is; with `may_slow`
/// false (a motion that continues a running one: slowing it would jump its speed) every
/// trajectory is checked and one the drives cannot follow at its speed is a ControlError.
DriveSlowing keep_within_drives(const RobotControl& control, std::span<const Robot* const> robots,
                                std::vector<Trajectory>& trajectories, const std::string& what, bool may_slow = true);

}  // namespace centric
