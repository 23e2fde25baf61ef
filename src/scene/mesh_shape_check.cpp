#include "scene/mesh_shape_check.hpp"

#include "centric/world/triangle_mesh.hpp"
#include "internal/concat.hpp"
#include "planning/convex_hull.hpp"

namespace centric::scene::detail {

std::optional<std::string> mesh_solid_problem(const Mesh& mesh) {
  try {
    std::string why;
    if (!collision_detail::try_convex_hull(load_mesh(mesh).vertices, why)) return why;
  } catch (const MeshFileError& e) {
    return e.reason();
  }
  return std::nullopt;
}

std::optional<std::string> mesh_shape_problem(const MeshFileDescription& mesh, const std::string& owner) {
  try {
    if (auto why = mesh_solid_problem(Mesh{mesh.resolved, mesh.scale}))
      return internal::cat(owner, ": mesh '", mesh.file, "' (tried '", mesh.resolved, "'): ", *why);
  } catch (const Error& e) {
    return internal::cat(owner, ": ", e.what());  // a scale that is not finite and non-zero: it says so
  }
  return std::nullopt;
}

}  // namespace centric::scene::detail
