// The argument checks shared by the to-rest and stop profiles, FeasibleDurations and the
// to-rest free functions (see moving_profile.hpp; the planner is in to_rest_planner.cpp, the
// stops in stop_profiles.cpp).
#include "centric/motion/moving_profile.hpp"

#include "centric/error.hpp"
#include "limit_checks.hpp"
#include "moving_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace centric {

namespace profile_detail {

void check_value(const char* who, const char* which, double value) {
  if (std::isfinite(value)) return;
  std::string msg = who;
  msg += ": ";
  msg += which;
  msg += " must be finite, got ";
  msg += std::to_string(value);
  throw InvalidArgument(msg);
}

Kin checked_kin(const char* who, double p0, double v0, double a0, const JointLimits& l) {
  internal::check_derivative_limits(who, l);
  check_value(who, "the start position", p0);
  check_value(who, "the start velocity", v0);
  check_value(who, "the start acceleration", a0);
  return {l.velocity, l.acceleration, l.jerk};
}

[[noreturn]] void fail_duration(const char* who, const char* what, double T, double bound, double bound2) {
  char buf[256];
  if (std::isfinite(bound2)) {
    std::snprintf(buf, sizeof buf, "%s: T = %.17g s %s (%.17g, %.17g) s", who, T, what, bound, bound2);
  } else {
    std::snprintf(buf, sizeof buf, "%s: T = %.17g s %s %.17g s", who, T, what, bound);
  }
  throw InvalidArgument(buf);
}

}  // namespace profile_detail

// ---------------------------------------------------------------------------------------------
// FeasibleDurations

bool FeasibleDurations::feasible(double T) const {
  if (!(T >= minimum)) return false;
  for (int i = 0; i < blocked_count; ++i) {
    const DurationInterval& b = blocked[static_cast<std::size_t>(i)];
    if (T > b.begin && T < b.end) return false;
  }
  return true;
}

double FeasibleDurations::earliest_feasible(double T) const {
  T = std::max(T, minimum);
  for (int i = 0; i < blocked_count; ++i) {
    const DurationInterval& b = blocked[static_cast<std::size_t>(i)];
    if (T > b.begin && T < b.end) T = b.end;
  }
  return T;
}

// ---------------------------------------------------------------------------------------------
// Free functions

AxisProfile time_optimal_to_rest(double p0, double v0, double a0, double p1, const JointLimits& l) {
  return ToRestPlanner(p0, v0, a0, p1, l).time_optimal();
}

FeasibleDurations to_rest_durations(double p0, double v0, double a0, double p1, const JointLimits& l) {
  return ToRestPlanner(p0, v0, a0, p1, l).durations();
}

AxisProfile to_rest_with_duration(double p0, double v0, double a0, double p1, const JointLimits& l, double T) {
  return ToRestPlanner(p0, v0, a0, p1, l).profile(T);
}

}  // namespace centric
