// The convex hull of a mesh's vertices, by qhull, and the same hull with its faces moved out or
// in: CollisionWorld checks a mesh as its hull, inset by half the contact tolerance (its core) or
// padded by the clearance, as it does a box. qhull rather than a quickhull of our own: meshes are
// full of coplanar and nearly coplanar triangles (every flat face of a part), where a hull
// algorithm's robustness is the whole difficulty, and qhull is installed for MuJoCo already.
// Internal to src/planning.
#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace centric::collision_detail {

struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;           // the hull's corners only
  std::vector<std::array<int, 3>> triangles;       // counter-clockwise seen from outside
  std::vector<Eigen::Vector3d> normals;            // per triangle, unit, outwards
  std::vector<double> offsets;                     // per triangle: normal . x <= offset inside
};

/// The hull of `points`, or nullopt with `why` set when they span no volume (fewer than four,
/// or all at a point, on a line or in a plane: a flat mesh bounds nothing a collision check
/// could use): "has no volume (a collision shape needs one): its 4 vertices lie in a plane".
std::optional<ConvexHull> try_convex_hull(const std::vector<Eigen::Vector3d>& points, std::string& why);
/// The hull of `points`; InvalidArgument "`what`: why" when try_convex_hull finds none.
ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points, const std::string& what);

/// `hull` with every face's plane moved outwards by `by` [m] (inwards for by < 0): the corners
/// stay sharp, as a padded box's do. nullopt when moving inwards leaves nothing.
std::optional<ConvexHull> offset_hull(const ConvexHull& hull, double by);

}  // namespace centric::collision_detail
