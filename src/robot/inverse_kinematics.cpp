#include "centric/robot/inverse_kinematics.hpp"

#include <Eigen/Cholesky>

#include <chrono>
#include <limits>
#include <numbers>
#include <cmath>
#include <random>

namespace centric {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// Error of X towards the target, in the base frame: translation, then rotation vector.
Vector6 pose_error(const Pose& X_BT, const Pose& X) {
  Vector6 e;
  e.head<3>() = X_BT.translation() - X.translation();
  Eigen::Quaterniond d = X_BT.rotation() * X.rotation().conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  const double s = d.vec().norm();
  const double angle = 2.0 * std::atan2(s, d.w());
  e.tail<3>() = s > 1e-12 ? Eigen::Vector3d(d.vec() * (angle / s)) : Eigen::Vector3d(2.0 * d.vec());
  return e;
}

// Whole turns of revolute joints change nothing in the pose: take the representative nearest the
// seed that is within the limits, so a solution does not spin a joint needlessly.
void nearest_turn(const Kinematics& kin, const JointVector& seed, JointVector& q) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  for (int i = 0; i < q.size(); ++i) {
    const JointModel& j = kin.model().joints[static_cast<std::size_t>(i)];
    if (j.type != JointType::Revolute) continue;
    const double shifted = q[i] + kTurn * std::round((seed[i] - q[i]) / kTurn);
    if (j.limits.contains(shifted)) q[i] = shifted;
  }
}

struct Clamp {
  JointVector lower, upper;
  void operator()(JointVector& q) const { q = q.cwiseMax(lower).cwiseMin(upper); }
};

// The smallest distance of a joint to one of its finite limits [rad or m].
double limit_margin(const Clamp& clamp, const JointVector& q) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < q.size(); ++i) {
    if (std::isfinite(clamp.lower[i])) m = std::min(m, q[i] - clamp.lower[i]);
    if (std::isfinite(clamp.upper[i])) m = std::min(m, clamp.upper[i] - q[i]);
  }
  return m;
}

// A redundant arm's solution pinned on a joint limit (the projection stops a joint there) leaves
// that joint nothing to move: a line from it soon leaves the range. Its null space moves the
// joints towards the middles of their ranges, the pose kept (Newton-corrected to `ok`), until
// every joint is 0.1 (rad or m) inside, no step helps, or after 60 steps.
template <class ErrorsOk>
void off_the_limits(const Kinematics& kin, const Pose& X_BT, const Pose& X_FT, const Clamp& clamp, const ErrorsOk& ok,
                    JointVector& q) {
  const int n = kin.dof();
  constexpr double kPinned = 1e-6, kInside = 0.1, kStep = 0.05;
  if (n <= 6 || !(limit_margin(clamp, q) < kPinned)) return;
  Jacobian J(6, n);
  JointVector g(n);
  const auto pinv_times = [&](const Vector6& b) { return JointVector(J.transpose() * (J * J.transpose()).ldlt().solve(b)); };
  for (int step = 0; step < 60 && limit_margin(clamp, q) < kInside; ++step) {
    kin.pose_and_jacobian(q, X_FT, J);
    for (int i = 0; i < n; ++i) {
      const bool finite = std::isfinite(clamp.lower[i]) && std::isfinite(clamp.upper[i]);
      const double half = 0.5 * (clamp.upper[i] - clamp.lower[i]);
      g[i] = finite && half > 0.0 ? (q[i] - (clamp.lower[i] + half)) / (half * half) : 0.0;
    }
    JointVector dq = -(g - pinv_times(Vector6(J * g)));
    const double largest = dq.cwiseAbs().maxCoeff();
    if (!(largest > 1e-12)) return;
    dq *= kStep / largest;
    JointVector next = q + dq;
    clamp(next);
    Vector6 e = pose_error(X_BT, kin.pose_and_jacobian(next, X_FT, J));
    for (int it = 0; it < 5 && !ok(e); ++it) {
      next += pinv_times(e);
      clamp(next);
      e = pose_error(X_BT, kin.pose_and_jacobian(next, X_FT, J));
    }
    if (!ok(e) || !(limit_margin(clamp, next) > limit_margin(clamp, q))) return;
    q = next;
  }
}

}  // namespace

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::Solved: return "solved";
    case IkStatus::NotConverged: return "not converged";
    case IkStatus::Unreachable: return "unreachable";
    case IkStatus::OutsideLimits: return "outside joint limits";
    case IkStatus::InvalidInput: return "invalid input";
  }
  return "?";
}

