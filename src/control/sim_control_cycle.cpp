// SimControl's control thread: the loop (idle wait, pacing, statistics) and one cycle's steps.
// In the steady state (motions running, nothing submitted or ending) a cycle does not allocate:
// trajectories sample into fixed-size vectors, the frame-graph batch is preallocated, observers
// are called through a shared snapshot.
#include "centric/control/deadline_pacer.hpp"
#include "centric/control/sim_control.hpp"
#include "centric/control/stop_ramp.hpp"

#include "control_messages.hpp"
#include "sim_control_impl.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

namespace centric {

using control_detail::axis_label;
using control_detail::cat;
using control_detail::number;
using control_detail::time_label;
using Job = SimControl::Impl::Job;

void SimControl::Impl::run() {
  control_thread.store(std::this_thread::get_id());
  const bool paced = options.pacing == Pacing::wall_time;
  if (paced) fifo.store(DeadlinePacer::prepare_thread(options.realtime_priority));
  DeadlinePacer pacer(dt);
  const long long period = pacer.period_ns();
  long long last_deadline = 0;  // of the last cycle run, paced
  bool resumed = true;          // the first cycle after an idle spell
  std::vector<std::shared_ptr<ExecutionState>> notifying;
  notifying.reserve(64);
  std::unique_lock lock(mutex);
  while (true) {
    if (!may_cycle()) {
      work.wait(lock, [&] { return shutdown || may_cycle(); });
      resumed = true;
    }
    if (shutdown) break;
    long long k = cycle_index + 1;
    long long late_ns = 0;
    if (paced) {
      if (resumed) {
        // The schedule goes on from the last cycle's deadline: control time keeps up with the
        // wall time spent idle (no motion ran then), the next wake-up is the next deadline.
        const long long now = DeadlinePacer::now_ns();
        if (cycle_index == 0) {
          pacer.restart_at(now + period);
        } else {
          const long long gap = std::max(0LL, (now - last_deadline) / period);
          k = cycle_index + 1 + gap;
          pacer.restart_at(last_deadline + (gap + 1) * period);
        }
      }
      lock.unlock();
      late_ns = pacer.sleep();
      lock.lock();
      if (shutdown) break;
    }
    resumed = false;
    in_cycle = true;
    const long long begin = DeadlinePacer::now_ns();
    try {
      run_cycle(k);
    } catch (const std::exception& e) {
      fail_all(cat("control cycle failed: ", e.what()), time_of(k));
    }
    remove_done();
    stats.work.add(static_cast<double>(DeadlinePacer::now_ns() - begin) * 1e-3);
    ++stats.cycles;
    if (paced) {
      stats.lateness.add(static_cast<double>(late_ns) * 1e-3);
      last_deadline = pacer.deadline_ns();
    }
    notifying.swap(ended);
    const std::shared_ptr<const Observers> observers = cycle_observers;
    const double t = time_of(k);
    lock.unlock();
    for (const auto& o : *observers) o.second(t);
    for (const auto& s : notifying) ExecutionState::notify(s);
    notifying.clear();
    lock.lock();
    in_cycle = false;
    idle_cv.notify_all();  // wait_idle and remove_cycle_observer wait for the observers' end
    if (paced && pacer.advance(DeadlinePacer::now_ns())) ++stats.overruns;
  }
  in_cycle = false;
  idle_cv.notify_all();
}

void SimControl::Impl::run_cycle(long long k) {
  const double t = time_of(k);
  cycle_index = k;
  accept(k, t);
  trigger_faults(t);
  apply_requests(k, t);
  advance_motions(k, t);
  write_frames(t);
  advance_devices(k, t);
  now_t.store(t);
}

// --- ending jobs -------------------------------------------------------------------------------

void SimControl::Impl::finish(Job& job, ExecutionStatus status, std::string reason, double t) {
  if (job.done) return;
  job.done = true;
  if (job.continues != nullptr) job.continues->continued_by = nullptr;
  if (Job* next = job.continued_by) {  // ended otherwise than by the hand-over
    job.continued_by = nullptr;
    next->continues = nullptr;
    finish(*next, ExecutionStatus::cancelled, cat("the motion it was to continue ended ", to_string(status)), t);
  }
  for (Job::Part& p : job.parts) {
    if (p.robot->job != &job) continue;  // a hand-over that never took its robots over
    p.robot->job = nullptr;
    p.robot->moving = false;
  }
  if (job.gripper && job.gripper->job == &job) job.gripper->job = nullptr;
  job.state->finish(status, std::move(reason), t);
  ended.push_back(job.state);
}

void SimControl::Impl::fail(Job& job, const std::string& reason, double t) {
  const bool owns_robots = job.continues == nullptr;  // a pending hand-over's robots are another's
  for (Job::Part& p : job.parts) {
    if (!owns_robots) break;
    p.robot->qd.setZero();
    p.robot->qdd.setZero();
    p.robot->dirty = false;  // the frame graph keeps the last cycle
  }
  finish(job, ExecutionStatus::failed, reason, t);
}

void SimControl::Impl::fail_all(const std::string& reason, double t) {
  for (auto* list : {&inbox, &active})
    for (auto& job : *list) fail(*job, reason, t);
}

void SimControl::Impl::remove_done() {
  std::erase_if(active, [](const std::unique_ptr<Job>& j) { return j->done; });
  std::erase_if(inbox, [](const std::unique_ptr<Job>& j) { return j->done; });
}

// --- the steps of a cycle ----------------------------------------------------------------------

void SimControl::Impl::accept(long long k, double t) {
  accept_splices(k, t);
  if (holds > 0) return;  // what is submitted under a hold starts together after it
  std::vector<std::unique_ptr<Job>> waiting;  // hand-overs due at a later cycle
  for (auto& job : inbox) {
    if (job->done) continue;  // a hand-over cancelled before its cycle: dropped
    if (job->continues != nullptr) {
      waiting.push_back(std::move(job));
      continue;
    }
    if (job->request != Job::Request::none) {
      const bool cancel = job->request == Job::Request::cancel;
      finish(*job, cancel ? ExecutionStatus::cancelled : ExecutionStatus::stopped,
             cancel ? "cancelled before it started" : "stopped before it started", t);
      continue;
    }
    std::string faulted;
    for (const Job::Part& p : job->parts)
      if (!p.robot->fault.empty() && faulted.empty())
        faulted = cat("robot '", p.robot->robot->name(), "' is faulted: ", p.robot->fault);
    if (!faulted.empty()) {
      fail(*job, faulted, t);
      continue;
    }
    job->start = k;
    job->state->start(t);
    active.push_back(std::move(job));
  }
  inbox = std::move(waiting);
}

void SimControl::Impl::trigger_faults(double t) {
  using Kind = control_detail::ScheduledFault::Kind;
  const double due = t + 1e-9 * dt;  // a fault at 1.234 s hits the cycle at 1.234 s
  std::size_t n = 0;
  for (; n < faults.size() && faults[n].time <= due; ++n) {
    const control_detail::ScheduledFault& f = faults[n];
    RobotEntry* r = f.robot;
    std::string reason;
    if (f.kind == Kind::emergency_stop) {
      reason = cat("emergency stop at ", time_label(t));
      for (const auto& e : robots)
        if (e->fault.empty()) e->fault = reason;
      fail_all(reason, t);
      continue;
    }
    const Robot& robot = *r->robot;
    if (f.kind == Kind::reported) {
      reason = f.reason;
    } else if (f.kind == Kind::drive) {
      reason = cat("drive fault on ", robot.name(), f.axis >= 0 ? " " : "", f.axis >= 0 ? axis_label(robot, f.axis) : "",
                   " at ", time_label(t));
    } else {
      r->deviation[f.axis] = f.error;
      r->deviates = true;
      if (std::abs(f.error) <= options.following_error_limit) {
        r->dirty = true;  // the world shows the actual position from now on
        continue;
      }
      const std::string u = control_detail::unit(robot, f.axis, 0);
      reason = cat("following error of ", number(f.error), " ", u, " on ", robot.name(), " ", axis_label(robot, f.axis),
                   " at ", time_label(t), " exceeds the limit ", number(options.following_error_limit), " ", u);
    }
    if (r->fault.empty()) r->fault = reason;
    if (r->job) fail(*r->job, reason, t);
  }
  faults.erase(faults.begin(), faults.begin() + static_cast<std::ptrdiff_t>(n));
}

void SimControl::Impl::apply_requests(long long k, double t) {
  for (auto& job : active) {
    if (job->done || job->request == Job::Request::none || job->stopping) continue;
    const bool cancel = job->request == Job::Request::cancel;
    if (Job* next = job->continued_by) {  // a stopped motion is not handed over
      job->continued_by = nullptr;
      next->continues = nullptr;
      finish(*next, ExecutionStatus::cancelled, "the motion it was to continue was stopped", t);
    }
    const double elapsed = static_cast<double>(k - job->start) * dt;
    if (job->kind != Job::Kind::motion) {
      finish(*job, cancel ? ExecutionStatus::cancelled : ExecutionStatus::stopped,
             cat(cancel ? "cancelled" : "stopped", " after ", number(elapsed), " s of ", number(job->planned), " s",
                 job->kind == Job::Kind::device ? ", the gripper did not act" : ""),
             t);
      continue;
    }
    // One robot on a PTP: its axes brake together, time-optimally and jerk-limited, from this
    // cycle's state (closed form, microseconds). The joint path stays near the PTP's, which is
    // all a PTP promises about its path.
    if (job->parts.size() == 1 && job->parts[0].trajectory.profiles()) {
      Job::Part& p = job->parts[0];
      JointTrajectory brake = centric::plan_stop(*p.trajectory.profiles(), elapsed, p.robot->limits);
      const auto n = static_cast<int>(std::ceil(brake.duration() / dt - 1e-9));
      p.trajectory = Trajectory(std::move(brake));
      p.cycles = n;
      job->stopping = true;
      job->stop_reaches_end = false;
      job->path.assign(static_cast<std::size_t>(n) + 1, elapsed);  // progress stays where the stop began
      job->start = k;
      job->cycles = n;
      continue;
    }
    // Otherwise stop from this cycle's point of the path: all robots of the job on one time
    // scaling, so robots that move together stay together.
    std::vector<StopMotion> motions;
    for (const Job::Part& p : job->parts) motions.push_back({&p.trajectory, p.robot->limits});
    StopPlan plan = plan_stop(motions, elapsed, dt);
    job->stopping = true;
    job->stop_reaches_end = plan.reaches_end;
    if (plan.follows_original) continue;
    for (std::size_t i = 0; i < job->parts.size(); ++i) {
      job->parts[i].trajectory = std::move(plan.trajectories[i]);
      job->parts[i].cycles = plan.cycles;
    }
    job->path = std::move(plan.path);
    job->start = k;
    job->cycles = plan.cycles;
  }
}

void SimControl::Impl::advance_motions(long long k, double t) {
  for (auto& job : active) {
    if (job->done || job->kind != Job::Kind::motion) continue;
    const long long n = k - job->start;
    const double tau = static_cast<double>(n) * dt;
    for (Job::Part& p : job->parts) {
      if (n > p.cycles) continue;  // at its end since an earlier cycle
      RobotEntry& r = *p.robot;
      p.trajectory.sample(tau, r.q, r.qd, r.qdd);
      r.moving = n < p.cycles;
      r.dirty = true;
    }
    const double path = job->path.empty() ? tau
                                          : job->path[static_cast<std::size_t>(
                                                std::min<long long>(n, static_cast<long long>(job->path.size()) - 1))];
    if (job->planned > 0.0) job->state->set_progress(std::min(1.0, path / job->planned));
    if (n < job->cycles) continue;
    if (job->request == Job::Request::none || (job->request == Job::Request::stop && job->stop_reaches_end)) {
      finish(*job, ExecutionStatus::succeeded, std::string(), t);
    } else {
      const bool cancel = job->request == Job::Request::cancel;
      finish(*job, cancel ? ExecutionStatus::cancelled : ExecutionStatus::stopped,
             cat(cancel ? "cancelled" : "stopped", ": at rest at ", time_label(t), ", path time ", number(path), " s of ",
                 number(job->planned), " s"),
             t);
    }
  }
}

void SimControl::Impl::write_frames(double t) {
  std::size_t n = 0;
  for (const auto& r : robots) {
    if (!r->dirty) continue;
    r->dirty = false;
    for (std::size_t j = 0; j < r->links.size(); ++j, ++n) {
      const auto i = static_cast<Eigen::Index>(j);
      batch_frames[n] = r->links[j];
      batch_values[n] = r->deviates ? r->q[i] + r->deviation[i] : r->q[i];
    }
  }
  // One edit for all robots: a reader sees every robot at this cycle or every one at the last.
  if (n > 0)
    world.frames().set_joint_values(std::span<const FrameId>(batch_frames.data(), n),
                                    std::span<const double>(batch_values.data(), n));
  if (clock && t >= clock->now()) clock->set(t);
}

void SimControl::Impl::advance_devices(long long k, double t) {
  for (auto& job : active) {
    if (job->done || job->kind == Job::Kind::motion) continue;
    const long long n = k - job->start;
    if (job->planned > 0.0) job->state->set_progress(std::min(1.0, static_cast<double>(n) * dt / job->planned));
    if (n < job->cycles) continue;
    if (job->kind == Job::Kind::device) {
      Gripper& g = *job->gripper->gripper;
      try {
        if (job->action == GripperAction::grip)
          g.grip(*job->object, job->site);
        else
          g.release(job->onto);
      } catch (const std::exception& e) {
        finish(*job, ExecutionStatus::failed, e.what(), t);
        continue;
      }
    }
    finish(*job, ExecutionStatus::succeeded, std::string(), t);
  }
}

}  // namespace centric
