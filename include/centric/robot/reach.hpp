// Reach: can robot R put tool frame T at pose X? The question manipulator selection asks for
// every candidate robot, so it answers cheaply where it can: a bound on the distance from the
// base (no IK) rejects what is too far, then the robot's IkSolver (closed form where the model
// has one, else numeric).
#pragma once

#include "centric/robot/ik_solver.hpp"

namespace centric {

class Reach {
 public:
  /// `ik` must outlive this object.
  explicit Reach(const IkSolver& ik);

  /// Farthest any point at distance `tool_offset` [m] from the flange origin can be from the base
  /// origin [m]: the sum of the chain's link offsets (prismatic strokes included) plus the offset.
  /// A necessary condition only.
  double bound(double tool_offset = 0.0) const { return chain_length_ + tool_offset; }

  /// Joint values placing X_FT at X_BT (base frame) within the joint limits, nearest the seed
  /// where the closed form applies. Unreachable at once (0 iterations; q = seed and its errors)
  /// beyond bound(); InvalidInput for a seed of the wrong size or a non-finite target; else
  /// IkSolver::nearest's result (the options apply to the numeric solver).
  IkResult solve(const Pose& X_BT, const JointVector& seed, const Pose& X_FT = Pose::identity(),
                 const IkOptions& options = {}) const;
  /// IkSolver::candidates, none at once beyond bound() or for invalid input.
  int candidates(const Pose& X_BT, const JointVector& seed, IkSolver::Candidates& out,
                 const Pose& X_FT = Pose::identity(), const IkOptions& options = {}) const;
  bool can_reach(const Pose& X_BT, const JointVector& seed, const Pose& X_FT = Pose::identity(),
                 const IkOptions& options = {}) const {
    return solve(X_BT, seed, X_FT, options).ok();
  }

 private:
  const IkSolver* ik_;
  double chain_length_ = 0.0;
};

}  // namespace centric
