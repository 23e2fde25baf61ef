#include "edge_check.hpp"

#include <algorithm>
#include <cmath>

namespace centric::planning_detail {

double EdgeCheck::travel(const JointVector& a, const JointVector& b) const {
  double bound = 0.0;
  for (int i = 0; i < a.size(); ++i) bound += radii_[static_cast<std::size_t>(i)] * std::abs(b[i] - a[i]);
  return bound;
}

double EdgeCheck::span(const JointVector& q, const JointVector& dq, double up_to) const {
  ++checks_;
  return world_.free_span(robot_, q, dq, up_to, clear_);
}

bool EdgeCheck::free(const JointVector& a, const JointVector& b) const {
  const JointVector dq = b - a;
  const double length = travel(a, b);
  const double t_a = span(a, dq, 1.0);
  if (t_a < 0.0) return false;
  if (t_a >= 1.0) return true;
  const double t_b = span(b, dq, 1.0 - t_a);
  if (t_b < 0.0) return false;
  // Pieces [s0, s1] of the edge with the spans at their ends, middles first (a blocked edge is
  // usually found early).
  struct Piece {
    double s0, s1, t0, t1;
  };
  thread_local std::vector<Piece> open;
  open.assign(1, Piece{0.0, 1.0, t_a, t_b});
  JointVector q(a.size());
  for (std::size_t next = 0; next < open.size(); ++next) {
    const Piece p = open[next];
    if (p.t0 + p.t1 >= p.s1 - p.s0 || length * (p.s1 - p.s0) <= max_move_) continue;
    const double mid = 0.5 * (p.s0 + p.s1);
    q = a + dq * mid;
    const double t = span(q, dq, 0.5 * (p.s1 - p.s0));
    if (t < 0.0) return false;
    open.push_back({p.s0, mid, p.t0, t});
    open.push_back({mid, p.s1, t, p.t1});
  }
  return true;
}

bool EdgeCheck::free_from(const JointVector& a, const JointVector& b, double& last) const {
  const JointVector dq = b - a;
  const double length = travel(a, b);
  const double least = length > 0.0 ? max_move_ / length : 1.0;  // max_move as a fraction of the edge
  last = 0.0;
  double t = span(a, dq, 1.0);
  if (t < 0.0) return false;
  JointVector q(a.size());
  double s = 0.0;
  while (1.0 - s > t) {
    // The span clears up to s + t; one under max_move still steps max_move.
    const double next = std::min(1.0, s + std::max(t, least));
    q = a + dq * next;
    t = span(q, dq, 1.0 - next);
    if (t < 0.0) {
      last = s;
      return false;
    }
    s = next;
  }
  last = 1.0;
  return true;
}

}  // namespace centric::planning_detail
