// DdsControl's RobotControl calls: each checks what it can locally and queues; the cycle sends.
#include "control/control_messages.hpp"
#include "dds/dds_control_impl.hpp"

#include <cmath>

namespace centric::dds {

using control_detail::cat;

namespace {

void check_motion(const RemoteRobot& r, const Trajectory& tr, double dt) {
  const Robot& robot = *r.robot;
  if (tr.dof() != robot.dof())
    throw ControlError(cat("execute: the trajectory for robot '", robot.name(), "' has ") + std::to_string(tr.dof()) +
                       " axes, the robot " + std::to_string(robot.dof()));
  if (r.busy) throw ControlError(cat("execute: robot '", robot.name(), "' is busy"));
  const JointVector q0 = tr.start();
  for (int i = 0; i < robot.dof(); ++i)
    if (std::abs(q0[i] - r.q[i]) > 1e-9)
      throw ControlError(cat("execute: the trajectory of robot '", robot.name(), "' starts at position ") +
                         control_detail::number(q0[i]) + " " + control_detail::unit(robot, i, 0) + " on " +
                         control_detail::axis_label(robot, i) + ", the robot is at " + control_detail::number(r.q[i]));
  const TrajectoryViolation v = validate(tr, r.limits, dt);
  if (!v.ok()) throw ControlError(control_detail::violation_message(robot, v, dt));
}

}  // namespace

Execution DdsControl::execute(std::span<const RobotMotion> motions) {
  Impl& im = *impl_;
  if (motions.empty()) throw ControlError("execute: no motion");
  Run run;
  run.state = std::make_shared<ExecutionState>();
  const std::lock_guard lock(im.mutex);
  im.refresh();
  for (const RobotMotion& m : motions) {
    if (!m.robot) throw ControlError("execute: a motion without a robot");
    const std::size_t i = im.robot_index(*m.robot);
    if (std::find(run.robots.begin(), run.robots.end(), i) != run.robots.end())
      throw ControlError(cat("execute: robot '", m.robot->name(), "' is in two motions"));
    check_motion(im.robots[i], m.trajectory, im.clock.cycle());
    run.robots.push_back(i);
    run.trajectories.push_back(m.trajectory);
    run.duration = std::max(run.duration, m.trajectory.duration());
  }
  for (std::size_t i : run.robots) im.robots[i].busy = run.state.get();
  im.runs.push_back(std::move(run));
  im.keep_cycling();
  return Execution(im.runs.back().state);
}

Execution DdsControl::actuate(Gripper& gripper, GripperAction action, const PhysicalObject* object,
                              const std::string& site, FrameId onto) {
  Impl& im = *impl_;
  const std::lock_guard lock(im.mutex);
  Run run;
  run.motion = false;
  run.gripper = im.grippers.size();
  for (std::size_t g = 0; g < im.grippers.size(); ++g)
    if (im.grippers[g].gripper == &gripper) run.gripper = g;
  if (run.gripper == im.grippers.size())
    throw ControlError(cat("actuate: gripper '", gripper.name(), "' is not a gripper of this control"));
  if (action == GripperAction::grip && !object) throw ControlError(cat("actuate: grip by '", gripper.name(), "' of no object"));
  run.state = std::make_shared<ExecutionState>();
  run.id = im.next_id++;
  run.action = action;
  run.object = object;
  run.site = site;
  run.onto = onto;
  im.runs.push_back(std::move(run));
  im.keep_cycling();
  return Execution(im.runs.back().state);
}

Execution DdsControl::wait(double seconds) { return impl_->clock.wait(seconds); }

ControlHold DdsControl::hold() {
  Impl& im = *impl_;
  auto clock_hold = std::make_shared<ControlHold>(im.clock.hold());
  {
    const std::lock_guard lock(im.mutex);
    ++im.holds;
  }
  return ControlHold([&im, clock_hold] {
    {
      const std::lock_guard lock(im.mutex);
      --im.holds;
    }
    clock_hold->reset();
  });
}

// The clock cycles only while it has work: a wait keeps it going while runs are on their way.
void DdsControl::Impl::keep_cycling() {
  if (!keep_alive.valid() || keep_alive.done()) keep_alive = clock.wait(kForever);
}

Run* DdsControl::Impl::find(const Execution& e) {
  for (Run& r : runs)
    if (r.state == e.state()) return &r;
  return nullptr;
}

void DdsControl::stop(const Execution& execution) {
  Impl& im = *impl_;
  {
    const std::lock_guard lock(im.mutex);
    if (Run* r = im.find(execution)) {
      if (r->stop_ns == 0) r->stop_ns = steady_ns();
      if (r->motion && r->sent_ns != 0) im.send_stop(*r);
      return;
    }
  }
  if (!execution.done()) im.clock.stop(execution);  // a wait
}

void DdsControl::cancel(const Execution& execution) {
  Impl& im = *impl_;
  {
    const std::lock_guard lock(im.mutex);
    if (Run* r = im.find(execution)) {
      r->stop_status = ExecutionStatus::cancelled;
      if (r->stop_ns == 0) r->stop_ns = steady_ns();
      if (r->motion && r->sent_ns != 0) im.send_stop(*r);
      return;
    }
  }
  if (!execution.done()) im.clock.cancel(execution);
}

RobotState DdsControl::state(const Robot& robot) const {
  Impl& im = *impl_;  // a state query takes the joint states that arrived
  const std::lock_guard lock(im.mutex);
  im.refresh();
  const RemoteRobot& r = im.robots[im.robot_index(robot)];
  RobotState s;
  s.q = r.q;
  s.qd = r.qd;
  s.qdd = JointVector::Zero(robot.dof());
  s.time = im.clock.now();
  s.moving = r.busy != nullptr;
  const double silent = static_cast<double>(steady_ns() - r.received_ns) * 1e-9;
  if (im.overdue(r, steady_ns())) {
    s.fault = cat("no joint state from '", robot.name(), "' for ") + std::to_string(std::lround(silent * 1e3)) + " ms";
  } else if (!s.moving) {
    // A controller that came back is heard before it may hear: a trajectory sent before its
    // reader matched would be lost.
    dds_publication_matched_status_t m{};
    dds_get_publication_matched_status(r.trajectories.get(), &m);
    if (m.current_count == 0)
      s.fault = cat("the controller of '", robot.name(), "' does not take trajectories yet (nothing reads rt/",
                    robot.name(), "/joint_trajectory)");
  }
  return s;
}

double DdsControl::now() const { return impl_->clock.now(); }

double DdsControl::cycle() const { return impl_->clock.cycle(); }

}  // namespace centric::dds
