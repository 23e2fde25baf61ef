// plan_waypoint_motion: a joint-space path of straight segments, timed rest to rest: every
// segment is one jerk-limited profile of its own path parameter, q = a + (b - a) s / |b - a|,
// so the joints stay on the segment exactly (the path a planner checked is the path driven).
// Its limits are the tightest joint's, scaled by that joint's share of the direction; the
// duration is rounded up to whole cycles so that the knots, one per cycle, meet every waypoint.
// Blending the corners (blend.hpp) is the caller's choice: it leaves the segments.
#pragma once

#include "centric/motion/sampled_trajectory.hpp"
#include "centric/motion/trajectory.hpp"
#include "centric/robot/joint_limits.hpp"

#include <span>

namespace centric {

/// Knots every `cycle` [s] from the first waypoint to the last, at rest at each one. Waypoints
/// that repeat the previous one are skipped. InvalidArgument for fewer than one waypoint, sizes
/// that differ from limits.size(), non-finite values, limits not > 0 or cycle not > 0.
SampledTrajectory plan_waypoint_motion(std::span<const JointVector> waypoints, std::span<const JointLimits> limits,
                                       double cycle = 1e-3);

/// Motions one after the other, each starting where the one before ends (within 1e-9) and at
/// rest there: knots every `cycle` (a closed-form part is sampled at whole cycles and rests at
/// its goal until the next whole one). InvalidArgument for no parts, parts of other sizes, a gap,
/// a part that does not end at rest, or a cycle not > 0.
SampledTrajectory concatenate(std::span<const Trajectory> parts, double cycle = 1e-3);

}  // namespace centric
