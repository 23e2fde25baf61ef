// ToRestPlanner: the to-rest profiles from a moving start (see moving_profile.hpp).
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

#include "axis_brake.hpp"
#include "bracketed_roots.hpp"
#include "centric/error.hpp"
#include "jerk_kinematics.hpp"
#include "moving_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <utility>

namespace centric {

namespace {

using namespace profile_detail;

// What the constructor's steps read: the limits, the state (vb, ab) after the brake, the distance
// h left, vs (clamped to the velocity limit) and the tolerance on distances.
struct Start {
  Kin k;
  double vb, ab, h, vs, ftol;
};

// The roots of S(vp) = h with their times, and S, t at -V, 0 and V (S' at 0 from either side).
struct Roots {
  std::array<double, 8> roots{};
  std::array<double, 8> root_times{};
  int nroots = 0;
  double S_minus = 0.0, t_minus = 0.0, S_plus = 0.0, t_plus = 0.0, S_zero = 0.0, t_zero = 0.0;
  double dS_zero_minus = 0.0, dS_zero_plus = 0.0;

  // A root within 1e-14 V of one already found is that one.
  void add(double r, double t, double V) {
    for (int i = 0; i < nroots; ++i)
      if (std::abs(roots[static_cast<std::size_t>(i)] - r) <= 1e-14 * V) return;
    if (nroots < 8) {
      roots[static_cast<std::size_t>(nroots)] = r;
      root_times[static_cast<std::size_t>(nroots)] = t;
      ++nroots;
    }
  }
};

// A piece [lo, hi] of [-V, V] between -V, vs, 0 and V: the directions of the two changes are
// fixed on it.
struct Piece {
  Start st;  // a copy: the roots written meanwhile cannot alias it
  double lo, hi, sA, sB;
  Eval at(double vp) const { return evaluate(st.vb, st.ab, vp, sA, sB, st.k); }
};

// The monotone parts of a piece: part q runs from x[q] to x[q + 1] (S, t there in e).
struct Parts {
  double x[3];
  Eval e[3];
  int n;
};

// Monotone parts: split at the extremum of S if S' changes sign.
Parts monotone_parts(const Piece& p, const Eval& elo, const Eval& ehi) {
  const double lo = p.lo, hi = p.hi, h = p.st.h;
  Parts parts{{lo, hi, hi}, {elo, ehi, ehi}, 1};
  if ((elo.dS > 0.0 && ehi.dS < 0.0) || (elo.dS < 0.0 && ehi.dS > 0.0)) {
    // Between the end values there is one root, bracketed by the ends; beyond both (on the
    // side of the extremum) there are none or two, separated by the extremum.
    const bool is_max = elo.dS > 0.0;
    if ((is_max && h > std::max(elo.S, ehi.S)) || (!is_max && h < std::min(elo.S, ehi.S))) {
      const double m = bracketed_root([&](double x) { return p.at(x).dS; }, lo, hi, elo.dS, ehi.dS,
                                      1e-13 * (hi - lo));
      parts.x[1] = m;
      parts.e[1] = p.at(m);
      parts.x[2] = hi;
      parts.e[2] = ehi;
      parts.n = 2;
    }
  }
  return parts;
}

// Next to vs, S grows like sqrt(|vp - vs|) on one side: solve in u = sqrt(|vp - vs|) there,
// where S is smooth, so that the distance (not just vp) is exact. anchor_dir: +1 if vs is the
// piece's lower end, -1 if its upper one.
double root_in_u(const Piece& p, double anchor_dir, double pl, double pu, double fl, double fu) {
  const double vs = p.st.vs, h = p.st.h;
  const auto to_u = [&](double vp) { return std::sqrt(std::abs(vp - vs)); };
  const auto from_u = [&](double u) { return vs + anchor_dir * u * u; };
  double ul = to_u(pl), uu = to_u(pu), gl = fl, gu = fu;
  if (ul > uu) {
    std::swap(ul, uu);
    std::swap(gl, gu);
  }
  const double u = bracketed_newton(
      [&](double x) {
        const Eval e = p.at(from_u(x));
        return std::pair<double, double>(e.S - h, e.dS * 2.0 * anchor_dir * x);
      },
      ul, uu, gl, gu, ul - gl * (uu - ul) / (gu - gl), p.st.ftol);
  return from_u(u);
}

// The root of S = h on the monotone part [pl, pu] of a piece, if S - h vanishes at an end or
// changes sign in between.
void root_on_part(const Piece& p, double anchor_dir, double pl, double pu, const Eval& el, const Eval& eu,
                  Roots& roots) {
  const double h = p.st.h, ftol = p.st.ftol, V = p.st.k.V;
  const double fl = el.S - h, fu = eu.S - h;
  if (std::abs(fl) <= ftol) {
    roots.add(pl, el.t, V);
    return;
  }
  if (std::abs(fu) <= ftol) {
    roots.add(pu, eu.t, V);
    return;
  }
  if ((fl > 0.0) == (fu > 0.0)) return;
  double r;
  if (anchor_dir != 0.0) {
    r = root_in_u(p, anchor_dir, pl, pu, fl, fu);
  } else {
    r = bracketed_newton(
        [&](double x) {
          const Eval e = p.at(x);
          return std::pair<double, double>(e.S - h, e.dS);
        },
        pl, pu, fl, fu, pl - fl * (pu - pl) / (fu - fl), ftol);
  }
  roots.add(r, p.at(r).t, V);
}

// One piece [lo, hi]: S, t at the cut points -V, 0, V among its ends, and its roots of S = h.
void scan_piece(const Start& st, double lo, double hi, Roots& roots) {
  const double mid = 0.5 * (lo + hi);
  const Piece p{st, lo, hi, mid >= st.vs ? 1.0 : -1.0, mid >= 0.0 ? 1.0 : -1.0};
  const Eval elo = p.at(lo), ehi = p.at(hi);
  if (lo == -st.k.V) {
    roots.S_minus = elo.S;
    roots.t_minus = elo.t;
  }
  if (hi == st.k.V) {
    roots.S_plus = ehi.S;
    roots.t_plus = ehi.t;
  }
  if (hi == 0.0 || lo == 0.0) {
    const Eval& e0 = hi == 0.0 ? ehi : elo;
    roots.S_zero = e0.S;
    roots.t_zero = e0.t;
    (hi == 0.0 ? roots.dS_zero_minus : roots.dS_zero_plus) = e0.dS;
  }
  const Parts parts = monotone_parts(p, elo, ehi);
  const double anchor_dir = lo == st.vs ? 1.0 : (hi == st.vs ? -1.0 : 0.0);
  for (int q = 0; q < parts.n; ++q)
    root_on_part(p, anchor_dir, parts.x[q], parts.x[q + 1], parts.e[q], parts.e[q + 1], roots);
}

// 1. Roots of S(vp) = h, piece by piece: [-V, min(vs, 0)], [min, max], [max(vs, 0), V].
Roots distance_roots(const Start& st) {
  const double cuts[4] = {-st.k.V, std::min(st.vs, 0.0), std::max(st.vs, 0.0), st.k.V};
  Roots roots;
  for (int piece = 0; piece < 3; ++piece) {
    const double lo = cuts[piece], hi = cuts[piece + 1];
    if (hi > lo) scan_piece(st, lo, hi, roots);
  }
  return roots;
}

// 2. vp = 0 as a root: the start stops exactly on the target (then it can only wait). Takes the
// roots at zero out of `roots`; true if vp = 0 is one.
bool drop_root_at_zero(Roots& roots, const Start& st) {
  bool root_at_zero = std::abs(st.h - roots.S_zero) <= st.ftol;
  int keep = 0;
  for (int i = 0; i < roots.nroots; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (std::abs(roots.roots[u]) <= 1e-12 * st.k.V) {
      root_at_zero = true;
      continue;
    }
    roots.roots[static_cast<std::size_t>(keep)] = roots.roots[u];
    roots.root_times[static_cast<std::size_t>(keep)] = roots.root_times[u];
    ++keep;
  }
  roots.nroots = keep;
  return root_at_zero;
}

struct Cut {
  double vp, S, t;
  bool root;
};

struct Cuts {
  std::array<Cut, 12> cut{};
  int n = 0;
};

// 3. Cut points -V, roots, 0, V, sorted.
Cuts cut_points(const Roots& roots, bool root_at_zero, const Start& st) {
  const double h = st.h, ftol = st.ftol, V = st.k.V;
  Cuts c;
  c.cut[static_cast<std::size_t>(c.n++)] = {-V, roots.S_minus, roots.t_minus, std::abs(h - roots.S_minus) <= ftol};
  c.cut[static_cast<std::size_t>(c.n++)] = {0.0, roots.S_zero, roots.t_zero, root_at_zero};
  c.cut[static_cast<std::size_t>(c.n++)] = {V, roots.S_plus, roots.t_plus, std::abs(h - roots.S_plus) <= ftol};
  for (int i = 0; i < roots.nroots; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (std::abs(std::abs(roots.roots[u]) - V) <= 1e-14 * V) continue;  // already an end
    c.cut[static_cast<std::size_t>(c.n++)] = {roots.roots[u], h, roots.root_times[u], true};
  }
  for (int i = 1; i < c.n; ++i)  // insertion sort: a handful of points
    for (int m = i; m > 0 && c.cut[static_cast<std::size_t>(m)].vp < c.cut[static_cast<std::size_t>(m - 1)].vp; --m)
      std::swap(c.cut[static_cast<std::size_t>(m)], c.cut[static_cast<std::size_t>(m - 1)]);
  return c;
}

// The duration at the cut point c of an interval; inward_sign: the side of c the interval is on.
double end_duration(const Cut& c, double inward_sign, const Roots& roots, bool root_at_zero, double h) {
  if (c.vp == 0.0) {
    if (!root_at_zero) return kInf;
    // Limit of T(vp) as vp -> 0 when h == S(0): tc -> -S'(0).
    const double dS = inward_sign > 0.0 ? roots.dS_zero_plus : roots.dS_zero_minus;
    return c.t + std::max(-dS, 0.0);
  }
  if (c.root) return c.t;
  return c.t + std::max((h - c.S) / c.vp, 0.0);
}

// A feasible interval of peak velocities between two cut points and the durations at its ends.
struct Span {
  double vp_lo, vp_hi, T_lo, T_hi;
};

struct Spans {
  std::array<Span, 12> span{};
  int n = 0;
};

// 3a. The feasible intervals between the cut points (cruise >= 0 inside), in order of vp.
Spans cruise_spans(const Cuts& cuts, const Roots& roots, bool root_at_zero, const Start& st) {
  const double h = st.h, vs = st.vs;
  Spans spans;
  for (int i = 0; i + 1 < cuts.n; ++i) {
    const Cut& a = cuts.cut[static_cast<std::size_t>(i)];
    const Cut& c = cuts.cut[static_cast<std::size_t>(i + 1)];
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
      sign_hs = h - evaluate(st.vb, st.ab, mid, sA, mid >= 0.0 ? 1.0 : -1.0, st.k).S;
    }
    if (!((sign_hs > 0.0) == (mid > 0.0)) && sign_hs != 0.0) continue;
    spans.span[static_cast<std::size_t>(spans.n++)] = {a.vp, c.vp, end_duration(a, 1.0, roots, root_at_zero, h),
                                                      end_duration(c, -1.0, roots, root_at_zero, h)};
  }
  return spans;
}

// The partial-coast member: its coast time tau and its duration T (after the brake).
struct Coast {
  double tau, T;
};

// 3b. Partial coast: decelerating (ab opposite to vs), ramp the acceleration toward zero for
// tau in [0, |ab|/J], then stop as fast as possible. tau = 0 is the plain stop (distance
// S(0)), tau = |ab|/J the member with vp = vs; in between the distance grows with tau.
std::optional<Coast> partial_coast(const Start& st) {
  const double vb = st.vb, ab = st.ab, h = st.h, vs = st.vs;
  const Kin& k = st.k;
  if (!(vs != 0.0 && ab * vs < 0.0)) return std::nullopt;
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
  if (!((f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0))) return std::nullopt;
  const double tau = bracketed_root([&](double x) { return coast_dist(x, nullptr); }, 0.0, tau_max, f0, f1,
                                    4.0 * std::numeric_limits<double>::epsilon() * tau_max);
  double T = 0.0;
  coast_dist(tau, &T);
  return Coast{tau, T};
}

struct Range {
  double lo, hi;
};

// 4. The union of the components' duration ranges (sorted here by their start): its start and
// its gaps, after the brake.
FeasibleDurations union_of_ranges(std::span<Range> ranges, double brake_time) {
  const int n = static_cast<int>(ranges.size());
  for (int i = 1; i < n; ++i)
    for (int m = i; m > 0 && ranges[static_cast<std::size_t>(m)].lo < ranges[static_cast<std::size_t>(m - 1)].lo; --m)
      std::swap(ranges[static_cast<std::size_t>(m)], ranges[static_cast<std::size_t>(m - 1)]);
  if (n == 0) throw InternalError("ToRestPlanner: no feasible peak velocity");
  FeasibleDurations durations{};
  durations.minimum = brake_time + ranges[0].lo;
  double covered = ranges[0].hi;
  for (int i = 1; i < n; ++i) {
    const Range& r = ranges[static_cast<std::size_t>(i)];
    if (r.lo > covered * (1.0 + kRelTol) && durations.blocked_count < FeasibleDurations::kMaxBlocked) {
      durations.blocked[static_cast<std::size_t>(durations.blocked_count++)] = {brake_time + covered,
                                                                                brake_time + r.lo};
    }
    covered = std::max(covered, r.hi);
  }
  return durations;
}

}  // namespace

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
  const Start st{k, vb, ab, h, vs, 1e-15 * std::max(1.0, std::abs(h))};

  Roots roots = distance_roots(st);
  S_zero_ = roots.S_zero;
  t_zero_ = roots.t_zero;
  const bool root_at_zero = drop_root_at_zero(roots, st);
  const Spans spans = cruise_spans(cut_points(roots, root_at_zero, st), roots, root_at_zero, st);

  // The components: the cruise intervals, the partial-coast member, the wait at the target.
  component_count_ = 0;
  for (int i = 0; i < spans.n; ++i) {
    if (component_count_ >= kMaxComponents) break;
    const Span& s = spans.span[static_cast<std::size_t>(i)];
    Component& comp = components_[static_cast<std::size_t>(component_count_++)];
    comp.vp_lo = s.vp_lo;
    comp.vp_hi = s.vp_hi;
    comp.T_lo = s.T_lo;
    comp.T_hi = s.T_hi;
  }
  if (const std::optional<Coast> coast = partial_coast(st); coast && component_count_ < kMaxComponents) {
    Component& comp = components_[static_cast<std::size_t>(component_count_++)];
    comp.coast = coast->tau;
    comp.T_lo = comp.T_hi = coast->T;
  }
  if (root_at_zero && component_count_ < kMaxComponents) {
    Component& comp = components_[static_cast<std::size_t>(component_count_++)];
    comp.hold = true;
    comp.T_lo = roots.t_zero;
    comp.T_hi = kInf;
  }

  std::array<Range, kMaxComponents> ranges{};
  for (int i = 0; i < component_count_; ++i) {
    const Component& c = components_[static_cast<std::size_t>(i)];
    ranges[static_cast<std::size_t>(i)] = {std::min(c.T_lo, c.T_hi), std::max(c.T_lo, c.T_hi)};
  }
  durations_ = union_of_ranges(std::span<Range>(ranges.data(), static_cast<std::size_t>(component_count_)),
                               brake_time_);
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

}  // namespace centric
