// MassProperties: mass [kg], centre of mass and rotational inertia of a rigid body, expressed in
// the body's base frame B. What a manipulator must carry, and what a physics engine simulates.
#pragma once

#include <Eigen/Core>

#include <string>

namespace centric {

struct MassProperties {
  double mass = 0.0;                                            // [kg]
  Eigen::Vector3d p_BCom = Eigen::Vector3d::Zero();             // centre of mass in B [m]
  Eigen::Matrix3d I_Com = Eigen::Matrix3d::Zero();              // inertia about the com, B axes [kg m^2]

  /// Solid, uniform bodies centred at B.
  static MassProperties solid_box(double mass, const Eigen::Vector3d& size);
  static MassProperties solid_cylinder(double mass, double radius, double length);
  static MassProperties solid_sphere(double mass, double radius);

  /// Throws InvalidArgument unless mass >= 0, everything is finite and the inertia is symmetric
  /// positive semi-definite satisfying the triangle inequalities. `what` names the owner.
  void validate(const std::string& what) const;

  bool operator==(const MassProperties&) const = default;
};

class Pose;

/// b expressed in a's frame at X_AB, merged into a: masses add, the centre of mass is their
/// weighted mean, inertias move there by the parallel-axis theorem.
MassProperties merged(const MassProperties& a, const MassProperties& b, const Pose& X_AB);

}  // namespace centric
