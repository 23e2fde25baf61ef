#include "centric/planning/primitive_distance.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>
#include <limits>

namespace centric::primitive {

namespace {

// The squared distance from p to the segment a + t d, t in [0, 1].
double point_segment_sq(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& d) {
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - p).squaredNorm();
}

// The squared distance from a point in the box's frame to the box.
double point_box_sq(const Eigen::Vector3d& x, const Eigen::Vector3d& half) {
  return (x.cwiseAbs() - half).cwiseMax(0.0).squaredNorm();
}

}  // namespace

double segment_segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                       const Eigen::Vector3d& q1) {
  // |r + s d1 - t d2|^2 over the unit square is convex: its minimum is the stationary point if
  // that lies inside, else on an edge of the square, where it is a point-segment distance.
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r);
  const double det = a * e - b * b;
  if (det > 1e-12 * a * e && det > 0.0) {
    const double s = (b * f - c * e) / det, t = (a * f - b * c) / det;
    if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0) return (r + s * d1 - t * d2).norm();
  }
  const double best = std::min({point_segment_sq(p0, q0, d2), point_segment_sq(p1, q0, d2),
                                point_segment_sq(q0, p0, d1), point_segment_sq(q1, p0, d1)});
  return std::sqrt(best);
}

double segment_box(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Matrix3d& R,
                   const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  // In the box's frame the squared distance along the segment is a convex, piecewise quadratic
  // function of t: each coordinate is below, inside or above the box's slab between the
  // parameters where it crosses a face's plane. The minimum of each piece is closed form.
  const Eigen::Vector3d a = R.transpose() * (p0 - centre);
  const Eigen::Vector3d d = R.transpose() * (p1 - p0);
  double cuts[8];
  int n = 0;
  cuts[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (const double face : {-half[i], half[i]}) {
      const double t = (face - a[i]) / d[i];
      if (t > 0.0 && t < 1.0) cuts[n++] = t;
    }
  }
  cuts[n++] = 1.0;
  for (int i = 1; i < n; ++i)  // at most eight: insertion sort
    for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
  double best = point_box_sq(a, half);
  for (int k = 0; k + 1 < n && best > 0.0; ++k) {
    const double t0 = cuts[k], t1 = cuts[k + 1];
    if (!(t1 > t0)) continue;
    const double mid = 0.5 * (t0 + t1);
    double A = 0.0, B = 0.0;  // the piece's t^2 and t coefficients
    for (int i = 0; i < 3; ++i) {
      const double x = a[i] + mid * d[i];
      if (std::abs(x) <= half[i]) continue;  // inside the slab on this piece: no term
      const double off = x > 0.0 ? a[i] - half[i] : a[i] + half[i];
      A += d[i] * d[i];
      B += 2.0 * d[i] * off;
    }
    const double t = A > 0.0 ? std::clamp(-B / (2.0 * A), t0, t1) : t0;
    best = std::min({best, point_box_sq(a + t * d, half), point_box_sq(a + t1 * d, half)});
  }
  return std::sqrt(best);
}

double box_box_gap(const Eigen::Matrix3d& Ra, const Eigen::Vector3d& ca, const Eigen::Vector3d& ha,
                   const Eigen::Matrix3d& Rb, const Eigen::Vector3d& cb, const Eigen::Vector3d& hb) {
  // Everything in a's frame: b's axes are the columns of C, its centre at T.
  const Eigen::Matrix3d C = Ra.transpose() * Rb;
  const Eigen::Matrix3d absC = C.cwiseAbs();
  const Eigen::Vector3d T = Ra.transpose() * (cb - ca);
  double gap = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) gap = std::max(gap, std::abs(T[i]) - ha[i] - absC.row(i).dot(hb));
  for (int j = 0; j < 3; ++j) gap = std::max(gap, std::abs(T.dot(C.col(j))) - absC.col(j).dot(ha) - hb[j]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(i).cross(C.col(j));
      const double len = u.norm();
      if (len < 1e-9) continue;  // parallel edges: the face axes cover them
      const double ra = u.cwiseAbs().dot(ha);
      const double rb = (C.transpose() * u).cwiseAbs().dot(hb);
      gap = std::max(gap, (std::abs(T.dot(u)) - ra - rb) / len);
    }
  return gap;
}

}  // namespace centric::primitive
