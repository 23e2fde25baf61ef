// IkSolver: the one way the framework asks "which joint values put this frame there?". Built
// once per robot (Robot::ik()): the closed-form solver where the arm has one (UR or OPW layout,
// its self-check run once, at construction), else the numeric one from a seed. Callers above
// robot/ never choose between them.
#pragma once

#include "centric/robot/analytic_ik.hpp"

#include <optional>

namespace centric {

class IkSolver {
 public:
  /// Up to AnalyticIk::kMaxSolutions configurations; the numeric solver gives at most one.
  using Candidates = AnalyticIk::Solutions;

  /// Keeps a reference: `kinematics` must outlive this object. Throws ModelError when the model
  /// has closed-form parameters that disagree with its chain (AnalyticIk's check).
  explicit IkSolver(const Kinematics& kinematics);

  const Kinematics& kinematics() const { return *kinematics_; }
  /// Whether the closed form answers (else the numeric solver).
  bool closed_form() const { return analytic_.has_value(); }

  /// The configuration placing X_FT at X_BT nearest the seed (closed form), or the numeric
  /// solver's from the seed (`options` apply to it only; its X_FT is replaced by `X_FT`).
  IkResult nearest(const Pose& X_BT, const JointVector& seed, const Pose& X_FT = Pose::identity(),
                   const IkOptions& options = {}) const;

  /// Configurations placing X_FT at X_BT within the limits, nearest the seed first, for a
  /// caller that must skip some (a goal that collides): every closed-form solution, or the one
  /// the numeric solver converges to from the seed. out[0, n), returns n (0: none).
  int candidates(const Pose& X_BT, const JointVector& seed, Candidates& out, const Pose& X_FT = Pose::identity(),
                 const IkOptions& options = {}) const;

  /// Numeric options at the precision of a motion goal (1e-9 m and rad): where a robot must
  /// end exactly where it was told, not within the default 1e-5. Asked so, the numeric solver
  /// keeps to the seed's arm configuration (solve_ik_near).
  static IkOptions exact();
  static constexpr double kExact = 1e-9;
  static bool is_exact(const IkOptions& options);

 private:
  const Kinematics* kinematics_;
  std::optional<AnalyticIk> analytic_;
};

}  // namespace centric
