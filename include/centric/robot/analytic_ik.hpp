// Closed-form inverse kinematics for the arm families that have one:
// - Universal Robots layout (detected from a classic DH table, RobotModel::ur);
// - ortho-parallel base with spherical wrist (OPW: KUKA, ABB, Fanuc, Staeubli 6-axis arms;
//   RobotModel::opw), after Brandstoetter, Angerer and Hofbaur (2014).
// Up to 8 solutions, every one returned; each joint is brought into its limits by whole turns
// where it can be, and solutions that cannot are dropped (reported as OutsideLimits).
//
// Conventions:
// - UR: the model's base is DH frame 0, its flange DH frame 6, q the DH joint variables.
// - OPW: theta_i = sign_i * q_i - offset_i (see OpwParameters); the paper's base frame is the
//   model's base frame. Its flange may differ from the model's flange by a constant transform.
// - The constructor checks the parametrisation against Kinematics::flange_pose at fixed joint
//   vectors: X_model(q) = X_param(q) * C for one constant C (within 1e-9 m and 1e-9 rad), else
//   ModelError. Explicit OPW parameters take precedence over a detected UR layout.
// - Whole turns: solve() picks, per joint, the value within [lower, upper] nearest 0 (ties as
//   std::round breaks them); nearest() the one nearest the seed's joint. A value within 1e-10 of
//   a limit is clamped onto it.
// - Singularities: at the wrist singularity (sin q5 = 0) one solution is returned per arm
//   configuration instead of two, with the free joint set so that q6 = 0 (UR) or q4 = 0 (OPW);
//   double roots (shoulder, elbow) are returned once. Solutions are never NaN.
#pragma once

#include "centric/robot/inverse_kinematics.hpp"

#include <array>
#include <memory>

namespace centric {

class AnalyticIk {
 public:
  static constexpr int kMaxSolutions = 8;
  using Solutions = std::array<JointVector, kMaxSolutions>;

  /// Whether the model has UR or OPW parameters (and 6 revolute joints).
  static bool applies(const RobotModel& model);
  /// Throws ModelError if !applies(model) or if the parameters disagree with the model's chain
  /// (the message names the robot and the deviation). Keeps a reference: `kinematics` must
  /// outlive this solver. Immutable afterwards: usable from any number of threads.
  explicit AnalyticIk(const Kinematics& kinematics);

  /// Writes the solutions placing the flange at X_BF (base frame) into out[0, n); returns n.
  /// Allocation-free. 0 when unreachable or when no solution fits the joint limits (or X_BF is
  /// not finite). Entries from n on are unspecified.
  int solve(const Pose& X_BF, Solutions& out) const;
  /// The solution placing X_FT at X_BT nearest to `seed` (Euclidean in joint space), or a
  /// status saying why there is none: Unreachable (no solution at all; q = seed), OutsideLimits
  /// (q = the solution nearest the seed ignoring limits), InvalidInput (seed not 6 finite
  /// values, or a non-finite pose). Position and orientation errors are those of q.
  /// Allocation-free.
  IkResult nearest(const Pose& X_BT, const JointVector& seed, const Pose& X_FT = Pose::identity()) const;
  /// Every solution within the limits placing X_FT at X_BT, each joint's whole turn nearest the
  /// seed, ordered by distance from the seed (nearest first): out[0, n), returns n (0: none, or
  /// invalid input). For a caller that must skip some (a goal that collides). Allocation-free.
  int all_near(const Pose& X_BT, const JointVector& seed, Solutions& out, const Pose& X_FT = Pose::identity()) const;

  const Kinematics& kinematics() const { return *kinematics_; }

 private:
  const Kinematics* kinematics_;
  // Private parametrisation data, defined in the source (UR or OPW, plus the constant
  // transforms between the parametrisation's frames and the model's).
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace centric
