// CollisionWorld's shapes: each with its FCL geometries (as given, its core inset by half the
// contact tolerance, padded by the clearance) and, for boxes, capsules and spheres, the same as
// closed-form primitives (primitive_distance.hpp), which the per-configuration checks use
// instead of FCL's GJK. A mesh is its convex hull (fcl::Convex), its core and padding that hull
// with its faces moved in or out; FCL's GJK checks it against anything. Internal to src/planning.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/world/geometry.hpp"

#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <vector>

namespace centric::collision_detail {

using Geom = std::shared_ptr<fcl::CollisionGeometryd>;

struct ShapeEntry {
  Geom geom;
  Geom core;    // inset by half the contact tolerance: two cores overlap when the shapes penetrate
  Geom padded;  // grown by the clearance (clearance > 0; else null)
  Pose X_BG;
  Eigen::Isometry3d T_BG = Eigen::Isometry3d::Identity();  // the same as a matrix
  Eigen::Vector3d centre_G = Eigen::Vector3d::Zero();  // of its local bounding box, in its frame
  Eigen::Vector3d half_G = Eigen::Vector3d::Zero();    // that box's half extents
  // The closed form: a box (half extents), or a segment along z of +-half_length grown by a
  // radius (capsule; sphere: length 0); `other` (cylinder) goes to FCL.
  enum class Kind { box, segment, other } kind = Kind::other;
  double half_length = 0.0;
  Eigen::Vector3d core_half = Eigen::Vector3d::Zero(), pad_half = Eigen::Vector3d::Zero();
  double core_radius = 0.0, pad_radius = 0.0;
  // A mesh's hull: the corners of its core, whose motion bounds every point's (else null).
  std::shared_ptr<const std::vector<Eigen::Vector3d>> corners;
  // For shapes FCL checks (kind other): a capsule around the shape as given, the segment
  // cover_centre +- cover_half cover_axis (in its frame) grown by cover_radius (its padded
  // shape's: cover_pad_radius); a pair whose covers (or cover and primitive) are apart needs no
  // GJK. cover_radius < 0: none.
  Eigen::Vector3d cover_centre = Eigen::Vector3d::Zero(), cover_axis = Eigen::Vector3d::UnitZ();
  double cover_half = 0.0, cover_radius = -1.0, cover_pad_radius = -1.0;
};

/// The entry for `shape` placed at X_BG in its body. A mesh is loaded (load_mesh) and checked as
/// its convex hull; throws MeshFileError for a file that cannot be used, InvalidArgument for a
/// flat mesh.
ShapeEntry make_shape(const Shape& shape, const Pose& X_BG, double inset, double clearance);

/// A shape placed in the world: its transform and world-aligned bounding box.
struct Placed {
  const ShapeEntry* shape;
  fcl::Transform3d T;
  Eigen::Vector3d centre, half;
};

Placed place(const ShapeEntry& s, const Pose& X_WB);
Placed place(const ShapeEntry& s, const Eigen::Isometry3d& T_WB);

inline bool boxes_overlap(const Placed& a, const Placed& b, double grow = 0.0) {
  return ((a.centre - b.centre).cwiseAbs() - a.half - b.half).maxCoeff() <= grow;
}

/// Whether the two shapes collide: their cores overlap (they penetrate by more than about the
/// contact tolerance; touching is not colliding).
bool collide(const Placed& a, const Placed& b);
/// Whether `a`, grown by its padding `pad` (the clearance), reaches into b's core.
bool closer_than(const Placed& a, const Placed& b, double pad);
/// A lower bound of the distance between a's core (padded: grown by the clearance `pad`) and
/// b's core [m], <= 0 when they overlap; exact for two segments, a segment and a box, or FCL's.
double gap(const Placed& a, const Placed& b, double pad = 0.0);
/// How deep the shapes as given penetrate [m], for reports (0 if they do not).
double depth(const Placed& a, const Placed& b);
/// Their distance as given [m] (0 if they touch or overlap), by FCL.
double distance(const Placed& a, const Placed& b);

}  // namespace centric::collision_detail
