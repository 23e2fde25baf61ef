#include "edge_check.hpp"

#include <algorithm>
#include <cmath>

namespace centric::planning_detail {

double EdgeCheck::travel(const JointVector& a, const JointVector& b) const {
  double bound = 0.0;
  for (int i = 0; i < a.size(); ++i) bound += radii_[static_cast<std::size_t>(i)] * std::abs(b[i] - a[i]);
  return bound;
}

double EdgeCheck::margin(const JointVector& q, double up_to) const {
  ++checks_;
  return world_.free_motion(robot_, q, up_to, clear_);
}

bool EdgeCheck::free(const JointVector& a, const JointVector& b) const {
  const double length = travel(a, b);
  const double m_a = margin(a, length);
  if (m_a < 0.0) return false;
  if (m_a >= length) return true;
  const double m_b = margin(b, length);
  if (m_b < 0.0) return false;
  // Pieces [s0, s1] of the edge with the bounds at their ends, middles first (a blocked edge is
  // usually found early).
  struct Piece {
    double s0, s1, m0, m1;
  };
  thread_local std::vector<Piece> open;
  open.assign(1, Piece{0.0, 1.0, m_a, m_b});
  JointVector q(a.size());
  for (std::size_t next = 0; next < open.size(); ++next) {
    const Piece p = open[next];
    const double moves = length * (p.s1 - p.s0);
    if (p.m0 + p.m1 >= moves || moves <= max_move_) continue;
    const double mid = 0.5 * (p.s0 + p.s1);
    q = a + (b - a) * mid;
    const double m = margin(q, 0.5 * moves);
    if (m < 0.0) return false;
    open.push_back({p.s0, mid, p.m0, m});
    open.push_back({mid, p.s1, m, p.m1});
  }
  return true;
}

bool EdgeCheck::free_from(const JointVector& a, const JointVector& b, double& last) const {
  const double length = travel(a, b);
  last = 0.0;
  double m = margin(a, length);
  if (m < 0.0) return false;
  JointVector q(a.size());
  double s = 0.0;
  while (length * (1.0 - s) > m) {
    // The bound clears up to s + m / length; a bound under max_move still steps max_move.
    const double next = std::min(1.0, s + std::max(m, max_move_) / length);
    q = a + (b - a) * next;
    m = margin(q, length * (1.0 - next));
    if (m < 0.0) {
      last = s;
      return false;
    }
    s = next;
  }
  last = 1.0;
  return true;
}

}  // namespace centric::planning_detail
