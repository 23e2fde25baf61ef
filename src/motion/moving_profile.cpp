// To-rest and stop profiles from a moving start (see moving_profile.hpp).
//
// Method. After the brake the start (vb, ab) is inside the limits and h is the distance left.
// Every to-rest profile is fixed by its peak velocity vp: S(vp) is the distance of the two
// velocity changes (start -> vp, vp -> rest), t(vp) their time, and the cruise lasts
// tc = (h - S(vp)) / vp, so vp is feasible iff that is >= 0 and the duration is
// T(vp) = t(vp) + tc. S and t are closed-form with closed-form derivatives. Split at vs (the
// velocity reached by turning the acceleration straight to zero, where the first change flips
// direction) and at 0, S has at most one extremum per piece; so the roots of S = h (profiles
// without cruise) are found by bracketed Newton on monotone parts. Roots, 0 and +-v_max cut
// [-v_max, v_max] into intervals of constant feasibility; on each feasible one T is monotone, so
// its durations run between its ends. The minimum is the smallest end, the blocked intervals
// are the gaps between the ranges, and a profile of duration T solves T(vp) = T on a component
// whose range holds T. A decelerating start adds the partial-coast members (one duration each):
// ramp the acceleration toward zero for tau, then stop; its distance runs from the plain stop's,
// S(0), to S(vs), so tau is a bracketed root. (The monotonicity and the one-extremum property
// were checked numerically over wide ranges of states and limits; moving_profile_test.cpp checks
// the minimum against a brute-force scan of the family and a lattice search over all jerk
// sequences.)
#include "centric/motion/moving_profile.hpp"

#include "centric/error.hpp"
#include "limit_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

namespace centric {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRelTol = 1e-12;  // limits and durations this close count as met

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

// Illinois false position on a bracket with f(lo), f(hi) of opposite signs (bisection while an
// end value is infinite).
template <class F>
double bracketed_root(F&& f, double lo, double hi, double flo, double fhi, double xtol) {
  int side = 0;
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100 && hi - lo > xtol; ++it) {
    x = (std::isfinite(flo) && std::isfinite(fhi)) ? (lo * fhi - hi * flo) / (fhi - flo) : 0.5 * (lo + hi);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (fx == 0.0) return x;
    if ((fx > 0.0) == (fhi > 0.0)) {
      hi = x;
      fhi = fx;
      if (side == -1) flo /= 2.0;
      side = -1;
    } else {
      lo = x;
      flo = fx;
      if (side == +1) fhi /= 2.0;
      side = +1;
    }
  }
  return x;
}

// Newton on g with the bracket [lo, hi] (g(lo), g(hi) of opposite signs), bisection when a step
// leaves it. gd(x) returns {g, g'}.
template <class G>
double bracketed_newton(G&& gd, double lo, double hi, double glo, double ghi, double x, double gtol) {
  const bool rising = ghi > glo;
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const auto [g, dg] = gd(x);
    if (std::abs(g) <= gtol) return x;
    if ((g > 0.0) == rising) hi = x; else lo = x;
    double xn = x - g / dg;
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(lo), std::abs(hi))) return xn;
    x = xn;
  }
  return x;
}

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

[[noreturn]] void fail_duration(const char* who, const char* what, double T, double bound, double bound2 = kInf) {
  char buf[256];
  if (std::isfinite(bound2)) {
    std::snprintf(buf, sizeof buf, "%s: T = %.17g s %s (%.17g, %.17g) s", who, T, what, bound, bound2);
  } else {
    std::snprintf(buf, sizeof buf, "%s: T = %.17g s %s %.17g s", who, T, what, bound);
  }
  throw InvalidArgument(buf);
}

// Brings (v, a) into the limits (see the header): at most two phases, appended to d/j.
struct Brake {
  int n = 0;
  double d[2] = {0.0, 0.0};
  double j[2] = {0.0, 0.0};
  double time() const { return d[0] + d[1]; }
};

