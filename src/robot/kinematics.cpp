#include "centric/robot/kinematics.hpp"

#include "centric/error.hpp"
#include "../math/fast_sincos.hpp"

#include <string>

namespace centric {
namespace {

// A rotation taking z onto the unit vector a (any one; the rotation about a is irrelevant).
Eigen::Matrix3d align_z_to(const Eigen::Vector3d& a) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), a).normalized().toRotationMatrix();
}

// T = T * Mz(q): a rotation about, or a translation along, the frame's own z axis.
inline void apply_joint(Eigen::Matrix3d& R, Eigen::Vector3d& p, bool prismatic, double q) {
  if (prismatic) {
    p += q * R.col(2);
    return;
  }
  double s;
  double c;
  internal::fast_sincos(q, s, c);
  const Eigen::Vector3d x = R.col(0);
  R.col(0) = c * x + s * R.col(1);
  R.col(1) = c * R.col(1) - s * x;
}

inline Pose to_pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  return Pose::unchecked(Eigen::Quaterniond(R).normalized(), p);
}

}  // namespace

Kinematics::Kinematics(RobotModel model) : model_(std::move(model)), dof_(model_.dof()) {
  model_.validate();
  Eigen::Matrix3d C_prev_T = Eigen::Matrix3d::Identity();
  for (const JointModel& j : model_.joints) {
    const Eigen::Matrix3d C = align_z_to(j.axis);
    steps_.push_back({C_prev_T * j.X_PJ.rotation_matrix() * C, C_prev_T * j.X_PJ.translation(),
                      j.type == JointType::Prismatic});
    unalign_.push_back(C.transpose());
    C_prev_T = C.transpose();
  }
  R_flange_ = C_prev_T * model_.X_LF.rotation_matrix();
  p_flange_ = C_prev_T * model_.X_LF.translation();
}

void Kinematics::check_size(const JointVector& q) const {
  if (q.size() != dof_)
    throw InvalidArgument("robot '" + model_.name + "': " + std::to_string(q.size()) + " joint values given, it has " +
                          std::to_string(dof_) + " joints");
}

template <class Visit>
void Kinematics::walk(const JointVector& q, int joints, Eigen::Matrix3d& R, Eigen::Vector3d& p, Visit&& visit) const {
  R.setIdentity();
  p.setZero();
  for (int i = 0; i < joints; ++i) {
    const Step& s = steps_[static_cast<std::size_t>(i)];
    p += R * s.p;
    R = R * s.R;
    apply_joint(R, p, s.prismatic, q[i]);
    visit(i, R, p);
  }
}

