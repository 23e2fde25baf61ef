// Readers of the elements listed in a scene file: robots, grippers, workpieces, fixtures and
// obstacles, and scene frames. Each reads one list item, reports what is wrong and returns what
// it could read (the caller throws at the end when anything was reported).
#pragma once

#include "scene/scene_names.hpp"
#include "scene/yaml_reader.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace centric::scene::detail {

struct ElementContext {
  Diagnostics& diagnostics;
  NameRegistry& names;          // the scene's one namespace
  std::string scene_directory;  // relative URDF paths are relative to it; empty: the working directory
};

/// `path` as written in the scene file: absolute, or relative to `directory` (empty: as it is).
std::string resolve_relative_to(const std::string& directory, const std::string& path);

/// `mesh: {file, scale}` of `m` as read: the file as written and resolved relative to the
/// scene's folder, the scale per axis, where `file` is. Nullopt when `mesh` is no map (reported).
std::optional<MeshFileDescription> read_mesh_keys(ElementContext& c, const MapReader& m);

RobotDescription read_robot(ElementContext& c, const YAML::Node& node, std::size_t index);
GripperDescription read_gripper(ElementContext& c, const YAML::Node& node, std::size_t index);
FrameDescription read_frame(ElementContext& c, const YAML::Node& node, std::size_t index);
WorkpieceDescription read_workpiece(ElementContext& c, const YAML::Node& node, std::size_t index);
FixtureDescription read_fixture(ElementContext& c, const YAML::Node& node, std::size_t index, bool obstacle);

}  // namespace centric::scene::detail
