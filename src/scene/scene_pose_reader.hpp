// Poses in scene files: a mapping with optional `xyz` [m] and `rpy` [rad] or `rpy_deg` [deg]
// (zero when absent); a placement adds `parent`, a frame name (empty: the world).
#pragma once

#include "scene/yaml_reader.hpp"

#include <optional>
#include <string_view>

namespace centric::scene::detail {

inline constexpr std::string_view kPoseKeys[] = {"xyz", "rpy", "rpy_deg"};

/// The xyz and rpy | rpy_deg keys of `m` itself (it must allow them).
Pose read_pose_keys(const MapReader& m);
/// The pose mapping at `key` of `m`; nullopt when absent or not a mapping.
std::optional<Pose> read_pose(const MapReader& m, std::string_view key);
/// The placement mapping at `key` of `m`; nullopt when absent or not a mapping. Its `where` is
/// the parent's location when one is written (what the frame checks point at), else the mapping's.
std::optional<Placement> read_placement(const MapReader& m, std::string_view key);

}  // namespace centric::scene::detail
