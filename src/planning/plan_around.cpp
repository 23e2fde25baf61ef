#include "centric/planning/plan_around.hpp"

#include "centric/motion/waypoint_motion.hpp"

#include <string>

namespace centric {

Trajectory plan_around(const CollisionWorld& world, const Robot& robot, const JointVector& q0, const JointVector& q1,
                       std::span<const JointLimits> limits, std::string_view what, const TrajectoryCheckOptions& check,
                       PathPlanningOptions planning) {
  planning.max_move = check.max_move;
  JointPath found;
  try {
    found = plan_joint_path(world, robot, q0, q1, planning);
  } catch (const PathPlanningError& e) {
    throw PathPlanningError(std::string(what) + ": " + e.what(), e.reason(), e.blocking());
  }
  Trajectory timed(plan_waypoint_motion(found.waypoints, limits, check.cycle));
  // The segments were checked as planned; the timed motion is checked again, as every
  // trajectory is, before anything moves.
  if (auto hit = find_collision(world, robot, timed, std::string(what) + " (planned)", check)) throw *hit;
  return timed;
}

}  // namespace centric
