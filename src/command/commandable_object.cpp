#include "centric/command/commandable_object.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/hand_over.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/world/frame_errors.hpp"
#include "wait_for_motion_before.hpp"

namespace centric {

const PhysicalObject& CommandableObject::object() const {
  const PhysicalObject* o = cell_->world().owner(frame_);
  if (!o) {
    std::string msg = "frame ";
    msg += cell_->world().frames().name(frame_);
    msg += " belongs to no object";
    throw UnknownFrame(msg);
  }
  return *o;
}

std::string CommandableObject::name() const {
  if (!valid()) return "(none)";
  return is_object_ ? object().name() : cell_->world().frames().name(frame_);
}

CommandableObject CommandableObject::frame(std::string_view name) const {
  const PhysicalObject& o = object();
  // "box1/bottom" and "bottom" name the same frame of box1.
  if (name.size() > o.name().size() && name.substr(0, o.name().size()) == o.name() && name[o.name().size()] == '/')
    name.remove_prefix(o.name().size() + 1);
  const FrameId f = o.frame(name);
  return CommandableObject(*cell_, f, f == o.base());
}

CommandableObject CommandableObject::owner() const { return CommandableObject(*cell_, object().base(), true); }

Pose CommandableObject::pose() const { return cell_->world().frames().world_pose(frame_); }

std::shared_ptr<ProcessingStrategy> CommandableObject::strategy() const { return cell_->strategy(*this); }

void CommandableObject::set_strategy(std::shared_ptr<ProcessingStrategy> strategy) const {
  cell_->set_strategy(*this, std::move(strategy));
}

void CommandableObject::process(Command& command) const {
  // Keep the strategy alive while it processes, even if it is swapped meanwhile.
  const std::shared_ptr<ProcessingStrategy> s = strategy();
  auto* motion = dynamic_cast<MotionCommand*>(&command);
  const std::shared_ptr<HandOver> before = motion ? motion->takes_over_from() : nullptr;
  if (before && !s->takes_early_motions() && !before->first_has_ended()) {
    // Started early, but not by a robot that can take over: it waits for the motion before.
    wait_for_motion_before(command, *before, [handle = *this, &command] { handle.process(command); });
    return;
  }
  s->process(*this, command);
}

namespace {
std::shared_ptr<Command> run(std::shared_ptr<Command> c) {
  c->execute();
  c->get();
  return c;
}
}  // namespace

std::shared_ptr<Command> CommandableObject::move(const MotionGoal& goal) const {
  return run(MotionCommand::make(*this, goal));
}
std::shared_ptr<Command> CommandableObject::grip() const { return run(GripCommand::make(*this)); }
std::shared_ptr<Command> CommandableObject::release() const { return run(ReleaseCommand::make(*this)); }

}  // namespace centric