Pose Kinematics::flange_pose(const JointVector& q) const {
  check_size(q);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  walk(q, dof_, R, p, [](int, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
  return to_pose(R * R_flange_, p + R * p_flange_);
}

void Kinematics::forward(const JointVector& q, std::span<Pose> out) const {
  check_size(q);
  if (out.size() != static_cast<std::size_t>(dof_) + 2)
    throw InvalidArgument("Kinematics::forward: output must hold dof + 2 = " + std::to_string(dof_ + 2) + " poses");
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  out[0] = Pose::identity();
  walk(q, dof_, R, p, [&](int i, const Eigen::Matrix3d& R_i, const Eigen::Vector3d& p_i) {
    const auto k = static_cast<std::size_t>(i);
    out[k + 1] = to_pose(R_i * unalign_[k], p_i);
  });
  out[static_cast<std::size_t>(dof_) + 1] = to_pose(R * R_flange_, p + R * p_flange_);
}

void Kinematics::forward(const JointVector& q, std::span<Eigen::Isometry3d> out) const {
  check_size(q);
  if (out.size() != static_cast<std::size_t>(dof_) + 2)
    throw InvalidArgument("Kinematics::forward: output must hold dof + 2 = " + std::to_string(dof_ + 2) + " transforms");
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  out[0].setIdentity();
  walk(q, dof_, R, p, [&](int i, const Eigen::Matrix3d& R_i, const Eigen::Vector3d& p_i) {
    Eigen::Isometry3d& X = out[static_cast<std::size_t>(i) + 1];
    X.linear() = R_i * unalign_[static_cast<std::size_t>(i)];
    X.translation() = p_i;
    X.makeAffine();
  });
  Eigen::Isometry3d& F = out[static_cast<std::size_t>(dof_) + 1];
  F.linear() = R * R_flange_;
  F.translation() = p + R * p_flange_;
  F.makeAffine();
}

Pose Kinematics::link_pose(const JointVector& q, int link) const {
  check_size(q);
  if (link < 0 || link > dof_)
    throw InvalidArgument("robot '" + model_.name + "' has links 0.." + std::to_string(dof_) + ", not " +
                          std::to_string(link));
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  walk(q, link, R, p, [](int, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
  return link == 0 ? Pose::identity() : to_pose(R * unalign_[static_cast<std::size_t>(link - 1)], p);
}

Pose Kinematics::pose_and_jacobian(const JointVector& q, const Pose& X_FT, Jacobian& J) const {
  check_size(q);
  // Axis directions and origins of every joint in the base frame, then the tool point.
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxDof> z(3, dof_);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxDof> o(3, dof_);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  walk(q, dof_, R, p, [&](int i, const Eigen::Matrix3d& R_i, const Eigen::Vector3d& p_i) {
    z.col(i) = R_i.col(2);
    o.col(i) = p_i;
  });
  const Eigen::Matrix3d R_BF = R * R_flange_;
  const Eigen::Vector3d p_BF = p + R * p_flange_;
  const Eigen::Vector3d p_BT = p_BF + R_BF * X_FT.translation();
  J.resize(6, dof_);
  for (int i = 0; i < dof_; ++i) {
    if (steps_[static_cast<std::size_t>(i)].prismatic) {
      J.col(i) << z.col(i), Eigen::Vector3d::Zero();
    } else {
      J.col(i) << z.col(i).cross(p_BT - o.col(i)), z.col(i);
    }
  }
  return to_pose(R_BF, p_BF) * X_FT;
}

void Kinematics::joint_axes(const JointVector& q, std::span<Eigen::Vector3d> axes, std::span<Eigen::Vector3d> points,
                            std::span<Eigen::Matrix3d> link_rotations) const {
  check_size(q);
  const auto n = static_cast<std::size_t>(dof_);
  if (axes.size() != n || points.size() != n || (!link_rotations.empty() && link_rotations.size() != n))
    throw InvalidArgument("Kinematics::joint_axes: outputs must hold dof = " + std::to_string(dof_) + " entries");
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  walk(q, dof_, R, p, [&](int i, const Eigen::Matrix3d& R_i, const Eigen::Vector3d& p_i) {
    const auto k = static_cast<std::size_t>(i);
    axes[k] = R_i.col(2);
    points[k] = p_i;
    if (!link_rotations.empty()) link_rotations[k] = R_i * unalign_[k];
  });
}

void Kinematics::jacobian(const JointVector& q, Jacobian& J, const Pose& X_FT) const {
  (void)pose_and_jacobian(q, X_FT, J);
}

void Kinematics::jacobian(const JointVector& q, int link, const Pose& X_LT, Jacobian& J) const {
  const Pose X_BL = link_pose(q, link);  // checks size and range
  const Eigen::Vector3d p_BT = X_BL * X_LT.translation();
  J.setZero(6, dof_);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  walk(q, link, R, p, [&](int i, const Eigen::Matrix3d& R_i, const Eigen::Vector3d& p_i) {
    if (steps_[static_cast<std::size_t>(i)].prismatic) {
      J.col(i) << R_i.col(2), Eigen::Vector3d::Zero();
    } else {
      J.col(i) << R_i.col(2).cross(p_BT - p_i), R_i.col(2);
    }
  });
}

bool Kinematics::within_limits(const JointVector& q, double tolerance) const {
  check_size(q);
  for (int i = 0; i < dof_; ++i)
    if (!model_.joints[static_cast<std::size_t>(i)].limits.contains(q[i], tolerance)) return false;
  return true;
}

JointVector Kinematics::lower_limits() const {
  JointVector v(dof_);
  for (int i = 0; i < dof_; ++i) v[i] = model_.joints[static_cast<std::size_t>(i)].limits.lower;
  return v;
}

JointVector Kinematics::upper_limits() const {
  JointVector v(dof_);
  for (int i = 0; i < dof_; ++i) v[i] = model_.joints[static_cast<std::size_t>(i)].limits.upper;
  return v;
}

JointVector Kinematics::middle() const {
  JointVector q(dof_);
  for (int i = 0; i < dof_; ++i) q[i] = model_.joints[static_cast<std::size_t>(i)].limits.middle();
  return q;
}

Jacobian express_in(const Eigen::Matrix3d& R_AB, const Jacobian& J_B) {
  Jacobian J_A(6, J_B.cols());
  J_A.topRows<3>() = R_AB * J_B.topRows<3>();
  J_A.bottomRows<3>() = R_AB * J_B.bottomRows<3>();
  return J_A;
}

}  // namespace centric
