// The RobotModel a scene's robot entry describes: a built-in model or a URDF (base, tip and
// package folders as the entry gives them), the entry's limits and payload over the model's own,
// and documented defaults for what neither gives (limit_defaults.hpp, payload_estimate.hpp).
// Every default used is listed, for `centric check`.
#pragma once

#include "centric/robot/robot_model.hpp"
#include "centric/scene/scene_description.hpp"
#include "scene/scene_problems.hpp"

#include <optional>
#include <string>
#include <vector>

namespace centric::scene::detail {

struct LoadedRobotModel {
  RobotModel model;
  std::vector<std::string> defaults;  // "robot 'arm': joint 'j1': acceleration 4 rad/s^2 (2 x velocity)"
};

/// The model, or nullopt with the problems reported at their places in the scene file.
std::optional<LoadedRobotModel> load_robot_model(const RobotDescription& r, Problems& problems);

/// Under a collision policy other than off every robot needs collision geometry: a problem
/// naming its links when none of them has any.
void require_collision_geometry(const RobotDescription& r, const RobotModel& model, Problems& problems);

/// A problem at the robot's model key for each collision mesh of its links that cannot be a
/// solid shape (mesh_solid_problem: a flat mesh, a vertex beyond the coordinate bound), so that
/// the cell is not built with a link it cannot check.
bool check_link_meshes(const RobotDescription& r, const RobotModel& model, Problems& problems);

}  // namespace centric::scene::detail
