// Reading scene files: YAML (yaml-cpp) into a SceneDescription, strictly. Unknown keys, wrong
// types, missing required keys, negative or non-finite sizes and masses, duplicate names and
// malformed task steps are all errors; parsing goes on after an error where it can, so one
// SceneError reports them together. Which frames exist and whether they form a cycle is checked
// when the scene is built (check_scene / SceneCell), since that needs the robot models.
#pragma once

#include "centric/scene/scene_description.hpp"

#include <string>
#include <string_view>

namespace centric::scene {

/// Parses scene text; `file` names it in diagnostics and resolves relative URDF paths.
/// Throws SceneError.
SceneDescription parse_scene(std::string_view text, const std::string& file);

/// Reads and parses a file and the task files it names (scene_limits.hpp: only regular files
/// of a bounded size, task files at most kMaxTaskFileDepth deep and without cycles); checks
/// that its URDF and mesh files are such files. SceneError also when a file cannot be read.
SceneDescription load_scene(const std::string& path);

/// load_scene for scene text already in memory, as if read from `file` (which names it in
/// diagnostics and is where its relative paths start): the same size bound, checks of its
/// URDF and mesh files, and its task files read.
SceneDescription load_scene_text(std::string_view text, const std::string& file);

}  // namespace centric::scene
