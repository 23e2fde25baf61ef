// MotionGuard while motions run: admit (in time against the other robots' running motions),
// watch, world_changed (check running motions again, stop the blocked ones), take_block.
#include "centric/control/stop_ramp.hpp"
#include "centric/motion/time_shift.hpp"
#include "centric/planning/motion_guard.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/robot/robot.hpp"
#include "internal/concat.hpp"
#include "wall_time.hpp"
#include "watched_motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace centric {

namespace {

// The control time a watched motion's time 0 is at (a pending one starts at the next cycle).
double start_of(const MotionGuard::Watched& w, double next_cycle) {
  if (w.start >= 0.0) return w.start;
  const double t = w.execution.start_time();
  return t >= 0.0 ? t : next_cycle;
}

// What the control makes of `w` when stop() reaches it at its time tau: SimControl's stop (a
// lone PTP brakes its axes together from its state there; anything else slows down along its
// path, all robots of the execution on one time scaling); a motion not yet started stays put.
std::vector<Trajectory> predicted_stop(const MotionGuard::Watched& w, double tau, double cycle) {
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

std::string robot_names(std::span<const Robot* const> robots) {
  std::string names;
  for (const Robot* r : robots) names += (names.empty() ? "" : " and ") + r->name();
  return names;
}

}  // namespace

void MotionGuard::prune_locked() {
  std::erase_if(watched_, [](const std::unique_ptr<Watched>& w) { return w->execution.done(); });
}

MotionGuard::Tails MotionGuard::tails_locked(double next_cycle, const Watched* except,
                                             std::span<const Robot* const> busy) const {
  Tails tails;
  for (const auto& w : watched_) {
    if (w.get() == except || w->execution.done()) continue;
    if (std::any_of(w->robots.begin(), w->robots.end(),
                    [&](const Robot* r) { return std::find(busy.begin(), busy.end(), r) != busy.end(); }))
      continue;  // the robots asked about: their own motion is what is being checked
    const double tau = next_cycle - start_of(*w, next_cycle);
    for (std::size_t i = 0; i < w->robots.size(); ++i) {
      tails.robots.push_back(w->robots[i]);
      tails.trajectories.emplace_back(remaining(w->trajectories[i], tau, options_.cycle));
      tails.longest = std::max(tails.longest, tails.trajectories.back().duration());
    }
  }
  return tails;
}

std::vector<Trajectory> MotionGuard::admit(std::span<const Robot* const> robots, std::vector<Trajectory> trajectories,
                                           std::string_view what, const RobotControl& control, double* waited) {
  if (waited) *waited = 0.0;
  if (options_.policy == CollisionPolicy::off || robots.empty()) return trajectories;
  if (robots.size() != trajectories.size()) throw InvalidArgument("MotionGuard::admit: one trajectory per robot");
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  prune_locked();
  const double cycle = control.cycle();
  const Tails others = tails_locked(control.now() + cycle, nullptr, robots);
  if (others.robots.empty()) return trajectories;
  world_->update();
  std::vector<const Robot*> all(robots.begin(), robots.end());
  all.insert(all.end(), others.robots.begin(), others.robots.end());
  const auto hit_with = [&](const std::vector<Trajectory>& ours) {
    std::vector<Trajectory> moving = ours;
    moving.insert(moving.end(), others.trajectories.begin(), others.trajectories.end());
    ++totals_.checked;
    return world_->first_collision_within(all, moving, options_.max_move, options_.cycle);
  };
  const auto hit = hit_with(trajectories);
  if (!hit) return trajectories;
  // Wait at the start until the others have passed: the shortest wait in steps of 0.1 s, up to
  // the end of the longest of their motions (after which waiting changes nothing).
  const double step = std::max(1.0, std::round(0.1 / cycle)) * cycle;
  for (double d = step; d <= others.longest + step + 1e-9; d += step) {
    std::vector<Trajectory> later;
    for (const Trajectory& t : trajectories) later.emplace_back(delayed(t, d, cycle));
    if (!hit_with(later)) {
      ++totals_.waits;
      if (waited) *waited = d;
      return later;
    }
  }
  ++totals_.refused;
  char buf[160];
  std::snprintf(buf, sizeof buf, " would collide %.3f s into it with a robot that moves meanwhile, and waiting up to %.1f s for "
                "the others to pass does not help: ", hit->time, others.longest + step);
  throw CollisionError(internal::cat(robot_names(robots), ": ", what, buf, hit->pair.describe()), robots[0]->name(),
                       hit->pair, hit->time);
}

Trajectory MotionGuard::admit(const Robot& robot, Trajectory trajectory, std::string_view what,
                              const RobotControl& control, double* waited) {
  const Robot* const robots[] = {&robot};
  std::vector<Trajectory> one;
  one.push_back(std::move(trajectory));
  return std::move(admit(robots, std::move(one), what, control, waited).front());
}

MotionGuard::WatchId MotionGuard::watch(std::span<const Robot* const> robots, std::vector<Trajectory> trajectories,
                                        Execution execution, RobotControl& control) {
  if (options_.policy == CollisionPolicy::off) return 0;
  if (robots.size() != trajectories.size() || robots.empty())
    throw InvalidArgument("MotionGuard::watch: one trajectory per robot, and at least one");
  std::lock_guard lock(mutex_);
  prune_locked();
  auto w = std::make_unique<Watched>();
  w->id = next_watch_++;
  w->robots.assign(robots.begin(), robots.end());
  w->trajectories = std::move(trajectories);
  w->execution = std::move(execution);
  w->control = &control;
  watched_.push_back(std::move(w));
  return watched_.back()->id;
}

int MotionGuard::world_changed(std::span<const std::string> new_obstacles) {
  if (options_.policy == CollisionPolicy::off) return 0;
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  if (!new_obstacles.empty()) {
    obstacles_.insert(obstacles_.end(), new_obstacles.begin(), new_obstacles.end());
    world_->set_obstacles(obstacles_);
  }
  world_->update();
  prune_locked();
  int stopped = 0;
  for (const auto& w : watched_) {
    if (w->stopping || w->execution.done()) continue;
    const double cycle = w->control->cycle();
    const double next = w->control->now() + cycle;
    const double tau = next - start_of(*w, next);
    const Tails others = tails_locked(next, w.get(), w->robots);
    std::vector<const Robot*> all = w->robots;
    all.insert(all.end(), others.robots.begin(), others.robots.end());
    const auto hit_with = [&](std::vector<Trajectory> ours) {
      ours.insert(ours.end(), others.trajectories.begin(), others.trajectories.end());
      ++totals_.checked;
      return world_->first_collision_within(all, ours, options_.max_move, options_.cycle);
    };
    std::vector<Trajectory> rest;
    for (const Trajectory& t : w->trajectories) rest.emplace_back(remaining(t, std::max(tau, 0.0), cycle));
    const auto hit = hit_with(rest);
    if (!hit) continue;
    std::vector<Trajectory> stop = predicted_stop(*w, tau, cycle);
    const bool unavoidable = hit_with(stop).has_value();
    blocks_.push_back({w->id, MotionBlock{hit->pair, next - cycle, std::max(tau, 0.0) + hit->time, unavoidable}});
    w->trajectories = std::move(stop);
    w->start = next;
    w->stopping = true;
    w->control->stop(w->execution);
    ++stopped;
    ++totals_.stops;
  }
  return stopped;
}

std::optional<MotionBlock> MotionGuard::take_block(WatchId id) {
  std::lock_guard lock(mutex_);
  const auto it = std::find_if(blocks_.begin(), blocks_.end(), [&](const auto& b) { return b.first == id; });
  if (it == blocks_.end()) return std::nullopt;
  MotionBlock block = it->second;
  blocks_.erase(it);
  return block;
}

}  // namespace centric
