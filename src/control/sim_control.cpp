// SimControl's API: registration, submission (with every check done on the caller's thread),
// stop/cancel requests, state, fault injection. The cycle itself is in sim_control_cycle.cpp.
#include "centric/control/sim_control.hpp"

#include "centric/robot/model_limits.hpp"

#include "control_messages.hpp"
#include "sim_control_impl.hpp"

#include <algorithm>
#include <cmath>

namespace centric {

using control_detail::axis_label;
using control_detail::cat;
using control_detail::cycles_for;
using control_detail::number;
using control_detail::unit;

namespace control_detail {
long long cycles_for(double T, double dt) {
  if (!(T > 0.0)) return 0;
  auto n = static_cast<long long>(std::floor(T / dt));
  if (static_cast<double>(n) * dt < T) ++n;
  return n;
}
}  // namespace control_detail

namespace {

double checked_cycle(const SimControlOptions& o) {
  if (!(o.cycle > 0.0) || !std::isfinite(o.cycle) || o.cycle > 1.0) {
    std::string msg = "SimControl: the control cycle must be finite, > 0 and at most 1 s, got ";
    msg += number(o.cycle);
    msg += " s";
    throw ControlError(msg);
  }
  if (!(o.following_error_limit > 0.0)) {
    std::string msg = "SimControl: the following-error limit must be > 0, got ";
    msg += number(o.following_error_limit);
    throw ControlError(msg);
  }
  return o.cycle;
}

SimulatedClock* checked_clock(World& world, const SimControlOptions& o) {
  SimulatedClock* clock = world.simulated_clock();
  if (!clock && o.pacing == Pacing::as_fast_as_possible)
    throw ControlError("SimControl: running as fast as possible needs a world with a SimulatedClock");
  return clock;
}

}  // namespace

SimControl::Impl::Impl(World& w, SimControlOptions o)
    : world(w),
      options(o),
      dt(checked_cycle(o)),
      clock(checked_clock(w, o)),
      t0(clock ? clock->now() : 0.0),
      now_t(t0) {}

SimControl::SimControl(World& world, SimControlOptions options) : impl_(std::make_unique<Impl>(world, options)) {
  impl_->active.reserve(64);
  impl_->inbox.reserve(64);
  impl_->ended.reserve(64);
  impl_->thread = std::thread([im = impl_.get()] { im->run(); });
}

SimControl::~SimControl() {
  Impl& im = *impl_;
  {
    std::lock_guard lock(im.mutex);
    im.shutdown = true;
  }
  im.work.notify_all();
  im.thread.join();
  std::vector<std::shared_ptr<ExecutionState>> ended;
  {
    std::lock_guard lock(im.mutex);
    const double t = im.now_t.load();
    for (auto* list : {&im.inbox, &im.active})
      for (auto& job : *list)
        if (!job->done) im.finish(*job, ExecutionStatus::cancelled, "cancelled: the control shut down", t);
    ended.swap(im.ended);
  }
  // Observers may submit more; the control refuses that now (see refused_at_shutdown).
  for (const auto& s : ended) ExecutionState::notify(s);
}

// --- registration ------------------------------------------------------------------------------

SimControl::Impl::RobotEntry* SimControl::Impl::find(const Robot* robot) const {
  for (const auto& r : robots)
    if (r->robot == robot) return r.get();
  return nullptr;
}

SimControl::Impl::RobotEntry& SimControl::Impl::entry(const Robot& robot, const char* what) const {
  if (RobotEntry* e = find(&robot)) return *e;
  std::string msg = what;
  msg += ": robot ";
  msg += cat("'", robot.name(), "'");
  msg += " is not known to this control (add it first)";
  throw ControlError(msg);
}

void SimControl::add(const Robot& robot) {
  Impl& im = *impl_;
  std::lock_guard lock(im.mutex);
  if (im.find(&robot)) throw ControlError(cat("SimControl::add: robot '", robot.name(), "' is already added"));
  auto e = std::make_unique<Impl::RobotEntry>();
  e->robot = &robot;
  for (int i = 1; i <= robot.dof(); ++i) e->links.push_back(robot.link(i));
  e->limits = joint_limits(robot.model());
  e->q = robot.joint_positions();
  e->qd = JointVector::Zero(robot.dof());
  e->qdd = JointVector::Zero(robot.dof());
  e->deviation = JointVector::Zero(robot.dof());
  im.batch_frames.resize(im.batch_frames.size() + e->links.size());
  im.batch_values.resize(im.batch_frames.size());
  im.robots.push_back(std::move(e));
}

void SimControl::add(Gripper& gripper) {
  Impl& im = *impl_;
  const double actuation = actuation_time(gripper.spec());
  std::lock_guard lock(im.mutex);
  for (const auto& g : im.grippers)
    if (g->gripper == &gripper)
      throw ControlError(cat("SimControl::add: gripper '", gripper.name(), "' is already added"));
  if (!std::isfinite(actuation)) {
    std::string msg = "SimControl::add: gripper ";
    msg += cat("'", gripper.name(), "'");
    msg += " has an actuation time that is not finite";
    throw ControlError(msg);
  }
  auto e = std::make_unique<Impl::GripperEntry>();
  e->gripper = &gripper;
  e->actuation = actuation;
  im.grippers.push_back(std::move(e));
}

// --- submission --------------------------------------------------------------------------------

Execution SimControl::Impl::refused_at_shutdown() {
  auto state = std::make_shared<ExecutionState>();
  state->finish(ExecutionStatus::cancelled, "cancelled: the control is shutting down", -1.0);
  return Execution(state);
}

Execution SimControl::Impl::submit(std::unique_ptr<Job> job) {
  job->state = std::make_shared<ExecutionState>();
  Execution handle(job->state);
  for (Job::Part& p : job->parts) p.robot->job = job.get();
  if (job->gripper) job->gripper->job = job.get();
  inbox.push_back(std::move(job));
  return handle;
}

namespace {

// The trajectory must start where the robot is: q, qd and qdd within 1e-9.
void check_start(const Robot& robot, const control_detail::RobotEntry& e, const Trajectory& tr) {
  JointVector q, qd, qdd;
  tr.sample(0.0, q, qd, qdd);
  const JointVector* have[] = {&e.q, &e.qd, &e.qdd};
  const JointVector* want[] = {&q, &qd, &qdd};
  const char* what[] = {"position", "velocity", "acceleration"};
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < robot.dof(); ++i) {
      const double diff = std::abs((*want[d])[i] - (*have[d])[i]);
      if (diff <= 1e-9) continue;
      std::string msg = "execute: the trajectory of robot ";
      msg += cat("'", robot.name(), "'");
      msg += " starts at ";
      msg += what[d];
      msg += ' ';
      msg += number((*want[d])[i]);
      msg += ' ';
      msg += unit(robot, i, d);
      msg += " on ";
      msg += axis_label(robot, i);
      msg += ", the robot is at ";
      msg += number((*have[d])[i]);
      msg += " (off by ";
      msg += number(diff);
      msg += ", more than 1e-9)";
      throw ControlError(msg);
    }
}

void check_ready(const control_detail::RobotEntry& e) {
  const Robot& robot = *e.robot;
  if (!e.fault.empty()) {
    std::string msg = "execute: robot ";
    msg += cat("'", robot.name(), "'");
    msg += " is faulted (";
    msg += e.fault;
    msg += "); reset_faults() first";
    throw ControlError(msg);
  }
  if (e.job) throw ControlError(cat("execute: robot '", robot.name(), "' is busy with an execution that has not ended"));
}

}  // namespace

