#include "centric/command/motion_monitor.hpp"

#include "centric/control/stop_ramp.hpp"
#include "centric/motion/time_shift.hpp"
#include "centric/planning/collision_error.hpp"
#include "centric/planning/trajectory_check.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/robot/robot.hpp"
#include "guarded_world.hpp"
#include "internal/concat.hpp"
#include "wall_time.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace centric {

namespace {

// A motion the monitor watches.
struct Watched {
  MotionMonitor::WatchId id = 0;
  std::vector<const Robot*> robots;
  std::vector<Trajectory> trajectories;  // what the control runs (the stop, once stopping)
  Execution execution;
  RobotControl* control = nullptr;
  double start = -1.0;  // control time of the trajectories' time 0 (-1: read from the execution)
  bool stopping = false;
};

// The rest of the running motions from a control cycle on.
struct Tails {
  std::vector<const Robot*> robots;
  std::vector<Trajectory> trajectories;
  double longest = 0.0;  // [s] the longest of them
};

// The control time a watched motion's time 0 is at (a pending one starts at the next cycle).
double start_of(const Watched& w, double next_cycle) {
  if (w.start >= 0.0) return w.start;
  const double t = w.execution.start_time();
  return t >= 0.0 ? t : next_cycle;
}

// What the control makes of `w` when stop() reaches it at its time tau: SimControl's stop (a
// lone PTP brakes its axes together from its state there; anything else slows down along its
// path, all robots of the execution on one time scaling); a motion not yet started stays put.
std::vector<Trajectory> predicted_stop(const Watched& w, double tau, double cycle) {
  std::vector<Trajectory> out;
  if (tau <= 0.0 || w.execution.status() == ExecutionStatus::pending) {
    for (const Trajectory& t : w.trajectories) {
      SampledTrajectory still(t.dof(), cycle);
      const JointVector zero = JointVector::Zero(t.dof());
      still.append(t.start(), zero, zero);
      out.emplace_back(std::move(still));
    }
    return out;
  }
  if (w.robots.size() == 1 && w.trajectories[0].profiles() && tau < w.trajectories[0].duration()) {
    out.emplace_back(plan_stop(*w.trajectories[0].profiles(), tau, joint_limits(w.robots[0]->model())));
    return out;
  }
  std::vector<std::vector<JointLimits>> limits;
  for (const Robot* r : w.robots) limits.push_back(joint_limits(r->model()));
  std::vector<StopMotion> motions;
  for (std::size_t i = 0; i < w.robots.size(); ++i) motions.push_back({&w.trajectories[i], limits[i]});
  StopPlan plan = plan_stop(motions, tau, cycle);
  if (plan.follows_original) {
    for (const Trajectory& t : w.trajectories) out.emplace_back(remaining(t, tau, cycle));
    return out;
  }
  for (SampledTrajectory& t : plan.trajectories) out.emplace_back(std::move(t));
  return out;
}

bool shares_robot(const Watched& w, std::span<const Robot* const> busy) {
  return std::any_of(w.robots.begin(), w.robots.end(),
                     [&](const Robot* r) { return std::find(busy.begin(), busy.end(), r) != busy.end(); });
}

// The first collision of `ours` (of `robots`) moving together with the others' tails, counted;
// with `involving`, among the pairs with one of those bodies only.
std::optional<CollisionWorld::TrajectoryCollision> hit_with(detail::GuardedWorld& g, std::span<const Robot* const> robots,
                                                            std::vector<Trajectory> ours, const Tails& others,
                                                            const std::span<const std::string>* involving = nullptr) {
  std::vector<const Robot*> all(robots.begin(), robots.end());
  all.insert(all.end(), others.robots.begin(), others.robots.end());
  ours.insert(ours.end(), others.trajectories.begin(), others.trajectories.end());
  ++g.totals.checked;
  if (involving) return g.world->first_collision_involving(all, ours, *involving, g.options.max_move, g.options.cycle);
  return g.world->first_collision_within(all, ours, g.options.max_move, g.options.cycle);
}

}  // namespace

struct MotionMonitor::Running {
  std::vector<std::unique_ptr<Watched>> watched;
  std::vector<std::pair<WatchId, MotionBlock>> blocks;
  WatchId next_watch = 1;

  void prune() {
    std::erase_if(watched, [](const std::unique_ptr<Watched>& w) { return w->execution.done(); });
  }

  // What is left of the running motions from next_cycle on, but `except` and the motions of the
  // robots asked about (their own motion is what is being checked).
  Tails tails(double next_cycle, const Watched* except, std::span<const Robot* const> busy, double cycle) const {
    Tails out;
    for (const auto& w : watched) {
      if (w.get() == except || w->execution.done() || shares_robot(*w, busy)) continue;
      const double tau = next_cycle - start_of(*w, next_cycle);
      for (std::size_t i = 0; i < w->robots.size(); ++i) {
        out.robots.push_back(w->robots[i]);
        out.trajectories.emplace_back(remaining(w->trajectories[i], tau, cycle));
        out.longest = std::max(out.longest, out.trajectories.back().duration());
      }
    }
    return out;
  }
};

