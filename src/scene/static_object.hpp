// The object a fixture, obstacle or scene frame of a scene file describes (its shapes and
// frames), for SceneCell and for obstacles the timeline puts down while the task runs.
#pragma once

#include "centric/scene/scene_description.hpp"
#include "centric/world/object_description.hpp"
#include "scene/scene_problems.hpp"

namespace centric::scene::detail {

ObjectDescription static_object(const FixtureDescription& f);

/// Reads every mesh file of f's shapes (once per process: load_mesh caches it); false with a
/// problem at each one's `file` that cannot be a solid shape (mesh_shape_problem: unusable, or
/// bounding no volume), naming the path tried, so that the cell is not built with a shape it
/// cannot check.
bool check_meshes(const FixtureDescription& f, Problems& problems);

}  // namespace centric::scene::detail
