#include "centric/motion/synchronize.hpp"

#include "centric/error.hpp"
#include "centric/motion/cartesian_error.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <string>

namespace centric {

std::vector<JointTrajectory> synchronize_ptp(std::span<const PtpMove> moves) {
  if (moves.empty()) throw InvalidArgument("synchronize_ptp: no moves");
  std::vector<JointTrajectory> out;
  out.reserve(moves.size());
  double T = 0.0;
  for (std::size_t m = 0; m < moves.size(); ++m) {
    try {
      out.push_back(plan_ptp(moves[m].start, moves[m].goal, moves[m].limits, moves[m].names));
    } catch (const InvalidArgument& e) {
      std::string msg = "synchronize_ptp: move ";
      msg += std::to_string(m);
      msg += ": ";
      msg += e.what();
      throw InvalidArgument(msg);
    }
    T = std::max(T, out.back().duration());
  }
  std::array<AxisProfile, kMaxDof> axes{};
  for (std::size_t m = 0; m < moves.size(); ++m) {
    const PtpMove& move = moves[m];
    const int dof = static_cast<int>(move.start.size());
    for (int i = 0; i < dof; ++i)
      axes[static_cast<std::size_t>(i)] =
          rest_to_rest_with_duration(move.start[i], move.goal[i], move.limits[static_cast<std::size_t>(i)], T);
    out[m] = JointTrajectory(std::span<const AxisProfile>(axes.data(), static_cast<std::size_t>(dof)), T);
  }
  return out;
}

SynchronizedCartesianMotion plan_object_lin(std::span<const HeldObjectArm> arms, const Pose& X_WO_target,
                                            const CartesianLimits& limits, const CartesianOptions& options) {
  limits.check();
  if (arms.empty()) throw InvalidArgument("plan_object_lin: no arms");
  std::vector<CartesianTask> tasks(arms.size());
  Pose X_WO0;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const HeldObjectArm& arm = arms[i];
    if (arm.kinematics == nullptr || arm.q0.size() != arm.kinematics->dof()) {
      std::string msg = "plan_object_lin: arm ";
      msg += std::to_string(i);
      msg += " has no kinematics or a q0 of the wrong size";
      throw InvalidArgument(msg);
    }
    const Pose X_WO = arm.X_WB * arm.kinematics->flange_pose(arm.q0) * arm.X_FO;
    if (i == 0) X_WO0 = X_WO;
    const double dp = translation_distance(X_WO, X_WO0), dr = angular_distance(X_WO, X_WO0);
    if (dp > 1e-9 || dr > 1e-9) {
      MotionFailure f;
      f.reason = MotionFailure::Reason::inconsistent;
      f.robot = arm.name.empty() ? arm.kinematics->model().name : arm.name;
      f.value = std::max(dp, dr);
      f.limit = 1e-9;
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    " (robot %zu) holds the object %.3g m and %.3g rad away from where robot 1 holds it", i + 1, dp,
                    dr);
      std::string msg = "LIN of a held object: ";
      msg += f.robot;
      msg += buf;
      throw MotionError(msg, f);
    }
  }
  const CartesianPath world = CartesianPath::line(X_WO0, X_WO_target);
  for (std::size_t i = 0; i < arms.size(); ++i) {
    CartesianTask& t = tasks[i];
    t.kinematics = arms[i].kinematics;
    t.ik = arms[i].ik;
    t.q0 = arms[i].q0;
    t.X_FT = arms[i].X_FO;
    t.name = arms[i].name;
    t.path = world.transformed(arms[i].X_WB.inverse());
  }
  JointLimits s;
  s.velocity = s.acceleration = s.jerk = std::numeric_limits<double>::infinity();
  if (world.length() > 0.0 || world.angle() > 0.0) s = path_parameter_limits(limits, world.length(), world.angle());
  return follow_paths(tasks, s, options, "LIN of a held object");
}

}  // namespace centric
