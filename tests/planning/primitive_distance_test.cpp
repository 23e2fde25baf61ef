// primitive::segment_segment, segment_box and box_box_gap against FCL and against a brute-force
// minimisation along the segment, on seeded random cases; and a few cases worked by hand.
#include "centric/planning/primitive_distance.hpp"

#include <Eigen/Geometry>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace centric {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Draw {
  std::mt19937_64 rng{7};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  Vector3d point(double r) { return {uniform(-r, r), uniform(-r, r), uniform(-r, r)}; }
  Matrix3d rotation() {
    Eigen::Quaterniond q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    return q.normalized().toRotationMatrix();
  }
};

fcl::Transform3d transform(const Matrix3d& R, const Vector3d& t) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

// A capsule of FCL (axis along z, centred) from a segment and a radius.
fcl::Transform3d capsule_pose(const Vector3d& p0, const Vector3d& p1) {
  const Vector3d z = (p1 - p0).normalized();
  const Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), z).toRotationMatrix();
  return transform(R, 0.5 * (p0 + p1));
}

double fcl_distance(const fcl::CollisionGeometryd& a, const fcl::Transform3d& Ta, const fcl::CollisionGeometryd& b,
                    const fcl::Transform3d& Tb) {
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  request.distance_tolerance = 1e-12;
  fcl::DistanceResultd result;
  return fcl::distance(&a, Ta, &b, Tb, request, result);
}

// The segment's distance to the box by golden-section search on the convex distance along it.
double brute_segment_box(const Vector3d& p0, const Vector3d& p1, const Matrix3d& R, const Vector3d& c,
                         const Vector3d& h) {
  const auto at = [&](double t) {
    const Vector3d x = R.transpose() * (p0 + t * (p1 - p0) - c);
    return (x.cwiseAbs() - h).cwiseMax(0.0).norm();
  };
  double lo = 0.0, hi = 1.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 200; ++k) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    (at(m1) < at(m2) ? hi : lo) = at(m1) < at(m2) ? m2 : m1;
  }
  return std::min({at(0.0), at(1.0), at(0.5 * (lo + hi))});
}

