#include "centric/motion/blend.hpp"

#include "centric/error.hpp"
#include "centric/motion/cartesian_error.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/motion/sampled_trajectory.hpp"
#include "centric/motion/waypoint_motion.hpp"
#include "centric/robot/model_limits.hpp"
#include "motion/planned_inside.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace centric {

namespace {

using Distance = std::function<double(const JointVector& q)>;

[[noreturn]] void bad(const std::string& what) {
  std::string msg = "blend: ";
  msg += what;
  throw InvalidArgument(msg);
}

void check(const Trajectory& first, const Trajectory& second, double radius, std::span<const JointLimits> limits,
           const BlendOptions& o) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    std::string msg = "the radius must be finite and > 0, got ";
    msg += std::to_string(radius);
    bad(msg);
  }
  if (!(o.cycle > 0.0) || !std::isfinite(o.cycle)) bad("the cycle must be finite and > 0");
  if (first.dof() != second.dof() || limits.size() != static_cast<std::size_t>(first.dof())) {
    std::string msg = "the motions have ";
    msg += std::to_string(first.dof());
    msg += " and ";
    msg += std::to_string(second.dof());
    msg += " axes, and ";
    msg += std::to_string(limits.size());
    msg += " limits were given";
    bad(msg);
  }
  JointVector q1, qd1, qdd1, q2, qd2, qdd2;
  first.sample(first.duration(), q1, qd1, qdd1);
  second.sample(0.0, q2, qd2, qdd2);
  for (int i = 0; i < first.dof(); ++i) {
    std::string msg = axis_label(i, o.names);
    if (std::abs(q1[i] - q2[i]) > 1e-9) {
      msg += ": the second motion starts at ";
      msg += std::to_string(q2[i]);
      msg += ", the first ends at ";
      msg += std::to_string(q1[i]);
      bad(msg);
    }
    if (std::abs(qd1[i]) > 1e-9 || std::abs(qdd1[i]) > 1e-9 || std::abs(qd2[i]) > 1e-9 || std::abs(qdd2[i]) > 1e-9) {
      msg += ": the motions must be at rest at the via point (velocities ";
      msg += std::to_string(qd1[i]);
      msg += " and ";
      msg += std::to_string(qd2[i]);
      msg += ")";
      bad(msg);
    }
  }
}

// Where the first motion enters the radius for good (a whole cycle, stepping back from its end)
// and where the second leaves it (a whole cycle from its start).
double entry_time(const Trajectory& first, double radius, double cycle, const Distance& distance) {
  JointVector q, qd, qdd;
  const double T = first.duration();
  int m = static_cast<int>(std::floor(T / cycle));
  for (; m >= 0; --m) {
    first.sample(m * cycle, q, qd, qdd);
    if (!(distance(q) < radius)) break;
  }
  return std::min(T, (m + 1) * cycle);
}
// The entry, but no earlier than the caller allows (a whole cycle at or after earliest_leave).
double leave_time(const Trajectory& first, double radius, const BlendOptions& o, const Distance& distance) {
  const double earliest = std::ceil(o.earliest_leave / o.cycle - 1e-9) * o.cycle;
  return std::max(entry_time(first, radius, o.cycle, distance), earliest);
}
double join_time(const Trajectory& second, double radius, double cycle, const Distance& distance) {
  JointVector q, qd, qdd;
  const double T = second.duration();
  int m = 0;
  for (; m * cycle <= T; ++m) {
    second.sample(m * cycle, q, qd, qdd);
    if (!(distance(q) < radius)) break;
  }
  return std::max(0, m - 1) * cycle;
}

// Per joint (columns): position, velocity, acceleration, jerk at the start (rows 0-3) and at the
// end (rows 4-7) of a transition.
using Ends = Eigen::Matrix<double, 8, Eigen::Dynamic, Eigen::ColMajor, 8, kMaxDof>;

// The transition: per joint the polynomial of degree 7 in time that matches position, velocity,
// acceleration and jerk at both ends (jerk too, so that it starts as the first motion goes on: a
// degree-5 one overshoots the acceleration limit where the first motion decelerates at it).
struct Transition {
  double T = 0.0;
  Ends c;  // coefficients of u^0 .. u^7, u = t / T

