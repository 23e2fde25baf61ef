#include "centric/command/robot_strategy.hpp"

#include "centric/command/line_detour.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/motion/cartesian_error.hpp"
#include "centric/motion/cartesian_motion.hpp"
#include "centric/motion/waypoint_motion.hpp"
#include "centric/robot/model_limits.hpp"
#include "command_reporter.hpp"
#include "delegation.hpp"
#include "guarded_submit.hpp"
#include "robot_in_the_way.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>
#include "internal/concat.hpp"

namespace centric {

namespace {

[[noreturn]] void unreachable(const Robot& robot, const MotionCommand& m, const IkResult& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " (IK %s, %.3g m / %.3g rad from it)", to_string(r.status), r.position_error,
                r.orientation_error);
  std::string msg = to_string(m.goal().kind);
  msg += " for ";
  msg += robot.name();
  msg += ": no joint configuration within the limits puts ";
  msg += m.point_name();
  msg += " at ";
  msg += m.goal().target.name();
  msg += buf;
  MotionFailure f;
  f.reason = MotionFailure::Reason::unreachable;
  f.robot = robot.name();
  throw MotionError(msg, f);
}

// The joints that put the point X_FP (on the flange) at X_BG, nearest to q_seed; of the
// closed-form solutions the nearest where the robot collides with nothing, when the guard checks
// (an arm reaching over a box with its elbow down hits it; elbow up it does not).
JointVector goal_joints(const Cell& cell, const Robot& robot, const MotionCommand& m, const JointVector& q_seed,
                        const Pose& X_FP, const Pose& X_BG) {
  const FreeConfiguration found = cell.motion_guard().free_configuration(robot, X_BG, q_seed, X_FP);
  if (!found.goal()) unreachable(robot, m, robot.ik().nearest(X_BG, q_seed, X_FP, IkSolver::exact()));
  return *found.goal();
}

PathFollowing following(const Cell& cell, const Robot& robot, const Pose& X_FP, const MotionGoal& goal) {
  return {&robot, X_FP, cell.cartesian_limits(robot), goal.speed, cell.control().cycle()};
}

// A blocked line as a detour (line_detour.hpp), counted.
Trajectory counted_detour(const Cell& cell, const Robot& robot, const MotionCommand& m, const JointVector& q0,
                          const Pose& X_FP, const Pose& X_BG, std::span<const JointLimits> limits, const std::string& what) {
  MotionGuard& guard = cell.motion_guard();
  const Eigen::Vector3d up =
      cell.world().frames().world_pose(robot.base()).rotation().inverse() * Eigen::Vector3d::UnitZ();
  try {
    Trajectory detour = line_detour(guard, following(cell, robot, X_FP, m.goal()), q0, X_BG, up, limits, what);
    guard.count_detour();
    return detour;
  } catch (const Error&) {
    guard.count_refusal();
    throw;
  }
}

// How often a command plans again after the guard stopped its motion (the world keeps changing
// in its way: give up with the last block).
constexpr int max_replans = 8;

// What a command has been through: replans after the guard stopped its motion, and the control
// time it waited for another robot to move out of its way.
struct Tries {
  int replans = 0;
  double waited = 0.0;
};

void run_motion(const CommandableObject& object, Command& command, MotionCommand& motion_command, Robot& robot_ref,
                Tries tries);

// A motion the guard stopped because the world changed in its way plans again from where it
// stopped (true); a stop it could not keep clear, a cancel, or too many replans end it (false or
// the error).
bool replan_after_stop(const CommandableObject& object, const std::shared_ptr<Command>& command, MotionCommand& motion,
                       Robot& robot, const MotionBlock& block, Tries tries) {
  const int replans = tries.replans;
  if (CommandReporter::cancel_requested(*command)) return false;
  char buf[128];
  std::snprintf(buf, sizeof buf, " at %.3f s, %.3f s into its motion", block.control_time, block.time);
  const std::string blocked = internal::cat(block.pair.describe(), buf);
  if (block.unavoidable || replans >= max_replans) {
    throw CollisionError(internal::cat(robot.name(), ": ", command->text(), ": the path became blocked (", blocked, ")",
                                       block.unavoidable ? " too close to stop clear of it" : ", again and again"),
                         robot.name(), block.pair, block.time);
  }
  command->shared_trace()->add({object.name(), "RobotMotion",
                                internal::cat("stopped: the path became blocked (", blocked, "); plans again from there"),
                                command->text()});
  ++tries.replans;
  CommandReporter::process_timed(*command, [&] { run_motion(object, *command, motion, robot, tries); });
  return true;
}

// A goal or line blocked by another robot at work (robot_in_the_way.hpp): the command waits a
// moment of control time and plans again (true); false when nothing like that blocks it, or it
// has waited long enough (the caller then fails with the block).
bool wait_for_robot_in_the_way(const CommandableObject& object, Command& command, MotionCommand& motion, Robot& robot,
                               const CollisionPair& pair, Tries tries) {
  Cell& cell = object.cell();
  const Robot* other = robot_at_work_in_the_way(cell, robot, pair);
  if (other == nullptr || tries.waited >= kInTheWayPatience) return false;
  if (tries.waited == 0.0)
    command.shared_trace()->add({object.name(), "RobotMotion",
                                 internal::cat("waits for ", other->name(), " to move out of the way (", pair.describe(), ")"),
                                 command.text()});
  CommandReporter::running(command);
  RobotControl& control = cell.control();
  const Execution pause = control.wait(kInTheWayRetry);
  CommandReporter::set_canceller(command, [&control, pause] { control.cancel(pause); });
  tries.waited += kInTheWayRetry;
  pause.on_done([object, self = command.shared_from_this(), &motion, &robot, tries](const Execution& e) {
    if (e.status() != ExecutionStatus::succeeded) {
      CommandReporter::cancelled(*self, internal::cat("cancelled while waiting for another robot (", e.reason(), ")"));
      return;
    }
    CommandReporter::process_timed(*self, [&] {
      try {
        run_motion(object, *self, motion, robot, tries);
      } catch (...) {
        CommandReporter::fail(*self, std::current_exception());
      }
    });
  });
  return true;
}

// A motion made for the guard's check: its trajectory and how it came about ("lin", "ptp
// planned around obstacles"); none: the point is already there.
struct PlannedMotion {
  Trajectory trajectory;
  std::string how;
};

PlannedMotion plan_ptp_motion(const Cell& cell, const Robot& robot, const MotionCommand& motion, const JointVector& q0,
                              const Pose& X_FP, const Pose& X_BG, std::span<const JointLimits> limits) {
  const MotionGoal& goal = motion.goal();
  const JointVector& near = goal.arm_near && goal.arm_near->size() == q0.size() ? *goal.arm_near : q0;
  const std::vector<std::string> names = joint_names(robot.model());
  Trajectory direct(plan_ptp(q0, goal_joints(cell, robot, motion, near, X_FP, X_BG), limits, names));
  MotionGuard::Ptp ptp = cell.motion_guard().ptp(robot, std::move(direct), limits, internal::cat("ptp to ", goal.target.name()));
  return {std::move(ptp.trajectory), ptp.planned ? "ptp planned around obstacles" : "ptp"};
}

// A LIN or CIRC along its path; a blocked line a detour where the guard allows it.
std::optional<PlannedMotion> plan_path_motion(const Cell& cell, const Robot& robot, const MotionCommand& motion,
                                              const JointVector& q0, const Pose& X_FP, const Pose& X_BG,
                                              std::span<const JointLimits> limits) {
  const MotionGoal& goal = motion.goal();
  const Pose X_BP0 = robot.kinematics().flange_pose(q0) * X_FP;
  CartesianPath path;
  PlannedMotion out;
  if (goal.kind == MotionKind::lin) {
    path = CartesianPath::line(X_BP0, X_BG);
    out.how = "lin";
  } else {
    const Eigen::Vector3d via = cell.world().frames().lookup(robot.base(), goal.via->frame_id()).translation();
    path = CartesianPath::arc(X_BP0, via, X_BG);
    out.how = "circ";
  }
  if (path.length() <= 1e-12 && path.angle() <= 1e-12) return std::nullopt;
  out.trajectory = follow_path(following(cell, robot, X_FP, goal), q0, path, goal.kind == MotionKind::lin ? "LIN" : "CIRC");
  MotionGuard& guard = cell.motion_guard();
  const std::string what = internal::cat(out.how, " to ", goal.target.name());
  if (auto blocked = guard.find_collision(robot, out.trajectory, what)) {
    const bool detour = goal.kind == MotionKind::lin && (guard.options().line_detours || goal.may_detour) &&
                        guard.options().policy == CollisionPolicy::plan;
    if (!detour) {
      guard.count_refusal();
      throw *blocked;
    }
    out.trajectory = counted_detour(cell, robot, motion, q0, X_FP, X_BG, limits, what);
    out.how = "lin with a planned detour (" + blocked->pair().describe() + " on the line)";
  }
  return out;
}

// "executes lin of 6 joints, 1.234 s: flange point ... to ... in the base (waits ...)".
std::string motion_action(const Robot& robot, const std::string& how, const Trajectory& trajectory, double waited,
                          const Pose& X_FP, const Pose& X_BG) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " of %d joints, %.3f s", robot.dof(), trajectory.duration());
  std::string action = internal::cat("executes ", how, buf, ": flange point ", describe_pose(X_FP), " to ",
                                     describe_pose(X_BG), " in the base");
  if (waited > 0.0) {
    std::snprintf(buf, sizeof buf, " (waits %.1f s at its start for another robot to pass)", waited);
    action += buf;
  }
  return action;
}

