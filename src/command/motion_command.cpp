#include "centric/command/motion_command.hpp"

#include "centric/command/cell.hpp"
#include "centric/world/world.hpp"

#include <cmath>
#include <cstdio>
#include "internal/concat.hpp"

namespace centric {

const char* to_string(MotionKind kind) {
  switch (kind) {
    case MotionKind::lin: return "lin";
    case MotionKind::ptp: return "ptp";
    case MotionKind::circ: return "circ";
  }
  return "unknown";
}

MotionGoal MotionGoal::with_speed(double fraction) const {
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    std::string msg = "MotionGoal::with_speed: the speed is a fraction in (0, 1], got ";
    msg += std::to_string(fraction);
    throw InvalidArgument(msg);
  }
  MotionGoal g = *this;
  g.speed = fraction;
  return g;
}

MotionGoal MotionGoal::with_blend(double radius) const {
  if (!(radius >= 0.0) || !std::isfinite(radius)) {
    std::string msg = "MotionGoal::with_blend: the radius [m] must be finite and >= 0, got ";
    msg += std::to_string(radius);
    throw InvalidArgument(msg);
  }
  MotionGoal g = *this;
  g.blend = radius;
  return g;
}

MotionGoal MotionGoal::with_arm_near(const JointVector& q) const {
  MotionGoal g = *this;
  g.arm_near = q;
  return g;
}

MotionGoal MotionGoal::with_detour() const {
  MotionGoal g = *this;
  g.may_detour = true;
  return g;
}

MotionGoal MotionGoal::with_robot(std::string robot) const {
  MotionGoal g = *this;
  g.robot_hint = std::move(robot);
  return g;
}

MotionGoal MotionGoal::with_offset(const Pose& X_target_goal) const {
  MotionGoal g = *this;
  g.offset = X_target_goal;
  return g;
}

namespace {
MotionGoal make_goal(MotionKind kind, const CommandableObject& target, const Pose& offset) {
  if (!target.valid()) throw InvalidArgument("motion goal: the target frame is not valid");
  MotionGoal g;
  g.kind = kind;
  g.target = target;
  g.offset = offset;
  return g;
}
}  // namespace

MotionGoal lin(const CommandableObject& target, const Pose& offset) { return make_goal(MotionKind::lin, target, offset); }
MotionGoal ptp(const CommandableObject& target, const Pose& offset) { return make_goal(MotionKind::ptp, target, offset); }
MotionGoal circ(const CommandableObject& via, const CommandableObject& target, const Pose& offset) {
  MotionGoal g = make_goal(MotionKind::circ, target, offset);
  if (!via.valid()) throw InvalidArgument("circ: the auxiliary frame is not valid");
  g.via = via;
  return g;
}

MotionCommand::MotionCommand(CommandableObject target, FrameId moved, MotionGoal goal, Pose X_MP,
                             std::string point_name)
    : ObjectCommand(std::move(target)),
      goal_(std::move(goal)),
      moved_(moved),
      X_MP_(X_MP),
      point_name_(std::move(point_name)) {}

std::shared_ptr<MotionCommand> MotionCommand::make(const CommandableObject& point, MotionGoal goal) {
  if (!point.valid()) throw InvalidArgument("motion: the moved frame is not valid");
  if (goal.kind == MotionKind::circ && !goal.via) throw InvalidArgument("circ: needs an auxiliary frame (via)");
  return std::shared_ptr<MotionCommand>(
      new MotionCommand(point, point.frame_id(), std::move(goal), Pose::identity(), point.name()));
}

Pose MotionCommand::goal_pose() const { return goal_.target.pose() * goal_.offset; }

std::string MotionCommand::text() const {
  std::string out = to_string(goal_.kind);
  out += ' ';
  const std::string moved = target_.cell().world().frames().name(moved_);
  out += moved;
  if (moved != point_name_) {
    out += " (point ";
    out += point_name_;
    out += ')';
  }
  if (goal_.via) {
    out += " via ";
    out += goal_.via->name();
  }
  out += " -> ";
  out += goal_.target.name();
  if (!goal_.offset.is_approx(Pose::identity(), 0.0, 0.0)) out += " * offset";
  if (goal_.blend > 0.0) {
    char radius[32];
    std::snprintf(radius, sizeof radius, " blend %.3g m", goal_.blend);
    out += radius;
  }
  if (goal_.speed != 1.0) {
    out += " at ";
    out += std::to_string(static_cast<int>(std::lround(goal_.speed * 100)));
    out += "%";
  }
  return out;
}

std::shared_ptr<Command> MotionCommand::clone() const {
  return std::shared_ptr<MotionCommand>(new MotionCommand(target_, moved_, goal_, X_MP_, point_name_));
}

std::shared_ptr<Command> MotionCommand::make_undo(std::string* why) const {
  if (status() != CommandStatus::succeeded) {
    if (why) {
      *why = internal::cat("'", text(), "' has not succeeded, there is nothing to undo");
    }
    return nullptr;
  }
  // Back to where the point was, along the same kind of path: a line retraces the line.
  const FrameGraph& frames = target_.cell().world().frames();
  MotionGoal back = goal_;
  back.via.reset();
  if (back.kind == MotionKind::circ) back.kind = MotionKind::lin;
  back.target = CommandableObject(target_.cell(), frames.world(), false);
  back.offset = start_pose_;
  return std::shared_ptr<MotionCommand>(new MotionCommand(target_, moved_, back, X_MP_, point_name_));
}

std::shared_ptr<ObjectCommand> MotionCommand::transformed_for(const CommandableObject& parent, FrameId parent_frame,
                                                              const Pose&) const {
  const FrameGraph& frames = target_.cell().world().frames();
  // X_P,point = X_P,moved * X_moved,point, rigid at this moment (the moved frame hangs rigidly
  // from the child, the child from P). Looked up from the moved frame itself, not from the
  // command's addressee, which may be a joint-driven frame handed to its owner unchanged.
  const Pose X_P_point = frames.lookup(parent_frame, moved_) * X_MP_;
  auto out = std::shared_ptr<MotionCommand>(new MotionCommand(parent, parent_frame, goal_, X_P_point, point_name_));
  out->start_pose_ = start_pose_;
  out->hands_over_to_ = hands_over_to_;
  out->takes_over_from_ = takes_over_from_;
  return out;
}

void MotionCommand::start() {
  start_pose_ = target_.cell().world().frames().world_pose(moved_) * X_MP_;
  ObjectCommand::start();
}

}  // namespace centric
