#include "centric/world/mass_properties.hpp"

#include "centric/error.hpp"
#include "centric/math/pose.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace centric {
namespace {
constexpr double kTolerance = 1e-9;

// The inertia a point mass m at offset d adds about the origin: m (|d|^2 1 - d d^T).
Eigen::Matrix3d offset_inertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}
}  // namespace

MassProperties MassProperties::solid_box(double mass, const Eigen::Vector3d& size) {
  const Eigen::Vector3d s2 = size.cwiseAbs2();
  MassProperties m;
  m.mass = mass;
  m.I_Com = (mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
  return m;
}

MassProperties MassProperties::solid_cylinder(double mass, double radius, double length) {
  const double side = mass * (3.0 * radius * radius + length * length) / 12.0;
  MassProperties m;
  m.mass = mass;
  m.I_Com = Eigen::Vector3d(side, side, 0.5 * mass * radius * radius).asDiagonal();
  return m;
}

MassProperties MassProperties::solid_sphere(double mass, double radius) {
  MassProperties m;
  m.mass = mass;
  m.I_Com = Eigen::Matrix3d::Identity() * (0.4 * mass * radius * radius);
  return m;
}

void MassProperties::validate(const std::string& what) const {
  std::ostringstream os;
  os << what << ": ";
  if (!(std::isfinite(mass) && mass >= 0.0)) {
    os << "mass must be finite and >= 0 kg, is " << mass;
    throw InvalidArgument(os.str());
  }
  if (!p_BCom.allFinite() || !I_Com.allFinite()) {
    os << "centre of mass or inertia is not finite";
    throw InvalidArgument(os.str());
  }
  const double scale = std::max(1.0, I_Com.cwiseAbs().maxCoeff());
  if ((I_Com - I_Com.transpose()).cwiseAbs().maxCoeff() > kTolerance * scale) {
    os << "inertia is not symmetric";
    throw InvalidArgument(os.str());
  }
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_Com).eigenvalues();
  const double slack = kTolerance * scale;
  if (principal.minCoeff() < -slack || principal[0] + principal[1] < principal[2] - slack) {
    os << "inertia with principal moments (" << principal.transpose()
       << ") kg m^2 is not physical (negative, or violates the triangle inequality)";
    throw InvalidArgument(os.str());
  }
}

MassProperties merged(const MassProperties& a, const MassProperties& b, const Pose& X_AB) {
  const Eigen::Matrix3d R = X_AB.rotation_matrix();
  const Eigen::Vector3d cb = X_AB * b.p_BCom;
  MassProperties out;
  out.mass = a.mass + b.mass;
  if (!(out.mass > 0.0)) return out;
  out.p_BCom = (a.mass * a.p_BCom + b.mass * cb) / out.mass;
  out.I_Com = a.I_Com + offset_inertia(a.mass, a.p_BCom - out.p_BCom) + R * b.I_Com * R.transpose() +
              offset_inertia(b.mass, cb - out.p_BCom);
  return out;
}

}  // namespace centric
