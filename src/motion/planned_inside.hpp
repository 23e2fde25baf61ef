// How far inside the limits motions are planned that run at them for whole phases (waypoint
// motions, the PTP a blend leaves into): their jerk reaches the bound to a few ulps, and a
// composition resampled at the control cycle (a blend's second motion, sampled between its own
// knots' segments) moves the cycle-to-cycle acceleration by about 1e-11, which at the bound
// exceeds validate()'s 1e-12 and would refuse a motion made within the limits. 1e-6 of a limit
// is far beyond that and costs a microsecond a second.
#pragma once

#include "centric/robot/joint_limits.hpp"

#include <span>
#include <vector>

namespace centric::detail {

inline constexpr double kPlannedInside = 1.0 - 1e-6;

/// The limits scaled by kPlannedInside (velocity, acceleration, jerk; the range unchanged).
inline std::vector<JointLimits> planned_inside(std::span<const JointLimits> limits) {
  std::vector<JointLimits> inside(limits.begin(), limits.end());
  for (JointLimits& l : inside) {
    l.velocity *= kPlannedInside;
    l.acceleration *= kPlannedInside;
    l.jerk *= kPlannedInside;
  }
  return inside;
}

}  // namespace centric::detail
