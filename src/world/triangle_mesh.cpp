#include "centric/world/triangle_mesh.hpp"

#include "centric/world/mesh_cache.hpp"
#include "world/bounded_io_system.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

namespace centric {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

// Appends the triangles of node's meshes and its children's, placed by the node transforms.
void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& T_parent, TriangleMesh& out) {
  const Eigen::Matrix4d T = T_parent * to_eigen(node.mTransformation);
  // A mirroring node transform turns the triangles inside out: flip them back.
  const bool mirrored = T.topLeftCorner<3, 3>().determinant() < 0.0;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const int first = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.vertices.push_back((T * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation: no surface
      const int a = first + static_cast<int>(face.mIndices[0]);
      const int b = first + static_cast<int>(face.mIndices[1]);
      const int c = first + static_cast<int>(face.mIndices[2]);
      out.triangles.push_back(mirrored ? std::array<int, 3>{a, c, b} : std::array<int, 3>{a, b, c});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], T, out);
}

// Merges vertices at the same position: STL repeats every corner per triangle (with that
// triangle's normal, which keeps assimp from merging them), and a closed surface needs its
// triangles to share corners.
void weld(TriangleMesh& mesh) {
  std::map<std::array<double, 3>, int> index;
  std::vector<int> to(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const auto [it, added] = index.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(kept.size()));
    if (added) kept.push_back(v);
    to[i] = it->second;
  }
  mesh.vertices = std::move(kept);
  for (auto& t : mesh.triangles)
    for (int& k : t) k = to[static_cast<std::size_t>(k)];
  // Triangles that welding collapsed (two corners at one place) bound nothing.
  std::erase_if(mesh.triangles, [](const std::array<int, 3>& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; });
}

// assimp turns a Collada file's up axis into its own convention, y up; centric's is z up.
Eigen::Matrix4d y_up_to_z_up() {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return T;
}

// A MeshFileError unless `path` is a regular file within the size bound (the reader checks the
// files it opens again: this is for the message).
void check_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec == std::errc::too_many_symbolic_link_levels)
    throw MeshFileError(path, "a loop of symbolic links (" + ec.message() + ")");
  if (ec && ec != std::errc::no_such_file_or_directory) throw MeshFileError(path, "cannot be read: " + ec.message());
  if (!std::filesystem::exists(status)) {
    const bool dangling = std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec));
    throw MeshFileError(path, dangling ? "no such file (a symbolic link to a file that does not exist)" : "no such file");
  }
  if (!std::filesystem::is_regular_file(status))
    throw MeshFileError(path, "not a regular file (only regular files are read)");
  if (std::filesystem::file_size(path, ec) > kMaxMeshFileBytes && !ec)
    throw MeshFileError(path, "larger than the limit of " + std::to_string(kMaxMeshFileBytes) + " bytes");
  // access(), not an open: the file is opened once, by the reader, which refuses what it must not read.
  if (::access(path.c_str(), R_OK) != 0)
    throw MeshFileError(path, std::string("cannot be opened for reading: ") + std::strerror(errno));
}

}  // namespace

MeshFileError::MeshFileError(std::string path, std::string reason)
    : Error("mesh file '" + path + "': " + reason), path_(std::move(path)), reason_(std::move(reason)) {}

std::array<Eigen::Vector3d, 2> TriangleMesh::bounds() const {
  if (vertices.empty()) throw InvalidArgument("bounds of a mesh without vertices");
  Eigen::Vector3d lo = vertices.front(), hi = vertices.front();
  for (const Eigen::Vector3d& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

TriangleMesh TriangleMesh::scaled(const Eigen::Vector3d& scale) const {
  TriangleMesh out = *this;
  for (Eigen::Vector3d& v : out.vertices) v = v.cwiseProduct(scale);
  if (scale.prod() < 0.0)
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

TriangleMesh read_mesh_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".dae")
    throw MeshFileError(path, "unknown mesh format '" + ext + "' (STL, OBJ or DAE files are read)");
  check_file(path);
  Assimp::Importer importer;
  auto* files = new mesh_detail::BoundedIOSystem;  // the importer owns it
  importer.SetIOHandler(files);
  // Triangles only (quads and polygons split); nothing else changed.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    std::string why = std::string("cannot be read: ") + importer.GetErrorString();
    for (const std::string& r : files->refused()) why += " (not opened: " + r + ")";
    throw MeshFileError(path, why);
  }
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, ext == ".dae" ? y_up_to_z_up() : Eigen::Matrix4d::Identity(), mesh);
  for (const Eigen::Vector3d& v : mesh.vertices)
    if (!v.allFinite()) throw MeshFileError(path, "has a vertex that is not finite");
  weld(mesh);
  if (mesh.triangles.empty()) throw MeshFileError(path, "has no triangles");
  return mesh;
}

TriangleMesh load_mesh(const Mesh& mesh) {
  if (!mesh.scale.allFinite() || (mesh.scale.array() == 0.0).any()) {
    std::ostringstream os;
    os << "mesh '" << mesh.path << "': scale must be finite and non-zero, is " << mesh.scale.transpose();
    throw InvalidArgument(os.str());
  }
  TriangleMesh out = MeshCache::shared().get(mesh.path)->scaled(mesh.scale);
  for (std::size_t i = 0; i < out.vertices.size(); ++i)
    if (out.vertices[i].cwiseAbs().maxCoeff() > kMaxMeshCoordinate) {
      std::ostringstream os;
      const Eigen::Vector3d& v = out.vertices[i];
      os << "vertex " << i << " is at (" << v.x() << ", " << v.y() << ", " << v.z() << ") m";
      if (mesh.scale != Eigen::Vector3d::Ones()) os << " with the scale applied";
      os << ", beyond the +-" << kMaxMeshCoordinate << " m a mesh's coordinates may have";
      throw MeshFileError(mesh.path, os.str());
    }
  return out;
}

}  // namespace centric
