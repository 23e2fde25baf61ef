#include "centric/planning/motion_guard.hpp"

#include "centric/motion/waypoint_motion.hpp"
#include "centric/robot/analytic_ik.hpp"
#include "centric/robot/inverse_kinematics.hpp"
#include "centric/robot/robot.hpp"
#include "wall_time.hpp"
#include "watched_motion.hpp"

#include <chrono>
#include <cstdio>

namespace centric {

namespace {

std::string collision_message(const Robot& robot, std::string_view what, const CollisionWorld::TrajectoryCollision& hit,
                              double duration) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " would collide %.3f s into its %.3f s: ", hit.time, duration);
  return robot.name() + ": " + std::string(what) + buf + hit.pair.describe();
}

}  // namespace

const char* to_string(CollisionPolicy policy) {
  switch (policy) {
    case CollisionPolicy::off: return "off";
    case CollisionPolicy::check: return "check";
    case CollisionPolicy::plan: return "plan";
  }
  return "?";
}

MotionGuard::MotionGuard(const World& world, std::vector<const Robot*> robots, std::vector<const Gripper*> grippers,
                         MotionGuardOptions options, std::vector<std::string> obstacles)
    : options_(options), world_(std::make_unique<CollisionWorld>(world, std::move(robots), options.collision)) {
  if (!(options.max_move > 0.0) || !(options.cycle > 0.0) || !(options.detour_approach > 0.0))
    throw InvalidArgument("MotionGuard: max_move, cycle and detour_approach must be > 0");
  world_->track_grippers(std::move(grippers));
  obstacles_ = std::move(obstacles);
  world_->set_obstacles(obstacles_);
}

MotionGuard::~MotionGuard() = default;

std::optional<CollisionWorld::TrajectoryCollision> MotionGuard::hit_locked(const Robot& robot,
                                                                           const Trajectory& trajectory) {
  ++totals_.checked;
  return world_->first_collision_within(robot, trajectory, options_.max_move, options_.cycle);
}

std::optional<CollisionError> MotionGuard::find_collision(const Robot& robot, const Trajectory& trajectory,
                                                          std::string_view what) {
  if (options_.policy == CollisionPolicy::off) return std::nullopt;
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  world_->update();
  if (auto hit = hit_locked(robot, trajectory))
    return CollisionError(collision_message(robot, what, *hit, trajectory.duration()), robot.name(), hit->pair, hit->time);
  return std::nullopt;
}

void MotionGuard::check(const Robot& robot, const Trajectory& trajectory, std::string_view what) {
  if (auto error = find_collision(robot, trajectory, what)) {
    count_refusal();
    throw *error;
  }
}

void MotionGuard::check(std::span<const Robot* const> robots, std::span<const Trajectory> trajectories,
                        std::string_view what) {
  if (options_.policy == CollisionPolicy::off || robots.empty()) return;
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  world_->update();
  ++totals_.checked;
  if (auto hit = world_->first_collision_within(robots, trajectories, options_.max_move, options_.cycle)) {
    ++totals_.refused;
    std::string names;
    for (const Robot* r : robots) names += (names.empty() ? "" : " and ") + r->name();
    char buf[64];
    std::snprintf(buf, sizeof buf, " would collide %.3f s into it: ", hit->time);
    throw CollisionError(names + ": " + std::string(what) + buf + hit->pair.describe(), robots[0]->name(), hit->pair,
                         hit->time);
  }
}

Trajectory MotionGuard::ptp(const Robot& robot, Trajectory direct, std::span<const JointLimits> limits,
                            std::string_view what, bool* planned) {
  if (planned) *planned = false;
  if (options_.policy == CollisionPolicy::off) return direct;
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  world_->update();
  const auto hit = hit_locked(robot, direct);
  if (!hit) return direct;
  if (options_.policy == CollisionPolicy::check) {
    ++totals_.refused;
    throw CollisionError(collision_message(robot, what, *hit, direct.duration()), robot.name(), hit->pair, hit->time);
  }
  if (planned) *planned = true;
  try {
    return plan_around(robot, direct.start(), direct.goal(), limits, what);
  } catch (const Error&) {
    ++totals_.refused;
    throw;
  }
}

Trajectory MotionGuard::path(const Robot& robot, const JointVector& q0, const JointVector& q1,
                             std::span<const JointLimits> limits, std::string_view what) {
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  world_->update();
  return plan_around(robot, q0, q1, limits, what);
}

Trajectory MotionGuard::plan_around(const Robot& robot, const JointVector& q0, const JointVector& q1,
                                    std::span<const JointLimits> limits, std::string_view what) {
  PathPlanningOptions planning = options_.planning;
  planning.max_move = options_.max_move;
  planning.seed = options_.planning.seed + searches_++;
  JointPath found;
  try {
    found = plan_joint_path(*world_, robot, q0, q1, planning);
  } catch (const PathPlanningError& e) {
    throw PathPlanningError(std::string(what) + ": " + e.what(), e.reason(), e.blocking());
  }
  Trajectory timed(plan_waypoint_motion(found.waypoints, limits, options_.cycle));
  // The segments were checked as planned; the timed motion is checked again, as every
  // trajectory is, before anything moves.
  if (auto hit = hit_locked(robot, timed)) {
    throw CollisionError(collision_message(robot, std::string(what) + " (planned)", *hit, timed.duration()),
                         robot.name(), hit->pair, hit->time);
  }
  ++totals_.planned;
  return timed;
}

int MotionGuard::first_free(const Robot& robot, std::span<const JointVector> candidates) {
  if (options_.policy == CollisionPolicy::off) return candidates.empty() ? -1 : 0;
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  world_->update();
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (world_->is_free(robot, candidates[i])) return static_cast<int>(i);
  return -1;
}

std::optional<JointVector> MotionGuard::free_configuration(const Robot& robot, const Pose& X_BG, const JointVector& seed,
                                                          const Pose& X_FP, std::vector<CollisionPair>* blocking) {
  std::vector<JointVector> candidates;
  if (AnalyticIk::applies(robot.model())) {
    AnalyticIk::Solutions all;
    const int n = AnalyticIk(robot.kinematics()).all_near(X_BG, seed, all, X_FP);
    candidates.assign(all.begin(), all.begin() + n);
  } else {
    IkOptions o;
    o.X_FT = X_FP;
    const IkResult r = solve_ik_near(robot.kinematics(), X_BG, seed, o);
    if (r.ok()) candidates.push_back(r.q);
  }
  if (candidates.empty()) return std::nullopt;
  if (options_.policy == CollisionPolicy::off) return candidates.front();
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  world_->update();
  for (const JointVector& q : candidates)
    if (world_->is_free(robot, q)) return q;
  if (blocking) *blocking = world_->collisions_at(robot, candidates.front());
  return std::nullopt;
}

std::vector<CollisionPair> MotionGuard::collisions_at(const Robot& robot, const JointVector& q) {
  std::lock_guard lock(mutex_);
  WallTime wall(totals_.wall_s);
  world_->update();
  return world_->collisions_at(robot, q);
}

void MotionGuard::count_detour() {
  std::lock_guard lock(mutex_);
  ++totals_.detours;
}

void MotionGuard::count_refusal() {
  std::lock_guard lock(mutex_);
  ++totals_.refused;
}

GuardTotals MotionGuard::totals() const {
  std::lock_guard lock(mutex_);
  return totals_;
}

}  // namespace centric