std::unique_ptr<SimControl::Impl::Job> SimControl::Impl::motion_job(std::span<const RobotMotion> motions,
                                                                    std::vector<RobotEntry*>& entries, const char* what) {
  if (motions.empty()) throw ControlError(cat(what, ": no motions given"));
  entries.assign(motions.size(), nullptr);
  {
    std::lock_guard lock(mutex);
    for (std::size_t i = 0; i < motions.size(); ++i) {
      if (!motions[i].robot) throw ControlError(cat(what, ": motion ", std::to_string(i), " names no robot"));
      entries[i] = &entry(*motions[i].robot, what);
      for (std::size_t j = 0; j < i; ++j)
        if (entries[j] == entries[i])
          throw ControlError(cat(what, ": robot '", motions[i].robot->name(), "' appears twice in one execution"));
    }
  }
  // Validation is the expensive part: on the caller's thread, without the lock (limits and
  // models do not change after add()).
  auto job = std::make_unique<Job>();
  job->kind = Job::Kind::motion;
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const Robot& robot = *motions[i].robot;
    const Trajectory& tr = motions[i].trajectory;
    if (tr.dof() != robot.dof()) {
      throw ControlError(cat(what, ": the trajectory for robot '", robot.name(), "' has ", std::to_string(tr.dof()),
                             " axes, the robot ", std::to_string(robot.dof())));
    }
    const TrajectoryViolation v = validate(tr, entries[i]->limits, dt);
    if (!v.ok()) throw ControlError(control_detail::violation_message(robot, v, dt));
    job->parts.push_back({entries[i], tr, cycles_for(tr.duration(), dt)});
    job->planned = std::max(job->planned, tr.duration());
    job->cycles = std::max(job->cycles, job->parts.back().cycles);
  }
  return job;
}

