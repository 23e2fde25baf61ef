#include "centric/world/mesh_grips.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace centric {
namespace {

// A vacuum cup's site on the bounding box's face toward `sign` along `axis`, in line with the
// centre of mass: where the mesh's surface lies on that face and is flat there.
bool flat_on_face(const TriangleMesh& mesh, const Eigen::Vector3d& p_com, int axis, int sign,
                  const std::array<Eigen::Vector3d, 2>& box) {
  const std::optional<SurfaceHit> hit = outermost_hit(mesh, p_com, axis, sign);
  if (!hit) return false;
  const double face = (sign > 0 ? box[1] : box[0])[axis];
  // chosen: a ten-millionth of the box's diagonal, far above the rounding of a file's numbers.
  const double tolerance = 1e-7 * (box[1] - box[0]).norm();
  return std::abs(hit->coordinate - face) <= tolerance && hit->normal[axis] * sign >= std::cos(kMeshFlatAngle);
}

}  // namespace

std::optional<SurfaceHit> outermost_hit(const TriangleMesh& mesh, const Eigen::Vector3d& through, int axis, int sign) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::optional<SurfaceHit> best;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    // Barycentric coordinates of the line's foot in the triangle projected along the axis.
    const double d = (b[u] - a[u]) * (c[v] - a[v]) - (c[u] - a[u]) * (b[v] - a[v]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(std::abs(d) > 1e-12 * n.norm())) continue;  // along the axis: the line grazes it
    const double wb = ((through[u] - a[u]) * (c[v] - a[v]) - (c[u] - a[u]) * (through[v] - a[v])) / d;
    const double wc = ((b[u] - a[u]) * (through[v] - a[v]) - (through[u] - a[u]) * (b[v] - a[v])) / d;
    const double wa = 1.0 - wb - wc;
    constexpr double kEdge = -1e-12;  // points on an edge belong to both triangles
    if (wa < kEdge || wb < kEdge || wc < kEdge) continue;
    SurfaceHit hit;
    hit.coordinate = wa * a[axis] + wb * b[axis] + wc * c[axis];
    // At the outermost point the surface faces outward along the axis, however the file winds it.
    hit.normal = n.normalized();
    if (hit.normal[axis] * sign < 0.0) hit.normal = -hit.normal;
    const bool farther = !best || (hit.coordinate - best->coordinate) * sign > 0.0;
    const bool same = best && hit.coordinate == best->coordinate && hit.normal[axis] * sign > best->normal[axis] * sign;
    if (farther || same) best = hit;
  }
  return best;
}

ShapeGrips mesh_grips(const TriangleMesh& mesh, const Eigen::Vector3d& p_com) {
  const std::array<Eigen::Vector3d, 2> box = mesh.bounds();
  const Eigen::Vector3d size = box[1] - box[0];
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), x = Eigen::Vector3d::UnitX();
  ShapeGrips g;
  // From the top as a box's grip_top: x along the base's x, the jaws closing across the box's y.
  const ToolKinds top = flat_on_face(mesh, p_com, 2, +1, box) ? ToolKinds::Vacuum | ToolKinds::ParallelJaw
                                                              : ToolKinds::ParallelJaw;
  g.frames.emplace_back("grip_top", grip_frame_from_axes({p_com.x(), p_com.y(), box[1].z()}, -up, x));
  g.sites.push_back({"grip_top", top, size.y()});
  struct Side {
    const char* name;
    int axis, sign;
  };
  for (const Side s : {Side{"grip_px", 0, +1}, Side{"grip_nx", 0, -1}, Side{"grip_py", 1, +1}, Side{"grip_ny", 1, -1}}) {
    if (!flat_on_face(mesh, p_com, s.axis, s.sign, box)) continue;
    Eigen::Vector3d at = p_com;
    at[s.axis] = (s.sign > 0 ? box[1] : box[0])[s.axis];
    const Eigen::Vector3d inward = -s.sign * Eigen::Vector3d::Unit(s.axis);
    g.frames.emplace_back(s.name, grip_frame_from_axes(at, inward, up));
    g.sites.push_back({s.name, ToolKinds::Vacuum, 0.0});
  }
  return g;
}

}  // namespace centric