void run_motion(const CommandableObject& object, Command& command, MotionCommand& motion_command, Robot& robot_ref,
                Tries tries) {
  MotionCommand* motion = &motion_command;
  Robot* robot = &robot_ref;
  Cell& cell = object.cell();
  const FrameGraph& frames = cell.world().frames();
  const JointVector q0 = cell.control().state(*robot).q;
  const Pose X_FP = frames.lookup(robot->flange(), motion->moved_frame()) * motion->X_moved_point();
  const Pose X_BG = frames.lookup(robot->base(), motion->goal().target.frame_id()) * motion->goal().offset;
  const MotionGoal& goal = motion->goal();
  const auto limits = joint_limits(robot->model(), goal.speed);
  std::optional<PlannedMotion> planned;
  try {
    planned = goal.kind == MotionKind::ptp ? plan_ptp_motion(cell, *robot, *motion, q0, X_FP, X_BG, limits)
                                           : plan_path_motion(cell, *robot, *motion, q0, X_FP, X_BG, limits);
  } catch (const PathPlanningError& e) {
    if (e.blocking() && wait_for_robot_in_the_way(object, command, *motion, *robot, *e.blocking(), tries)) return;
    throw;
  } catch (const CollisionError& e) {
    if (wait_for_robot_in_the_way(object, command, *motion, *robot, e.pair(), tries)) return;
    throw;
  }
  if (!planned) {
    command.shared_trace()->add({object.name(), "RobotMotion", "already there: nothing to move", command.text()});
    CommandReporter::running(command);
    CommandReporter::succeed(command);
    return;
  }
  GuardedMotion submitted{{robot}, {}, internal::cat(planned->how, " to ", goal.target.name()), "RobotMotion"};
  submitted.trajectories.push_back(std::move(planned->trajectory));
  try {
    guarded_submit(
        object, command, std::move(submitted),
        [&](const std::vector<Trajectory>& admitted, double waited) {
          return motion_action(*robot, planned->how, admitted.front(), waited, X_FP, X_BG);
        },
        [object, self = command.shared_from_this(), motion, robot, tries](const MotionBlock& block) {
          return replan_after_stop(object, self, *motion, *robot, block, tries);
        });
  } catch (const CollisionError& e) {
    // A robot that moves meanwhile crosses the motion, and stands in its way where its motion
    // ends: it is at work, and will move on (refused by the monitor before anything moved).
    if (wait_for_robot_in_the_way(object, command, *motion, *robot, e.pair(), tries)) return;
    throw;
  }
}

}  // namespace

void RobotMotionStrategy::process(const CommandableObject& object, Command& command) {
  auto* motion = dynamic_cast<MotionCommand*>(&command);
  Cell& cell = object.cell();
  Robot* robot = cell.robot(object.object());
  if (!robot) refuse(object, *this, command, "not a robot of this cell");
  if (!motion) delegate_to_parent(object, command, *this);  // a robot on a rail, a mobile base
  if (!motion) return;
  const FrameGraph& frames = cell.world().frames();
  if (!rigidly_below(frames, motion->moved_frame(), robot->flange())) {
    refuse(object, *this, command,
           internal::cat("moves frames on its flange; ", frames.name(motion->moved_frame()), " is not rigidly attached to it"));
  }
  run_motion(object, command, *motion, *robot, {});
}

}  // namespace centric
