// The object a fixture, obstacle or scene frame of a scene file describes (its shapes and
// frames), for SceneCell and for obstacles the timeline puts down while the task runs.
#pragma once

#include "centric/scene/scene_description.hpp"
#include "centric/world/object_description.hpp"

namespace centric::scene::detail {

ObjectDescription static_object(const FixtureDescription& f);

}  // namespace centric::scene::detail
