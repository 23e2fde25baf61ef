#include "centric/command/robot_strategy.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/motion/cartesian_error.hpp"
#include "centric/motion/cartesian_motion.hpp"
#include "centric/motion/waypoint_motion.hpp"
#include "centric/planning/motion_guard.hpp"
#include "centric/robot/model_limits.hpp"
#include "command_reporter.hpp"
#include "delegation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>
#include "internal/concat.hpp"

namespace centric {

namespace {

std::vector<JointLimits> scaled_limits(const RobotModel& model, double f) {
  std::vector<JointLimits> out;
  for (const auto& j : model.joints) {
    JointLimits l = j.limits;
    l.velocity *= f;
    l.acceleration *= f * f;
    l.jerk *= f * f * f;
    out.push_back(l);
  }
  return out;
}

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

// The joints that put the point X_FP (on the flange) at X_BG, nearest to q_seed; with a motion
// guard, of the closed-form solutions the nearest where the robot collides with nothing (an arm
// reaching over a box with its elbow down hits it; elbow up it does not).
JointVector goal_joints(const Cell& cell, const Robot& robot, const MotionCommand& m, const JointVector& q_seed,
                        const Pose& X_FP, const Pose& X_BG) {
  IkSolver::Candidates all;
  const int n = robot.ik().candidates(X_BG, q_seed, all, X_FP, IkSolver::exact());
  if (n == 0) unreachable(robot, m, robot.ik().nearest(X_BG, q_seed, X_FP, IkSolver::exact()));
  if (MotionGuard* guard = cell.motion_guard()) {
    const int free = guard->first_free(robot, std::span<const JointVector>(all.data(), static_cast<std::size_t>(n)));
    if (free >= 0) return all[static_cast<std::size_t>(free)];
  }
  return all[0];
}

Trajectory follow(const Cell& cell, const Robot& robot, const JointVector& q0, const Pose& X_FP, const CartesianPath& path,
                  const MotionGoal& goal) {
  CartesianTask task;
  task.kinematics = &robot.kinematics();
  task.ik = &robot.ik();
  task.q0 = q0;
  task.X_FT = X_FP;
  task.path = path;
  task.name = robot.name();
  CartesianOptions options;
  options.cycle = cell.control().cycle();
  const JointLimits s_limits =
      path_parameter_limits(cell.cartesian_limits(robot), path.length(), path.angle(), goal.speed);
  const char* label = goal.kind == MotionKind::lin ? "LIN" : "CIRC";
  return std::move(follow_path(task, s_limits, options, label).trajectory);
}

// A blocked line as a detour: a planned joint-space path to a point short of the goal, then
// the rest straight to the goal, so the piece arrives the way a line would: first back along
// the line itself (by the guard's detour_approach, at most half the line), else from above (the
// world's z: a line that runs flat into its goal next to a wall cannot end on the line).
Trajectory line_detour(const Cell& cell, const Robot& robot, const MotionCommand& m, const JointVector& q0,
                       const Pose& X_FP, const Pose& X_BP0, const Pose& X_BG, std::span<const JointLimits> limits,
                       const std::string& what) {
  MotionGuard& guard = *cell.motion_guard();
  const FrameGraph& frames = cell.world().frames();
  const double approach = guard.options().detour_approach;
  const Eigen::Vector3d line = X_BG.translation() - X_BP0.translation();
  const Eigen::Vector3d up = frames.world_pose(robot.base()).rotation().inverse() * Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> backs;  // from the goal to the detour's end
  if (line.norm() > 1e-12) backs.push_back(-line.normalized() * std::min(approach, 0.5 * line.norm()));
  backs.push_back(up * approach);
  const JointVector q_goal = goal_joints(cell, robot, m, q0, X_FP, X_BG);
  if (const auto hits = guard.collisions_at(robot, q_goal); !hits.empty()) {  // no way in can help
    guard.count_refusal();
    std::string pairs;
    for (const CollisionPair& p : hits) pairs += (pairs.empty() ? "" : "; ") + p.describe();
    throw PathPlanningError(
        internal::cat(what, ": ", robot.name(), ": the goal collides in every arm configuration: ", pairs),
        PathPlanningError::Reason::goal_in_collision, hits.front());
  }
  for (std::size_t k = 0; k < backs.size(); ++k) {
    const Pose X_BA(X_BG.rotation(), X_BG.translation() + backs[k]);
    try {
      const JointVector q_a = goal_joints(cell, robot, m, q_goal, X_FP, X_BA);
      const Trajectory last = follow(cell, robot, q_a, X_FP, CartesianPath::line(X_BA, X_BG), m.goal());
      if (auto blocked = guard.find_collision(robot, last, what + " (the detour's last stretch)")) throw *blocked;
      const Trajectory to_a = guard.path(robot, q0, q_a, limits, what + " (detour)");
      const std::array<Trajectory, 2> parts{to_a, last};
      guard.count_detour();
      return Trajectory(concatenate(parts, cell.control().cycle()));
    } catch (const Error&) {
      if (k + 1 < backs.size()) continue;
      guard.count_refusal();  // the last way in: its error says why
      throw;
    }
  }
  throw InvalidArgument("line_detour: no way in");  // not reached: the loop returns or throws
}

// How often a command plans again after the guard stopped its motion (the world keeps changing
// in its way: give up with the last block).
constexpr int max_replans = 8;

void run_motion(const CommandableObject& object, Command& command, MotionCommand& motion_command, Robot& robot_ref,
                int replans);

// A motion the guard stopped because the world changed in its way plans again from where it
// stopped (true); a stop it could not keep clear, a cancel, or too many replans end it (false or
// the error).
bool replan_after_stop(const CommandableObject& object, const std::shared_ptr<Command>& command, MotionCommand& motion,
                       Robot& robot, MotionGuard& guard, MotionGuard::WatchId id, int replans) {
  const std::optional<MotionBlock> block = guard.take_block(id);
  if (!block || CommandReporter::cancel_requested(*command)) return false;
  char buf[128];
  std::snprintf(buf, sizeof buf, " at %.3f s, %.3f s into its motion", block->control_time, block->time);
  const std::string blocked = internal::cat(block->pair.describe(), buf);
  if (block->unavoidable || replans >= max_replans) {
    throw CollisionError(internal::cat(robot.name(), ": ", command->text(), ": the path became blocked (", blocked, ")",
                                       block->unavoidable ? " too close to stop clear of it" : ", again and again"),
                         robot.name(), block->pair, block->time);
  }
  command->shared_trace()->add({object.name(), "RobotMotion",
                                internal::cat("stopped: the path became blocked (", blocked, "); plans again from there"),
                                command->text()});
  CommandReporter::process_timed(*command, [&] { run_motion(object, *command, motion, robot, replans + 1); });
  return true;
}

void run_motion(const CommandableObject& object, Command& command, MotionCommand& motion_command, Robot& robot_ref,
                int replans) {
  MotionCommand* motion = &motion_command;
  Robot* robot = &robot_ref;
  Cell& cell = object.cell();
  const FrameGraph& frames = cell.world().frames();
  RobotControl& control = cell.control();
  const RobotState state = control.state(*robot);
  const JointVector& q0 = state.q;
  const Pose X_FP = frames.lookup(robot->flange(), motion->moved_frame()) * motion->X_moved_point();
  const Pose X_BG = frames.lookup(robot->base(), motion->goal().target.frame_id()) * motion->goal().offset;
  const MotionGoal& goal = motion->goal();

  Trajectory trajectory;
  std::string how;
  MotionGuard* guard = cell.motion_guard();
  const auto limits = scaled_limits(robot->model(), goal.speed);
  if (goal.kind == MotionKind::ptp) {
    how = "ptp";
    const JointVector& near = goal.arm_near && goal.arm_near->size() == q0.size() ? *goal.arm_near : q0;
    const std::vector<std::string> names = joint_names(robot->model());
    Trajectory direct(plan_ptp(q0, goal_joints(cell, *robot, *motion, near, X_FP, X_BG), limits, names));
    bool planned = false;
    trajectory = guard ? guard->ptp(*robot, std::move(direct), limits, internal::cat("ptp to ", goal.target.name()), &planned)
                       : std::move(direct);
    if (planned) how = "ptp planned around obstacles";
  } else {
    const Pose X_BP0 = robot->kinematics().flange_pose(q0) * X_FP;
    CartesianPath path;
    if (goal.kind == MotionKind::lin) {
      path = CartesianPath::line(X_BP0, X_BG);
      how = "lin";
    } else {
      const Eigen::Vector3d via = frames.lookup(robot->base(), goal.via->frame_id()).translation();
      path = CartesianPath::arc(X_BP0, via, X_BG);
      how = "circ";
    }
    if (path.length() <= 1e-12 && path.angle() <= 1e-12) {
      command.shared_trace()->add({object.name(), "RobotMotion", "already there: nothing to move", command.text()});
      CommandReporter::running(command);
      CommandReporter::succeed(command);
      return;
    }
    trajectory = follow(cell, *robot, q0, X_FP, path, goal);
    const std::string what = internal::cat(how, " to ", goal.target.name());
    if (auto blocked = guard ? guard->find_collision(*robot, trajectory, what) : std::nullopt) {
      const bool detour = goal.kind == MotionKind::lin && (guard->options().line_detours || goal.may_detour) &&
                          guard->options().policy == CollisionPolicy::plan;
      if (!detour) {
        guard->count_refusal();
        throw *blocked;
      }
      trajectory = line_detour(cell, *robot, *motion, q0, X_FP, X_BP0, X_BG, limits, what);
      how = "lin with a planned detour (" + blocked->pair().describe() + " on the line)";
    }
  }
  double waited = 0.0;
  if (guard) trajectory = guard->admit(*robot, std::move(trajectory), internal::cat(how, " to ", goal.target.name()), control, &waited);
  char buf[96];
  std::snprintf(buf, sizeof buf, " of %d joints, %.3f s", robot->dof(), trajectory.duration());
  std::string action = "executes ";
  action += how;
  action += buf;
  action += ": flange point ";
  action += describe_pose(X_FP);
  action += " to ";
  action += describe_pose(X_BG);
  action += " in the base";
  if (waited > 0.0) {
    std::snprintf(buf, sizeof buf, " (waits %.1f s at its start for another robot to pass)", waited);
    action += buf;
  }
  command.shared_trace()->add({object.name(), "RobotMotion", action, command.text()});
  // Held until the command is bound to the execution, so that on simulated time no cycle of
  // it runs before the command can report progress or be cancelled.
  ControlHold hold = control.hold();
  const Robot* const moving[] = {robot};
  const Execution execution = control.execute(*robot, trajectory);
  if (!guard) {
    CommandReporter::bind(command, control, execution);
    return;
  }
  const MotionGuard::WatchId id = guard->watch(moving, {trajectory}, execution, control);
  CommandReporter::bind(command, control, execution, {},
                        [object, self = command.shared_from_this(), motion, robot, guard, id, replans](const Execution&) {
                          return replan_after_stop(object, self, *motion, *robot, *guard, id, replans);
                        });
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
  run_motion(object, command, *motion, *robot, 0);
}

}  // namespace centric
