// torque_scaling: how much a trajectory must be slowed so that every drive stays within its
// effort limit. Slowing a trajectory in time by a speed fraction s (velocities times s,
// accelerations times s^2) scales every torque but the static one by s^2:
// tau(s) = g(q) + s^2 (tau(q, qd, qdd) - g(q)); the largest s in (0, 1] that keeps
// |tau_i| <= (1 - margin) effort_i at every control-cycle sample follows in closed form per sample.
// Where the static load alone exceeds a limit no slowing helps: the result names the joint, the
// torque it needs and its limit. A joint whose effort limit is 0 (not given) is not checked.
#pragma once

#include "centric/motion/trajectory.hpp"
#include "centric/robot/inverse_dynamics.hpp"

#include <optional>
#include <string>

namespace centric {

struct TorqueScalingOptions {
  Eigen::Vector3d gravity_B{0.0, 0.0, -9.81};  // [m/s^2] in the robot's base frame
  double cycle = 1e-3;                          // [s] sampling period, the control cycle
  double margin = 0.1;                          // share of every effort limit kept free, [0, 1)
};

/// A static load no slowing can carry: at `time` joint `joint` must hold `torque`, beyond `limit`
/// ((1 - margin) times its effort).
struct TorqueOverload {
  int joint = -1;
  std::string joint_name;
  double time = 0.0;    // [s] into the trajectory
  double torque = 0.0;  // [Nm or N], signed
  double limit = 0.0;   // [Nm or N]
  bool prismatic = false;  // the unit: N, else Nm
  /// "robot 'ur10e' joint 'elbow' must hold -171.30 Nm at 0.420 s, beyond its limit 135.00 Nm
  /// (90 % of its effort 150.00 Nm): ...": what a refusal says.
  std::string message(const std::string& robot, double margin) const;
};

struct TorqueScaling {
  /// The largest speed fraction in (0, 1] that keeps every checked drive within its limit;
  /// 0 when the static load is too much (overload is set).
  double speed_fraction = 1.0;
  int joint = -1;          // the joint that bounds it, -1 when nothing does (speed_fraction 1)
  double time = 0.0;       // [s] the sample where it does
  double worst_ratio = 0.0;  // largest |tau_i| / effort_i at full speed (no margin)
  int worst_joint = -1;
  std::optional<TorqueOverload> overload;

  bool feasible() const { return !overload.has_value(); }
};

/// Samples `trajectory` at t = 0, cycle, 2 cycle, ... up to the first cycle at or after its
/// duration. InvalidArgument if the trajectory's dof differs from the dynamics', cycle <= 0 or
/// margin outside [0, 1).
TorqueScaling torque_scaling(const InverseDynamics& dynamics, const Trajectory& trajectory,
                             const TorqueScalingOptions& options = {});

}  // namespace centric
