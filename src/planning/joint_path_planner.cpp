#include "centric/planning/joint_path_planner.hpp"
#include "centric/planning/path_planning_process.hpp"

#include "edge_check.hpp"
#include "internal/concat.hpp"

#include "centric/robot/robot.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <optional>
#include <utility>

namespace centric {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// How many pieces the segment a-b needs so that none moves a point more than max_move.
int pieces(const std::vector<double>& radii, const JointVector& a, const JointVector& b, double max_move) {
  double bound = 0.0;
  for (int i = 0; i < a.size(); ++i) bound += radii[static_cast<std::size_t>(i)] * std::abs(b[i] - a[i]);
  return std::max(1, static_cast<int>(std::ceil(bound / max_move)));
}

JointVector to_joints(const ob::State* s, int n) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  JointVector q(n);
  for (int i = 0; i < n; ++i) q[i] = v->values[i];
  return q;
}

// The straight edge a-b free, checked at every piece's end, middles first (a blocked edge is
// usually found early); a is taken as valid.
bool edge_is_free(const CollisionWorld& world, const Robot& robot, const std::vector<double>& radii,
                  const JointVector& a, const JointVector& b, double max_move, std::atomic<long>& checks,
                  bool clear = false) {
  const int n = pieces(radii, a, b, max_move);
  std::vector<std::pair<int, int>> open{{0, n}};  // intervals of piece ends whose inside is unchecked
  JointVector q(a.size());
  const auto at = [&](int k) {
    q = a + (b - a) * (static_cast<double>(k) / n);
    ++checks;
    return clear ? world.is_clear(robot, q) : world.is_free(robot, q);
  };
  if (!at(n)) return false;
  for (std::size_t next = 0; next < open.size(); ++next) {
    const auto [lo, hi] = open[next];
    if (hi - lo < 2) continue;
    const int mid = (lo + hi) / 2;
    if (!at(mid)) return false;
    open.emplace_back(lo, mid);
    open.emplace_back(mid, hi);
  }
  return true;
}

// OMPL's edge check: conservative advancement (EdgeCheck) or, without it, a check at every
// max_move of motion.
class EdgeValidator final : public ob::MotionValidator {
 public:
  EdgeValidator(const ob::SpaceInformationPtr& si, const CollisionWorld& world, const Robot& robot,
                std::vector<double> radii, double max_move, std::atomic<long>& checks, bool clear, bool advance)
      : ob::MotionValidator(si), world_(world), robot_(robot), radii_(radii), max_move_(max_move), checks_(checks),
        clear_(clear), advance_(advance), edges_(world, robot, std::move(radii), max_move, clear, checks) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const JointVector a = to_joints(s1, robot_.dof()), b = to_joints(s2, robot_.dof());
    const bool ok = advance_ ? edges_.free(a, b) : edge_is_free(world_, robot_, radii_, a, b, max_move_, checks_, clear_);
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  // The last free point of the edge, walking from s1.
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const JointVector a = to_joints(s1, robot_.dof());
    const JointVector b = to_joints(s2, robot_.dof());
    bool ok = true;
    if (advance_) {
      ok = edges_.free_from(a, b, last_valid.second);
    } else {
      const int n = pieces(radii_, a, b, max_move_);
      for (int k = 1; k <= n && ok; ++k) {
        ++checks_;
        const JointVector q = a + (b - a) * (static_cast<double>(k) / n);
        ok = clear_ ? world_.is_clear(robot_, q) : world_.is_free(robot_, q);
        if (!ok) last_valid.second = static_cast<double>(k - 1) / n;
      }
    }
    if (!ok && last_valid.first) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    (ok ? valid_ : invalid_)++;
    return ok;
  }

 private:
  const CollisionWorld& world_;
  const Robot& robot_;
  std::vector<double> radii_;
  double max_move_;
  std::atomic<long>& checks_;
  bool clear_;
  bool advance_;
  planning_detail::EdgeCheck edges_;
};

// Samples uniformly in the joint box with a seed of its own, so the search is repeatable.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// The settings made so far (set_path_planning_process or the first search), under their lock.
std::mutex process_mutex;
std::optional<PathPlanningProcess> process_made;