Execution SimControl::execute(std::span<const RobotMotion> motions) {
  Impl& im = *impl_;
  {
    std::lock_guard lock(im.mutex);
    if (im.shutdown) return Impl::refused_at_shutdown();
  }
  std::vector<Impl::RobotEntry*> entries;
  std::unique_ptr<Impl::Job> job = im.motion_job(motions, entries, "execute");
  Execution handle;
  {
    std::lock_guard lock(im.mutex);
    if (im.shutdown) return Impl::refused_at_shutdown();
    for (std::size_t i = 0; i < motions.size(); ++i) {
      check_ready(*entries[i]);
      check_start(*motions[i].robot, *entries[i], motions[i].trajectory);
    }
    handle = im.submit(std::move(job));
  }
  im.work.notify_one();
  return handle;
}

Execution SimControl::actuate(Gripper& gripper, GripperAction action, const PhysicalObject* object,
                              const std::string& site, FrameId onto) {
  Impl& im = *impl_;
  if (action == GripperAction::grip && (!object || site.empty()))
    throw ControlError(cat("actuate: gripping with '", gripper.name(), "' needs an object and a grip site"));
  Execution handle;
  {
    std::lock_guard lock(im.mutex);
    if (im.shutdown) return Impl::refused_at_shutdown();
    Impl::GripperEntry* g = nullptr;
    for (const auto& e : im.grippers)
      if (e->gripper == &gripper) g = e.get();
    if (!g) throw ControlError(cat("actuate: gripper '", gripper.name(), "' is not known to this control (add it first)"));
    if (g->job) throw ControlError(cat("actuate: gripper '", gripper.name(), "' is busy with an action that has not ended"));
    auto job = std::make_unique<Impl::Job>();
    job->kind = Impl::Job::Kind::device;
    job->gripper = g;
    job->action = action;
    job->object = object;
    job->site = site;
    job->onto = onto;
    job->planned = g->actuation;
    job->cycles = cycles_for(g->actuation - 1e-9 * im.dt, im.dt);
    handle = im.submit(std::move(job));
  }
  im.work.notify_one();
  return handle;
}

ControlHold SimControl::hold() {
  Impl* im = impl_.get();
  {
    std::lock_guard lock(im->mutex);
    ++im->holds;
  }
  return ControlHold([im] {
    {
      std::lock_guard lock(im->mutex);
      --im->holds;
    }
    im->work.notify_all();
  });
}