  Transition(double duration, const Ends& ends) : T(duration) {
    // Row k (k-th derivative at u = 0) and 4 + k (at u = 1) of the basis u^i.
    Eigen::Matrix<double, 8, 8> M = Eigen::Matrix<double, 8, 8>::Zero();
    for (int k = 0; k < 4; ++k)
      for (int i = k; i < 8; ++i) {
        double f = 1.0;
        for (int m = 0; m < k; ++m) f *= i - m;
        if (i == k) M(k, i) = f;
        M(4 + k, i) = f;
      }
    Ends scaled = ends;
    for (int k = 0; k < 4; ++k) {
      const double Tk = std::pow(T, k);
      scaled.row(k) *= Tk;
      scaled.row(4 + k) *= Tk;
    }
    c = M.partialPivLu().solve(scaled);
  }
  void sample(double t, JointVector& q, JointVector& qd, JointVector& qdd) const {
    const double u = std::clamp(t / T, 0.0, 1.0);
    const auto n = c.cols();
    q.resize(n);
    qd.resize(n);
    qdd.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      double p = 0, d = 0, dd = 0;
      for (int i = 7; i >= 0; --i) {  // Horner for p, p', p''
        dd = dd * u + 2.0 * d;
        d = d * u + p;
        p = p * u + c(i, j);
      }
      q[j] = p;
      qd[j] = d / T;
      qdd[j] = dd / (T * T);
    }
  }
};

// The blended motion: first until t_leave, the transition, then second from t_join on.
struct Piecewise {
  const Trajectory& first;
  const Trajectory& second;
  Transition transition;
  double t_leave, t_join;
  double duration() const { return t_leave + transition.T + second.duration() - t_join; }
  void operator()(double t, JointVector& q, JointVector& qd, JointVector& qdd) const {
    const double w = transition.T;
    if (t <= t_leave) return first.sample(t, q, qd, qdd);
    if (t <= t_leave + w) return transition.sample(t - t_leave, q, qd, qdd);
    second.sample(t - t_leave - w + t_join, q, qd, qdd);
  }
};

// The state at t, with the jerk as a one-sided difference of the acceleration toward `side`
// (-1: from before t, +1: from after).
void state(const Trajectory& m, double t, double side, Ends& ends, int row) {
  JointVector q, qd, qdd, q2, qd2, qdd2;
  m.sample(t, q, qd, qdd);
  constexpr double h = 1e-5;
  m.sample(t + side * h, q2, qd2, qdd2);
  ends.row(row) = q.transpose();
  ends.row(row + 1) = qd.transpose();
  ends.row(row + 2) = qdd.transpose();
  ends.row(row + 3) = ((qdd2 - qdd) * (side / h)).transpose();
}

}  // namespace