void make_process_locked(const PathPlanningProcess& settings) {
  ompl::msg::setLogLevel(settings.quiet ? ompl::msg::LOG_ERROR : ompl::msg::LOG_INFO);
  ompl::RNG::setSeed(settings.seed);
  process_made = settings;
}

// The first search of a program that made no settings makes the defaults.
void ensure_process_made() {
  std::lock_guard lock(process_mutex);
  if (!process_made) make_process_locked({});
}

std::string joints_text(const JointVector& q) {
  std::string s = "[";
  char buf[32];
  for (int i = 0; i < q.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.4g", i ? ", " : "", q[i]);
    s += buf;
  }
  return s + "]";
}

}  // namespace

bool segment_is_free(const CollisionWorld& world, const Robot& robot, const std::vector<double>& radii,
                     const JointVector& a, const JointVector& b, double max_move, long* checks) {
  std::atomic<long> counted{0};
  const bool free = world.is_free(robot, a) && edge_is_free(world, robot, radii, a, b, max_move, counted);
  if (checks) *checks += counted + 1;
  return free;
}

namespace {

// Arguments and both ends: within the limits and free, else the error says which end and why.
void refuse_bad_request(const CollisionWorld& world, const Robot& robot, const JointVector& start,
                        const JointVector& goal, const PathPlanningOptions& options) {
  const int n = robot.dof();
  if (start.size() != n || goal.size() != n)
    throw InvalidArgument("plan_joint_path: start and goal need " + std::to_string(n) + " joints for '" + robot.name() + "'");
  if (!(options.time_limit > 0.0) || !(options.max_move > 0.0) || options.max_checks < 0)
    throw InvalidArgument("plan_joint_path: time_limit and max_move must be > 0, max_checks >= 0");
  using Reason = PathPlanningError::Reason;
  for (const auto& [q, what] : {std::pair{&start, "start"}, std::pair{&goal, "goal"}}) {
    if (!robot.kinematics().within_limits(*q, 1e-9))
      throw PathPlanningError(robot.name() + ": the " + what + " " + joints_text(*q) + " is outside the joint limits",
                              Reason::outside_limits, std::nullopt);
    if (auto hit = world.first_collision(robot, *q)) {
      const Reason reason = q == &start ? Reason::start_in_collision : Reason::goal_in_collision;
      throw PathPlanningError(robot.name() + ": the " + what + " " + joints_text(*q) + " collides: " + hit->describe(),
                              reason, hit);
    }
  }
}

ob::RealVectorBounds search_bounds(const Robot& robot, const JointVector& start, const JointVector& goal) {
  const int n = robot.dof();
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) {
    // A joint without limits (URDF "continuous") is searched over the turn either side of its
    // start and goal: a path never needs more, and OMPL samples only within finite bounds.
    const JointLimits& l = robot.model().joints[static_cast<std::size_t>(i)].limits;
    const double turn = 2.0 * std::numbers::pi;
    bounds.setLow(static_cast<unsigned>(i), std::isfinite(l.lower) ? l.lower : std::min(start[i], goal[i]) - turn);
    bounds.setHigh(static_cast<unsigned>(i), std::isfinite(l.upper) ? l.upper : std::max(start[i], goal[i]) + turn);
  }
  return bounds;
}

// No path within the budget: the error names what blocks the straight way, if anything does.
[[noreturn]] void refuse_no_path(const CollisionWorld& world, const Robot& robot, const std::vector<double>& radii,
                                 const JointVector& start, const JointVector& goal, double max_move, long checks,
                                 double seconds) {
  std::optional<CollisionPair> blocking;
  const int parts = pieces(radii, start, goal, max_move);
  for (int k = 1; k <= parts && !blocking; ++k)
    blocking = world.first_collision(robot, start + (goal - start) * (static_cast<double>(k) / parts));
  char buf[96];
  std::snprintf(buf, sizeof buf, " found in %ld checks (%.3g s)", checks, seconds);
  throw PathPlanningError(robot.name() + ": no collision-free path from " + joints_text(start) + " to " +
                              joints_text(goal) + buf + (blocking ? "; the straight way is blocked by " + blocking->describe() : ""),
                          PathPlanningError::Reason::no_path, blocking);
}

}  // namespace