Execution SimControl::wait(double seconds) {
  Impl& im = *impl_;
  if (!(seconds >= 0.0) || !std::isfinite(seconds))
    throw ControlError(cat("wait: the time must be finite and >= 0 s, got ", number(seconds), " s"));
  // Beyond 2^53 cycles the count would no longer be exact, and past 2^63 it would wrap.
  if (seconds / im.dt > 9007199254740992.0)
    throw ControlError(cat("wait: ", number(seconds), " s is more control cycles of ", number(im.dt),
                           " s than can be counted (at most 2^53)"));
  Execution handle;
  {
    std::lock_guard lock(im.mutex);
    if (im.shutdown) return Impl::refused_at_shutdown();
    auto job = std::make_unique<Impl::Job>();
    job->kind = Impl::Job::Kind::wait;
    job->planned = seconds;
    job->cycles = cycles_for(seconds - 1e-9 * im.dt, im.dt);  // 0.2 s is 200 cycles, not 201
    handle = im.submit(std::move(job));
  }
  im.work.notify_one();
  return handle;
}

// --- stop / cancel -----------------------------------------------------------------------------

SimControl::Impl::Job* SimControl::Impl::find_job(const ExecutionState* state) const {
  for (const auto* list : {&inbox, &active})
    for (const auto& job : *list)
      if (job->state.get() == state) return job.get();
  return nullptr;
}

void SimControl::Impl::request(const Execution& execution, Job::Request r, const char* what) {
  if (!execution.valid()) throw ControlError(cat(what, ": the execution handle is invalid"));
  std::lock_guard lock(mutex);
  if (Job* job = find_job(execution.state().get())) {
    if (!job->done && job->request != Job::Request::cancel) job->request = r;  // cancel wins
    return;
  }
  if (!execution.done()) throw ControlError(cat(what, ": the execution is not one of this control's"));
}

void SimControl::stop(const Execution& execution) { impl_->request(execution, Impl::Job::Request::stop, "stop"); }
void SimControl::cancel(const Execution& execution) { impl_->request(execution, Impl::Job::Request::cancel, "cancel"); }

// --- state -------------------------------------------------------------------------------------

RobotState SimControl::state(const Robot& robot) const {
  const Impl& im = *impl_;
  std::lock_guard lock(im.mutex);
  const Impl::RobotEntry& e = im.entry(robot, "state");
  RobotState s;
  s.q = e.q;
  s.qd = e.qd;
  s.qdd = e.qdd;
  s.time = im.now_t.load();
  s.moving = e.moving;
  s.fault = e.fault;
  return s;
}

double SimControl::now() const { return impl_->now_t.load(); }
double SimControl::cycle() const { return impl_->dt; }

int SimControl::on_cycle(CycleObserver observer) {
  Impl& im = *impl_;
  std::lock_guard lock(im.mutex);
  auto next = std::make_shared<Impl::Observers>(*im.cycle_observers);
  next->emplace_back(im.next_observer, std::move(observer));
  im.cycle_observers = std::move(next);
  return im.next_observer++;
}

void SimControl::remove_cycle_observer(int id) {
  Impl& im = *impl_;
  std::unique_lock lock(im.mutex);
  auto next = std::make_shared<Impl::Observers>(*im.cycle_observers);
  std::erase_if(*next, [id](const auto& o) { return o.first == id; });
  im.cycle_observers = std::move(next);
  // The running cycle may still hold the old list: wait until its observers have returned, so
  // that the caller may destroy what the observer uses.
  if (std::this_thread::get_id() == im.control_thread.load()) return;
  const long long cycle = im.cycle_index;
  im.idle_cv.wait(lock, [&] { return im.shutdown || !im.in_cycle || im.cycle_index != cycle; });
}

void SimControl::wait_idle() const {
  const Impl& im = *impl_;
  if (std::this_thread::get_id() == im.control_thread.load())
    throw ControlError("wait_idle: called on the control thread (from an observer), it would never return");
  std::unique_lock lock(im.mutex);
  im.idle_cv.wait(lock, [&] { return im.shutdown || (!im.has_work() && !im.in_cycle); });
}

