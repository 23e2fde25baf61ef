#include "centric/robot/ik_solver.hpp"

namespace centric {

IkSolver::IkSolver(const Kinematics& kinematics) : kinematics_(&kinematics) {
  if (AnalyticIk::applies(kinematics.model())) analytic_.emplace(kinematics);
}

IkResult IkSolver::nearest(const Pose& X_BT, const JointVector& seed, const Pose& X_FT, const IkOptions& options) const {
  if (analytic_) return analytic_->nearest(X_BT, seed, X_FT);
  IkOptions o = options;
  o.X_FT = X_FT;
  if (!is_exact(o)) return solve_ik(*kinematics_, X_BT, seed, o);
  // Exact, on the seed's branch: solve_ik_near falls back to the default tolerances' solution
  // where the precise solve leaves the branch (a joint pinned on its limit, then restarts).
  o.position_tolerance = IkOptions{}.position_tolerance;
  o.orientation_tolerance = IkOptions{}.orientation_tolerance;
  return solve_ik_near(*kinematics_, X_BT, seed, o);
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
  o.position_tolerance = kExact;
  o.orientation_tolerance = kExact;
  return o;
}

bool IkSolver::is_exact(const IkOptions& o) { return o.position_tolerance <= kExact && o.orientation_tolerance <= kExact; }

}  // namespace centric