JointPath plan_joint_path(const CollisionWorld& world, const Robot& robot, const JointVector& start,
                          const JointVector& goal, const PathPlanningOptions& options) {
  refuse_bad_request(world, robot, start, goal, options);
  const int n = robot.dof();
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  JointPath path;
  const std::vector<double> radii = world.motion_radii(robot);
  std::atomic<long> checks{2};
  // Keep the clearance where start and goal keep it (a goal on a box next to a wall may not:
  // then the path only has to be free).
  const bool clear = world.clearance() > 0.0 && world.is_clear(robot, start) && world.is_clear(robot, goal);
  path.kept_clearance = clear;
  const planning_detail::EdgeCheck edges(world, robot, radii, options.max_move, clear, checks);
  const bool straight = options.conservative_advancement
                            ? edges.free(start, goal)
                            : edge_is_free(world, robot, radii, start, goal, options.max_move, checks, clear);
  if (straight) {
    path.waypoints = {start, goal};
    path.checks = checks;
    path.planning_s = elapsed();
    return path;
  }

  ensure_process_made();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  space->setBounds(search_bounds(robot, start, goal));
  const unsigned seed = options.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* s) {
    ++checks;
    const JointVector q = to_joints(s, n);
    return clear ? world.is_clear(robot, q) : world.is_free(robot, q);
  });
  si->setMotionValidator(std::make_shared<EdgeValidator>(si, world, robot, radii, options.max_move, checks, clear,
                                                         options.conservative_advancement));
  si->setup();

  og::SimpleSetup setup(si);
  ob::ScopedState<> from(space), to(space);
  for (int i = 0; i < n; ++i) {
    from[static_cast<unsigned>(i)] = start[i];
    to[static_cast<unsigned>(i)] = goal[i];
  }
  setup.setStartAndGoalStates(from, to);
  auto rrt = std::make_shared<og::RRTConnect>(si);
  // Steps of at most `range` [rad]: OMPL's default (a fifth of the joint box's diagonal, several
  // radians for arms that turn twice around) makes edges so long that most of them collide.
  // With conservative advancement a free stretch costs a few distance queries, so the default
  // range (3 rad) is longer than it was with a check every max_move (1 rad): fewer, longer edges.
  rrt->setRange(options.range);
  setup.setPlanner(rrt);
  setup.setup();
  const long budget = options.max_checks;
  bool stopped = false;
  const ob::PlannerStatus status = setup.solve(ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(options.time_limit),
      ob::PlannerTerminationCondition([&] {
        stopped = stopped || (options.stop && options.stop());
        return stopped || (budget > 0 && checks >= budget);
      })));
  if (stopped) {
    char after[32];
    std::snprintf(after, sizeof after, "%.3f", elapsed());
    throw PathPlanningError(internal::cat("no path searched to the end: the search was stopped after ", after,
                                          " s (the task was cancelled)"),
                            PathPlanningError::Reason::stopped, std::nullopt);
  }
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    refuse_no_path(world, robot, radii, start, goal, options.max_move, checks, elapsed());
  og::PathGeometric& solution = setup.getSolutionPath();
  og::PathSimplifier simplifier(si);
  simplifier.reduceVertices(solution);
  simplifier.shortcutPath(solution);
  simplifier.reduceVertices(solution);
  for (std::size_t i = 0; i < solution.getStateCount(); ++i) path.waypoints.push_back(to_joints(solution.getState(i), n));
  path.waypoints.front() = start;  // exactly, not through the state space's copies
  path.waypoints.back() = goal;
  path.searched = true;
  path.checks = checks;
  path.planning_s = elapsed();
  return path;
}

void set_path_planning_process(const PathPlanningProcess& settings) {
  std::lock_guard lock(process_mutex);
  if (process_made) {
    if (process_made->quiet == settings.quiet && process_made->seed == settings.seed) return;
    throw InvalidState(internal::cat("set_path_planning_process: OMPL's settings were made already (seed ",
                                     std::to_string(process_made->seed), ", ", process_made->quiet ? "quiet" : "informs",
                                     "); they are made once per process, before the first search"));
  }
  make_process_locked(settings);
}

}  // namespace centric
