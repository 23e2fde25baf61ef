// Whether a mesh a scene names can be a solid shape: its file usable and its vertices bounding
// a volume, checked as the collision checks will use it (its convex hull), so that a flat or
// unreadable mesh is refused at its `file` key when the cell is built, not while it runs.
#pragma once

#include "centric/scene/scene_description.hpp"
#include "centric/world/geometry.hpp"

#include <optional>
#include <string>

namespace centric::scene::detail {

/// Why `mesh` (scale applied) cannot be a solid shape: its file's reason (MeshFileError), or why
/// its vertices bound no volume; nullopt when it can.
std::optional<std::string> mesh_solid_problem(const Mesh& mesh);

/// Why `mesh` cannot be a shape of `owner` ("fixture 'stand': mesh 'flat.stl' (tried
/// 'cell/flat.stl'): has no volume (...): its 4 vertices lie in a plane"); nullopt when it can.
/// Reads the file once per process (load_mesh).
std::optional<std::string> mesh_shape_problem(const MeshFileDescription& mesh, const std::string& owner);

}  // namespace centric::scene::detail
