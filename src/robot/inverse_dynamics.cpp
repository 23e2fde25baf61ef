#include "centric/robot/inverse_dynamics.hpp"

#include "centric/error.hpp"

#include <cmath>
#include <string>

namespace centric {
namespace {

void check_motion_size(const Kinematics& k, const JointVector& v, const char* what) {
  if (v.size() != k.dof())
    throw InvalidArgument("robot '" + k.model().name + "': " + std::to_string(v.size()) + " joint " + what +
                          " given, it has " + std::to_string(k.dof()) + " joints");
}

}  // namespace

InverseDynamics::InverseDynamics(Kinematics kinematics, std::span<const double> armature,
                                 std::span<const CarriedBody> carried)
    : kinematics_(std::move(kinematics)) {
  const RobotModel& model = kinematics_.model();
  const std::string who = "robot '" + model.name + "'";
  const auto n = static_cast<std::size_t>(model.dof());
  if (!armature.empty() && armature.size() != n)
    throw InvalidArgument(who + ": " + std::to_string(armature.size()) + " armature values given, it has " +
                          std::to_string(n) + " joints");
  for (std::size_t i = 0; i < armature.size(); ++i) {
    if (!(std::isfinite(armature[i]) && armature[i] >= 0.0))
      throw InvalidArgument(who + " joint '" + model.joints[i].name + "': armature must be finite and >= 0, is " +
                            std::to_string(armature[i]));
    armature_[i] = armature[i];
  }
  for (std::size_t i = 1; i <= n; ++i) links_.push_back(model.links[i].mass.value_or(MassProperties{}));
  for (std::size_t b = 0; b < carried.size(); ++b) {
    carried[b].mass.validate(who + " carried body " + std::to_string(b));
    links_.back() = merged(links_.back(), carried[b].mass, model.X_LF * carried[b].X_FB);
  }
}

void InverseDynamics::torques(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                              const Eigen::Vector3d& gravity_B, JointVector& tau) const {
  check_motion_size(kinematics_, qd, "velocities");
  check_motion_size(kinematics_, qdd, "accelerations");
  const int n = dof();
  const auto un = static_cast<std::size_t>(n);
  std::array<Eigen::Vector3d, kMaxDof> z, p, F, N;
  std::array<Eigen::Matrix3d, kMaxDof> R;
  kinematics_.joint_axes(q, std::span(z.data(), un), std::span(p.data(), un), std::span(R.data(), un));
  // Outwards: each link's angular velocity w and acceleration dw, the linear acceleration a of
  // its origin (the base accelerating against gravity stands for gravity), and the force F and
  // moment N about its origin that its own motion takes.
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), dw = Eigen::Vector3d::Zero(), a = -gravity_B;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const Eigen::Vector3d r = p[uk] - origin;
    a += dw.cross(r) + w.cross(w.cross(r));
    if (kinematics_.prismatic(k)) {
      a += 2.0 * w.cross(qd[k] * z[uk]) + qdd[k] * z[uk];
    } else {
      dw += qdd[k] * z[uk] + w.cross(qd[k] * z[uk]);
      w += qd[k] * z[uk];
    }
    origin = p[uk];
    const MassProperties& m = links_[uk];
    const Eigen::Vector3d c = R[uk] * m.p_BCom;
    F[uk] = m.mass * (a + dw.cross(c) + w.cross(w.cross(c)));
    const Eigen::Matrix3d I = R[uk] * m.I_Com * R[uk].transpose();
    N[uk] = I * dw + w.cross(I * w) + c.cross(F[uk]);
  }
  // Inwards: the wrench each joint transmits, about its link's origin, projected on its axis.
  tau.resize(n);
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int k = n - 1; k >= 0; --k) {
    const auto uk = static_cast<std::size_t>(k);
    if (k + 1 < n) moment += (p[uk + 1] - p[uk]).cross(f);
    f += F[uk];
    moment += N[uk];
    tau[k] = (kinematics_.prismatic(k) ? z[uk].dot(f) : z[uk].dot(moment)) + armature_[uk] * qdd[k];
  }
}

JointVector InverseDynamics::torques(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                     const Eigen::Vector3d& gravity_B) const {
  JointVector tau;
  torques(q, qd, qdd, gravity_B, tau);
  return tau;
}

JointVector InverseDynamics::gravity_torques(const JointVector& q, const Eigen::Vector3d& gravity_B) const {
  const JointVector zero = JointVector::Zero(q.size());
  return torques(q, zero, zero, gravity_B);
}

}  // namespace centric
