#include "axis_brake.hpp"

#include <algorithm>
#include <cmath>

namespace centric::profile_detail {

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

}  // namespace centric::profile_detail
