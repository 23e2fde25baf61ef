// The `task:` of a scene file: a list of steps, each a mapping with one key (move, grip,
// release, wait, sequence, parallel); sequence and parallel nest.
#pragma once

#include "scene/yaml_reader.hpp"

#include <cstddef>
#include <vector>

namespace centric::scene::detail {

/// Bounds on the task tree: the reader recurses once per level, and YAML aliases can make a
/// short file describe an exponentially large tree.
inline constexpr int kMaxTaskDepth = 64;
inline constexpr std::size_t kMaxTaskSteps = 10000;

/// `node` is the value of `task:` (null: no steps), `where` its location.
std::vector<TaskStep> read_task(Diagnostics& diagnostics, const YAML::Node& node, const SourceLocation& where);

}  // namespace centric::scene::detail
