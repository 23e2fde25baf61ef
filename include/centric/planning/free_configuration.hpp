// Choosing the free IK branch: of the joint configurations that put a point on the flange at a
// pose, the one nearest the seed where the robot collides with nothing (an arm reaching over a
// box with its elbow down hits it; elbow up it does not). Against a CollisionWorld as last read.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/robot/kinematics.hpp"
#include "centric/planning/collision_world.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace centric {

class Robot;

struct FreeConfiguration {
  std::optional<JointVector> q;         // none: every solution collides, or there is none
  std::optional<JointVector> nearest;   // the solution nearest the seed, free or not
  std::vector<CollisionPair> blocking;  // none free: what the nearest solution collides with

  /// Where a joint move to the pose goes: the free solution, else the nearest (whose collision
  /// the move's check then reports); none: the pose is out of reach.
  const std::optional<JointVector>& goal() const { return q ? q : nearest; }
};

/// X_FP: the point on the flange; X_BG: where it goes, in the base. Every closed-form solution
/// where the arm has them, else the numeric one from the seed (Robot::ik()).
FreeConfiguration free_configuration(const CollisionWorld& world, const Robot& robot, const Pose& X_BG,
                                     const JointVector& seed, const Pose& X_FP);

/// The index of the first of `candidates` where `robot` collides with nothing; none: all do.
std::optional<std::size_t> first_free(const CollisionWorld& world, const Robot& robot,
                                      std::span<const JointVector> candidates);

}  // namespace centric
