#include "centric/command/load_sharing_strategy.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/command/robot_strategy.hpp"
#include "centric/command/shared_hold.hpp"
#include "centric/robot/carrying_capacity.hpp"
#include "centric/motion/synchronize.hpp"
#include "centric/planning/trajectory_check.hpp"
#include "command_reporter.hpp"
#include "delegation.hpp"
#include "guarded_submit.hpp"
#include "release_contact.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>
#include "internal/concat.hpp"
#include "internal/quantity_text.hpp"

namespace centric {

namespace {

using internal::kg;

std::string holder_names(const SharedHold& hold) {
  std::string out;
  for (const Gripper* g : hold.holders) {
    if (!out.empty()) out += ", ";
    out += g->name();
  }
  return out;
}

CartesianLimits tightest(const CartesianLimits& a, const CartesianLimits& b) {
  CartesianLimits l;
  l.velocity = std::min(a.velocity, b.velocity);
  l.acceleration = std::min(a.acceleration, b.acceleration);
  l.jerk = std::min(a.jerk, b.jerk);
  l.angular_velocity = std::min(a.angular_velocity, b.angular_velocity);
  l.angular_acceleration = std::min(a.angular_acceleration, b.angular_acceleration);
  l.angular_jerk = std::min(a.angular_jerk, b.angular_jerk);
  return l;
}

// The command's speed fraction f as path_parameter_limits applies it: v f, a f^2, j f^3.
CartesianLimits scaled(CartesianLimits l, double f) {
  l.velocity *= f;
  l.acceleration *= f * f;
  l.jerk *= f * f * f;
  l.angular_velocity *= f;
  l.angular_acceleration *= f * f;
  l.angular_jerk *= f * f * f;
  return l;
}

void release_by_all(const CommandableObject& object, ReleaseCommand& release, const SharedHold& hold,
                    const ProcessingStrategy& by) {
  Cell& cell = object.cell();
  std::vector<CommandPtr> releases;
  for (const Gripper* g : hold.holders)
    releases.push_back(ReleaseCommand::make(cell.object(g->object()), release.onto()));
  release.shared_trace()->add(
      {object.name(), by.name(), internal::cat("released by all holders in parallel: ", holder_names(hold)),
       release.text()});
  auto all = Parallel::make(std::move(releases));
  release.follow(all);
  if (!all->started()) all->execute();  // not if cancelled meanwhile
}

// The holders' robots as arms of one piece, each once (two holders on one robot: its chain is
// rigid, one part of the motion is enough), and the tightest of their Cartesian limits.
struct HolderArms {
  std::vector<HeldObjectArm> arms;
  std::vector<const Robot*> robots;
  CartesianLimits limits;
};

HolderArms holder_arms(const CommandableObject& object, MotionCommand& motion, const SharedHold& hold,
                       const ProcessingStrategy& by, const Pose& X_piece_point) {
  Cell& cell = object.cell();
  const PhysicalObject& piece = object.object();
  const FrameGraph& frames = cell.world().frames();
  const double carried = cell.world().carried_mass(piece);  // with what rests on it
  const double share = carried / static_cast<double>(hold.holders.size());
  HolderArms out;
  for (const Gripper* g : hold.holders) {
    const Robot* robot = robot_of(cell, *g);
    if (!robot || !rigidly_below(frames, g->tcp(), robot->flange()))
      refuse(object, by, motion, internal::cat(g->name(), " is not mounted on the flange of a robot of this cell"));
    if (share > carrying_capacity(robot->model(), g->spec()))
      refuse(object, by, motion,
             internal::cat(g->name(), " on ", robot->name(), " would carry ", kg(share), " of ", piece.name(), "'s ",
                           kg(carried), " but can carry ", kg(carrying_capacity(robot->model(), g->spec()))));
    if (std::find(out.robots.begin(), out.robots.end(), robot) != out.robots.end()) continue;
    HeldObjectArm arm;
    arm.kinematics = &robot->kinematics();
    arm.ik = &robot->ik();
    arm.X_WB = frames.world_pose(robot->base());
    arm.q0 = cell.control().state(*robot).q;
    arm.X_FO = frames.lookup(robot->flange(), g->tcp()) * holder_grasp(frames, *g) * X_piece_point;
    arm.name = robot->name();
    out.limits = out.robots.empty() ? cell.cartesian_limits(*robot) : tightest(out.limits, cell.cartesian_limits(*robot));
    out.arms.push_back(arm);
    out.robots.push_back(robot);
  }
  return out;
}

void move_together(const CommandableObject& object, MotionCommand& motion, const SharedHold& hold,
                   const ProcessingStrategy& by) {
  Cell& cell = object.cell();
  const PhysicalObject& piece = object.object();
  const FrameGraph& frames = cell.world().frames();
  const MotionGoal& goal = motion.goal();
  if (goal.kind != MotionKind::lin)
    refuse(object, by, motion,
           internal::cat("held by ", holder_names(hold), ", it moves on lines only (", to_string(goal.kind),
                         " would move the grippers apart); use lin"));
  if (!rigidly_below(frames, motion.moved_frame(), piece.base()))
    refuse(object, by, motion, internal::cat(frames.name(motion.moved_frame()), " is not rigidly attached to it"));
  // Every holder is a constraint: the piece hangs from something that would not move along.
  if (hold.holders.front()->constrained())
    refuse(object, by, motion,
           internal::cat("it hangs from ", frames.name(frames.parent(piece.base())),
                         ", which is no gripper holding it"));
  RobotControl& control = cell.control();
  const Pose X_piece_point = frames.lookup(piece.base(), motion.moved_frame()) * motion.X_moved_point();
  const HolderArms holders = holder_arms(object, motion, hold, by, X_piece_point);
  const std::vector<const Robot*>& robots = holders.robots;
  const Pose X_W_point = frames.world_pose(motion.moved_frame()) * motion.X_moved_point();
  const Pose X_W_goal = motion.goal_pose();
  if (translation_distance(X_W_point, X_W_goal) <= 1e-12 && angular_distance(X_W_point, X_W_goal) <= 1e-12) {
    motion.shared_trace()->add({object.name(), by.name(), "already there: nothing to move", motion.text()});
    CommandReporter::running(motion);
    CommandReporter::succeed(motion);
    return;
  }
  CartesianOptions options;
  options.cycle = control.cycle();
  // Throws MotionError naming the robot that cannot follow: nothing has moved yet.
  SynchronizedCartesianMotion planned = plan_object_lin(holders.arms, X_W_goal, scaled(holders.limits, goal.speed), options);
  const std::string who = robot_names(robots);
  // The holders move together: checked together (a shared piece's line is not planned around
  // anything; a collision on it fails the command before anything moves), watched as one: a
  // stop because the world changed in its way fails the command (a shared line is not planned
  // again).
  const std::string what = internal::cat("lin of the shared ", object.name(), " to ", goal.target.name());
  cell.motion_guard().check(robots, planned.trajectories, what);
  const double duration = planned.duration;
  const std::string action = internal::cat("held by ", holder_names(hold), ", ", motion.point_name(), " to ",
                                           describe_pose(X_W_goal), " in the world");
  GuardedMotion shared{robots, std::move(planned.trajectories), what, by.name()};
  MotionIntent coupled;
  coupled.kind = MotionIntent::Kind::coupled;
  coupled.point = motion.point_name();
  shared.intents.assign(robots.size(), coupled);
  guarded_submit(
      object, motion, std::move(shared),
      [&](const std::vector<Trajectory>&, double waited) {
        char buf[96];
        if (waited > 0.0)
          std::snprintf(buf, sizeof buf, ", %.3f s (waits %.1f s for another robot to pass): ", duration, waited);
        else
          std::snprintf(buf, sizeof buf, ", %.3f s: ", duration);
        return internal::cat("executes lin with ", who, " as one execution", buf, action);
      },
      [who, text = motion.text()](const MotionBlock& block) -> bool {
        char when[96];
        std::snprintf(when, sizeof when, " at %.3f s, %.3f s into it", block.control_time, block.time);
        throw CollisionError(internal::cat(who, ": ", text, ": stopped, the path became blocked (", block.pair.describe(),
                                           when, "); a shared line is not planned again"),
                             who, block.pair, block.time);
      });
}

}  // namespace

namespace {

// A motion asked of a robot (`with:`) that is not one of the holders' is not made by them instead.
void refuse_other_robot(const CommandableObject& object, MotionCommand& motion, const SharedHold& hold,
                        const ProcessingStrategy& by) {
  const std::string& asked = motion.goal().robot_hint;
  if (asked.empty()) return;
  std::string robots;
  for (const Gripper* g : hold.holders) {
    const Robot* robot = robot_of(object.cell(), *g);
    if (!robot) continue;
    if (robot->name() == asked) return;
    if (robots.find(robot->name()) == std::string::npos) robots += (robots.empty() ? "" : " and ") + robot->name();
  }
  refuse(object, by, motion,
         internal::cat("asked of robot '", asked, "' (with:), but ", object.object().name(), " is held by ", robots));
}

}  // namespace

void LoadSharingStrategy::process(const CommandableObject& object, Command& command) {
  Cell& cell = object.cell();
  // A frame (set explicitly): its piece moves it. Not shared (any more): as Delegation.
  if (!object.is_object()) {
    delegate_to_parent(object, command, *this);
    return;
  }
  if (const Robot* robot = cell.robot(object.object())) {
    const PhysicalObject* piece = shared_piece_of(cell, *robot);
    if (!piece || !dynamic_cast<MotionCommand*>(&command)) {
      RobotMotionStrategy().process(object, command);  // free again (or not a motion): as usual
      return;
    }
    // Moving alone would tear the closed chain.
    std::string mine, others;
    for (const Gripper* g : shared_hold(cell, *piece).holders) {
      std::string& list = robot_of(cell, *g) == robot ? mine : others;
      if (!list.empty()) list += ", ";
      list += g->name();
    }
    refuse(object, *this, command,
           internal::cat(mine, " holds ", piece->name(), " together with ", others, "; move ", piece->name(),
                         " (all of them together), or release it first"));
  }
  const SharedHold hold = shared_hold(cell, object.object());
  if (!hold.shared()) {
    delegate_to_parent(object, command, *this);
    return;
  }
  if (auto* motion = dynamic_cast<MotionCommand*>(&command)) {
    refuse_other_robot(object, *motion, hold, *this);
    move_together(object, *motion, hold, *this);
    return;
  }
  if (auto* release = dynamic_cast<ReleaseCommand*>(&command)) {
    // Checked once for all holders, before any of them lets go.
    if (auto why = release_contact_problem(cell.world(), object.object(), release->onto())) refuse(object, *this, command, *why);
    release_by_all(object, *release, hold, *this);
    return;
  }
  if (dynamic_cast<GripCommand*>(&command))
    refuse(object, *this, command,
           internal::cat("held by ", holder_names(hold),
                         " already; address a further grip to the gripper that is to take it"));
  refuse(object, *this, command, internal::cat("shared load; it accepts ", accepts(), ", not '", command.text(), "'"));
}

}  // namespace centric