namespace {

// Whether the transition of `p` keeps `distance` within the radius at every cycle.
bool stays_inside(const Piecewise& p, double radius, double cycle, const Distance& distance) {
  JointVector q, qd, qdd;
  const int n = static_cast<int>(std::round(p.transition.T / cycle));
  for (int m = 0; m <= n; ++m) {
    p(p.t_leave + m * cycle, q, qd, qdd);
    if (distance(q) > radius * (1.0 + 1e-9)) return false;
  }
  return true;
}

// keep_inside: the transition must keep within the radius (a Cartesian one: the moved point may
// not stray farther from the programmed corner than the radius).
BlendedMotion blend_by(const Trajectory& first, const Trajectory& second, std::span<const JointLimits> limits,
                       double radius, const BlendOptions& o, const Distance& distance, bool keep_inside) {
  const int dof = first.dof();
  const double c = o.cycle;
  const double stop_and_go = first.duration() + second.duration();
  JointVector q, qd, qdd;
  const double entry = leave_time(first, radius, o, distance), exit = join_time(second, radius, c, distance);
  // Leave and join at the radius first, then ever closer to the via point (where the motions are
  // slower and no longer at their acceleration limits).
  constexpr double kCloser[] = {0.0, 0.25, 0.5, 0.7, 0.85, 0.93};
  int tries = 0;
  for (double closer : kCloser) {
    const double t_leave = std::round((entry + closer * (first.duration() - entry)) / c) * c;
    const double t_join = std::round((1.0 - closer) * exit / c) * c;
    const double inside = first.duration() - t_leave + t_join;  // stop-and-go's time within
    if (t_leave >= first.duration() || t_join <= 0.0) continue;
    Ends ends(8, dof);
    state(first, t_leave, -1.0, ends, 0);
    state(second, t_join, 1.0, ends, 4);
    for (int step = 0; step <= 5; ++step, ++tries) {
      const double w = std::max(1.0, std::round((0.5 + 0.1 * step) * inside / c)) * c;
      const Piecewise p{first, second, Transition(w, ends), t_leave, t_join};
      // Only the transition and one cycle either side can break a limit the motions keep.
      const double t0 = std::max(0.0, t_leave - c);
      const int n = static_cast<int>(std::round((std::min(p.duration(), t_leave + w + c) - t0) / c));
      const SampledTrajectory window = SampledTrajectory::from_function(
          dof, n * c, c, [&](double t, JointVector& a, JointVector& b, JointVector& d) { p(t0 + t, a, b, d); });
      if (!validate(Trajectory(window), limits, c).ok()) continue;
      if (keep_inside && !stays_inside(p, radius, c, distance)) continue;
      // Knots on the control cycles, the end held at rest to a whole cycle.
      const double total = std::ceil(p.duration() / c - 1e-9) * c;
      BlendedMotion out;
      out.trajectory = SampledTrajectory::from_function(dof, total, c, std::cref(p));
      out.leave_time = t_leave;
      out.transition = w;
      out.saved = stop_and_go - total;
      out.tries = tries;
      return out;
    }
  }
  // Stop and go: the first motion, at rest until the next cycle, then the second.
  Ends rest(8, dof);
  state(first, first.duration(), -1.0, rest, 0);
  rest.row(3).setZero();
  rest.bottomRows<4>() = rest.topRows<4>();
  const double hold = std::ceil(first.duration() / c - 1e-9) * c - first.duration() + c;
  const Piecewise p{first, second, Transition(hold, rest), first.duration(), 0.0};
  const double total = std::ceil(p.duration() / c - 1e-9) * c;
  Trajectory candidate = SampledTrajectory::from_function(dof, total, c, std::cref(p));
  const TrajectoryViolation v = validate(candidate, limits, c);
  if (!v.ok()) {
    MotionFailure f;
    f.reason = v.kind == TrajectoryViolation::Kind::position       ? MotionFailure::Reason::position
               : v.kind == TrajectoryViolation::Kind::velocity     ? MotionFailure::Reason::velocity
               : v.kind == TrajectoryViolation::Kind::acceleration ? MotionFailure::Reason::acceleration
                                                                   : MotionFailure::Reason::jerk;
    f.joint = v.axis;
    f.value = v.value;
    f.limit = v.limit;
    std::string msg = "blend: even stop-and-go exceeds the ";
    msg += to_string(v.kind);
    msg += " limit of ";
    msg += axis_label(v.axis, o.names);
    msg += " at t = ";
    msg += std::to_string(v.time);
    msg += " s (";
    msg += std::to_string(v.value);
    msg += ", limit ";
    msg += std::to_string(v.limit);
    msg += "): the motions themselves do";
    throw MotionError(msg, f);
  }
  BlendedMotion out;
  out.trajectory = std::move(candidate);
  out.leave_time = first.duration();
  out.saved = stop_and_go - total;
  out.tries = tries;
  return out;
}

// The first motion until t_leave, then the PTP from its state there to the goal.
struct IntoPtp {
  const Trajectory& first;
  JointTrajectory tail;
  double t_leave;
  double duration() const { return t_leave + tail.duration(); }
  void operator()(double t, JointVector& q, JointVector& qd, JointVector& qdd) const {
    if (t <= t_leave) return first.sample(t, q, qd, qdd);
    tail.sample(t - t_leave, q, qd, qdd);
  }
};

// `second`: the PTP to the goal from rest at the via point (stop-and-go's second part).
BlendedMotion blend_into_ptp_by(const Trajectory& first, const Trajectory& second, std::span<const JointLimits> limits,
                                double radius, const BlendOptions& o, const Distance& distance) {
  const int dof = first.dof();
  const double c = o.cycle;
  const JointVector goal = second.goal();
  const double stop_and_go = first.duration() + second.duration();
  const double entry = leave_time(first, radius, o, distance);
  constexpr double kCloser[] = {0.0, 0.25, 0.5, 0.75, 0.9};
  const std::vector<JointLimits> inside = detail::planned_inside(limits);  // it runs at them to the end
  int tries = 0;
  JointVector q, qd, qdd;
  for (double closer : kCloser) {
    const double t_leave = std::round((entry + closer * (first.duration() - entry)) / c) * c;
    if (t_leave >= first.duration() - 0.5 * c) continue;
    ++tries;
    first.sample(t_leave, q, qd, qdd);
    const IntoPtp p{first, plan_ptp(q, qd, qdd, goal, inside, o.names), t_leave};
    const double total = std::ceil(p.duration() / c - 1e-9) * c;
    Trajectory candidate = SampledTrajectory::from_function(dof, total, c, std::cref(p));
    if (total >= stop_and_go || !validate(candidate, limits, c).ok()) continue;
    BlendedMotion out;
    out.trajectory = std::move(candidate);
    out.leave_time = t_leave;
    out.transition = p.tail.duration();
    out.saved = stop_and_go - total;
    out.tries = tries;
    return out;
  }
  // Stop and go: the first motion, then the PTP from rest (each at rest to a whole cycle).
  const Trajectory parts[] = {first, second};
  BlendedMotion out;
  out.trajectory = concatenate(parts, c);
  out.leave_time = first.duration();
  out.saved = stop_and_go - out.trajectory.duration();
  out.tries = tries;
  return out;
}

void check_goal(const Trajectory& first, const JointVector& goal) {
  if (goal.size() != first.dof()) {
    std::string msg = "the goal has ";
    msg += std::to_string(goal.size());
    msg += " axes, the first motion ";
    msg += std::to_string(first.dof());
    bad(msg);
  }
  if (!goal.allFinite()) bad("the goal must be finite");
}

}  // namespace

