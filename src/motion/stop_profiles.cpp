// Stop profiles from a moving start (see moving_profile.hpp): the brake, then the time-optimal
// change to v = 0, or the same three phases at a lower deceleration level for a given duration.
#include "centric/motion/moving_profile.hpp"

#include "axis_brake.hpp"
#include "jerk_kinematics.hpp"
#include "moving_checks.hpp"

#include <algorithm>
#include <cmath>

namespace centric {

namespace {

using namespace profile_detail;

// The stop after the brake: direction s and the time-optimal change to v = 0.
struct StopPlan {
  Brake brake;
  double vb = 0.0, ab = 0.0, s = 1.0;
  Change change;
};

StopPlan plan_stop_of(const char* who, double p0, double v0, double a0, const JointLimits& l, Kin& k) {
  k = checked_kin(who, p0, v0, a0, l);
  StopPlan sp;
  sp.brake = brake_into_limits(v0, a0, k);
  double p = 0.0;
  sp.vb = v0;
  sp.ab = a0;
  after_brake(sp.brake, p, sp.vb, sp.ab);
  const double vs = sp.vb + sp.ab * std::abs(sp.ab) / (2.0 * k.J);
  sp.s = 0.0 >= vs ? 1.0 : -1.0;
  sp.change = change_to(sp.vb, sp.ab, 0.0, sp.s, k);
  return sp;
}

AxisProfile stop_profile(double p0, double v0, double a0, const StopPlan& sp, const double* d, const double* j, int n) {
  PhaseList ph;
  for (int i = 0; i < sp.brake.n; ++i) ph.add(sp.brake.d[i], sp.brake.j[i]);
  for (int i = 0; i < n; ++i) ph.add(d[i], j[i]);
  return AxisProfile::from_phases(p0, v0, a0, ph.d, ph.j, ph.n);
}

}  // namespace

AxisProfile time_optimal_stop(double p0, double v0, double a0, const JointLimits& l) {
  Kin k{};
  const StopPlan sp = plan_stop_of("time_optimal_stop", p0, v0, a0, l, k);
  const double d[3] = {sp.change.ramp_up, sp.change.hold, sp.change.ramp_down};
  const double j[3] = {sp.s * k.J, 0.0, -sp.s * k.J};
  return stop_profile(p0, v0, a0, sp, d, j, 3);
}

double time_optimal_stop_duration(double p0, double v0, double a0, const JointLimits& l) {
  Kin k{};
  const StopPlan sp = plan_stop_of("time_optimal_stop_duration", p0, v0, a0, l, k);
  return sp.brake.time() + sp.change.time;
}

AxisProfile stop_with_duration(double p0, double v0, double a0, const JointLimits& l, double T) {
  static const char* who = "stop_with_duration";
  Kin k{};
  const StopPlan sp = plan_stop_of(who, p0, v0, a0, l, k);
  const double Tmin = sp.brake.time() + sp.change.time;
  if (!std::isfinite(T)) fail_duration(who, "is not finite; the minimum is", T, Tmin);
  if (T < Tmin - kRelTol * std::max(1.0, T)) fail_duration(who, "is below the time-optimal stop", T, Tmin);
  const double Tr = std::max(T - sp.brake.time(), sp.change.time);
  // Mirrored so that the velocity rises to zero: vm <= 0 after turning am straight to zero.
  const double s = sp.s, J = k.J;
  const double vm = s * sp.vb, am = s * sp.ab;
  const double vsm = vm + am * std::abs(am) / (2.0 * J);
  double d[3] = {0.0, 0.0, 0.0};
  double j[3] = {0.0, 0.0, 0.0};
  if (Tr <= sp.change.time) {
    d[0] = sp.change.ramp_up;
    d[1] = sp.change.hold;
    d[2] = sp.change.ramp_down;
    j[0] = s * J;
    j[2] = -s * J;
  } else if (vsm >= -1e-15 * std::max(1.0, std::abs(vm))) {
    // Turning a straight to zero stops: do that, then stand still.
    d[0] = std::abs(am) / J;
    j[0] = am > 0.0 ? -s * J : s * J;
    d[1] = Tr - d[0];
  } else {
    // Deceleration level c < the optimum's: ramp to c, hold, ramp to zero. With c >= am,
    // T = (c - am)/J + K/c (K = -vm + am^2/(2J)), the smaller root of c^2 - (J T + am) c + J K;
    // with c < am (am > 0), T = am/J - vsm/c.
    const double K = -vm + am * am / (2.0 * J);
    const double B = J * Tr + am;
    const double c1 = 2.0 * J * K / (B + std::sqrt(std::max(B * B - 4.0 * J * K, 0.0)));
    if (c1 >= am) {
      d[0] = (c1 - am) / J;
      d[1] = std::max(K / c1 - c1 / J, 0.0);
      d[2] = c1 / J;
      j[0] = s * J;
      j[2] = -s * J;
    } else {
      const double c2 = -vsm / (Tr - am / J);
      d[0] = (am - c2) / J;
      d[1] = -vsm / c2;
      d[2] = c2 / J;
      j[0] = -s * J;
      j[2] = -s * J;
    }
  }
  return stop_profile(p0, v0, a0, sp, d, j, 3);
}

}  // namespace centric
