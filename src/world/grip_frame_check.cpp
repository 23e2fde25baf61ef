#include "centric/world/grip_frame_check.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace centric {
namespace {

struct Face {
  const char* name;
  Eigen::Vector3d outward;
};

// The faces the point lies on (within the tolerance) and its distance from the surface, for a
// solid given by its faces' signed distances (positive outside).
struct Surface {
  double distance = 0.0;  // from the surface [m]
  std::vector<Face> faces;
};

Surface box_surface(const Box& box, const Eigen::Vector3d& p) {
  static const char* const names[3][2] = {{"-x", "+x"}, {"-y", "+y"}, {"-z (bottom)", "+z (top)"}};
  const Eigen::Vector3d h = 0.5 * box.size;
  const Eigen::Vector3d q = p.cwiseAbs() - h;  // per axis: beyond the face (> 0) or inside it
  Surface s;
  s.distance = q.maxCoeff() > 0.0 ? q.cwiseMax(0.0).norm() : -q.maxCoeff();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(q[i]) > kGripSurfaceTolerance) continue;
    const int side = p[i] >= 0.0 ? 1 : 0;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[i] = side ? 1.0 : -1.0;
    s.faces.push_back({names[i][side], n});
  }
  return s;
}

Surface cylinder_surface(const Cylinder& c, const Eigen::Vector3d& p) {
  const double rho = std::hypot(p.x(), p.y());
  const double radial = rho - c.radius, axial = std::abs(p.z()) - 0.5 * c.length;
  Surface s;
  s.distance = std::max(radial, axial) > 0.0 ? std::hypot(std::max(radial, 0.0), std::max(axial, 0.0))
                                             : -std::max(radial, axial);
  if (std::abs(radial) <= kGripSurfaceTolerance && rho > 0.0)
    s.faces.push_back({"side", Eigen::Vector3d(p.x() / rho, p.y() / rho, 0.0)});
  if (std::abs(axial) <= kGripSurfaceTolerance)
    s.faces.push_back({p.z() >= 0.0 ? "top" : "bottom", Eigen::Vector3d(0, 0, p.z() >= 0.0 ? 1.0 : -1.0)});
  return s;
}

std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", metres * 1e3);
  return text;
}

std::string vector_text(Eigen::Vector3d v) {
  for (double& c : v) c = std::abs(c) < 1e-9 ? 0.0 : c;  // rounding noise of the rotation
  char text[64];
  std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", v.x(), v.y(), v.z());
  return text;
}

std::string judge(const Surface& s, const Pose& X_B_grip) {
  const Eigen::Vector3d& p = X_B_grip.translation();
  if (s.distance > kGripSurfaceTolerance)
    return "its origin " + vector_text(p) + " lies " + mm(s.distance) + " from the piece's surface (at most " +
           mm(kGripSurfaceTolerance) + ")";
  const Eigen::Vector3d z = X_B_grip.rotation() * Eigen::Vector3d::UnitZ();
  for (const Face& f : s.faces)
    if (z.dot(f.outward) > -1e-9)
      return std::string("its z axis ") + vector_text(z) + " does not point into the piece at its " + f.name +
             " face (a grip frame's z points into the piece)";
  return "";
}

}  // namespace

std::string grip_frame_problem(const Shape& shape, const Pose& X_B_grip) {
  const Eigen::Vector3d& p = X_B_grip.translation();
  if (const auto* b = std::get_if<Box>(&shape)) return judge(box_surface(*b, p), X_B_grip);
  if (const auto* c = std::get_if<Cylinder>(&shape)) return judge(cylinder_surface(*c, p), X_B_grip);
  return "";
}

}  // namespace centric
