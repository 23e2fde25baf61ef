#include "centric/robot/ik_solver.hpp"

namespace centric {

IkSolver::IkSolver(const Kinematics& kinematics) : kinematics_(&kinematics) {
  if (AnalyticIk::applies(kinematics.model())) analytic_.emplace(kinematics);
}

IkResult IkSolver::nearest(const Pose& X_BT, const JointVector& seed, const Pose& X_FT, const IkOptions& options) const {
  if (analytic_) return analytic_->nearest(X_BT, seed, X_FT);
  IkOptions o = options;
  o.X_FT = X_FT;
  return solve_ik(*kinematics_, X_BT, seed, o);
}

int IkSolver::candidates(const Pose& X_BT, const JointVector& seed, Candidates& out, const Pose& X_FT,
                         const IkOptions& options) const {
  if (analytic_) return analytic_->all_near(X_BT, seed, out, X_FT);
  const IkResult r = nearest(X_BT, seed, X_FT, options);
  if (!r.ok()) return 0;
  out[0] = r.q;
  return 1;
}

IkOptions IkSolver::exact() {
  IkOptions o;
  o.position_tolerance = 1e-9;
  o.orientation_tolerance = 1e-9;
  return o;
}

}  // namespace centric