MotionMonitor::MotionMonitor(std::shared_ptr<detail::GuardedWorld> guarded)
    : guarded_(std::move(guarded)), running_(std::make_unique<Running>()) {}

MotionMonitor::~MotionMonitor() = default;

MotionMonitor::Admitted MotionMonitor::admit(std::span<const Robot* const> robots, std::vector<Trajectory> trajectories,
                                             std::string_view what, const RobotControl& control) {
  detail::GuardedWorld& g = *guarded_;
  if (g.off() || robots.empty()) return {std::move(trajectories), 0.0};
  if (robots.size() != trajectories.size()) throw InvalidArgument("MotionMonitor::admit: one trajectory per robot");
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  running_->prune();
  const double cycle = control.cycle();
  const Tails others = running_->tails(control.now() + cycle, nullptr, robots, g.options.cycle);
  if (others.robots.empty()) return {std::move(trajectories), 0.0};
  g.world->update();
  const auto hit = hit_with(g, robots, trajectories, others);
  if (!hit) return {std::move(trajectories), 0.0};
  // Wait at the start until the others have passed: the shortest wait in steps of 0.1 s, up to
  // the end of the longest of their motions (after which waiting changes nothing).
  const double step = std::max(1.0, std::round(0.1 / cycle)) * cycle;
  for (double d = step; d <= others.longest + step + 1e-9; d += step) {
    std::vector<Trajectory> later;
    for (const Trajectory& t : trajectories) later.emplace_back(delayed(t, d, cycle));
    if (!hit_with(g, robots, later, others)) {
      ++g.totals.waits;
      return {std::move(later), d};
    }
  }
  ++g.totals.refused;
  char buf[160];
  std::snprintf(buf, sizeof buf, " would collide %.3f s into it with a robot that moves meanwhile, and waiting up to %.1f s for "
                "the others to pass does not help: ", hit->time, others.longest + step);
  throw CollisionError(internal::cat(robot_names(robots), ": ", what, buf, hit->pair.describe()), robots[0]->name(),
                       hit->pair, hit->time);
}

MotionMonitor::WatchId MotionMonitor::watch(std::span<const Robot* const> robots, std::vector<Trajectory> trajectories,
                                            Execution execution, RobotControl& control) {
  detail::GuardedWorld& g = *guarded_;
  if (g.off()) return 0;
  if (robots.size() != trajectories.size() || robots.empty())
    throw InvalidArgument("MotionMonitor::watch: one trajectory per robot, and at least one");
  std::lock_guard lock(g.mutex);
  running_->prune();
  auto w = std::make_unique<Watched>();
  w->id = running_->next_watch++;
  w->robots.assign(robots.begin(), robots.end());
  w->trajectories = std::move(trajectories);
  w->execution = std::move(execution);
  w->control = &control;
  running_->watched.push_back(std::move(w));
  return running_->watched.back()->id;
}

int MotionMonitor::world_changed(std::span<const std::string> new_obstacles,
                                 std::optional<std::span<const std::string>> changed) {
  detail::GuardedWorld& g = *guarded_;
  if (g.off()) return 0;
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  if (!new_obstacles.empty()) {
    g.obstacles.insert(g.obstacles.end(), new_obstacles.begin(), new_obstacles.end());
    g.world->set_obstacles(g.obstacles);
  }
  g.world->update();
  running_->prune();
  int stopped = 0;
  if (changed && changed->empty()) return 0;  // only removed: nothing new in anyone's way
  const std::span<const std::string>* involving = changed ? &*changed : nullptr;
  for (const auto& w : running_->watched) {
    if (w->stopping || w->execution.done()) continue;
    const double cycle = w->control->cycle();
    const double next = w->control->now() + cycle;
    const double tau = next - start_of(*w, next);
    const Tails others = running_->tails(next, w.get(), w->robots, g.options.cycle);
    std::vector<Trajectory> rest;
    for (const Trajectory& t : w->trajectories) rest.emplace_back(remaining(t, std::max(tau, 0.0), cycle));
    const auto hit = hit_with(g, w->robots, std::move(rest), others, involving);
    if (!hit) continue;
    std::vector<Trajectory> stop = predicted_stop(*w, tau, cycle);
    const bool unavoidable = hit_with(g, w->robots, stop, others).has_value();
    running_->blocks.push_back({w->id, MotionBlock{hit->pair, next - cycle, std::max(tau, 0.0) + hit->time, unavoidable}});
    w->trajectories = std::move(stop);
    w->start = next;
    w->stopping = true;
    w->control->stop(w->execution);
    ++stopped;
    ++g.totals.stops;
  }
  return stopped;
}

std::optional<MotionBlock> MotionMonitor::take_block(WatchId id) {
  std::lock_guard lock(guarded_->mutex);
  auto& blocks = running_->blocks;
  const auto it = std::find_if(blocks.begin(), blocks.end(), [&](const auto& b) { return b.first == id; });
  if (it == blocks.end()) return std::nullopt;
  MotionBlock block = it->second;
  blocks.erase(it);
  return block;
}

}  // namespace centric