Brake brake_into_limits(double v, double a, const Kin& k) {
  Brake b;
  const double tol = 1.0 + kRelTol;
  const double vs = v + a * std::abs(a) / (2.0 * k.J);
  double s = 0.0;
  bool velocity = true;
  if (vs > k.V * tol) s = 1.0;
  else if (vs < -k.V * tol) s = -1.0;
  else if (v > k.V * tol) s = 1.0;
  else if (v < -k.V * tol) s = -1.0;
  else if (std::abs(a) > k.A * tol) {
    s = a > 0.0 ? 1.0 : -1.0;
    velocity = false;
  } else {
    return b;
  }
  const double vm = s * v, am = s * a;
  if (!velocity) {  // only the acceleration is too high: jerk it down to the limit
    b.n = 1;
    b.d[0] = (am - k.A) / k.J;
    b.j[0] = -s * k.J;
    return b;
  }
  // The velocity is (or will be) above v_max: decelerate at c, no harder than what still lets
  // the jerk bring a back to zero without undershooting -v_max, until v = v_max.
  const double c = std::min(k.A, 2.0 * std::sqrt(k.J * k.V));
  const double jm = am > -c ? -k.J : k.J;
  const double t1 = std::abs(am + c) / k.J;
  // Jerking the deceleration up toward c (from above the limit: jm > 0) always runs to c; jerking
  // it down ends early if v comes down through v_max on the way.
  if (jm < 0.0) {
    const double disc = am * am + 2.0 * k.J * (vm - k.V);
    const double cross = disc >= 0.0 ? (am + std::sqrt(disc)) / k.J : kInf;
    if (cross <= t1) {
      b.n = 1;
      b.d[0] = std::max(cross, 0.0);
      b.j[0] = s * jm;
      return b;
    }
  }
  const double v1 = vm + t1 * (am + t1 * jm / 2.0);
  b.n = 2;
  b.d[0] = t1;
  b.j[0] = s * jm;
  b.d[1] = std::max((v1 - k.V) / c, 0.0);
  b.j[1] = 0.0;
  return b;
}

// The state after the brake.
void after_brake(const Brake& b, double& p, double& v, double& a) {
  for (int i = 0; i < b.n; ++i) advance(p, v, a, b.d[i], b.j[i]);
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

}  // namespace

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
// ToRestPlanner

