// The lines a robot drives with a point on its flange (LIN, CIRC), and a blocked line's detour:
// a planned joint-space path to a point short of the goal, then the rest straight to the goal,
// so the piece arrives the way a line would. One function for the robot strategy, which runs
// them, and for the pick's check before its first motion, which must make them the same way.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/motion/cartesian_limits.hpp"
#include "centric/motion/cartesian_path.hpp"
#include "centric/motion/trajectory.hpp"
#include "centric/planning/assumed_state.hpp"
#include "centric/robot/joint_limits.hpp"

#include <span>
#include <string>

namespace centric {

class MotionGuard;
class Robot;

/// Who follows a path and how: the robot, the point on its flange (X_FP), its Cartesian limits,
/// the motion's speed fraction and the control cycle [s].
struct PathFollowing {
  const Robot* robot = nullptr;
  Pose X_FP;
  CartesianLimits limits;
  double speed = 1.0;
  double cycle = 1e-3;
};

/// `path` (in the robot's base frame) followed from q0: MotionError where it cannot be (a
/// singularity, the joint range). `label` names the motion kind in errors ("LIN", "CIRC").
Trajectory follow_path(const PathFollowing& how, const JointVector& q0, const CartesianPath& path,
                       const char* label = "LIN");

/// The line from q0 to X_BG (in the base) as a detour around what blocks it: the last stretch
/// first back along the line itself (by the guard's detour_approach, at most half the line),
/// else from above (`up_B`: the world's z in the base; a line that runs flat into its goal next
/// to a wall cannot end on the line). The goal is where the guard puts a joint move
/// (free_configuration's goal). PathPlanningError when the goal collides in every arm
/// configuration or no way in is free; `assumed` as in MotionGuard. Counts nothing.
Trajectory line_detour(MotionGuard& guard, const PathFollowing& how, const JointVector& q0, const Pose& X_BG,
                       const Eigen::Vector3d& up_B, std::span<const JointLimits> limits, const std::string& what,
                       const AssumedState& assumed = {});

}  // namespace centric
