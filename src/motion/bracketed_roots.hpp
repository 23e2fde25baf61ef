// Root finders on a bracket (both ends of opposite sign), used by the to-rest planner.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace centric::profile_detail {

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

}  // namespace centric::profile_detail