ToRestPlanner::ToRestPlanner(double p0, double v0, double a0, double p1, const JointLimits& l)
    : limits_(l), p0_(p0), v0_(v0), a0_(a0) {
  const Kin k = checked_kin("ToRestPlanner", p0, v0, a0, l);
  check_value("ToRestPlanner", "the target position", p1);
  const Brake b = brake_into_limits(v0, a0, k);
  brake_phases_ = b.n;
  brake_durations_ = {b.d[0], b.d[1]};
  brake_jerks_ = {b.j[0], b.j[1]};
  brake_time_ = b.time();
  double pb = p0, vb = v0, ab = a0;
  after_brake(b, pb, vb, ab);
  vb_ = vb;
  ab_ = ab;
  h_ = p1 - pb;
  const double h = h_;
  const double vs = std::clamp(vb + ab * std::abs(ab) / (2.0 * k.J), -k.V, k.V);
  const double ftol = 1e-15 * std::max(1.0, std::abs(h));

  // 1. Roots of S(vp) = h, piece by piece: [-V, min(vs, 0)], [min, max], [max(vs, 0), V].
  double cuts[4] = {-k.V, std::min(vs, 0.0), std::max(vs, 0.0), k.V};
  std::array<double, 8> roots{};
  std::array<double, 8> root_times{};
  int nroots = 0;
  double S_minus = 0.0, t_minus = 0.0, S_plus = 0.0, t_plus = 0.0, S_zero = 0.0, t_zero = 0.0;
  double dS_zero_minus = 0.0, dS_zero_plus = 0.0;
  const auto add_root = [&](double r, double t) {
    for (int i = 0; i < nroots; ++i)
      if (std::abs(roots[static_cast<std::size_t>(i)] - r) <= 1e-14 * k.V) return;
    if (nroots < 8) {
      roots[static_cast<std::size_t>(nroots)] = r;
      root_times[static_cast<std::size_t>(nroots)] = t;
      ++nroots;
    }
  };
  for (int piece = 0; piece < 3; ++piece) {
    const double lo = cuts[piece], hi = cuts[piece + 1];
    if (!(hi > lo)) continue;
    const double mid = 0.5 * (lo + hi);
    const double sA = mid >= vs ? 1.0 : -1.0;
    const double sB = mid >= 0.0 ? 1.0 : -1.0;
    const auto at = [&](double vp) { return evaluate(vb, ab, vp, sA, sB, k); };
    const Eval elo = at(lo), ehi = at(hi);
    if (lo == -k.V) {
      S_minus = elo.S;
      t_minus = elo.t;
    }
    if (hi == k.V) {
      S_plus = ehi.S;
      t_plus = ehi.t;
    }
    if (hi == 0.0 || lo == 0.0) {
      const Eval& e0 = hi == 0.0 ? ehi : elo;
      S_zero = e0.S;
      t_zero = e0.t;
      (hi == 0.0 ? dS_zero_minus : dS_zero_plus) = e0.dS;
    }
    // Monotone parts: split at the extremum of S if S' changes sign.
    double parts[3] = {lo, hi, hi};
    Eval pe[3] = {elo, ehi, ehi};
    int nparts = 1;
    if ((elo.dS > 0.0 && ehi.dS < 0.0) || (elo.dS < 0.0 && ehi.dS > 0.0)) {
      // Between the end values there is one root, bracketed by the ends; beyond both (on the
      // side of the extremum) there are none or two, separated by the extremum.
      const bool is_max = elo.dS > 0.0;
      if ((is_max && h > std::max(elo.S, ehi.S)) || (!is_max && h < std::min(elo.S, ehi.S))) {
        const double m = bracketed_root([&](double x) { return at(x).dS; }, lo, hi, elo.dS, ehi.dS,
                                        1e-13 * (hi - lo));
        parts[1] = m;
        pe[1] = at(m);
        parts[2] = hi;
        pe[2] = ehi;
        nparts = 2;
      }
    }
    // Next to vs, S grows like sqrt(|vp - vs|) on one side: solve in u = sqrt(|vp - vs|) there,
    // where S is smooth, so that the distance (not just vp) is exact.
    const double anchor_dir = lo == vs ? 1.0 : (hi == vs ? -1.0 : 0.0);
    const auto to_u = [&](double vp) { return std::sqrt(std::abs(vp - vs)); };
    const auto from_u = [&](double u) { return vs + anchor_dir * u * u; };
    for (int q = 0; q < nparts; ++q) {
      const double pl = parts[q], pu = parts[q + 1];
      const double fl = pe[q].S - h, fu = pe[q + 1].S - h;
      if (std::abs(fl) <= ftol) {
        add_root(pl, pe[q].t);
        continue;
      }
      if (std::abs(fu) <= ftol) {
        add_root(pu, pe[q + 1].t);
        continue;
      }
      if ((fl > 0.0) == (fu > 0.0)) continue;
      double r;
      if (anchor_dir != 0.0) {
        double ul = to_u(pl), uu = to_u(pu), gl = fl, gu = fu;
        if (ul > uu) {
          std::swap(ul, uu);
          std::swap(gl, gu);
        }
        const double u = bracketed_newton(
            [&](double x) {
              const Eval e = at(from_u(x));
              return std::pair<double, double>(e.S - h, e.dS * 2.0 * anchor_dir * x);
            },
            ul, uu, gl, gu, ul - gl * (uu - ul) / (gu - gl), ftol);
        r = from_u(u);
      } else {
        r = bracketed_newton(
            [&](double x) {
              const Eval e = at(x);
              return std::pair<double, double>(e.S - h, e.dS);
            },
            pl, pu, fl, fu, pl - fl * (pu - pl) / (fu - fl), ftol);
      }
      add_root(r, at(r).t);
    }
  }

  S_zero_ = S_zero;
  t_zero_ = t_zero;
  // 2. vp = 0 as a root: the start stops exactly on the target (then it can only wait).
  bool root_at_zero = std::abs(h - S_zero) <= ftol;
  {
    int keep = 0;
    for (int i = 0; i < nroots; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (std::abs(roots[u]) <= 1e-12 * k.V) {
        root_at_zero = true;
        continue;
      }
      roots[static_cast<std::size_t>(keep)] = roots[u];
      root_times[static_cast<std::size_t>(keep)] = root_times[u];
      ++keep;
    }
    nroots = keep;
  }

  // 3. Cut points -V, roots, 0, V (sorted) and the feasible intervals between them.
  struct Cut {
    double vp, S, t;
    bool root;
  };
  std::array<Cut, 12> cut{};
  int ncut = 0;
  cut[static_cast<std::size_t>(ncut++)] = {-k.V, S_minus, t_minus, std::abs(h - S_minus) <= ftol};
  cut[static_cast<std::size_t>(ncut++)] = {0.0, S_zero, t_zero, root_at_zero};
  cut[static_cast<std::size_t>(ncut++)] = {k.V, S_plus, t_plus, std::abs(h - S_plus) <= ftol};
  for (int i = 0; i < nroots; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (std::abs(std::abs(roots[u]) - k.V) <= 1e-14 * k.V) continue;  // already an end
    cut[static_cast<std::size_t>(ncut++)] = {roots[u], h, root_times[u], true};
  }
  for (int i = 1; i < ncut; ++i)  // insertion sort: a handful of points
    for (int m = i; m > 0 && cut[static_cast<std::size_t>(m)].vp < cut[static_cast<std::size_t>(m - 1)].vp; --m)
      std::swap(cut[static_cast<std::size_t>(m)], cut[static_cast<std::size_t>(m - 1)]);

  const auto end_duration = [&](const Cut& c, double inward_sign) {
    if (c.vp == 0.0) {
      if (!root_at_zero) return kInf;
      // Limit of T(vp) as vp -> 0 when h == S(0): tc -> -S'(0).
      const double dS = inward_sign > 0.0 ? dS_zero_plus : dS_zero_minus;
      return c.t + std::max(-dS, 0.0);
    }
    if (c.root) return c.t;
    return c.t + std::max((h - c.S) / c.vp, 0.0);
  };
  component_count_ = 0;
  for (int i = 0; i + 1 < ncut; ++i) {
    const Cut& a = cut[static_cast<std::size_t>(i)];
    const Cut& c = cut[static_cast<std::size_t>(i + 1)];
    if (!(c.vp > a.vp)) continue;
    // Sign of the cruise (h - S) / vp inside: from an end that is not a root, else the middle.
    double sign_hs;
    const double mid = 0.5 * (a.vp + c.vp);
    if (!a.root) {
      sign_hs = h - a.S;
    } else if (!c.root) {
      sign_hs = h - c.S;
    } else {
      const double sA = mid >= vs ? 1.0 : -1.0;
      sign_hs = h - evaluate(vb, ab, mid, sA, mid >= 0.0 ? 1.0 : -1.0, k).S;
    }
    if (!((sign_hs > 0.0) == (mid > 0.0)) && sign_hs != 0.0) continue;
    if (component_count_ >= kMaxComponents) break;
    Component& comp = components_[static_cast<std::size_t>(component_count_++)];
    comp.vp_lo = a.vp;
    comp.vp_hi = c.vp;
    comp.T_lo = end_duration(a, 1.0);
    comp.T_hi = end_duration(c, -1.0);
  }
  // 3b. Partial coast: decelerating (ab opposite to vs), ramp the acceleration toward zero for
  // tau in [0, |ab|/J], then stop as fast as possible. tau = 0 is the plain stop (distance
  // S(0)), tau = |ab|/J the member with vp = vs; in between the distance grows with tau.
  if (vs != 0.0 && ab * vs < 0.0) {
    const double sg = vs > 0.0 ? 1.0 : -1.0;
    const double tau_max = std::abs(ab) / k.J;
    const auto coast_dist = [&](double tau, double* time) {
      double d = 0.0, v = vb, a = ab;
      advance(d, v, a, tau, sg * k.J);
      const double vs3 = v + a * std::abs(a) / (2.0 * k.J);
      const Change c = change_to(v, a, 0.0, 0.0 >= vs3 ? 1.0 : -1.0, k);
      if (time != nullptr) *time = tau + c.time;
      return d + c.dist - h;
    };
    const double f0 = coast_dist(0.0, nullptr), f1 = coast_dist(tau_max, nullptr);
    if ((f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0)) {
      const double tau = bracketed_root([&](double x) { return coast_dist(x, nullptr); }, 0.0, tau_max, f0, f1,
                                        4.0 * std::numeric_limits<double>::epsilon() * tau_max);
      double T = 0.0;
      coast_dist(tau, &T);
      if (component_count_ < kMaxComponents) {
        Component& comp = components_[static_cast<std::size_t>(component_count_++)];
        comp.coast = tau;
        comp.T_lo = comp.T_hi = T;
      }
    }
  }
  if (root_at_zero && component_count_ < kMaxComponents) {
    Component& comp = components_[static_cast<std::size_t>(component_count_++)];
    comp.hold = true;
    comp.T_lo = t_zero;
    comp.T_hi = kInf;
  }

  // 4. The union of the components' duration ranges: its start and its gaps.
  struct Range {
    double lo, hi;
  };
  std::array<Range, kMaxComponents> ranges{};
  for (int i = 0; i < component_count_; ++i) {
    const Component& c = components_[static_cast<std::size_t>(i)];
    ranges[static_cast<std::size_t>(i)] = {std::min(c.T_lo, c.T_hi), std::max(c.T_lo, c.T_hi)};
  }
  for (int i = 1; i < component_count_; ++i)
    for (int m = i; m > 0 && ranges[static_cast<std::size_t>(m)].lo < ranges[static_cast<std::size_t>(m - 1)].lo; --m)
      std::swap(ranges[static_cast<std::size_t>(m)], ranges[static_cast<std::size_t>(m - 1)]);
  if (component_count_ == 0) throw InternalError("ToRestPlanner: no feasible peak velocity");
  durations_ = FeasibleDurations{};
  durations_.minimum = brake_time_ + ranges[0].lo;
  double covered = ranges[0].hi;
  for (int i = 1; i < component_count_; ++i) {
    const Range& r = ranges[static_cast<std::size_t>(i)];
    if (r.lo > covered * (1.0 + kRelTol) && durations_.blocked_count < FeasibleDurations::kMaxBlocked) {
      durations_.blocked[static_cast<std::size_t>(durations_.blocked_count++)] = {brake_time_ + covered,
                                                                                  brake_time_ + r.lo};
    }
    covered = std::max(covered, r.hi);
  }
}

