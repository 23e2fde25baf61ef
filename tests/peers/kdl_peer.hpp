// KdlArm: an Orocos KDL (1.5.x) chain of a serial arm, built independently of centric's own
// kinematics, with KDL's solvers: forward kinematics (ChainFkSolverPos_recursive), Jacobian
// (ChainJntToJacSolver), inverse kinematics (ChainIkSolverPos_NR_JL, ChainIkSolverPos_LMA),
// and, for chains built from a RobotModel, inverse dynamics (ChainIdSolver_RNE).
//
// Two ways to build the chain:
//  - from_model_file: reads the model file's DH table itself (yaml-cpp) and builds the chain with
//    KDL's own DH frames (Frame::DH for `chain: dh`, Frame::DH_Craig1989 for `chain: modified_dh`),
//    so that a cross-check does not go through centric's DH conversion (src/robot/model_file.cpp).
//  - from_robot_model: from a centric RobotModel's joints (X_PJ, axis, type) and X_LF.
//
// KDL's Segment(joint, f_tip) has the pose joint.pose(q) * f_tip: the motion comes first, the
// fixed part after it. The chains are laid out so that this reproduces each convention exactly:
//  - classic DH, X_(i-1),i = Rz(theta_i + q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) = Mz(q_i) DH_i:
//    one segment per row, Segment(RotZ or TransZ, Frame::DH(a, alpha, d, theta)); the last
//    segment's f_tip is DH_n * flange.
//  - modified DH, X_(i-1),i = Rx(alpha_i) Tx(a_i) Rz(theta_i + q_i) Tz(d_i) = Craig_i Mz(q_i): a
//    leading fixed segment with f_tip = Craig_1, then Segment(joint i, Craig_(i+1)), the last one's
//    f_tip being the flange.
//  - RobotModel: a leading fixed segment with f_tip = X_PJ(1), then Segment(joint i about/along its
//    axis, X_PJ(i+1)), the last one's f_tip being X_LF. KDL expresses a segment's inertia in its
//    tip frame: link i+1's mass properties are moved there with KDL's own Frame * inertia, and
//    the carried bodies are added to the last segment's at their pose in its tip, the flange;
//    a joint's armature is KDL's joint inertia (which ChainIdSolver_RNE adds as inertia * qdd).
// (Prismatic DH rows add q to d; Rz and Tz commute, so Tz(q) DH_i is the same transform.)
// In all three the chain's tip is the flange, and the frame right after joint i's motion is
// centric's link i frame (link_pose).
//
// Not thread-safe: KDL's solvers keep scratch state. One KdlArm per thread.
#pragma once

#include "centric/robot/inverse_dynamics.hpp"
#include "centric/robot/kinematics.hpp"

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace centric::peers {

struct KdlIkOptions {
  // ChainIkSolverPos_NR_JL (with ChainIkSolverVel_pinv as its velocity solver).
  unsigned int nr_jl_max_iterations = 1000;
  double nr_jl_eps = 1e-5;  // KDL's test: every component of the pose error twist within eps
  // Wall-time budget of one NR_JL solve [s]: the peer's forward kinematics solver (the one NR_JL
  // calls once per iteration) fails after the deadline, which makes NR_JL return
  // E_FKSOLVERPOS_FAILED. Infinity: no budget.
  double nr_jl_time_budget = std::numeric_limits<double>::infinity();
  // ChainIkSolverPos_LMA. Its stop test is |L e| < eps, L = diag(weights), e = (position error,
  // rotation vector error). KDL's default weights are 1, 1, 1, 0.01, 0.01, 0.01 (a rotation
  // tolerance 100 times the position one); all 1 makes eps hold for both.
  double lma_eps = 1e-5;
  int lma_max_iterations = 500;
  double lma_eps_joints = 1e-15;
  bool lma_default_weights = false;
};

struct KdlDynamics {
  std::vector<double> armature;      // per joint, or empty
  std::vector<CarriedBody> carried;  // on the flange
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

class KdlArm {
 public:
  /// Reads the model file (the schema of models/README.md: chain, joints with a, alpha, d, theta,
  /// type, direction, lower, upper; flange xyz/rpy) with yaml-cpp and builds the chain from KDL's
  /// DH frames (direction -1: KDL's joint scale -1, the joint turns by -q).
  /// Throws std::runtime_error on a file it cannot use.
  static KdlArm from_model_file(const std::string& path, const KdlIkOptions& options = {});
  /// From a RobotModel's joints (X_PJ, axis, type, limits) and X_LF.
  static KdlArm from_robot_model(const RobotModel& model, const KdlIkOptions& options = {},
                                 const KdlDynamics& dynamics = {});

  KdlArm(KdlArm&&) noexcept;
  KdlArm& operator=(KdlArm&&) noexcept;
  ~KdlArm();

  int dof() const;
  const KDL::Chain& chain() const;
  const KDL::JntArray& lower_limits() const;
  const KDL::JntArray& upper_limits() const;

  // --- KDL types (what a KDL user calls; used for timing) ------------------------------------
  /// ChainFkSolverPos_recursive::JntToCart: the flange (chain tip) in the base frame.
  int fk(const KDL::JntArray& q, KDL::Frame& X_BF);
  /// ChainJntToJacSolver::JntToJac: reference point the chain tip, in the base frame.
  int jacobian(const KDL::JntArray& q, KDL::Jacobian& J);
  /// ChainIkSolverPos_NR_JL::CartToJnt (joint limits, time budget of the options).
  int ik_nr_jl(const KDL::JntArray& seed, const KDL::Frame& X_BF, KDL::JntArray& q_out);
  /// ChainIkSolverPos_LMA::CartToJnt (no joint limits: KDL's LMA has none).
  int ik_lma(const KDL::JntArray& seed, const KDL::Frame& X_BF, KDL::JntArray& q_out);
  /// ChainIdSolver_RNE::CartToJnt without external wrenches (gravity of the KdlDynamics).
  int inverse_dynamics(const KDL::JntArray& q, const KDL::JntArray& qd, const KDL::JntArray& qdd, KDL::JntArray& tau);

  // --- centric types ---------------------------------------------------------------------------
  Pose flange_pose(const JointVector& q);
  /// Link i (0 <= i <= dof): the frame right after joint i's motion (0: the base).
  Pose link_pose(const JointVector& q, int link);
  /// Rows 0-2 linear, 3-5 angular, at the flange origin, in the base frame (KDL's convention too).
  Jacobian jacobian(const JointVector& q);
  JointVector inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd);

  static KDL::JntArray to_kdl(const JointVector& q);
  static JointVector from_kdl(const KDL::JntArray& q);
  static Pose to_pose(const KDL::Frame& X);
  static KDL::Frame to_frame(const Pose& X);

 private:
  struct State;
  explicit KdlArm(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

}  // namespace centric::peers
