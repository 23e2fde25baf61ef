// Link masses from collision shapes: what a link without inertial data weighs when its collision
// shapes are filled uniformly at a density, as the physics model weighs such links (MuJoCo's
// inertia from geometry; PhysicsOptions::link_density). The built-in models publish no link
// masses: a torque check that should predict the physics' drives needs these.
#pragma once

#include "centric/robot/robot_model.hpp"

#include <span>
#include <string>

namespace centric {

/// Boxes, cylinders and spheres as solids; a capsule as a cylinder with two hemispheres, their
/// inertia as MuJoCo 2.2 computes it; meshes and shapes without volume weigh nothing. density
/// must be finite and >= 0 (InvalidArgument).
MassProperties mass_from_collision(const LinkModel& link, double density);
/// The same for any shapes in a body's frame (a gripper without mass data); `what` names the
/// body in the error.
MassProperties mass_from_geometry(std::span<const Geometry> geometry, double density, const std::string& what);

/// The model with every link that has no mass properties given mass_from_collision.
RobotModel with_collision_masses(RobotModel model, double density);

}  // namespace centric
