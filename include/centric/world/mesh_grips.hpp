// Grip sites of a mesh workpiece, derived where the mesh makes them obvious: a vacuum cup on a
// flat patch of the surface where the bounding box's face is, in line with the centre of mass;
// parallel jaws from the top across the bounding box. The conventions are in workpiece.hpp.
#pragma once

#include "centric/world/grip_sites.hpp"
#include "centric/world/triangle_mesh.hpp"

#include <optional>

namespace centric {

/// The largest angle [rad] between a triangle's normal and a bounding-box face's outward normal
/// for which a vacuum cup is offered there. chosen: 0.5 degrees (a flat face written to a file).
inline constexpr double kMeshFlatAngle = 0.5 * 3.14159265358979323846 / 180.0;

/// Where the line through `through` along axis `axis` (0, 1, 2) meets the mesh farthest toward
/// `sign` (+1 or -1), and the outward unit normal there; nullopt when it misses the mesh. Where
/// it meets several triangles at that point (an edge), the one whose normal points most nearly
/// along the axis.
struct SurfaceHit {
  double coordinate = 0.0;  // along the axis [m]
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};
std::optional<SurfaceHit> outermost_hit(const TriangleMesh& mesh, const Eigen::Vector3d& through, int axis, int sign);

/// The grip frames and sites of a solid of this mesh (in its own frame) whose centre of mass is
/// `p_com`.
ShapeGrips mesh_grips(const TriangleMesh& mesh, const Eigen::Vector3d& p_com);

}  // namespace centric
