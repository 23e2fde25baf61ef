// A rated payload for a robot description that gives none (URDF has no such field). The
// estimate: half of the largest load at the flange that every joint's effort limit holds
// statically, in the worst of 512 configurations spread over the joint ranges (seeded, so the
// same for every run), the arm standing upright (gravity along -z of its base) and carrying its
// own links' weight (their inertials). Half, because URDF efforts are the drives' peak torques;
// for the UR5e and the Panda the rated payload is about half of what their peak torques hold.
#pragma once

#include "centric/robot/robot_model.hpp"

#include <optional>

namespace centric {

/// [kg]; nullopt when no joint has an effort limit (nothing to estimate from).
std::optional<double> estimate_payload(const RobotModel& model);

}  // namespace centric
