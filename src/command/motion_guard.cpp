#include "centric/command/motion_guard.hpp"

#include "centric/command/motion_monitor.hpp"
#include "centric/planning/plan_around.hpp"
#include "centric/robot/robot.hpp"
#include "cancel_scope.hpp"
#include "guarded_world.hpp"
#include "internal/concat.hpp"
#include "wall_time.hpp"

namespace centric {

namespace {

// plan_around under the guard's lock, counted: the timed motion's check (also when it fails),
// and the plan once it is free.
Trajectory counted_plan(detail::GuardedWorld& g, const Robot& robot, const JointVector& q0, const JointVector& q1,
                        std::span<const JointLimits> limits, std::string_view what) {
  PathPlanningOptions planning = g.options.planning;
  planning.seed = g.options.planning.seed + g.searches++;
  planning.stop = [] { return detail::cancelled_here(); };  // a cancelled task plans no further
  try {
    Trajectory timed = plan_around(*g.world, robot, q0, q1, limits, what, g.check(), planning);
    ++g.totals.checked;
    ++g.totals.planned;
    return timed;
  } catch (const CollisionError&) {
    ++g.totals.checked;  // only the check of the timed motion throws this
    throw;
  }
}

// The world as it is now, then what the check assumes of it (until the next read).
void read(detail::GuardedWorld& g, const AssumedState& assumed) {
  g.world->update();
  if (!assumed.empty()) g.world->assume(assumed);
}

}  // namespace

MotionGuard::MotionGuard() : shared_(std::make_shared<detail::GuardedWorld>()) {
  shared_->options.policy = CollisionPolicy::off;
  monitor_ = std::make_unique<MotionMonitor>(shared_);
}

MotionGuard::MotionGuard(const World& world, std::vector<const Robot*> robots, std::vector<const Gripper*> grippers,
                         MotionGuardOptions options, std::vector<std::string> obstacles)
    : shared_(std::make_shared<detail::GuardedWorld>()) {
  if (!(options.max_move > 0.0) || !(options.cycle > 0.0) || !(options.detour_approach > 0.0))
    throw InvalidArgument("MotionGuard: max_move, cycle and detour_approach must be > 0");
  shared_->options = options;
  shared_->world = std::make_unique<CollisionWorld>(world, std::move(robots), options.collision);
  shared_->world->track_grippers(std::move(grippers));
  shared_->obstacles = std::move(obstacles);
  shared_->world->set_obstacles(shared_->obstacles);
  monitor_ = std::make_unique<MotionMonitor>(shared_);
}

MotionGuard::~MotionGuard() = default;

const MotionGuardOptions& MotionGuard::options() const { return shared_->options; }

std::optional<CollisionError> MotionGuard::find_collision(const Robot& robot, const Trajectory& trajectory,
                                                          std::string_view what, const AssumedState& assumed) {
  detail::GuardedWorld& g = *shared_;
  if (g.off()) return std::nullopt;
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  read(g, assumed);
  ++g.totals.checked;
  return centric::find_collision(*g.world, robot, trajectory, what, g.check());
}

void MotionGuard::check(std::span<const Robot* const> robots, std::span<const Trajectory> trajectories,
                        std::string_view what) {
  detail::GuardedWorld& g = *shared_;
  if (g.off() || robots.empty()) return;
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  g.world->update();
  ++g.totals.checked;
  if (auto hit = centric::find_collision(*g.world, robots, trajectories, what, g.check())) {
    ++g.totals.refused;
    throw *hit;
  }
}

MotionGuard::Ptp MotionGuard::ptp(const Robot& robot, Trajectory direct, std::span<const JointLimits> limits,
                                  std::string_view what) {
  detail::GuardedWorld& g = *shared_;
  if (g.off()) return {std::move(direct), false};
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  g.world->update();
  ++g.totals.checked;
  auto hit = centric::find_collision(*g.world, robot, direct, what, g.check());
  if (!hit) return {std::move(direct), false};
  if (g.options.policy == CollisionPolicy::check) {
    ++g.totals.refused;
    throw *hit;
  }
  try {
    return {counted_plan(g, robot, direct.start(), direct.goal(), limits, what), true};
  } catch (const Error&) {
    ++g.totals.refused;
    throw;
  }
}

Trajectory MotionGuard::path(const Robot& robot, const JointVector& q0, const JointVector& q1,
                             std::span<const JointLimits> limits, std::string_view what, const AssumedState& assumed) {
  detail::GuardedWorld& g = *shared_;
  if (g.off()) throw InvalidState(internal::cat(what, ": the motion guard's policy is off; it plans no paths"));
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  read(g, assumed);
  return counted_plan(g, robot, q0, q1, limits, what);
}

std::optional<std::size_t> MotionGuard::first_free(const Robot& robot, std::span<const JointVector> candidates,
                                                   const AssumedState& assumed) {
  detail::GuardedWorld& g = *shared_;
  if (g.off()) return candidates.empty() ? std::nullopt : std::optional<std::size_t>(0);
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  read(g, assumed);
  return centric::first_free(*g.world, robot, candidates);
}

FreeConfiguration MotionGuard::free_configuration(const Robot& robot, const Pose& X_BG, const JointVector& seed,
                                                  const Pose& X_FP, const AssumedState& assumed) {
  detail::GuardedWorld& g = *shared_;
  if (g.off()) {
    FreeConfiguration out;
    IkSolver::Candidates all;
    if (robot.ik().candidates(X_BG, seed, all, X_FP, IkSolver::exact()) > 0) out.q = out.nearest = all[0];
    return out;
  }
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  read(g, assumed);
  return centric::free_configuration(*g.world, robot, X_BG, seed, X_FP);
}

std::vector<CollisionPair> MotionGuard::collisions_at(const Robot& robot, const JointVector& q,
                                                    const AssumedState& assumed) {
  detail::GuardedWorld& g = *shared_;
  if (g.off()) return {};
  std::lock_guard lock(g.mutex);
  WallTime wall(g.totals.wall_s);
  read(g, assumed);
  return g.world->collisions_at(robot, q);
}

void MotionGuard::count_detour() {
  std::lock_guard lock(shared_->mutex);
  ++shared_->totals.detours;
}

void MotionGuard::count_refusal() {
  std::lock_guard lock(shared_->mutex);
  ++shared_->totals.refused;
}

GuardTotals MotionGuard::totals() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->totals;
}

}  // namespace centric