bool SimControl::idle() const {
  const Impl& im = *impl_;
  std::lock_guard lock(im.mutex);
  return !im.has_work() && !im.in_cycle;
}

// --- faults ------------------------------------------------------------------------------------

namespace {
void check_axis(const Robot& robot, int axis, bool any_allowed, const char* what) {
  if ((any_allowed && axis == -1) || (axis >= 0 && axis < robot.dof())) return;
  std::string msg = what;
  msg += ": robot ";
  msg += cat("'", robot.name(), "'");
  msg += " has axes 0..";
  msg += std::to_string(robot.dof() - 1);
  msg += ", not ";
  msg += std::to_string(axis);
  throw ControlError(msg);
}

void check_time(double t, const char* what) {
  if (!std::isfinite(t)) throw ControlError(cat(what, ": the time must be finite"));
}

// Kept by time; injections due at the same time act in the order they were made.
void schedule(std::vector<control_detail::ScheduledFault>& faults, const control_detail::ScheduledFault& f) {
  const auto at = std::upper_bound(faults.begin(), faults.end(), f.time,
                                   [](double t, const control_detail::ScheduledFault& g) { return t < g.time; });
  faults.insert(at, f);
}
}  // namespace

void SimControl::inject_drive_fault(const Robot& robot, double t, int axis) {
  Impl& im = *impl_;
  check_time(t, "inject_drive_fault");
  check_axis(robot, axis, true, "inject_drive_fault");
  std::lock_guard lock(im.mutex);
  schedule(im.faults, {control_detail::ScheduledFault::Kind::drive, t, &im.entry(robot, "inject_drive_fault"), axis, 0.0});
}

void SimControl::inject_emergency_stop(double t) {
  Impl& im = *impl_;
  check_time(t, "inject_emergency_stop");
  std::lock_guard lock(im.mutex);
  schedule(im.faults, {control_detail::ScheduledFault::Kind::emergency_stop, t, nullptr, -1, 0.0});
}

void SimControl::inject_following_error(const Robot& robot, int axis, double error, double t) {
  Impl& im = *impl_;
  check_time(t, "inject_following_error");
  check_axis(robot, axis, false, "inject_following_error");
  if (!std::isfinite(error)) throw ControlError("inject_following_error: the error must be finite");
  std::lock_guard lock(im.mutex);
  schedule(im.faults,
           {control_detail::ScheduledFault::Kind::following_error, t, &im.entry(robot, "inject_following_error"), axis, error});
}

void SimControl::report_fault(const Robot& robot, std::string reason) {
  Impl& im = *impl_;
  std::lock_guard lock(im.mutex);
  control_detail::ScheduledFault f{control_detail::ScheduledFault::Kind::reported, im.time_of(im.cycle_index), &im.entry(robot, "report_fault"), -1, 0.0, std::move(reason)};
  schedule(im.faults, std::move(f));
}

void SimControl::reset_faults() {
  Impl& im = *impl_;
  std::lock_guard lock(im.mutex);
  im.faults.clear();
  std::size_t n = 0;
  for (const auto& r : im.robots) {
    r->fault.clear();
    if (!r->deviates) continue;
    r->deviates = false;
    r->deviation.setZero();
    for (std::size_t j = 0; j < r->links.size(); ++j, ++n) {
      im.batch_frames[n] = r->links[j];
      im.batch_values[n] = r->q[static_cast<Eigen::Index>(j)];
    }
  }
  if (n > 0)
    im.world.frames().set_joint_values(std::span<const FrameId>(im.batch_frames.data(), n),
                                       std::span<const double>(im.batch_values.data(), n));
}

// --- timing ------------------------------------------------------------------------------------

CycleStatistics SimControl::statistics() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

void SimControl::reset_statistics() {
  std::lock_guard lock(impl_->mutex);
  impl_->stats = CycleStatistics();
}

bool SimControl::realtime_scheduling() const { return impl_->fifo.load(); }

}  // namespace centric
