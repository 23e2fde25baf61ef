// Synchronized motion of several robots with one common start and one common duration:
//  - synchronize_ptp: every robot's PTP move, all axes of all robots stretched to the slowest
//    robot's duration (rest_to_rest_with_duration per axis);
//  - plan_object_lin: an object held rigidly by several robots (each with its base pose in the
//    world and the object's frame on its flange) moves on one straight line with its rotation
//    slerped. All robots follow the same path parameter s(t), planned for the slowest of them
//    (each one's joint limits), so the object's pose, and the relative pose of the grippers, is
//    the same for all of them at every knot.
#pragma once

#include "centric/motion/cartesian_motion.hpp"
#include "centric/motion/joint_trajectory.hpp"

#include <span>
#include <string>
#include <vector>

namespace centric {

struct PtpMove {
  JointVector start, goal;
  std::span<const JointLimits> limits;  // one per axis; must outlive the call
  AxisNames names;                      // the joints' names for messages (may be empty); must outlive the call
};

/// InvalidArgument as plan_ptp (naming the move's index), or for no moves.
std::vector<JointTrajectory> synchronize_ptp(std::span<const PtpMove> moves);

struct HeldObjectArm {
  const Kinematics* kinematics = nullptr;  // must outlive the call
  const IkSolver* ik = nullptr;            // the robot's (Robot::ik()); null: one made when needed
  Pose X_WB;                               // the robot's base in the world
  JointVector q0;                          // where it is
  Pose X_FO;                               // the object's frame on its flange (the grasp)
  std::string name;                        // for messages; "" = the model's name
};

/// The object moves from its pose at q0 (which all arms must agree on within 1e-9 m and rad,
/// else MotionError inconsistent) to X_WO_target (world frame). Trajectories in the order of the
/// arms. Errors as follow_paths, naming the robot.
SynchronizedCartesianMotion plan_object_lin(std::span<const HeldObjectArm> arms, const Pose& X_WO_target,
                                            const CartesianLimits& limits = {}, const CartesianOptions& options = {});

}  // namespace centric
