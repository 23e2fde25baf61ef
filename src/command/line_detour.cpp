#include "centric/command/line_detour.hpp"

#include "centric/command/motion_guard.hpp"
#include "centric/motion/cartesian_motion.hpp"
#include "centric/motion/waypoint_motion.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/planning/joint_path_planner.hpp"
#include "centric/robot/robot.hpp"
#include "internal/concat.hpp"

#include <array>
#include <vector>

namespace centric {

Trajectory follow_path(const PathFollowing& how, const JointVector& q0, const CartesianPath& path, const char* label) {
  const Robot& robot = *how.robot;
  CartesianTask task;
  task.kinematics = &robot.kinematics();
  task.ik = &robot.ik();
  task.q0 = q0;
  task.X_FT = how.X_FP;
  task.path = path;
  task.name = robot.name();
  CartesianOptions options;
  options.cycle = how.cycle;
  const JointLimits s_limits = path_parameter_limits(how.limits, path.length(), path.angle(), how.speed);
  return std::move(follow_path(task, s_limits, options, label).trajectory);
}

namespace {

// Where a joint move to X_BG goes; PathPlanningError naming every pair when it collides there
// in every arm configuration (no way in can help).
JointVector free_goal(MotionGuard& guard, const PathFollowing& how, const JointVector& seed, const Pose& X_BG,
                      const std::string& what, const AssumedState& assumed) {
  const Robot& robot = *how.robot;
  const FreeConfiguration found = guard.free_configuration(robot, X_BG, seed, how.X_FP, assumed);
  if (!found.goal())
    throw PathPlanningError(internal::cat(what, ": ", robot.name(), ": no arm configuration reaches the goal"),
                            PathPlanningError::Reason::no_path, std::nullopt);
  if (found.q) return *found.q;
  const std::vector<CollisionPair> hits = guard.collisions_at(robot, *found.goal(), assumed);
  std::string pairs;
  for (const CollisionPair& p : hits) pairs += (pairs.empty() ? "" : "; ") + p.describe();
  throw PathPlanningError(internal::cat(what, ": ", robot.name(), ": the goal collides in every arm configuration: ", pairs),
                          PathPlanningError::Reason::goal_in_collision, hits.empty() ? CollisionPair{} : hits.front());
}

}  // namespace

Trajectory line_detour(MotionGuard& guard, const PathFollowing& how, const JointVector& q0, const Pose& X_BG,
                       const Eigen::Vector3d& up_B, std::span<const JointLimits> limits, const std::string& what,
                       const AssumedState& assumed) {
  const Robot& robot = *how.robot;
  const double approach = guard.options().detour_approach;
  const Eigen::Vector3d line = X_BG.translation() - (robot.kinematics().flange_pose(q0) * how.X_FP).translation();
  std::vector<Eigen::Vector3d> backs;  // from the goal to the detour's end
  if (line.norm() > 1e-12) backs.push_back(-line.normalized() * std::min(approach, 0.5 * line.norm()));
  backs.push_back(up_B * approach);
  const JointVector q_goal = free_goal(guard, how, q0, X_BG, what, assumed);
  for (std::size_t k = 0; k < backs.size(); ++k) {
    const Pose X_BA(X_BG.rotation(), X_BG.translation() + backs[k]);
    try {
      const FreeConfiguration at_a = guard.free_configuration(robot, X_BA, q_goal, how.X_FP, assumed);
      if (!at_a.goal())
        throw PathPlanningError(internal::cat(what, ": ", robot.name(), ": the detour's last stretch cannot be reached"),
                                PathPlanningError::Reason::no_path, std::nullopt);
      const JointVector q_a = *at_a.goal();
      const Trajectory last = follow_path(how, q_a, CartesianPath::line(X_BA, X_BG));
      if (auto blocked = guard.find_collision(robot, last, what + " (the detour's last stretch)", assumed)) throw *blocked;
      const Trajectory to_a = guard.path(robot, q0, q_a, limits, what + " (detour)", assumed);
      const std::array<Trajectory, 2> parts{to_a, last};
      return Trajectory(concatenate(parts, how.cycle));
    } catch (const Error&) {
      if (k + 1 < backs.size()) continue;
      throw;  // the last way in: its error says why
    }
  }
  throw InvalidArgument("line_detour: no way in");  // not reached: the loop returns or throws
}

}  // namespace centric
