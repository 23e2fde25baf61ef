#include "centric/control/physics_control.hpp"

#include "control/control_messages.hpp"
#include "control/physics/physics_plant.hpp"

#include <algorithm>

namespace centric {
namespace {

using control_detail::cat;
using physics_detail::body_pose;

}  // namespace

// --- PhysicsControl ---------------------------------------------------------------------------

PhysicsControl::PhysicsControl(World& world, SimControl& controller, std::vector<const Robot*> robots,
                               std::vector<Gripper*> grippers, PhysicsOptions options)
    : impl_(std::make_shared<Impl>(world, controller, std::move(robots), std::move(grippers), options)) {
  Impl* im = impl_.get();
  impl_->observer = controller.on_cycle([im](double t) { im->step(t); });
}

PhysicsControl::~PhysicsControl() { impl_->controller.remove_cycle_observer(impl_->observer); }

namespace {
// Registered before the caller's observers: the world model is synced before the next command.
Execution synced_at_end(Execution e, const std::shared_ptr<PhysicsControl::Impl>& impl) {
  std::weak_ptr<PhysicsControl::Impl> weak = impl;
  e.on_done([weak](const Execution& done) {
    if (auto im = weak.lock()) {
      std::lock_guard lock(im->mutex);
      im->sync_loose_pieces(done.end_time());
    }
  });
  return e;
}
}  // namespace

Execution PhysicsControl::execute(std::span<const RobotMotion> motions) {
  return synced_at_end(impl_->controller.execute(motions), impl_);
}

Execution PhysicsControl::continue_with(const Execution& running, double at, std::span<const RobotMotion> motions) {
  return synced_at_end(impl_->controller.continue_with(running, at, motions), impl_);
}

Execution PhysicsControl::wait(double seconds) { return impl_->controller.wait(seconds); }

ControlHold PhysicsControl::hold() { return impl_->controller.hold(); }

Execution PhysicsControl::actuate(Gripper& gripper, GripperAction action, const PhysicalObject* object,
                                  const std::string& site, FrameId onto) {
  Impl& im = *impl_;
  auto outer = std::make_shared<ExecutionState>();
  Execution inner = im.controller.actuate(gripper, action, object, site, onto);
  {
    std::lock_guard lock(im.mutex);
    im.actuations[outer.get()] = inner;
  }
  std::weak_ptr<Impl> weak = impl_;
  auto finish = [weak, outer](ExecutionStatus status, std::string reason, double start, double end) {
    outer->start(start);
    outer->finish(status, std::move(reason), end);
    if (auto im2 = weak.lock()) {
      std::lock_guard lock(im2->mutex);
      im2->actuations.erase(outer.get());
    }
    ExecutionState::notify(outer);
  };
  Gripper* g = &gripper;
  inner.on_done([weak, outer, finish, g, action](const Execution& done) {
    auto im2 = weak.lock();
    if (!im2 || done.status() != ExecutionStatus::succeeded) {
      finish(im2 ? done.status() : ExecutionStatus::cancelled, im2 ? done.reason() : "the physics control is gone",
             done.start_time(), done.end_time());
      return;
    }
    std::unique_lock lock(im2->mutex);
    const int gi = im2->grip_of(*g);
    if (gi < 0) {
      lock.unlock();
      finish(ExecutionStatus::succeeded, "", done.start_time(), done.end_time());
      return;
    }
    Impl::GripPlant& gp = im2->grips[static_cast<std::size_t>(gi)];
    if (action == GripperAction::grip) {
      std::string why = im2->weld(gp, im2->piece_of(g->held()));
      if (!why.empty()) im2->fail(why);
      im2->sync_loose_pieces(done.end_time());
      lock.unlock();
      finish(why.empty() ? ExecutionStatus::succeeded : ExecutionStatus::failed, why, done.start_time(), done.end_time());
      return;
    }
    const int piece = gp.piece;
    if (gp.weld >= 0) im2->m->eq_active[gp.weld] = 0;
    gp.piece = -1;
    bool still_held = false;
    for (const Impl::GripPlant& other : im2->grips) still_held = still_held || (piece >= 0 && other.piece == piece);
    if (piece < 0 || still_held) {
      lock.unlock();
      finish(ExecutionStatus::succeeded, "", done.start_time(), done.end_time());
      return;
    }
    // Let it settle, then judge where it lies.
    Execution settle = im2->controller.wait(im2->options.settle_time);
    im2->actuations[outer.get()] = settle;
    lock.unlock();
    const double start = done.start_time();
    settle.on_done([weak, piece, finish, start](const Execution& settled) {
      auto im3 = weak.lock();
      if (!im3 || settled.status() != ExecutionStatus::succeeded) {
        finish(im3 ? settled.status() : ExecutionStatus::cancelled,
               im3 ? cat("released; settling ", settled.reason()) : "the physics control is gone", start, settled.end_time());
        return;
      }
      std::unique_lock lock3(im3->mutex);
      std::string why = im3->judge(piece);
      if (!why.empty()) im3->fail(why);
      im3->sync_loose_pieces(settled.end_time());
      lock3.unlock();
      finish(why.empty() ? ExecutionStatus::succeeded : ExecutionStatus::failed, why, start, settled.end_time());
    });
  });
  return Execution(outer);
}

void PhysicsControl::stop(const Execution& execution) {
  Execution inner = execution;
  {
    std::lock_guard lock(impl_->mutex);
    const auto it = impl_->actuations.find(execution.state().get());
    if (it != impl_->actuations.end()) inner = it->second;
  }
  impl_->controller.stop(inner);
}

void PhysicsControl::cancel(const Execution& execution) {
  Execution inner = execution;
  {
    std::lock_guard lock(impl_->mutex);
    const auto it = impl_->actuations.find(execution.state().get());
    if (it != impl_->actuations.end()) inner = it->second;
  }
  impl_->controller.cancel(inner);
}

RobotState PhysicsControl::state(const Robot& robot) const { return impl_->controller.state(robot); }

double PhysicsControl::now() const { return impl_->controller.now(); }

double PhysicsControl::cycle() const { return impl_->controller.cycle(); }

PhysicsReport PhysicsControl::report() const {
  const Impl& im = *impl_;
  std::lock_guard lock(im.mutex);
  PhysicsReport out = im.totals;
  out.objects.clear();
  for (const Impl::Piece& p : im.pieces) {
    PhysicsObjectReport o;
    o.name = p.object->name();
    const Pose actual = body_pose(im.d, p.body);
    bool held = false;
    for (const Impl::GripPlant& g : im.grips) held = held || (g.piece >= 0 && im.pieces[static_cast<std::size_t>(g.piece)].object == p.object);
    const Pose expected = held ? im.world.pose(*p.object) : p.predicted;
    o.position_error = translation_distance(actual, expected);
    o.orientation_error = angular_distance(actual, expected);
    o.max_slip = p.max_slip;
    o.placements = p.placements;
    out.objects.push_back(o);
  }
  return out;
}

Pose PhysicsControl::physics_pose(const PhysicalObject& workpiece) const {
  std::lock_guard lock(impl_->mutex);
  const int i = impl_->piece_of(&workpiece);
  if (i < 0) throw InvalidArgument(cat("physics: '", workpiece.name(), "' is no workpiece of the physics model"));
  return body_pose(impl_->d, impl_->pieces[static_cast<std::size_t>(i)].body);
}

const std::string& PhysicsControl::model_xml() const { return impl_->names.xml; }

const PhysicsOptions& PhysicsControl::options() const { return impl_->options; }

}  // namespace centric
