#include "centric/motion/joint_trajectory.hpp"

#include "centric/error.hpp"
#include "limit_checks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace centric {

namespace {

[[noreturn]] void fail_axis(int axis, const char* what, double value, AxisNames names) {
  std::string msg = "plan_ptp: ";
  msg += axis_label(axis, names);
  msg += ": ";
  msg += what;
  msg += ", got ";
  msg += std::to_string(value);
  throw InvalidArgument(msg);
}

void check_axis(int i, double q0, double q1, const JointLimits& l, AxisNames names = {}) {
  if (!std::isfinite(q0)) fail_axis(i, "start position is not finite", q0, names);
  if (!std::isfinite(q1)) fail_axis(i, "goal position is not finite", q1, names);
  const auto good = [](double x) { return x > 0.0 && std::isfinite(x); };
  if (!good(l.velocity)) fail_axis(i, "velocity limit must be finite and > 0", l.velocity, names);
  if (!good(l.acceleration)) fail_axis(i, "acceleration limit must be finite and > 0", l.acceleration, names);
  if (!good(l.jerk)) fail_axis(i, "jerk limit must be finite and > 0", l.jerk, names);
}

void check_motion(int i, double qd, double qdd, AxisNames names = {}) {
  if (!std::isfinite(qd)) fail_axis(i, "start velocity is not finite", qd, names);
  if (!std::isfinite(qdd)) fail_axis(i, "start acceleration is not finite", qdd, names);
}

void check_sizes(const char* who, std::size_t n, std::size_t a, std::size_t b, std::size_t c, std::size_t limits) {
  if (a == n && b == n && c == n && limits == n) return;
  std::string msg = who;
  msg += ": the state, goal and limits must have the same size, got ";
  for (std::size_t x : {n, a, b, c}) {
    msg += std::to_string(x);
    msg += ", ";
  }
  msg += "and ";
  msg += std::to_string(limits);
  msg += " limits";
  throw InvalidArgument(msg);
}

}  // namespace

JointTrajectory::JointTrajectory(std::span<const AxisProfile> axes, double duration) {
  if (axes.size() > static_cast<std::size_t>(kMaxDof)) {
    std::string msg = "JointTrajectory: at most ";
    msg += std::to_string(kMaxDof);
    msg += " axes, got ";
    msg += std::to_string(axes.size());
    throw InvalidArgument(msg);
  }
  if (!std::isfinite(duration) || duration < 0.0) {
    std::string msg = "JointTrajectory: duration must be finite and >= 0, got ";
    msg += std::to_string(duration);
    throw InvalidArgument(msg);
  }
  std::copy(axes.begin(), axes.end(), axes_.begin());
  dof_ = static_cast<int>(axes.size());
  duration_ = duration;
}

JointVector JointTrajectory::start() const {
  JointVector q(dof_);
  for (int i = 0; i < dof_; ++i) q[i] = axis(i).start_position();
  return q;
}

JointVector JointTrajectory::goal() const {
  JointVector q(dof_);
  for (int i = 0; i < dof_; ++i) q[i] = axis(i).end_position();
  return q;
}

void JointTrajectory::sample(double t, JointVector& q, JointVector& qd, JointVector& qdd) const {
  q.resize(dof_);
  qd.resize(dof_);
  qdd.resize(dof_);
  for (int i = 0; i < dof_; ++i) axis(i).at(t, q[i], qd[i], qdd[i]);
}

JointTrajectory plan_ptp(const JointVector& start, const JointVector& goal, std::span<const JointLimits> limits,
                         AxisNames names) {
  const auto n = static_cast<std::size_t>(start.size());
  if (static_cast<std::size_t>(goal.size()) != n || limits.size() != n) {
    std::string msg = "plan_ptp: start, goal and limits must have the same size, got ";
    msg += std::to_string(start.size());
    msg += ", ";
    msg += std::to_string(goal.size());
    msg += " and ";
    msg += std::to_string(limits.size());
    throw InvalidArgument(msg);
  }
  const int dof = static_cast<int>(n);  // <= kMaxDof: JointVector cannot hold more
  double T = 0.0;
  for (int i = 0; i < dof; ++i) {
    const JointLimits& l = limits[static_cast<std::size_t>(i)];
    check_axis(i, start[i], goal[i], l, names);
    T = std::max(T, time_optimal_duration(start[i], goal[i], l));
  }
  std::array<AxisProfile, kMaxDof> axes;
  for (int i = 0; i < dof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    axes[k] = rest_to_rest_with_duration(start[i], goal[i], limits[k], T);
  }
  return JointTrajectory(std::span<const AxisProfile>(axes.data(), n), T);
}