IkResult solve_ik(const Kinematics& kin, const Pose& X_BT, const JointVector& seed, const IkOptions& options) {
  IkResult result;
  const int n = kin.dof();
  if (seed.size() != n || !seed.allFinite()) {
    result.status = IkStatus::InvalidInput;
    result.q = seed;
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(options.time_budget));
  const Clamp clamp{kin.lower_limits(), kin.upper_limits()};
  // Restarts draw from the joint ranges (a full turn either way for unbounded joints).
  JointVector sample_lo = clamp.lower.cwiseMax(-std::numbers::pi), sample_hi = clamp.upper.cwiseMin(std::numbers::pi);
  for (int i = 0; i < n; ++i)
    if (std::isfinite(clamp.lower[i]) && std::isfinite(clamp.upper[i])) sample_lo[i] = clamp.lower[i], sample_hi[i] = clamp.upper[i];
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  const auto errors_ok = [&](const Vector6& e) {
    return e.head<3>().norm() <= options.position_tolerance && e.tail<3>().norm() <= options.orientation_tolerance;
  };
  Jacobian J(6, n);
  double best_cost = std::numeric_limits<double>::infinity();
  const auto keep = [&](const JointVector& q, const Vector6& e) {
    result.q = q;
    result.position_error = e.head<3>().norm();
    result.orientation_error = e.tail<3>().norm();
  };
  const auto solved = [&](JointVector q, Vector6 e) {
    off_the_limits(kin, X_BT, options.X_FT, clamp, errors_ok, q);
    e = pose_error(X_BT, kin.flange_pose(q) * options.X_FT);
    keep(q, e);
    result.status = IkStatus::Solved;
    nearest_turn(kin, seed, result.q);
    return result;
  };
  JointVector q = seed;
  clamp(q);
  for (;;) {
    ++result.attempts;
    double lambda = 1e-4;
    Pose X = kin.pose_and_jacobian(q, options.X_FT, J);
    Vector6 e = pose_error(X_BT, X);
    double cost = e.squaredNorm();
    int slow_steps = 0;
    for (int it = 0; it < options.iterations_per_attempt; ++it) {
      ++result.iterations;
      if (errors_ok(e)) return solved(q, e);
      if (cost < best_cost) {
        best_cost = cost;
        keep(q, e);
      }
      // Levenberg step: dq = J^T (J J^T + lambda I)^-1 e; grow lambda until the cost drops.
      const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
      const double cost_before = cost;
      bool improved = false;
      for (int tries = 0; tries < 8 && !improved; ++tries) {
        const Eigen::Matrix<double, 6, 6> A = JJt + lambda * Eigen::Matrix<double, 6, 6>::Identity();
        JointVector q_new = q + J.transpose() * A.llt().solve(e);
        clamp(q_new);
        const Vector6 e_new = pose_error(X_BT, kin.flange_pose(q_new) * options.X_FT);
        const double cost_new = e_new.squaredNorm();
        if (cost_new < cost) {
          improved = true;
          q = q_new;
          e = e_new;
          cost = cost_new;
          lambda = std::max(lambda * 0.2, 1e-12);
        } else {
          lambda *= 10.0;
        }
      }
      // No descent (a local minimum, or pinned at a limit), or crawling for several steps where
      // a converging attempt halves the error at every step: a fresh start is quicker.
      slow_steps = improved && cost > 0.5 * cost_before ? slow_steps + 1 : 0;
      if (!improved || slow_steps >= 5) break;
      X = kin.pose_and_jacobian(q, options.X_FT, J);
    }
    if (errors_ok(e)) return solved(q, e);
    if (cost < best_cost) {
      best_cost = cost;
      keep(q, e);
    }
    if (std::chrono::steady_clock::now() >= deadline) break;
    for (int i = 0; i < n; ++i) q[i] = sample_lo[i] + unit(rng) * (sample_hi[i] - sample_lo[i]);
  }
  result.status = IkStatus::NotConverged;
  return result;
}

IkResult solve_ik_near(const Kinematics& kin, const Pose& X_BT, const JointVector& seed, IkOptions options) {
  IkOptions precise = options;
  precise.position_tolerance = 1e-9;
  precise.orientation_tolerance = 1e-9;
  IkResult tight = solve_ik(kin, X_BT, seed, precise);
  if (tight.status == IkStatus::InvalidInput) return tight;
  const IkResult loose = solve_ik(kin, X_BT, seed, options);
  if (!loose.ok()) return tight;
  const auto away = [&](const IkResult& r) { return (r.q - seed).cwiseAbs().maxCoeff(); };
  return tight.ok() && away(tight) <= away(loose) + 1e-3 ? tight : loose;
}

}  // namespace centric
