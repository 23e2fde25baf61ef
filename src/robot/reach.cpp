#include "centric/robot/reach.hpp"

#include <algorithm>
#include <cmath>

namespace centric {

Reach::Reach(const IkSolver& ik) : ik_(&ik) {
  // Revolute joints only turn the offsets that follow them, so by the triangle inequality no
  // point of the chain gets farther from the base than the sum of their lengths.
  const RobotModel& m = ik.kinematics().model();
  for (const JointModel& j : m.joints) {
    chain_length_ += j.X_PJ.translation().norm();
    if (j.type == JointType::Prismatic) chain_length_ += std::max(std::abs(j.limits.lower), std::abs(j.limits.upper));
  }
  chain_length_ += m.X_LF.translation().norm();
}

int Reach::candidates(const Pose& X_BT, const JointVector& seed, IkSolver::Candidates& out, const Pose& X_FT,
                      const IkOptions& options) const {
  const bool valid_seed = seed.size() == ik_->kinematics().dof() && seed.allFinite();
  if (!valid_seed || !(X_BT.translation().norm() <= bound(X_FT.translation().norm()))) return 0;
  return ik_->candidates(X_BT, seed, out, X_FT, options);
}

IkResult Reach::solve(const Pose& X_BT, const JointVector& seed, const Pose& X_FT, const IkOptions& options) const {
  const bool valid_seed = seed.size() == ik_->kinematics().dof() && seed.allFinite();
  if (!valid_seed || !(X_BT.translation().norm() <= bound(X_FT.translation().norm()))) {
    IkResult r;
    r.q = seed;
    r.status = valid_seed && X_BT.translation().allFinite() ? IkStatus::Unreachable : IkStatus::InvalidInput;
    if (r.status == IkStatus::Unreachable) {
      const Pose X = ik_->kinematics().flange_pose(seed) * X_FT;
      r.position_error = translation_distance(X, X_BT);
      r.orientation_error = angular_distance(X, X_BT);
    }
    return r;
  }
  return ik_->nearest(X_BT, seed, X_FT, options);
}

}  // namespace centric
