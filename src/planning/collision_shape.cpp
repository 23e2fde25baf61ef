#include "collision_shape.hpp"

#include "convex_hull.hpp"

#include "centric/planning/primitive_distance.hpp"
#include "centric/world/triangle_mesh.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

namespace centric::collision_detail {

namespace {

// Moves every surface inwards by `inset` where that leaves something (else keeps it); a negative
// inset pads (a box grows into a larger box: padded by at least that everywhere).
double in(double v, double by) { return v - by > 0.0 ? v - by : v; }

Geom to_fcl(const Shape& shape, double inset) {
  if (const auto* b = std::get_if<Box>(&shape))
    return std::make_shared<fcl::Boxd>(in(b->size.x(), 2 * inset), in(b->size.y(), 2 * inset), in(b->size.z(), 2 * inset));
  if (const auto* c = std::get_if<Cylinder>(&shape))
    return std::make_shared<fcl::Cylinderd>(in(c->radius, inset), in(c->length, 2 * inset));
  if (const auto* s = std::get_if<Sphere>(&shape)) return std::make_shared<fcl::Sphered>(in(s->radius, inset));
  if (const auto* c = std::get_if<Capsule>(&shape)) return std::make_shared<fcl::Capsuled>(in(c->radius, inset), c->length);
  return nullptr;
}

std::shared_ptr<fcl::Convexd> to_fcl(const ConvexHull& hull) {
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * hull.triangles.size());
  for (const auto& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(std::make_shared<const std::vector<Eigen::Vector3d>>(hull.vertices),
                                        static_cast<int>(hull.triangles.size()), std::move(faces));
}

// A capsule around the points: its axis their principal one, its radius their largest distance
// from it, its ends as close together as that radius allows.
void cover_points(ShapeEntry& s, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::Vector3d u = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2).normalized();
  double r = 0.0;
  for (const Eigen::Vector3d& p : points) r = std::max(r, ((p - mean) - (p - mean).dot(u) * u).norm());
  // A point at t along the axis, d from it, lies within r of the segment [lo, hi] when
  // lo <= t + sqrt(r^2 - d^2) and t - sqrt(r^2 - d^2) <= hi.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    const double t = (p - mean).dot(u), d = ((p - mean) - t * u).norm();
    const double slack = std::sqrt(std::max(0.0, r * r - d * d));
    lo = std::min(lo, t + slack);
    hi = std::max(hi, t - slack);
  }
  if (lo > hi) {  // a ball about the middle covers them
    lo = hi = 0.5 * (lo + hi);
    for (const Eigen::Vector3d& p : points) r = std::max(r, (p - (mean + lo * u)).norm());
  }
  s.cover_centre = mean + 0.5 * (lo + hi) * u;
  s.cover_axis = u;
  s.cover_half = 0.5 * (hi - lo);
  s.cover_radius = r * (1.0 + 1e-12) + 1e-12;  // rounding never uncovers a corner
}

// A mesh as FCL convexes: its hull, the hull inset (kept as is where too thin), padded.
void add_hull(ShapeEntry& s, const Mesh& mesh, double inset, double clearance) {
  const ConvexHull hull = convex_hull(load_mesh(mesh).vertices, "mesh '" + mesh.path + "'");
  const std::optional<ConvexHull> core = offset_hull(hull, -inset);
  const ConvexHull& core_hull = core ? *core : hull;
  s.geom = to_fcl(hull);
  s.core = to_fcl(core_hull);
  s.corners = std::make_shared<const std::vector<Eigen::Vector3d>>(core_hull.vertices);
  cover_points(s, hull.vertices);
  s.cover_pad_radius = s.cover_radius;
  if (clearance > 0.0) {
    const std::optional<ConvexHull> padded = offset_hull(hull, clearance);
    s.padded = padded ? to_fcl(*padded) : s.geom;
    // Its corners reach out further than the clearance where faces meet at sharp angles.
    const Eigen::Vector3d p0 = s.cover_centre - s.cover_half * s.cover_axis, p1 = s.cover_centre + s.cover_half * s.cover_axis;
    for (const Eigen::Vector3d& v : padded ? padded->vertices : hull.vertices)
      s.cover_pad_radius = std::max(s.cover_pad_radius, primitive::segment_segment(v, v, p0, p1) * (1.0 + 1e-12) + 1e-12);
  }
}

