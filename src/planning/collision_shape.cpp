#include "collision_shape.hpp"

#include "centric/planning/primitive_distance.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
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

std::optional<ShapeEntry> make_shape(const Shape& shape, const Pose& X_BG, double inset, double clearance) {
  Geom geom = to_fcl(shape, 0.0);
  if (!geom) return std::nullopt;
  geom->computeLocalAABB();
  ShapeEntry s;
  s.core = to_fcl(shape, inset);
  s.padded = clearance > 0.0 ? to_fcl(shape, -clearance) : nullptr;
  s.centre_G = geom->aabb_local.center();
  s.half_G = 0.5 * (geom->aabb_local.max_ - geom->aabb_local.min_);
  s.geom = std::move(geom);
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
  return fcl_collide(a.shape->core.get(), a.T, b.shape->core.get(), b.T);
}

bool closer_than(const Placed& a, const Placed& b, double pad) {
  if (!boxes_overlap(a, b, pad)) return false;
  if (primitives(a, b)) return primitive_gap(a, b, true) < 0.0;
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
  for (std::size_t i = 0; i < contacts.numContacts(); ++i) d = std::max(d, contacts.getContact(i).penetration_depth);
  return d;
}

double distance(const Placed& a, const Placed& b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return std::max(0.0, fcl::distance(a.shape->geom.get(), a.T, b.shape->geom.get(), b.T, request, result));
}

}  // namespace centric::collision_detail
