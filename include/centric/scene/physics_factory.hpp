// A scene cell whose commands run on PhysicsControl: the ControlFactory that puts MuJoCo behind
// the cell's SimControl with every robot and gripper of the scene, the scene's following error
// limit as the drives' tracking limit. Part of centric_physics.
//
//   PhysicsControl* physics = nullptr;
//   scene::SceneCell cell(description, Pacing::as_fast_as_possible, scene::physics_factory(physics));
#pragma once

#include "centric/control/physics_control.hpp"
#include "centric/scene/scene_cell.hpp"

namespace centric::scene {

/// `made` points to the control once the cell is built; the cell owns it.
ControlFactory physics_factory(PhysicsControl*& made);

}  // namespace centric::scene
