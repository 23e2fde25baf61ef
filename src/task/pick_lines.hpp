// A pick planned whole before its first motion: the straight lines of a pick (onto the grip
// frame, the lift, down onto the place, the retreat) and the joint move between them (the
// transfer) are made the way the robot will make them, and, with the cell's guard, checked for
// collisions with the piece where it will be: in the gripper from the grip to the release, on
// its place for the retreat. A line into a singularity, out of the joint range, or whose goal
// collides in every arm configuration, and a transfer with no free goal or path, rule the grip
// site out now, so the selection takes the next one, instead of the pick failing half-way after
// the robot has begun to move.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/motion/cartesian_limits.hpp"
#include "centric/planning/assumed_state.hpp"
#include "centric/robot/kinematics.hpp"
#include "centric/task/manipulator.hpp"

#include <optional>
#include <string>

namespace centric {

class MotionGuard;
class PhysicalObject;

/// The pick's poses of the TCP in the robot's base frame (where each motion ends), where the
/// robot starts (its joints now) and the configuration a numeric arm's approach is sought near
/// (the one the selection judged; its steps ask for it). A robot busy with another pick starts
/// where that one leaves it, not known yet (`start_known` false): its move to the approach then
/// needs only a free goal, and is planned once the robot is free.
struct PickLines {
  Pose approach, pick, lift, above_place, place, retreat;
  JointVector q_start, arm_near;
  Eigen::Vector3d up_B = Eigen::Vector3d::UnitZ();  // the world's z in the base (detours come from above)
  bool start_known = true;
};

/// The piece and the cell the checks assume: its base in the tool's base frame once gripped
/// (X_TP), in the world once placed (X_WP); the cell up to the lift (`before`: as it is now) and
/// from the transfer on (`after`: the other robots moved on, the other picks' pieces set down).
struct PickPiece {
  const PhysicalObject* piece = nullptr;
  Pose X_TP, X_WP;
  AssumedState before, after;
};

/// How the lines are followed: the robot's Cartesian limits, the issuer's speed fraction (the
/// place line's and the transfer's), the control cycle [s], and the cell's guard (null: no
/// collision check; the transfer's goal is then the nearest arm configuration).
struct LineFollowing {
  CartesianLimits limits;
  double speed = 1.0;
  double cycle = 1e-3;
  MotionGuard* guard = nullptr;
};

/// Why the pick cannot be made whole ("the lift of box1 at grip_top: LIN ... near a
/// singularity ..."), or none. Each motion starts where the one before it ends, as when the pick
/// runs; the joint moves (to the approach, the transfer above the place) go where the robot
/// strategy would take them (MotionGuard::free_configuration's goal).
std::optional<std::string> unplannable_pick(const Manipulator& m, const PickLines& lines, const PickPiece& piece,
                                            const LineFollowing& how, const std::string& what);

}  // namespace centric