BlendedMotion blend_into_ptp(const Trajectory& first, const JointVector& goal, double radius,
                             std::span<const JointLimits> limits, const BlendOptions& options) {
  check_goal(first, goal);
  const Trajectory second(plan_ptp(first.goal(), goal, limits, options.names));
  check(first, second, radius, limits, options);
  const JointVector via = first.goal();
  return blend_into_ptp_by(first, second, limits, radius, options, [&](const JointVector& q) { return (q - via).norm(); });
}

BlendedMotion blend_into_ptp(const Trajectory& first, const JointVector& goal, const Kinematics& kinematics,
                             const Pose& X_FT, double radius, const BlendOptions& options) {
  const std::vector<JointLimits> limits = joint_limits(kinematics.model());
  const std::vector<std::string> names = joint_names(kinematics.model());
  BlendOptions named = options;
  if (named.names.empty()) named.names = names;
  check_goal(first, goal);
  const Trajectory second(plan_ptp(first.goal(), goal, limits, named.names));
  check(first, second, radius, limits, named);
  const Eigen::Vector3d p_via = (kinematics.flange_pose(first.goal()) * X_FT).translation();
  return blend_into_ptp_by(first, second, limits, radius, named, [&](const JointVector& q) {
    return ((kinematics.flange_pose(q) * X_FT).translation() - p_via).norm();
  });
}

BlendedMotion blend(const Trajectory& first, const Trajectory& second, double radius,
                    std::span<const JointLimits> limits, const BlendOptions& options) {
  check(first, second, radius, limits, options);
  const JointVector via = first.goal();
  return blend_by(first, second, limits, radius, options, [&](const JointVector& q) { return (q - via).norm(); },
                  false);
}

BlendedMotion blend(const Trajectory& first, const Trajectory& second, const Kinematics& kinematics, const Pose& X_FT,
                    double radius, const BlendOptions& options) {
  const std::vector<JointLimits> limits = joint_limits(kinematics.model());
  const std::vector<std::string> names = joint_names(kinematics.model());
  BlendOptions named = options;
  if (named.names.empty()) named.names = names;
  check(first, second, radius, limits, named);
  const Eigen::Vector3d p_via = (kinematics.flange_pose(first.goal()) * X_FT).translation();
  return blend_by(
      first, second, limits, radius, named,
      [&](const JointVector& q) { return ((kinematics.flange_pose(q) * X_FT).translation() - p_via).norm(); }, true);
}

double radius_entry_time(const Trajectory& trajectory, const Kinematics& kinematics, const Pose& X_FT, double radius,
                         double cycle) {
  if (!(cycle > 0.0) || !std::isfinite(cycle)) bad("the cycle must be finite and > 0");
  const Eigen::Vector3d p_end = (kinematics.flange_pose(trajectory.goal()) * X_FT).translation();
  return entry_time(trajectory, radius, cycle, [&](const JointVector& q) {
    return ((kinematics.flange_pose(q) * X_FT).translation() - p_end).norm();
  });
}

}  // namespace centric
