// plan_around: a PTP move's way around what blocks it: a collision-free joint path
// (plan_joint_path) timed rest to rest through its waypoints within the limits, and the timed
// motion checked again as every trajectory is, before anything moves.
#pragma once

#include "centric/robot/joint_limits.hpp"
#include "centric/motion/trajectory.hpp"
#include "centric/planning/joint_path_planner.hpp"
#include "centric/planning/trajectory_check.hpp"

#include <span>
#include <string_view>

namespace centric {

/// From q0 to q1 of `robot` around what `world` holds (as last read). The search checks at
/// check.max_move (planning.max_move is not read) with planning's seed and budget.
/// PathPlanningError (its message led by `what`) if there is no path, CollisionError if the
/// timed motion collides.
Trajectory plan_around(const CollisionWorld& world, const Robot& robot, const JointVector& q0, const JointVector& q1,
                       std::span<const JointLimits> limits, std::string_view what, const TrajectoryCheckOptions& check,
                       PathPlanningOptions planning);

}  // namespace centric
