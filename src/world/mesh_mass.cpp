#include "centric/world/mesh_mass.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <sstream>
#include <utility>

namespace centric {

namespace {

// The integrals over the solid of 1, x and x x^T, summed over the signed tetrahedra
// (origin, a, b, c): volume det/6, first moment volume (a+b+c)/4, second moment
// volume/20 (a a^T + b b^T + c c^T + s s^T) with s = a+b+c.
struct Moments {
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

Moments moments(const TriangleMesh& mesh) {
  Moments m;
  // Relative to a vertex of the mesh: far from the origin, tetrahedra from it lose digits.
  const Eigen::Vector3d o = mesh.vertices.front();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[static_cast<std::size_t>(t[0])] - o;
    const Eigen::Vector3d b = mesh.vertices[static_cast<std::size_t>(t[1])] - o;
    const Eigen::Vector3d c = mesh.vertices[static_cast<std::size_t>(t[2])] - o;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    m.volume += v;
    m.first += v * s / 4.0;
    m.second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (m.volume < 0.0) {  // wound inwards throughout: the same solid
    m.volume = -m.volume;
    m.first = -m.first;
    m.second = -m.second;
  }
  // Back to the mesh's frame: x = o + y.
  m.second += m.first * o.transpose() + o * m.first.transpose() + m.volume * o * o.transpose();
  m.first += m.volume * o;
  return m;
}

}  // namespace

void require_closed(const TriangleMesh& mesh, const std::string& what) {
  // Each directed edge once, and its reverse once: then every edge borders exactly two
  // triangles that agree on which side is outside.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]}];
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (count != 1 || back != 1) {
      std::ostringstream os;
      os << what << ": the mesh is not a closed surface: its edge between vertices " << edge.first << " and "
         << edge.second << " borders " << count + back << " triangle(s) (" << count << " one way, " << back
         << " the other), a closed surface has two running it in opposite directions";
      throw InvalidArgument(os.str());
    }
  }
  if (mesh.triangles.empty()) throw InvalidArgument(what + ": the mesh has no triangles");
}

double enclosed_volume(const TriangleMesh& mesh, const std::string& what) {
  require_closed(mesh, what);
  return moments(mesh).volume;
}

MassProperties solid_mesh(const TriangleMesh& mesh, double density, const std::string& what) {
  if (!(std::isfinite(density) && density > 0.0)) {
    std::ostringstream os;
    os << what << ": density must be finite and > 0, is " << density;
    throw InvalidArgument(os.str());
  }
  require_closed(mesh, what);
  const Moments m = moments(mesh);
  if (!(m.volume > 0.0)) throw InvalidArgument(what + ": the mesh encloses no volume");
  MassProperties out;
  out.mass = density * m.volume;
  out.p_BCom = m.first / m.volume;
  // Second moment about the centre of mass, then I = tr(C) 1 - C.
  const Eigen::Matrix3d C = density * (m.second - m.volume * out.p_BCom * out.p_BCom.transpose());
  out.I_Com = C.trace() * Eigen::Matrix3d::Identity() - C;
  out.I_Com = 0.5 * (out.I_Com + out.I_Com.transpose());
  return out;
}

}  // namespace centric
