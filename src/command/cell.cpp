#include "centric/command/cell.hpp"

#include "centric/command/delegation_strategy.hpp"
#include "centric/command/gripper_strategy.hpp"
#include "centric/command/load_sharing_strategy.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/command/resting_strategy.hpp"
#include "centric/command/robot_strategy.hpp"
#include "centric/command/shared_hold.hpp"
#include "centric/world/object_errors.hpp"

#include <algorithm>
#include "internal/concat.hpp"

namespace centric {

Cell::Cell(World& world, RobotControl& control)
    : world_(&world),
      control_(&control),
      robot_strategy_(std::make_shared<RobotMotionStrategy>()),
      gripper_strategy_(std::make_shared<GripperStrategy>()),
      delegation_(std::make_shared<DelegationStrategy>()),
      resting_(std::make_shared<RestingStrategy>()),
      load_sharing_(std::make_shared<LoadSharingStrategy>()),
      geometric_(std::make_shared<GeometricTransformation>()),
      guard_(std::make_shared<MotionGuard>()) {}

void Cell::set_motion_guard(std::shared_ptr<MotionGuard> guard) {
  if (!guard) throw InvalidArgument("Cell::set_motion_guard: no guard given (a MotionGuard() checks nothing)");
  guard_ = std::move(guard);
}

void Cell::add(Robot& robot) {
  std::lock_guard lock(mutex_);
  if (std::find(robots_.begin(), robots_.end(), &robot) == robots_.end()) robots_.push_back(&robot);
}

void Cell::add(Gripper& gripper) {
  std::lock_guard lock(mutex_);
  if (std::find(grippers_.begin(), grippers_.end(), &gripper) == grippers_.end()) grippers_.push_back(&gripper);
}

Robot* Cell::robot(const PhysicalObject& object) const {
  for (Robot* r : robots_)
    if (&r->object() == &object) return r;
  return nullptr;
}

Gripper* Cell::gripper(const PhysicalObject& object) const {
  for (Gripper* g : grippers_)
    if (&g->object() == &object) return g;
  return nullptr;
}

Gripper* Cell::holder(const PhysicalObject& object) const {
  const SharedHold hold = shared_hold(*this, object);
  return hold.holders.empty() ? nullptr : hold.holders.front();
}

CommandableObject Cell::object(std::string_view name) { return object(world_->object(name)); }

CommandableObject Cell::object(const PhysicalObject& object) { return CommandableObject(*this, object.base(), true); }

CommandableObject Cell::frame(std::string_view name) {
  const FrameId f = world_->frames().id(name);
  return CommandableObject(*this, f, false);
}

Cell::Key Cell::key(const CommandableObject& h) {
  const FrameId f = h.frame_id();
  return {(static_cast<std::uint64_t>(f.generation) << 32) | f.index, h.is_object()};
}

std::shared_ptr<ProcessingStrategy> Cell::strategy(const CommandableObject& handle) const {
  {
    std::lock_guard lock(mutex_);
    const auto it = strategies_.find(key(handle));
    if (it != strategies_.end()) return it->second;
  }
  if (!handle.is_object()) return delegation_;
  const PhysicalObject& o = handle.object();
  // A shared load, and the robots carrying it, move only together.
  if (const Robot* r = robot(o)) return shared_piece_of(*this, *r) ? load_sharing_ : robot_strategy_;
  if (gripper(o)) return gripper_strategy_;
  if (o.kind() == ObjectKind::Workpiece && shared_hold(*this, o).shared()) return load_sharing_;
  // A workpiece held by a manipulator (a tool or a robot) delegates; one that rests, on the
  // floor, a fixture or another box, waits for a manipulator.
  if (const PhysicalObject* p = world_->parent_object(o))
    if (p->kind() == ObjectKind::Tool || p->kind() == ObjectKind::Robot) return delegation_;
  std::lock_guard lock(mutex_);
  return resting_;
}

void Cell::set_strategy(const CommandableObject& handle, std::shared_ptr<ProcessingStrategy> strategy) {
  if (!strategy) throw InvalidArgument(internal::cat("Cell::set_strategy: null strategy for ", handle.name()));
  std::lock_guard lock(mutex_);
  strategies_[key(handle)] = std::move(strategy);
}

void Cell::clear_strategy(const CommandableObject& handle) {
  std::lock_guard lock(mutex_);
  strategies_.erase(key(handle));
}

void Cell::set_resting_strategy(std::shared_ptr<ProcessingStrategy> strategy) {
  if (!strategy) throw InvalidArgument("Cell::set_resting_strategy: null strategy");
  std::lock_guard lock(mutex_);
  resting_ = std::move(strategy);
}

std::shared_ptr<Transformation> Cell::transformation(const CommandableObject& child) const {
  std::lock_guard lock(mutex_);
  const auto it = transformations_.find(key(child));
  return it != transformations_.end() ? it->second : geometric_;
}

void Cell::set_transformation(const CommandableObject& child, std::shared_ptr<Transformation> transformation) {
  if (!transformation) throw InvalidArgument(internal::cat("Cell::set_transformation: null transformation for ", child.name()));
  std::lock_guard lock(mutex_);
  transformations_[key(child)] = std::move(transformation);
}

CartesianLimits Cell::cartesian_limits(const Robot&) const { return cartesian_limits_; }

}  // namespace centric
