#include "centric/motion/time_shift.hpp"

#include "centric/error.hpp"

#include <algorithm>
#include <cmath>

namespace centric {

namespace {

// Knots of `trajectory` at (k - shift) * cycle for k = 0, 1, ... up to the first at or after its end.
SampledTrajectory knots_from(const Trajectory& trajectory, long long shift, double cycle, double from) {
  const int n = trajectory.dof();
  SampledTrajectory out(n, cycle);
  JointVector q(n), qd(n), qdd(n);
  const double end = trajectory.duration();
  const auto last = static_cast<long long>(std::ceil((end - from) / cycle - 1e-9)) + shift;
  for (long long k = 0; k <= std::max(last, 0LL); ++k) {
    trajectory.sample(from + static_cast<double>(k - shift) * cycle, q, qd, qdd);
    out.append(q, qd, qdd);
  }
  return out;
}

}  // namespace

SampledTrajectory remaining(const Trajectory& trajectory, double from, double cycle) {
  if (!(cycle > 0.0) || !std::isfinite(from)) throw InvalidArgument("remaining: the cycle must be > 0, the time finite");
  return knots_from(trajectory, 0, cycle, from);
}

SampledTrajectory delayed(const Trajectory& trajectory, double delay, double cycle) {
  if (!(cycle > 0.0) || !(delay >= 0.0) || !std::isfinite(delay))
    throw InvalidArgument("delayed: the cycle must be > 0, the delay >= 0 and finite");
  return knots_from(trajectory, std::llround(delay / cycle), cycle, 0.0);
}

SampledTrajectory slowed(const Trajectory& trajectory, double speed_fraction, double cycle) {
  const double s = speed_fraction;
  if (!(cycle > 0.0) || !(s > 0.0 && s <= 1.0))
    throw InvalidArgument("slowed: the cycle must be > 0 and the speed fraction in (0, 1]");
  const int n = trajectory.dof();
  SampledTrajectory out(n, cycle);
  JointVector q(n), qd(n), qdd(n);
  const double end = trajectory.duration() / s;
  const auto last = static_cast<long long>(std::ceil(end / cycle - 1e-9));
  for (long long k = 0; k <= std::max(last, 0LL); ++k) {
    trajectory.sample(s * static_cast<double>(k) * cycle, q, qd, qdd);
    qd *= s;
    qdd *= s * s;
    out.append(q, qd, qdd);
  }
  return out;
}

}  // namespace centric
