// Inverse kinematics: joint values that put a frame on the flange at a target pose.
//
// solve_ik is numeric (damped least squares with Levenberg-Marquardt steps, joint limits kept by
// projection, random restarts within a time budget) and works for any chain; for redundant arms
// it returns the solution its restarts find first from the seed, so seed-nearest behaviour comes
// from seeding with the current state. Results are typed: never a NaN, never a silent jump.
#pragma once

#include "centric/robot/kinematics.hpp"

#include <cstdint>

namespace centric {

enum class IkStatus {
  Solved,         // within both tolerances and within joint limits
  NotConverged,   // no solution found within the time budget (probably unreachable)
  Unreachable,    // proven: no joint values reach the pose (analytic solvers)
  OutsideLimits,  // solutions exist, but none within the joint limits (analytic solvers)
  InvalidInput,   // seed of the wrong size, non-finite target
};
const char* to_string(IkStatus status);

struct IkOptions {
  double position_tolerance = 1e-5;     // [m]
  double orientation_tolerance = 1e-5;  // [rad]
  double time_budget = 5e-3;            // [s] of wall time per solve
  int iterations_per_attempt = 60;      // before a restart from a random configuration
  std::uint64_t seed = 0x5eedULL;       // of the restarts' random numbers: solves are repeatable
  Pose X_FT;                            // the frame to place, on the flange (identity: the flange)
};

struct IkResult {
  IkStatus status = IkStatus::NotConverged;
  JointVector q;                   // the solution, or the best configuration found
  double position_error = 0.0;     // [m] of q
  double orientation_error = 0.0;  // [rad] of q
  int iterations = 0;
  int attempts = 0;                // 1 + restarts

  bool ok() const { return status == IkStatus::Solved; }
};

/// Joint values placing X_FT (options) at X_BT (target in the robot's base frame), starting at
/// `seed`.
IkResult solve_ik(const Kinematics& kinematics, const Pose& X_BT, const JointVector& seed, const IkOptions& options = {});

/// A precise solution (1e-9 m and rad) on the seed's branch: solve_ik to those tolerances, unless
/// that lands farther from the seed (largest joint difference, by more than 1e-3) than a solve to
/// `options`' own tolerances does; then that one. A joint pinned at its limit can keep the precise
/// solve from converging, and its restarts find a solution anywhere (a motion to an arm
/// configuration nobody checked).
IkResult solve_ik_near(const Kinematics& kinematics, const Pose& X_BT, const JointVector& seed, IkOptions options = {});

}  // namespace centric
