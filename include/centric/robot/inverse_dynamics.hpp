// InverseDynamics: the joint torques a serial arm needs for a motion (q, qd, qdd), by the
// recursive Newton-Euler algorithm in the base frame: every link's mass properties
// (LinkModel::mass; a link without them weighs nothing), a rotor inertia per joint (armature,
// adding armature * qdd) and rigid bodies carried on the flange (a tool, a held piece). What a
// planner needs to keep every drive within its effort limit (torque_scaling.hpp).
// Constructed once, evaluated many times from any number of threads (immutable), allocation-free.
#pragma once

#include "centric/robot/kinematics.hpp"
#include "centric/world/mass_properties.hpp"

#include <array>
#include <span>
#include <vector>

namespace centric {

/// A rigid body fixed on the flange: its mass properties in its own frame B, placed at X_FB.
struct CarriedBody {
  MassProperties mass;
  Pose X_FB;
};

class InverseDynamics {
 public:
  /// armature: empty (none) or one rotor inertia per joint [kg m^2, or kg for a prismatic
  /// joint], finite and >= 0; carried bodies are validated as MassProperties. InvalidArgument
  /// naming the robot and the value otherwise.
  InverseDynamics(Kinematics kinematics, std::span<const double> armature = {},
                  std::span<const CarriedBody> carried = {});

  const Kinematics& kinematics() const { return kinematics_; }
  int dof() const { return kinematics_.dof(); }
  /// The last link's mass properties with the carried bodies merged in (in its link frame).
  const MassProperties& last_link_mass() const { return links_.back(); }

  /// tau [Nm, or N for a prismatic joint] for the motion (q, qd, qdd) under gravity_B (the
  /// gravitational acceleration in the base frame, e.g. (0, 0, -9.81) for an upright base).
  /// Sizes must be dof() (InvalidArgument); tau is resized.
  void torques(const JointVector& q, const JointVector& qd, const JointVector& qdd,
               const Eigen::Vector3d& gravity_B, JointVector& tau) const;
  JointVector torques(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                      const Eigen::Vector3d& gravity_B) const;
  /// The static part g(q): the torques that hold the arm still at q.
  JointVector gravity_torques(const JointVector& q, const Eigen::Vector3d& gravity_B) const;

 private:
  Kinematics kinematics_;
  std::array<double, kMaxDof> armature_{};
  std::vector<MassProperties> links_;  // links 1..dof, in their link frames; the last with the load
};

}  // namespace centric
