// A rated payload for a robot description that gives none (URDF has no such field). The
// estimate: half of the largest load at the flange that every joint's effort limit holds
// statically, in the worst of 512 configurations spread over the joint ranges (seeded, so the
// same for every run), the arm standing upright (gravity along -z of its base) and carrying its
// own links' weight (their inertials). Half, because URDF efforts are the drives' peak torques:
// with the UR5's published masses and joint torques it gives 4.96 kg, the UR5 is rated 5 kg;
// from the built-in models' torques alone (no link masses) it is within 0.7-1.6 x their rated
// payloads (tested).
#pragma once

#include "centric/robot/robot_model.hpp"

#include <optional>

namespace centric {

/// [kg]; nullopt when no joint has an effort limit (nothing to estimate from).
std::optional<double> estimate_payload(const RobotModel& model);

}  // namespace centric
