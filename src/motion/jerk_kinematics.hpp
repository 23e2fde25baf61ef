// The jerk-limited kinematics the to-rest and stop profiles are made of (moving_profile.hpp):
// advancing a state under constant jerk, the time-optimal velocity changes to a peak velocity and
// from it to rest, with their derivatives, and the phase list a profile is built from.
#pragma once

#include "centric/motion/axis_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace centric::profile_detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kRelTol = 1e-12;  // limits and durations this close count as met

struct Kin {
  double V, A, J;
};

inline void advance(double& d, double& v, double& a, double t, double j) {
  d += t * (v + t * (a / 2.0 + t * j / 6.0));
  v += t * (a + t * j / 2.0);
  a += t * j;
}

// The time-optimal change from (v0, a0) to (vt, 0) in direction s: jerk s*J to the peak
// acceleration s*x, hold it (only at the limit), jerk -s*J to zero. s = +1 when vt is above the
// velocity reached by turning a0 straight to zero. Derivatives are with respect to vt.
struct Change {
  double ramp_up = 0.0, hold = 0.0, ramp_down = 0.0;
  double time = 0.0, dist = 0.0, dtime = 0.0, ddist = 0.0;
};

inline Change change_to(double v0, double a0, double vt, double s, const Kin& k) {
  Change c;
  const double v0m = s * v0, a0m = s * a0, vtm = s * vt;
  double x = std::sqrt(std::max(k.J * (vtm - v0m) + 0.5 * a0m * a0m, 0.0));
  if (x > k.A) {
    x = k.A;
    c.hold = std::max((vtm - v0m) / k.A - (2.0 * k.A * k.A - a0m * a0m) / (2.0 * k.J * k.A), 0.0);
  }
  c.ramp_up = std::max((x - a0m) / k.J, 0.0);
  c.ramp_down = x / k.J;
  c.time = c.ramp_up + c.hold + c.ramp_down;
  double d = 0.0, v = v0m, a = a0m;
  advance(d, v, a, c.ramp_up, k.J);
  advance(d, v, a, c.hold, 0.0);
  advance(d, v, a, c.ramp_down, -k.J);
  c.dist = s * d;
  if (x > 0.0) {
    c.dtime = s / x;
    c.ddist = (vtm + x * x / (2.0 * k.J)) / x;
  } else {
    c.dtime = s * kInf;
    c.ddist = vtm > 0.0 ? kInf : (vtm < 0.0 ? -kInf : 0.0);
  }
  return c;
}

// The time-optimal change from (vp, 0) to rest, s = the sign of vp: jerk -s*J, hold, +s*J.
// Symmetric, so it covers vp * time / 2. Derivatives are with respect to vp.
struct ToRest {
  double ramp = 0.0, hold = 0.0;
  double time = 0.0, dist = 0.0, dtime = 0.0, ddist = 0.0;
};

inline ToRest rest_from(double vp, double s, const Kin& k) {
  ToRest r;
  const double w = std::max(s * vp, 0.0);
  double y = std::sqrt(k.J * w);
  if (y > k.A) {
    y = k.A;
    r.hold = std::max(w / k.A - k.A / k.J, 0.0);
  }
  r.ramp = y / k.J;
  r.time = 2.0 * r.ramp + r.hold;
  r.dist = vp * r.time / 2.0;
  r.dtime = y > 0.0 ? s / y : s * kInf;
  r.ddist = r.time / 2.0 + (y > 0.0 ? w / (2.0 * y) : 0.0);
  return r;
}

// S, S', t, t' at vp with the directions of the two changes given.
struct Eval {
  double S, dS, t, dt;
};

inline Eval evaluate(double vb, double ab, double vp, double sA, double sB, const Kin& k) {
  const Change c = change_to(vb, ab, vp, sA, k);
  const ToRest r = rest_from(vp, sB, k);
  return {c.dist + r.dist, c.ddist + r.ddist, c.time + r.time, c.dtime + r.dtime};
}

// Appends a phase, merging it into the previous one when the jerk is the same.
struct PhaseList {
  int n = 0;
  double d[AxisProfile::kMaxPhases];
  double j[AxisProfile::kMaxPhases];
  void add(double duration, double jerk) {
    if (!(duration > 0.0)) return;
    if (n > 0 && j[n - 1] == jerk) {
      d[n - 1] += duration;
      return;
    }
    d[n] = duration;
    j[n] = jerk;
    ++n;
  }
};

}  // namespace centric::profile_detail