double ToRestPlanner::solve_peak(const Component& c, double T) const {
  const Kin k{limits_.velocity, limits_.acceleration, limits_.jerk};
  const double vb = vb_, ab = ab_, h = h_;
  const double vs = vb + ab * std::abs(ab) / (2.0 * k.J);
  const auto T_of = [&](double vp, double& dT) {
    const double sA = vp >= vs ? 1.0 : -1.0;
    const Eval e = evaluate(vb, ab, vp, sA, vp >= 0.0 ? 1.0 : -1.0, k);
    const double tc = (h - e.S) / vp;
    dT = e.dt - e.dS / vp - tc / vp;
    return e.t + tc;
  };
  const double lo_T = std::min(c.T_lo, c.T_hi), hi_T = std::max(c.T_lo, c.T_hi);
  if (T <= lo_T) return c.T_lo <= c.T_hi ? c.vp_lo : c.vp_hi;
  if (T >= hi_T) return c.T_lo <= c.T_hi ? c.vp_hi : c.vp_lo;
  // Bracket [x_fast, x_slow]: T(x_fast) <= T <= T(x_slow).
  double x_fast = c.T_lo <= c.T_hi ? c.vp_lo : c.vp_hi;
  double x_slow = c.T_lo <= c.T_hi ? c.vp_hi : c.vp_lo;
  double T_fast = lo_T, T_slow = hi_T, dT = 0.0;
  if (x_slow == 0.0) {
    // T -> inf toward vp = 0, where T ~ t(0) + (h - S(0)) / vp: start from that estimate.
    const double est = (h - S_zero_) / std::max(T - t_zero_, 1e-300);
    double x = (est > 0.0) == (x_fast > 0.0) && std::abs(est) < std::abs(x_fast) ? est : 0.5 * x_fast;
    for (int it = 0; it < 200; ++it) {
      const double Tx = T_of(x, dT);
      if (Tx >= T) {
        x_slow = x;
        T_slow = Tx;
        break;
      }
      x_fast = x;
      T_fast = Tx;
      x *= 0.5;
    }
  }
  // Newton in w = 1/vp, where T is nearly linear for small |vp| (T ~ t + (h - S) w).
  double lo = 1.0 / x_slow, hi = 1.0 / x_fast;
  double glo = T_slow - T, ghi = T_fast - T;
  if (lo > hi) {
    std::swap(lo, hi);
    std::swap(glo, ghi);
  }
  if (glo == 0.0) return 1.0 / lo;
  if (ghi == 0.0) return 1.0 / hi;
  double guess = 0.5 * (lo + hi);
  if (std::isfinite(glo) && std::isfinite(ghi)) guess = lo - glo * (hi - lo) / (ghi - glo);
  const double w = bracketed_newton(
      [&](double wx) {
        double d = 0.0;
        const double vp = 1.0 / wx;
        const double g = T_of(vp, d) - T;
        return std::pair<double, double>(g, -d * vp * vp);
      },
      lo, hi, glo, ghi, guess, 1e-15 * T);
  return 1.0 / w;
}