Eigen::Vector3d box_half(const Box& b, double inset) {
  return 0.5 * Eigen::Vector3d(in(b.size.x(), 2 * inset), in(b.size.y(), 2 * inset), in(b.size.z(), 2 * inset));
}

// Segment endpoints of a placed segment shape.
struct Segment {
  Eigen::Vector3d p0, p1;
};
Segment segment_of(const Placed& p) {
  const Eigen::Vector3d axis = p.T.linear().col(2) * p.shape->half_length;
  return {p.T.translation() - axis, p.T.translation() + axis};
}

using Kind = ShapeEntry::Kind;

// The closed form for two primitives, a grown by its padding when `padded`.
double primitive_gap(const Placed& a, const Placed& b, bool padded) {
  const ShapeEntry& sa = *a.shape;
  const ShapeEntry& sb = *b.shape;
  const double ra = padded ? sa.pad_radius : sa.core_radius;
  const Eigen::Vector3d& ha = padded ? sa.pad_half : sa.core_half;
  if (sa.kind == Kind::segment && sb.kind == Kind::segment) {
    const Segment x = segment_of(a), y = segment_of(b);
    return primitive::segment_segment(x.p0, x.p1, y.p0, y.p1) - ra - sb.core_radius;
  }
  if (sa.kind == Kind::segment) {
    const Segment x = segment_of(a);
    return primitive::segment_box(x.p0, x.p1, b.T.linear(), b.T.translation(), sb.core_half) - ra;
  }
  if (sb.kind == Kind::segment) {
    const Segment y = segment_of(b);
    return primitive::segment_box(y.p0, y.p1, a.T.linear(), a.T.translation(), ha) - sb.core_radius;
  }
  return primitive::box_box_gap(a.T.linear(), a.T.translation(), ha, b.T.linear(), b.T.translation(), sb.core_half);
}

// Whether a's cover (padded: of its padded shape) and b's cover or primitive are apart: then so
// are the shapes, without GJK. False when either has neither.
bool covers_apart(const Placed& a, const Placed& b, bool padded) {
  const auto cover = [](const Placed& p, bool pad, Segment& seg, double& radius) {
    const ShapeEntry& s = *p.shape;
    if (s.kind == Kind::segment) {
      seg = segment_of(p);
      radius = pad ? s.pad_radius : s.core_radius;
      return true;
    }
    if (s.cover_radius < 0.0) return false;
    const Eigen::Vector3d c = p.T * s.cover_centre, h = p.T.linear() * (s.cover_half * s.cover_axis);
    seg = {c - h, c + h};
    radius = pad ? s.cover_pad_radius : s.cover_radius;
    return true;
  };
  Segment x, y;
  double rx = 0.0, ry = 0.0;
  const bool ax = cover(a, padded, x, rx), by = cover(b, false, y, ry);
  if (ax && by) return primitive::segment_segment(x.p0, x.p1, y.p0, y.p1) > rx + ry;
  if (ax && b.shape->kind == Kind::box)
    return primitive::segment_box(x.p0, x.p1, b.T.linear(), b.T.translation(), b.shape->core_half) > rx;
  if (by && a.shape->kind == Kind::box)
    return primitive::segment_box(y.p0, y.p1, a.T.linear(), a.T.translation(), padded ? a.shape->pad_half : a.shape->core_half) > ry;
  return false;
}

bool primitives(const Placed& a, const Placed& b) {
  return a.shape->kind != Kind::other && b.shape->kind != Kind::other;
}

bool fcl_collide(const fcl::CollisionGeometryd* a, const fcl::Transform3d& Ta, const fcl::CollisionGeometryd* b,
                 const fcl::Transform3d& Tb) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a, Ta, b, Tb, request, result);
  return result.isCollision();
}

}  // namespace