JointTrajectory plan_ptp(const JointVector& q0, const JointVector& qd0, const JointVector& qdd0, const JointVector& goal,
                         std::span<const JointLimits> limits, AxisNames names) {
  const auto n = static_cast<std::size_t>(q0.size());
  check_sizes("plan_ptp", n, static_cast<std::size_t>(qd0.size()), static_cast<std::size_t>(qdd0.size()),
              static_cast<std::size_t>(goal.size()), limits.size());
  const int dof = static_cast<int>(n);
  std::array<std::optional<ToRestPlanner>, kMaxDof> plans;
  double T = 0.0;
  for (int i = 0; i < dof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    check_axis(i, q0[i], goal[i], limits[k], names);
    check_motion(i, qd0[i], qdd0[i], names);
    plans[k].emplace(q0[i], qd0[i], qdd0[i], goal[i], limits[k]);
    T = std::max(T, plans[k]->minimum_duration());
  }
  // The smallest common duration outside every axis' blocked intervals: raising T past one
  // axis' interval can land in another's, so repeat until no axis moves it (each round moves T
  // to the end of some interval, so this ends).
  for (int round = 0; round <= dof * FeasibleDurations::kMaxBlocked; ++round) {
    double next = T;
    for (int i = 0; i < dof; ++i) next = std::max(next, plans[static_cast<std::size_t>(i)]->durations().earliest_feasible(T));
    if (next == T) break;
    T = next;
  }
  std::array<AxisProfile, kMaxDof> axes;
  for (int i = 0; i < dof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    axes[k] = plans[k]->profile(T);
  }
  return JointTrajectory(std::span<const AxisProfile>(axes.data(), n), T);
}

JointTrajectory plan_stop(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                          std::span<const JointLimits> limits, StopTiming timing) {
  const auto n = static_cast<std::size_t>(q.size());
  check_sizes("plan_stop", n, static_cast<std::size_t>(qd.size()), static_cast<std::size_t>(qdd.size()), n,
              limits.size());
  const int dof = static_cast<int>(n);
  double T = 0.0;
  for (int i = 0; i < dof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    check_axis(i, q[i], q[i], limits[k]);
    check_motion(i, qd[i], qdd[i]);
    T = std::max(T, time_optimal_stop_duration(q[i], qd[i], qdd[i], limits[k]));
  }
  std::array<AxisProfile, kMaxDof> axes;
  for (int i = 0; i < dof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    axes[k] = timing == StopTiming::synchronized ? stop_with_duration(q[i], qd[i], qdd[i], limits[k], T)
                                                 : time_optimal_stop(q[i], qd[i], qdd[i], limits[k]);
  }
  return JointTrajectory(std::span<const AxisProfile>(axes.data(), n), T);
}

JointTrajectory plan_stop(const JointTrajectory& running, double t, std::span<const JointLimits> limits,
                          StopTiming timing) {
  JointVector q, qd, qdd;
  running.sample(t, q, qd, qdd);
  return plan_stop(q, qd, qdd, limits, timing);
}

const char* to_string(TrajectoryViolation::Kind kind) {
  switch (kind) {
    case TrajectoryViolation::Kind::none: return "none";
    case TrajectoryViolation::Kind::position: return "position";
    case TrajectoryViolation::Kind::velocity: return "velocity";
    case TrajectoryViolation::Kind::acceleration: return "acceleration";
    case TrajectoryViolation::Kind::jerk: return "jerk";
  }
  return "unknown";
}

TrajectoryViolation validate(const JointTrajectory& trajectory, std::span<const JointLimits> limits, double dt,
                             double rel_tol) {
  internal::check_validate_arguments(trajectory.dof(), limits.size(), dt);
  using Kind = TrajectoryViolation::Kind;
  TrajectoryViolation first;
  // Jerk: exact, from the phases.
  for (int i = 0; i < trajectory.dof(); ++i) {
    const JointLimits& l = limits[static_cast<std::size_t>(i)];
    if (!(l.jerk > 0.0)) continue;
    const AxisProfile& ax = trajectory.axis(i);
    const double bound = l.jerk * (1.0 + rel_tol);
    for (int k = 0; k < ax.phases; ++k) {
      const auto u = static_cast<std::size_t>(k);
      const double j = std::abs(ax.jerks[u]);
      if (j > bound && ax.durations[u] > 0.0) {
        if (first.ok() || ax.t[u] < first.time) first = {Kind::jerk, i, ax.t[u], j, l.jerk};
        break;
      }
    }
  }
  // Everything else: sampled.
  const double T = trajectory.duration();
  const auto steps = static_cast<long long>(std::floor(T / dt));
  for (long long s = 0; s <= steps + 1; ++s) {
    const double t = s <= steps ? static_cast<double>(s) * dt : T;
    if (!first.ok() && t >= first.time) break;
    for (int i = 0; i < trajectory.dof(); ++i) {
      const JointLimits& l = limits[static_cast<std::size_t>(i)];
      double p, v, a;
      trajectory.axis(i).at(t, p, v, a);
      const auto pos_tol = [&](double b) { return std::isfinite(b) ? rel_tol * std::max(1.0, std::abs(b)) : 0.0; };
      if (p < l.lower - pos_tol(l.lower)) return {Kind::position, i, t, p, l.lower};
      if (p > l.upper + pos_tol(l.upper)) return {Kind::position, i, t, p, l.upper};
      if (l.velocity > 0.0 && std::abs(v) > l.velocity * (1.0 + rel_tol)) return {Kind::velocity, i, t, std::abs(v), l.velocity};
      if (l.acceleration > 0.0 && std::abs(a) > l.acceleration * (1.0 + rel_tol))
        return {Kind::acceleration, i, t, std::abs(a), l.acceleration};
    }
  }
  return first;
}

}  // namespace centric
