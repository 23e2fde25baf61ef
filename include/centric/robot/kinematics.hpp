// Kinematics: forward kinematics and geometric Jacobians of a RobotModel, allocation-free.
// Constructed once from a model (it precomputes per-joint transforms with the joint axis along
// z), then evaluated many times from any number of threads (it is immutable).
#pragma once

#include "centric/robot/robot_model.hpp"

#include <span>
#include <vector>

namespace centric {

inline constexpr int kMaxDof = 10;
/// Joint values [rad or m], at most kMaxDof, never on the heap.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
/// Rows 0-2: linear velocity of the point; rows 3-5: angular velocity; one column a joint.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof>;

class Kinematics {
 public:
  /// Validates the model (ModelError) and precomputes the chain.
  explicit Kinematics(RobotModel model);

  const RobotModel& model() const { return model_; }
  int dof() const { return dof_; }

  /// X_BF: the flange in the base link frame. q.size() must equal dof() (InvalidArgument).
  Pose flange_pose(const JointVector& q) const;
  /// X_BL of link i, 0 <= i <= dof (0: the base link itself).
  Pose link_pose(const JointVector& q, int link) const;
  /// X_BL of every link (dof + 1 entries) followed by the flange: out.size() == dof + 2.
  void forward(const JointVector& q, std::span<Pose> out) const;
  /// The same as rigid transforms (rotation matrices, no quaternions): for callers that place
  /// many shapes per configuration (collision checks).
  void forward(const JointVector& q, std::span<Eigen::Isometry3d> out) const;

  /// Geometric Jacobian, in the base frame, of the frame T fixed on the flange at X_FT.
  void jacobian(const JointVector& q, Jacobian& J, const Pose& X_FT = Pose::identity()) const;
  /// Same for a frame T fixed on link `link` at X_LT; joints beyond that link give zero columns.
  void jacobian(const JointVector& q, int link, const Pose& X_LT, Jacobian& J) const;
  /// Flange pose and its Jacobian at the point X_FT in one pass (what numeric IK needs).
  Pose pose_and_jacobian(const JointVector& q, const Pose& X_FT, Jacobian& J) const;
  /// Every joint's axis (unit) and a point on it, both in the base frame, at q: joint i's point
  /// is the origin of link i + 1 (for a prismatic joint it moves with q_i). If link_rotations is
  /// not empty it receives R_BL of links 1..dof in the same pass (what dynamics needs to place
  /// the links' inertias). Non-empty spans must hold dof() entries (InvalidArgument).
  void joint_axes(const JointVector& q, std::span<Eigen::Vector3d> axes, std::span<Eigen::Vector3d> points,
                  std::span<Eigen::Matrix3d> link_rotations = {}) const;
  bool prismatic(int joint) const { return steps_[static_cast<std::size_t>(joint)].prismatic; }

  bool within_limits(const JointVector& q, double tolerance = 0.0) const;
  JointVector lower_limits() const;
  JointVector upper_limits() const;
  /// The middle of every joint range (JointLimits::middle: finite for joints without limits too).
  JointVector middle() const;

 private:
  struct Step {  // X_(link i),(joint frame rotated so that the axis is z)
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    bool prismatic;
  };
  void check_size(const JointVector& q) const;
  // Moves (R, p) from the base through the first `joints` joints, calling visit(i, R, p) with the
  // z-aligned frame of joint i after it moved.
  template <class Visit>
  void walk(const JointVector& q, int joints, Eigen::Matrix3d& R, Eigen::Vector3d& p, Visit&& visit) const;

  RobotModel model_;
  int dof_;
  std::vector<Step> steps_;              // one per joint
  std::vector<Eigen::Matrix3d> unalign_; // per joint: from the z-aligned frame to the link frame
  Eigen::Matrix3d R_flange_;             // flange in the last z-aligned frame
  Eigen::Vector3d p_flange_;
};

/// J expressed in frame A instead of B: both halves rotated by R_AB.
Jacobian express_in(const Eigen::Matrix3d& R_AB, const Jacobian& J_B);

}  // namespace centric
