#include "pick_lines.hpp"

#include "centric/command/motion_guard.hpp"
#include "centric/error.hpp"
#include "centric/motion/cartesian_motion.hpp"
#include "internal/concat.hpp"

#include <span>

namespace centric {

namespace {

// The line of the TCP from where the arm is at q0 to `to`, followed; its end state, or the
// follower's MotionError.
JointVector follow_line(const Manipulator& m, const JointVector& q0, const Pose& to, const LineFollowing& how,
                        double speed) {
  const Robot& robot = *m.robot;
  CartesianTask task;
  task.kinematics = &robot.kinematics();
  task.ik = &robot.ik();
  task.q0 = q0;
  task.X_FT = m.X_FT;
  task.path = CartesianPath::line(robot.kinematics().flange_pose(q0) * m.X_FT, to);
  task.name = robot.name();
  if (task.path.length() <= 1e-12 && task.path.angle() <= 1e-12) return q0;
  CartesianOptions options;
  options.cycle = how.cycle;
  const JointLimits s = path_parameter_limits(how.limits, task.path.length(), task.path.angle(), speed);
  return follow_path(task, s, options, "LIN").trajectory.goal();
}

// The transfer's goal as the robot strategy takes it: of the solutions nearest the seed first,
// the first free one (with a guard), else the nearest.
std::optional<JointVector> transfer_goal(const Manipulator& m, const Pose& X_B, const JointVector& seed,
                                         MotionGuard* guard) {
  IkSolver::Candidates all;
  const int n = m.robot->ik().candidates(X_B, seed, all, m.X_FT, IkSolver::exact());
  if (n == 0) return std::nullopt;
  const std::span<const JointVector> candidates(all.data(), static_cast<std::size_t>(n));
  const auto free = guard ? guard->first_free(*m.robot, candidates) : std::nullopt;
  return candidates[free.value_or(0)];
}

}  // namespace

std::optional<std::string> unfollowable_line(const Manipulator& m, const PickLines& lines, const LineFollowing& how,
                                             const std::string& what) {
  const char* line = "the line onto ";
  try {
    JointVector q = follow_line(m, lines.q_approach, lines.pick, how, 1.0);
    line = "the lift of ";
    q = follow_line(m, q, lines.lift, how, 1.0);
    const auto above = transfer_goal(m, lines.above_place, q, how.guard);
    if (!above) return internal::cat("cannot reach above the place of ", what);
    line = "the line down onto the place of ";
    q = follow_line(m, *above, lines.place, how, how.speed);
    line = "the retreat from ";
    follow_line(m, q, lines.retreat, how, 1.0);
  } catch (const Error& e) {  // MotionError; InvalidArgument for an arm that follows no lines
    return internal::cat(line, what, ": ", e.what());
  }
  return std::nullopt;
}

}  // namespace centric