ShapeEntry make_shape(const Shape& shape, const Pose& X_BG, double inset, double clearance) {
  ShapeEntry s;
  if (const auto* m = std::get_if<Mesh>(&shape)) {
    add_hull(s, *m, inset, clearance);
  } else {
    s.geom = to_fcl(shape, 0.0);
    s.core = to_fcl(shape, inset);
    s.padded = clearance > 0.0 ? to_fcl(shape, -clearance) : nullptr;
  }
  s.geom->computeLocalAABB();
  s.centre_G = s.geom->aabb_local.center();
  s.half_G = 0.5 * (s.geom->aabb_local.max_ - s.geom->aabb_local.min_);
  s.X_BG = X_BG;
  s.T_BG.linear() = X_BG.rotation_matrix();
  s.T_BG.translation() = X_BG.translation();
  if (const auto* b = std::get_if<Box>(&shape)) {
    s.kind = Kind::box;
    s.core_half = box_half(*b, inset);
    s.pad_half = box_half(*b, -clearance);
  } else if (const auto* c = std::get_if<Capsule>(&shape)) {
    s.kind = Kind::segment;
    s.half_length = 0.5 * c->length;
    s.core_radius = in(c->radius, inset);
    s.pad_radius = in(c->radius, -clearance);
  } else if (const auto* p = std::get_if<Sphere>(&shape)) {
    s.kind = Kind::segment;
    s.core_radius = in(p->radius, inset);
    s.pad_radius = in(p->radius, -clearance);
  } else if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    s.cover_half = 0.5 * cyl->length;  // the capsule of its radius and length holds it
    s.cover_radius = cyl->radius;
    // Padded, it is clearance longer at each end too: its rim reaches that far past the ends.
    s.cover_pad_radius = std::hypot(cyl->radius + clearance, clearance);
  }
  return s;
}

Placed place(const ShapeEntry& s, const Pose& X_WB) {
  const Pose X_WG = X_WB * s.X_BG;
  Placed p{&s, fcl::Transform3d::Identity(), {}, {}};
  p.T.linear() = X_WG.rotation().toRotationMatrix();
  p.T.translation() = X_WG.translation();
  p.centre = p.T * s.centre_G;
  p.half = p.T.linear().cwiseAbs() * s.half_G;
  return p;
}

Placed place(const ShapeEntry& s, const Eigen::Isometry3d& T_WB) {
  Placed p{&s, fcl::Transform3d::Identity(), {}, {}};
  // Rotation and translation apart: Eigen's transform product goes through 4 x 4 matrices.
  p.T.linear().noalias() = T_WB.linear() * s.T_BG.linear();
  p.T.translation().noalias() = T_WB.linear() * s.T_BG.translation();
  p.T.translation() += T_WB.translation();
  p.centre = p.T * s.centre_G;
  p.half = p.T.linear().cwiseAbs() * s.half_G;
  return p;
}

bool collide(const Placed& a, const Placed& b) {
  if (!boxes_overlap(a, b)) return false;
  if (primitives(a, b)) return primitive_gap(a, b, false) < 0.0;
  if (covers_apart(a, b, false)) return false;
  return fcl_collide(a.shape->core.get(), a.T, b.shape->core.get(), b.T);
}

bool closer_than(const Placed& a, const Placed& b, double pad) {
  if (!boxes_overlap(a, b, pad)) return false;
  if (primitives(a, b)) return primitive_gap(a, b, true) < 0.0;
  if (covers_apart(a, b, true)) return false;
  return fcl_collide(a.shape->padded.get(), a.T, b.shape->core.get(), b.T);
}

double gap(const Placed& a, const Placed& b, double pad) {
  if (primitives(a, b)) return primitive_gap(a, b, pad > 0.0);
  const fcl::CollisionGeometryd* ga = pad > 0.0 ? a.shape->padded.get() : a.shape->core.get();
  if (fcl_collide(ga, a.T, b.shape->core.get(), b.T)) return -1.0;  // overlap: how deep is not needed
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return std::max(0.0, fcl::distance(ga, a.T, b.shape->core.get(), b.T, request, result));
}

double depth(const Placed& a, const Placed& b) {
  fcl::CollisionRequestd request(1, true);
  // libccd's MPR depth is far off for thin boxes; FCL's own EPA reports a cylinder 1 cm into a
  // box as 0.1 mm deep, libccd as 1 cm.
  const bool cylinder = a.shape->kind == Kind::other || b.shape->kind == Kind::other;
  request.gjk_solver_type = cylinder ? fcl::GST_LIBCCD : fcl::GST_INDEP;
  fcl::CollisionResultd contacts;
  fcl::collide(a.shape->geom.get(), a.T, b.shape->geom.get(), b.T, request, contacts);
  double d = 0.0;
  // FCL 0.7's EPA gives some convex pairs' depth with a negative sign: the size is the depth.
  for (std::size_t i = 0; i < contacts.numContacts(); ++i) d = std::max(d, std::abs(contacts.getContact(i).penetration_depth));
  return d;
}

double distance(const Placed& a, const Placed& b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return std::max(0.0, fcl::distance(a.shape->geom.get(), a.T, b.shape->geom.get(), b.T, request, result));
}

}  // namespace centric::collision_detail
