// TriangleMesh: the vertices and triangles of a mesh file, in metres and in the frame the file's
// shape is placed in (z up), with a Mesh's per-axis scale applied. What collision hulls, mass
// properties and viewers are made from. load_mesh reads each file once per process (MeshCache).
#pragma once

#include "centric/error.hpp"
#include "centric/world/geometry.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace centric {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;           // [m]
  std::vector<std::array<int, 3>> triangles;       // indices into vertices, counter-clockwise outside

  /// The axis-aligned bounds of the vertices: {min, max} [m]; InvalidArgument when empty.
  std::array<Eigen::Vector3d, 2> bounds() const;
  /// A copy with every vertex multiplied per axis by `scale` (a negative product of the three
  /// factors mirrors the mesh; triangles are then flipped so that they still face outwards).
  TriangleMesh scaled(const Eigen::Vector3d& scale) const;
};

/// A mesh file that cannot be used: missing, unreadable, of an unknown format, or with no
/// triangles. path() is the path tried, reason() why, so that a caller can say where the
/// reference came from ("robot.urdf:42: ...").
class MeshFileError : public Error {
 public:
  MeshFileError(std::string path, std::string reason);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_, reason_;
};

/// The file's mesh unscaled, read now (no cache): STL (ASCII or binary), OBJ or Collada (.dae:
/// its <unit> applied, and its <up_axis> honoured, so a Y_UP file comes out z up). Every mesh in
/// the file, placed by its node transforms, becomes one TriangleMesh. Throws MeshFileError. The
/// file and every file it names (an OBJ's `mtllib`) are opened only when they are regular files
/// of at most kMaxMeshFileBytes; a material library that is not is ignored, as a missing one is.
TriangleMesh read_mesh_file(const std::string& path);
/// The largest mesh file read_mesh_file reads (MeshFileError beyond it).
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{256} << 20;

/// Every coordinate of a mesh's vertices, with its scale applied, is within +-kMaxMeshCoordinate m
/// of the frame it is placed in (as a scene's positions are): a part kilometres wide is a mistake
/// in the file or its scale, and a vertex at 1e38 leaves a hull's arithmetic no precision for the rest.
inline constexpr double kMaxMeshCoordinate = 1000.0;

/// mesh.path's triangles with mesh.scale applied, the file read once per process and shared by
/// every caller (a file edited since it was read, as its size and modification time tell, is read
/// again). Thread-safe. Throws MeshFileError (also for a vertex beyond kMaxMeshCoordinate), and
/// InvalidArgument for a scale that is not finite and non-zero.
TriangleMesh load_mesh(const Mesh& mesh);

}  // namespace centric
