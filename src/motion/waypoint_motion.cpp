#include "centric/motion/waypoint_motion.hpp"

#include "motion/planned_inside.hpp"

#include "centric/error.hpp"
#include "centric/motion/axis_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace centric {

namespace {

// Planned inside the limits (planned_inside.hpp): its phases run at their jerk to the bound.
constexpr double kInside = detail::kPlannedInside;

// The path parameter's limits along direction u (unit): each joint's limit over its share.
JointLimits along(const JointVector& u, std::span<const JointLimits> limits) {
  JointLimits s;
  s.velocity = s.acceleration = s.jerk = std::numeric_limits<double>::infinity();
  for (int i = 0; i < u.size(); ++i) {
    const double share = std::abs(u[i]);
    if (share < 1e-15) continue;
    const JointLimits& l = limits[static_cast<std::size_t>(i)];
    s.velocity = std::min(s.velocity, kInside * l.velocity / share);
    s.acceleration = std::min(s.acceleration, kInside * l.acceleration / share);
    s.jerk = std::min(s.jerk, kInside * l.jerk / share);
  }
  return s;
}

}  // namespace

SampledTrajectory plan_waypoint_motion(std::span<const JointVector> waypoints, std::span<const JointLimits> limits,
                                       double cycle) {
  if (waypoints.empty()) throw InvalidArgument("plan_waypoint_motion: no waypoints");
  if (!(cycle > 0.0)) throw InvalidArgument("plan_waypoint_motion: the cycle must be > 0");
  const int n = static_cast<int>(limits.size());
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (waypoints[k].size() != n)
      throw InvalidArgument("plan_waypoint_motion: waypoint " + std::to_string(k) + " has " +
                            std::to_string(waypoints[k].size()) + " joints, the limits " + std::to_string(n));
    if (!waypoints[k].allFinite())
      throw InvalidArgument("plan_waypoint_motion: waypoint " + std::to_string(k) + " is not finite");
  }
  for (int i = 0; i < n; ++i) {
    const JointLimits& l = limits[static_cast<std::size_t>(i)];
    if (!(l.velocity > 0.0) || !(l.acceleration > 0.0) || !(l.jerk > 0.0) || !std::isfinite(l.velocity) ||
        !std::isfinite(l.acceleration) || !std::isfinite(l.jerk))
      throw InvalidArgument("plan_waypoint_motion: joint " + std::to_string(i) +
                            " needs finite velocity, acceleration and jerk limits > 0");
  }
  SampledTrajectory out(n, cycle);
  const JointVector zero = JointVector::Zero(n);
  out.append(waypoints[0], zero, zero);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const JointVector& a = waypoints[k - 1];
    const JointVector delta = waypoints[k] - a;
    const double length = delta.norm();
    if (length <= 1e-12) continue;
    const JointVector u = delta / length;
    const JointLimits s = along(u, limits);
    const double fastest = time_optimal_duration(0.0, length, s);
    const double whole = std::max(1.0, std::ceil(fastest / cycle - 1e-9));
    const AxisProfile profile = rest_to_rest_with_duration(0.0, length, s, std::max(fastest, whole * cycle));
    const auto knots = static_cast<int>(whole);
    for (int j = 1; j <= knots; ++j) {
      double p, v, acc;
      profile.at(j == knots ? profile.duration() : j * cycle, p, v, acc);
      if (j == knots) {
        out.append(waypoints[k], zero, zero);  // exactly there, at rest
      } else {
        out.append(a + u * p, u * v, u * acc);
      }
    }
  }
  return out;
}

SampledTrajectory concatenate(std::span<const Trajectory> parts, double cycle) {
  if (parts.empty()) throw InvalidArgument("concatenate: no motions");
  if (!(cycle > 0.0)) throw InvalidArgument("concatenate: the cycle must be > 0");
  const int n = parts[0].dof();
  SampledTrajectory out(n, cycle);
  JointVector q(n), qd(n), qdd(n);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Trajectory& part = parts[k];
    if (part.dof() != n)
      throw InvalidArgument("concatenate: motion " + std::to_string(k) + " has " + std::to_string(part.dof()) +
                            " axes, the first " + std::to_string(n));
    const double T = part.duration();
    part.sample(T, q, qd, qdd);
    if (qd.norm() > 1e-9 || qdd.norm() > 1e-9)
      throw InvalidArgument("concatenate: motion " + std::to_string(k) + " does not end at rest");
    if (k > 0 && (part.start() - out.goal()).norm() > 1e-9)
      throw InvalidArgument("concatenate: motion " + std::to_string(k) + " does not start where motion " +
                            std::to_string(k - 1) + " ends");
    const SampledTrajectory* knots = part.knots();
    if (knots && std::abs(knots->spacing() - cycle) <= 1e-12 * cycle) {
      for (int j = k == 0 ? 0 : 1; j < knots->knots(); ++j)
        out.append(knots->position(j), knots->velocity(j), knots->acceleration(j));
      continue;
    }
    const auto whole = static_cast<int>(std::ceil(T / cycle - 1e-9));
    for (int j = k == 0 ? 0 : 1; j <= whole; ++j) {
      part.sample(std::min(T, j * cycle), q, qd, qdd);
      out.append(q, qd, qdd);
    }
  }
  return out;
}

}  // namespace centric