AxisProfile ToRestPlanner::build(double vp, double T) const {
  const Kin k{limits_.velocity, limits_.acceleration, limits_.jerk};
  const double vs = vb_ + ab_ * std::abs(ab_) / (2.0 * k.J);
  const double sA = vp >= vs ? 1.0 : -1.0;
  const double sB = vp >= 0.0 ? 1.0 : -1.0;
  const Change c = change_to(vb_, ab_, vp, sA, k);
  const ToRest r = rest_from(vp, sB, k);
  const double cruise = std::max(T - brake_time_ - c.time - r.time, 0.0);
  PhaseList ph;
  for (int i = 0; i < brake_phases_; ++i)
    ph.add(brake_durations_[static_cast<std::size_t>(i)], brake_jerks_[static_cast<std::size_t>(i)]);
  ph.add(c.ramp_up, sA * k.J);
  ph.add(c.hold, 0.0);
  ph.add(c.ramp_down, -sA * k.J);
  ph.add(cruise, 0.0);
  ph.add(r.ramp, -sB * k.J);
  ph.add(r.hold, 0.0);
  ph.add(r.ramp, sB * k.J);
  return AxisProfile::from_phases(p0_, v0_, a0_, ph.d, ph.j, ph.n);
}

AxisProfile ToRestPlanner::profile(double T) const {
  static const char* who = "to_rest_with_duration";
  if (!std::isfinite(T)) fail_duration(who, "is not finite; the minimum is", T, durations_.minimum);
  const double tol = kRelTol * std::max(1.0, T);
  if (T < durations_.minimum - tol) fail_duration(who, "is below the minimum", T, durations_.minimum);
  const double Tr = std::max(T - brake_time_, 0.0);
  // The first smooth component whose range holds T (fastest first); waiting only as a last resort.
  const Component* best = nullptr;
  double best_lo = kInf;
  for (int pass = 0; pass < 2 && best == nullptr; ++pass) {
    for (int i = 0; i < component_count_; ++i) {
      const Component& c = components_[static_cast<std::size_t>(i)];
      if (c.hold != (pass == 1)) continue;
      const double lo = std::min(c.T_lo, c.T_hi), hi = std::max(c.T_lo, c.T_hi);
      if (Tr >= lo - tol && Tr <= hi + tol && lo < best_lo) {
        best = &c;
        best_lo = lo;
      }
    }
  }
  if (best == nullptr) {
    for (int i = 0; i < durations_.blocked_count; ++i) {
      const DurationInterval& b = durations_.blocked[static_cast<std::size_t>(i)];
      if (T > b.begin && T < b.end) fail_duration(who, "is inside the blocked interval", T, b.begin, b.end);
    }
    fail_duration(who, "is not reachable; the minimum is", T, durations_.minimum);
  }
  if (best->coast >= 0.0) return build_coast(best->coast);
  const double vp = best->hold ? 0.0 : solve_peak(*best, Tr);
  return build(vp, std::max(T, durations_.minimum));
}

AxisProfile ToRestPlanner::build_coast(double coast) const {
  const Kin k{limits_.velocity, limits_.acceleration, limits_.jerk};
  const double vs = vb_ + ab_ * std::abs(ab_) / (2.0 * k.J);
  const double sg = vs > 0.0 ? 1.0 : -1.0;
  double d = 0.0, v = vb_, a = ab_;
  advance(d, v, a, coast, sg * k.J);
  const double vs3 = v + a * std::abs(a) / (2.0 * k.J);
  const double s = 0.0 >= vs3 ? 1.0 : -1.0;
  const Change c = change_to(v, a, 0.0, s, k);
  PhaseList ph;
  for (int i = 0; i < brake_phases_; ++i)
    ph.add(brake_durations_[static_cast<std::size_t>(i)], brake_jerks_[static_cast<std::size_t>(i)]);
  ph.add(coast, sg * k.J);
  ph.add(c.ramp_up, s * k.J);
  ph.add(c.hold, 0.0);
  ph.add(c.ramp_down, -s * k.J);
  return AxisProfile::from_phases(p0_, v0_, a0_, ph.d, ph.j, ph.n);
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

namespace {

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
