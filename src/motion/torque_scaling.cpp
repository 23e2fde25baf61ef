#include "centric/motion/torque_scaling.hpp"

#include "centric/error.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace centric {
namespace {

std::string fixed(double v, const char* format) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

void check(const InverseDynamics& dynamics, const Trajectory& trajectory, const TorqueScalingOptions& o) {
  const std::string who = "torque_scaling for robot '" + dynamics.kinematics().model().name + "': ";
  if (trajectory.dof() != dynamics.dof())
    throw InvalidArgument(who + "the trajectory has " + std::to_string(trajectory.dof()) + " axes, the robot " +
                          std::to_string(dynamics.dof()));
  if (!(o.cycle > 0.0) || !std::isfinite(o.cycle)) throw InvalidArgument(who + "cycle must be > 0 s, is " + fixed(o.cycle, "%g"));
  if (!(o.margin >= 0.0 && o.margin < 1.0)) throw InvalidArgument(who + "margin must be in [0, 1), is " + fixed(o.margin, "%g"));
  if (!o.gravity_B.allFinite()) throw InvalidArgument(who + "gravity must be finite");
}

// The largest s^2 in (0, 1] that keeps g + s^2 d within [-L, L], given |g| < L.
double speed_squared_bound(double g, double d, double L) {
  if (d > 0.0) return (L - g) / d;
  if (d < 0.0) return (L + g) / -d;
  return std::numeric_limits<double>::infinity();
}

}  // namespace

std::string TorqueOverload::message(const std::string& robot, double margin) const {
  const std::string unit = prismatic ? " N" : " Nm";
  const double effort = limit / (1.0 - margin);
  return "robot '" + robot + "' joint '" + joint_name + "' must hold " + fixed(torque, "%.2f") + unit + " at " +
         fixed(time, "%.3f") + " s, beyond its limit " + fixed(limit, "%.2f") + unit + " (" +
         fixed(100.0 * (1.0 - margin), "%.0f") + " % of its effort " + fixed(effort, "%.2f") + unit +
         "): no slower motion can carry this load";
}

TorqueScaling torque_scaling(const InverseDynamics& dynamics, const Trajectory& trajectory,
                             const TorqueScalingOptions& options) {
  check(dynamics, trajectory, options);
  const RobotModel& model = dynamics.kinematics().model();
  const int n = dynamics.dof();
  const double duration = trajectory.duration();
  if (!std::isfinite(duration))
    throw InvalidArgument("torque_scaling for robot '" + model.name + "': the trajectory's duration is not finite");
  TorqueScaling out;
  double u_min = 1.0;          // s^2
  double worst_static = 1.0;   // |g| / L of the worst overload so far
  JointVector q, qd, qdd, tau;
  const JointVector zero = JointVector::Zero(n);
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * options.cycle;
    trajectory.sample(t, q, qd, qdd);
    dynamics.torques(q, qd, qdd, options.gravity_B, tau);
    const JointVector g = dynamics.torques(q, zero, zero, options.gravity_B);
    for (int i = 0; i < n; ++i) {
      const JointModel& joint = model.joints[static_cast<std::size_t>(i)];
      const double effort = joint.limits.effort;
      if (!(effort > 0.0)) continue;
      const double L = (1.0 - options.margin) * effort;
      if (std::abs(tau[i]) / effort > out.worst_ratio) {
        out.worst_ratio = std::abs(tau[i]) / effort;
        out.worst_joint = i;
      }
      if (!(std::abs(g[i]) < L)) {
        if (std::abs(g[i]) / L >= worst_static) {
          worst_static = std::abs(g[i]) / L;
          out.overload = TorqueOverload{i, joint.name, t, g[i], L, joint.type == JointType::Prismatic};
        }
        continue;
      }
      const double u = speed_squared_bound(g[i], tau[i] - g[i], L);
      if (u < u_min) {
        u_min = u;
        out.joint = i;
        out.time = t;
      }
    }
    if (t >= duration) break;
  }
  out.speed_fraction = out.overload ? 0.0 : std::sqrt(u_min);
  if (out.overload) {
    out.joint = out.overload->joint;
    out.time = out.overload->time;
  }
  return out;
}

}  // namespace centric