TEST(PrimitiveDistance, SegmentSegmentByHand) {
  // Crossing at right angles 1 apart; parallel and overlapping 2 apart; collinear with a gap 3.
  EXPECT_DOUBLE_EQ(primitive::segment_segment({-1, 0, 0}, {1, 0, 0}, {0, -1, 1}, {0, 1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(primitive::segment_segment({0, 0, 0}, {2, 0, 0}, {1, 2, 0}, {5, 2, 0}), 2.0);
  EXPECT_DOUBLE_EQ(primitive::segment_segment({0, 0, 0}, {1, 0, 0}, {4, 0, 0}, {6, 0, 0}), 3.0);
  EXPECT_DOUBLE_EQ(primitive::segment_segment({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}), 5.0);  // points
}

TEST(PrimitiveDistance, SegmentBoxByHand) {
  const Matrix3d I = Matrix3d::Identity();
  const Vector3d h(0.5, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(primitive::segment_box({-2, 0, 1.5}, {2, 0, 1.5}, I, Vector3d::Zero(), h), 1.0);  // over a face
  EXPECT_NEAR(primitive::segment_box({1.5, 1.5, -2}, {1.5, 1.5, 2}, I, Vector3d::Zero(), h), std::sqrt(2.0), 1e-15);
  EXPECT_DOUBLE_EQ(primitive::segment_box({-2, 0, 0}, {2, 0, 0}, I, Vector3d::Zero(), h), 0.0);  // through it
  EXPECT_DOUBLE_EQ(primitive::segment_box({0, 0, 0.1}, {0, 0, 0.2}, I, Vector3d::Zero(), h), 0.0);  // inside
  EXPECT_DOUBLE_EQ(primitive::segment_box({3, 0, 0}, {3, 0, 0}, I, {1, 0, 0}, h), 1.5);  // a point
}

TEST(PrimitiveDistance, CapsulesMatchFcl) {
  Draw draw;
  int compared = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vector3d p0 = draw.point(0.5), p1 = draw.point(0.5), q0 = draw.point(0.5), q1 = draw.point(0.5);
    const double ra = draw.uniform(0.01, 0.1), rb = draw.uniform(0.01, 0.1);
    const double d = primitive::segment_segment(p0, p1, q0, q1) - ra - rb;
    if (d < 1e-3) continue;  // FCL reports penetration differently; only separated pairs compared
    const fcl::Capsuled a(ra, (p1 - p0).norm()), b(rb, (q1 - q0).norm());
    EXPECT_NEAR(d, fcl_distance(a, capsule_pose(p0, p1), b, capsule_pose(q0, q1)), 1e-9) << "case " << k;
    ++compared;
  }
  EXPECT_GT(compared, 800);
}

TEST(PrimitiveDistance, SegmentBoxMatchesBruteForceAndFcl) {
  Draw draw;
  int separated = 0, touching = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vector3d p0 = draw.point(0.6), p1 = draw.point(0.6), c = draw.point(0.2);
    const Vector3d h(draw.uniform(0.02, 0.3), draw.uniform(0.02, 0.3), draw.uniform(0.02, 0.3));
    const Matrix3d R = draw.rotation();
    const double d = primitive::segment_box(p0, p1, R, c, h);
    EXPECT_NEAR(d, brute_segment_box(p0, p1, R, c, h), 1e-9) << "case " << k;
    const double r = draw.uniform(0.01, 0.1);
    if (d - r > 1e-3) {
      const fcl::Capsuled capsule(r, (p1 - p0).norm());
      const fcl::Boxd box(2 * h.x(), 2 * h.y(), 2 * h.z());
      EXPECT_NEAR(d - r, fcl_distance(capsule, capsule_pose(p0, p1), box, transform(R, c)), 1e-9) << "case " << k;
      ++separated;
    }
    if (d == 0.0) ++touching;
  }
  EXPECT_GT(separated, 500);
  EXPECT_GT(touching, 300);
}

TEST(PrimitiveDistance, BoxGapIsALowerBoundAndSignOfOverlap) {
  Draw draw;
  int apart = 0, overlapping = 0;
  for (int k = 0; k < 3000; ++k) {
    const Matrix3d Ra = draw.rotation(), Rb = draw.rotation();
    const Vector3d ca = draw.point(0.4), cb = draw.point(0.4);
    const Vector3d ha(draw.uniform(0.02, 0.2), draw.uniform(0.02, 0.2), draw.uniform(0.02, 0.2));
    const Vector3d hb(draw.uniform(0.02, 0.2), draw.uniform(0.02, 0.2), draw.uniform(0.02, 0.2));
    const double gap = primitive::box_box_gap(Ra, ca, ha, Rb, cb, hb);
    const fcl::Boxd a(2 * ha.x(), 2 * ha.y(), 2 * ha.z()), b(2 * hb.x(), 2 * hb.y(), 2 * hb.z());
    if (std::abs(gap) < 1e-6) continue;  // touching: either answer is right
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&a, transform(Ra, ca), &b, transform(Rb, cb), request, result);
    EXPECT_EQ(gap > 0.0, !result.isCollision()) << "case " << k;
    if (gap > 0.0) {
      EXPECT_LE(gap, fcl_distance(a, transform(Ra, ca), b, transform(Rb, cb)) + 1e-9) << "case " << k;
      ++apart;
    } else {
      ++overlapping;
    }
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(overlapping, 300);
  // Face to face, 0.1 apart along x: the gap is the distance.
  const Matrix3d I = Matrix3d::Identity();
  EXPECT_NEAR(primitive::box_box_gap(I, {0, 0, 0}, {0.5, 0.5, 0.5}, I, {1.1, 0.2, 0}, {0.5, 0.3, 0.5}), 0.1, 1e-15);
}

}  // namespace
}  // namespace centric
