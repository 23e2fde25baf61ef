// SimControl's hand-over (RobotControl::continue_with): a motion job that takes its robots over
// from a running one at a cycle still to come, so that a motion blends into the next without a
// stop. Until that cycle the running job keeps its robots (a fault or a stop hits it, and the
// hand-over is then cancelled); at that cycle it ends as succeeded and the new job samples its
// trajectories from their time 0, the running ones' state there.
#include "centric/control/sim_control.hpp"

#include "control_messages.hpp"
#include "sim_control_impl.hpp"

#include <cmath>

namespace centric {

using control_detail::cat;
using control_detail::number;
using Job = SimControl::Impl::Job;

namespace {

// The running part's state at cycle `k` must be the new trajectory's at its start.
void check_continues(const Job::Part& running, const Job& job, long long k, const Trajectory& next, double dt) {
  const Robot& robot = *running.robot->robot;
  JointVector have[3], want[3];
  running.trajectory.sample(static_cast<double>(k - job.start) * dt, have[0], have[1], have[2]);
  next.sample(0.0, want[0], want[1], want[2]);
  const char* what[] = {"position", "velocity", "acceleration"};
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < robot.dof(); ++i) {
      if (std::abs(want[d][i] - have[d][i]) <= 1e-9) continue;
      throw ControlError(cat("continue_with: the trajectory of robot '", robot.name(), "' starts at ", what[d], " ",
                             number(want[d][i]), " ", control_detail::unit(robot, i, d), " on ",
                             control_detail::axis_label(robot, i), ", its running motion is at ", number(have[d][i]),
                             " then"));
    }
}

// The running job `old` may hand over at cycle k to motions of exactly its robots.
void check_running(const Job* old, long long k, long long current, const std::vector<control_detail::RobotEntry*>& entries) {
  if (old == nullptr || old->done || old->kind != Job::Kind::motion || old->start < 0)
    throw ControlError("continue_with: the execution is not a running motion of this control");
  if (old->request != Job::Request::none || old->stopping)
    throw ControlError("continue_with: the running motion is being stopped");
  if (old->continued_by != nullptr) throw ControlError("continue_with: the running motion is handed over already");
  if (k <= current) throw ControlError("continue_with: too late, the hand-over cycle has passed");
  if (k > old->start + old->cycles) throw ControlError("continue_with: the running motion ends before the hand-over");
  if (entries.size() != old->parts.size())
    throw ControlError(cat("continue_with: the running motion moves ", std::to_string(old->parts.size()),
                           " robots, the next ", std::to_string(entries.size())));
  for (const control_detail::RobotEntry* e : entries)
    if (e->job != old) throw ControlError(cat("continue_with: robot '", e->robot->name(), "' is not in the running motion"));
}

}  // namespace

Execution SimControl::continue_with(const Execution& running, double at, std::span<const RobotMotion> motions) {
  Impl& im = *impl_;
  if (!running.valid()) throw ControlError("continue_with: the execution handle is invalid");
  if (!std::isfinite(at)) throw ControlError("continue_with: the hand-over time is not finite");
  const double cycles = (at - im.t0) / im.dt;
  const long long k = std::llround(cycles);
  if (std::abs(cycles - static_cast<double>(k)) > 1e-6)
    throw ControlError(cat("continue_with: ", number(at), " s is not on a control cycle"));
  std::vector<Impl::RobotEntry*> entries;
  std::unique_ptr<Job> job = im.motion_job(motions, entries, "continue_with");
  Execution handle;
  {
    std::lock_guard lock(im.mutex);
    if (im.shutdown) return Impl::refused_at_shutdown();
    Job* old = im.find_job(running.state().get());
    check_running(old, k, im.cycle_index, entries);
    for (std::size_t i = 0; i < entries.size(); ++i)
      for (const Job::Part& p : old->parts)
        if (p.robot == entries[i]) check_continues(p, *old, k, motions[i].trajectory, im.dt);
    job->continues = old;
    job->splice_cycle = k;
    job->state = std::make_shared<ExecutionState>();
    handle = Execution(job->state);
    old->continued_by = job.get();
    im.inbox.push_back(std::move(job));  // its robots stay the running job's until the splice
  }
  im.work.notify_one();
  return handle;
}

void SimControl::Impl::accept_splices(long long k, double t) {
  for (auto& job : inbox) {
    if (job->continues == nullptr || job->done || job->splice_cycle != k) continue;
    Job& old = *job->continues;
    old.continued_by = nullptr;
    job->continues = nullptr;
    if (job->request != Job::Request::none) {  // stopped before it took over: the running one goes on
      const bool cancel = job->request == Job::Request::cancel;
      finish(*job, cancel ? ExecutionStatus::cancelled : ExecutionStatus::stopped,
             cancel ? "cancelled before it took over" : "stopped before it took over", t);
      continue;
    }
    finish(old, ExecutionStatus::succeeded, std::string(), t);
    for (Job::Part& p : job->parts) p.robot->job = job.get();
    job->start = k;
    job->state->start(t);
    active.push_back(std::move(job));
  }
  std::erase_if(inbox, [](const std::unique_ptr<Job>& j) { return j == nullptr; });
}

}  // namespace centric
