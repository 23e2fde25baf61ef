// Meshes the tests (and benches) make themselves, and the files they write them to:
//
//   box_mesh(size)                     a box centred at the origin, 8 vertices, 12 triangles
//   prism_mesh(radius, height, sides)  a regular prism along z centred at the origin (a cylinder's
//                                      stand-in), its caps fanned from their centres
//   capsule_mesh(radius, length, segments, rings)  a convex capsule along z: a robot link's shape
//   write_stl_binary / write_stl_ascii / write_obj / write_dae(path, mesh[, unit, up axis])
//   TempDir                            a fresh directory, removed with everything in it
//
// Every triangle faces outwards (counter-clockwise seen from outside).
#pragma once

#include "centric/world/triangle_mesh.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace centric::test_support {

// Flips the triangles of a mesh that is convex about `inside` so that each faces away from it.
inline void face_outwards(TriangleMesh& m, const Eigen::Vector3d& inside = Eigen::Vector3d::Zero()) {
  for (auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = m.vertices[static_cast<std::size_t>(t[2])];
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - inside) < 0.0) std::swap(t[1], t[2]);
  }
}

// Two triangles a-b-c, a-c-d of the quad a-b-c-d.
inline void add_quad(TriangleMesh& m, int a, int b, int c, int d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

inline TriangleMesh box_mesh(const Eigen::Vector3d& size) {
  TriangleMesh m;
  for (int c = 0; c < 8; ++c)
    m.vertices.push_back(0.5 * Eigen::Vector3d(c & 1 ? size.x() : -size.x(), c & 2 ? size.y() : -size.y(),
                                               c & 4 ? size.z() : -size.z()));
  add_quad(m, 0, 1, 3, 2);  // z-
  add_quad(m, 4, 5, 7, 6);  // z+
  add_quad(m, 0, 1, 5, 4);  // y-
  add_quad(m, 2, 3, 7, 6);  // y+
  add_quad(m, 0, 2, 6, 4);  // x-
  add_quad(m, 1, 3, 7, 5);  // x+
  face_outwards(m);
  return m;
}

inline TriangleMesh prism_mesh(double radius, double height, int sides) {
  TriangleMesh m;
  for (const double z : {-0.5 * height, 0.5 * height})
    for (int i = 0; i < sides; ++i) {
      const double a = 2.0 * std::numbers::pi * i / sides;
      m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    }
  m.vertices.emplace_back(0, 0, -0.5 * height);
  m.vertices.emplace_back(0, 0, 0.5 * height);
  for (int i = 0; i < sides; ++i) {
    const int j = (i + 1) % sides;
    add_quad(m, i, j, sides + j, sides + i);
    m.triangles.push_back({2 * sides, j, i});
    m.triangles.push_back({2 * sides + 1, sides + i, sides + j});
  }
  face_outwards(m);
  return m;
}

// Rings of `segments` vertices: `rings` per hemisphere from the poles' rings to the equator,
// the hemispheres' centres at z = +-length/2, and a vertex at each pole.
inline TriangleMesh capsule_mesh(double radius, double length, int segments, int rings) {
  TriangleMesh m;
  m.vertices.emplace_back(0, 0, -0.5 * length - radius);
  int ring_count = 0;
  for (const int side : {-1, 1})
    for (int r = 0; r < rings; ++r, ++ring_count) {
      const int k = side < 0 ? r + 1 : rings - r;  // 1 .. rings from the pole to the equator
      const double polar = 0.5 * std::numbers::pi * k / rings;
      const double z = side * (0.5 * length + radius * std::cos(polar));
      for (int s = 0; s < segments; ++s) {
        const double a = 2.0 * std::numbers::pi * s / segments;
        m.vertices.emplace_back(radius * std::sin(polar) * std::cos(a), radius * std::sin(polar) * std::sin(a), z);
      }
    }
  const int top = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, 0.5 * length + radius);
  const auto at = [&](int ring, int s) { return 1 + ring * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0, at(0, s + 1), at(0, s)});
    for (int r = 0; r + 1 < ring_count; ++r) add_quad(m, at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r + 1, s));
    m.triangles.push_back({top, at(ring_count - 1, s), at(ring_count - 1, s + 1)});
  }
  face_outwards(m);
  return m;
}

inline void write_stl_binary(const std::string& path, const TriangleMesh& m) {
  std::ofstream out(path, std::ios::binary);
  char header[80] = "centric test mesh";
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(m.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  const auto put = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
      const auto f = static_cast<float>(v[i]);
      out.write(reinterpret_cast<const char*>(&f), 4);
    }
  };
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = m.vertices[static_cast<std::size_t>(t[2])];
    put((b - a).cross(c - a).normalized());
    put(a);
    put(b);
    put(c);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

inline void write_stl_ascii(const std::string& path, const TriangleMesh& m) {
  std::ofstream out(path);
  out.precision(17);
  out << "solid test\n";
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = m.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    out << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n outer loop\n";
    for (const Eigen::Vector3d* v : {&a, &b, &c}) out << "  vertex " << v->x() << ' ' << v->y() << ' ' << v->z() << '\n';
    out << " endloop\nendfacet\n";
  }
  out << "endsolid test\n";
}

inline void write_obj(const std::string& path, const TriangleMesh& m) {
  std::ofstream out(path);
  out.precision(17);
  out << "# centric test mesh\n";
  for (const Eigen::Vector3d& v : m.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : m.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

// A Collada file of one mesh whose coordinates are in units of `meter` metres, `up` "Z_UP" or
// "Y_UP".
inline void write_dae(const std::string& path, const TriangleMesh& m, double meter = 1.0, const std::string& up = "Z_UP") {
  std::ofstream out(path);
  out.precision(17);
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
      << "<asset><unit name=\"u\" meter=\"" << meter << "\"/><up_axis>" << up << "</up_axis></asset>\n"
      << "<library_geometries><geometry id=\"g\"><mesh>\n<source id=\"p\"><float_array id=\"pa\" count=\""
      << 3 * m.vertices.size() << "\">";
  for (const Eigen::Vector3d& v : m.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << ' ';
  out << "</float_array>\n<technique_common><accessor source=\"#pa\" count=\"" << m.vertices.size()
      << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
      << "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
      << "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n<triangles count=\""
      << m.triangles.size() << "\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>";
  for (const auto& t : m.triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << ' ';
  out << "</p></triangles>\n</mesh></geometry></library_geometries>\n"
      << "<library_visual_scenes><visual_scene id=\"s\"><node id=\"n\"><instance_geometry url=\"#g\"/></node>"
      << "</visual_scene></library_visual_scenes>\n<scene><instance_visual_scene url=\"#s\"/></scene>\n</COLLADA>\n";
}

// A fresh directory under the system's temporary one, removed with its contents at the end.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "centric-mesh-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("TempDir: mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace centric::test_support
