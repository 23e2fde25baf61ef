// The straight lines of a pick (onto the grip frame, the lift, down onto the place, the
// retreat), followed the way the robot will follow them before the pick is chosen: a line that
// runs into a singularity or out of the joint limits rules the grip site out now, so the
// selection takes the next one, instead of the pick failing at 90 % of a line after the robot
// has begun to move.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/motion/cartesian_limits.hpp"
#include "centric/robot/kinematics.hpp"
#include "centric/task/manipulator.hpp"

#include <optional>
#include <string>

namespace centric {

class MotionGuard;

/// The pick's poses of the TCP in the robot's base frame (where each motion ends), and the arm
/// configuration at the approach, where the first line starts.
struct PickLines {
  Pose pick, lift, above_place, place, retreat;
  JointVector q_approach;
};

/// How the lines are followed: the robot's Cartesian limits, the issuer's speed fraction (the
/// place line's), the control cycle [s], and the guard that chooses the transfer's arm
/// configuration as the robot strategy does (null: the nearest).
struct LineFollowing {
  CartesianLimits limits;
  double speed = 1.0;
  double cycle = 1e-3;
  MotionGuard* guard = nullptr;
};

/// Why one of the lines cannot be followed ("the lift of box1 at grip_top: LIN ... near a
/// singularity ..."), or none. Each starts where the motion before it ends, as when the pick
/// runs: the transfer to above the place goes to the arm configuration nearest the end of the
/// lift (of those free, with a guard).
std::optional<std::string> unfollowable_line(const Manipulator& m, const PickLines& lines, const LineFollowing& how,
                                             const std::string& what);

}  // namespace centric
