#include "kdl_peer.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace centric::peers {
namespace {

using Clock = std::chrono::steady_clock;

// The forward kinematics solver NR_JL calls once per iteration; fails once the deadline passed.
class DeadlineFkSolver final : public KDL::ChainFkSolverPos {
 public:
  static constexpr int E_DEADLINE = -101;  // KDL: derived solvers' codes are below -100

  explicit DeadlineFkSolver(const KDL::Chain& chain) : fk_(chain) {}

  void arm(double budget_seconds) {
    armed_ = std::isfinite(budget_seconds);
    if (armed_)
      deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget_seconds));
  }

  int JntToCart(const KDL::JntArray& q_in, KDL::Frame& p_out, int segmentNr = -1) override {
    if (armed_ && Clock::now() >= deadline_) return (error = E_DEADLINE);
    return (error = fk_.JntToCart(q_in, p_out, segmentNr));
  }
  int JntToCart(const KDL::JntArray& q_in, std::vector<KDL::Frame>& p_out, int segmentNr = -1) override {
    if (armed_ && Clock::now() >= deadline_) return (error = E_DEADLINE);
    return (error = fk_.JntToCart(q_in, p_out, segmentNr));
  }
  void updateInternalDataStructures() override { fk_.updateInternalDataStructures(); }
  const char* strError(const int code) const override {
    return code == E_DEADLINE ? "time budget exhausted" : KDL::SolverI::strError(code);
  }

 private:
  KDL::ChainFkSolverPos_recursive fk_;
  bool armed_ = false;
  Clock::time_point deadline_{};
};

Eigen::Matrix<double, 6, 1> lma_weights(const KdlIkOptions& o) {
  Eigen::Matrix<double, 6, 1> L;
  if (o.lma_default_weights) {
    L << 1, 1, 1, 0.01, 0.01, 0.01;
  } else {
    L.setOnes();
  }
  return L;
}

KDL::Frame xyz_rpy_frame(double x, double y, double z, double roll, double pitch, double yaw) {
  // KDL's RPY is fixed-axis X, then Y, then Z: Rz(yaw) Ry(pitch) Rx(roll), as URDF.
  return KDL::Frame(KDL::Rotation::RPY(roll, pitch, yaw), KDL::Vector(x, y, z));
}

// --- the model file, read here rather than through centric ------------------------------------

[[noreturn]] void file_error(const std::string& path, const YAML::Node& at, const std::string& message) {
  std::string where = path;
  if (at.Mark().line >= 0) {
    where += ':';
    where += std::to_string(at.Mark().line + 1);
  }
  where += ": ";
  where += message;
  throw std::runtime_error(where);
}

double number(const std::string& path, const YAML::Node& map, const char* key, bool required, double fallback = 0.0) {
  const YAML::Node n = map[key];
  if (!n) {
    if (required) {
      std::string m = "missing key '";
      m += key;
      m += '\'';
      file_error(path, map, m);
    }
    return fallback;
  }
  return n.as<double>();
}

struct DhTable {
  bool modified = false;
  struct Row {
    std::string name;
    double a, alpha, d, theta;
    double direction;  // -1: the joint moves by -q about (along) z
    bool prismatic;
    double lower, upper;
  };
  std::vector<Row> rows;
  KDL::Frame flange = KDL::Frame::Identity();
};

DhTable read_dh_table(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  DhTable t;
  const std::string chain = root["chain"].as<std::string>("");
  if (chain == "modified_dh") {
    t.modified = true;
  } else if (chain != "dh") {
    file_error(path, root, "chain must be dh or modified_dh");
  }
  const YAML::Node joints = root["joints"];
  if (!joints || !joints.IsSequence() || joints.size() == 0) file_error(path, root, "no joints list");
  for (const YAML::Node& j : joints) {
    DhTable::Row r;
    r.name = j["name"].as<std::string>();
    r.a = number(path, j, "a", true);
    r.alpha = number(path, j, "alpha", true);
    r.d = number(path, j, "d", true);
    r.theta = number(path, j, "theta", false, 0.0);
    r.direction = number(path, j, "direction", false, 1.0);
    const std::string type = j["type"].as<std::string>("revolute");
    if (type != "revolute" && type != "prismatic") file_error(path, j, "type must be revolute or prismatic");
    r.prismatic = type == "prismatic";
    r.lower = number(path, j, "lower", true);
    r.upper = number(path, j, "upper", true);
    t.rows.push_back(r);
  }
  if (const YAML::Node f = root["flange"]) {
    double xyz[3] = {0, 0, 0};
    double rpy[3] = {0, 0, 0};
    if (f["xyz"])
      for (std::size_t i = 0; i < 3; ++i) xyz[i] = f["xyz"][i].as<double>();
    if (f["rpy"])
      for (std::size_t i = 0; i < 3; ++i) rpy[i] = f["rpy"][i].as<double>();
    t.flange = xyz_rpy_frame(xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]);
  }
  return t;
}

}  // namespace

struct KdlArm::State {
  KDL::Chain chain;
  KDL::JntArray lower, upper;
  std::vector<unsigned int> joint_segment;  // per joint: the index of its segment in the chain
  KdlIkOptions options;
  // Solvers, built once the chain is complete (they keep references to it).
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  std::unique_ptr<KDL::ChainIkSolverVel_pinv> vel;
  std::unique_ptr<DeadlineFkSolver> deadline_fk;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> nr_jl;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma;
  std::unique_ptr<KDL::ChainIdSolver_RNE> rne;
  KDL::Vector gravity{0.0, 0.0, -9.81};
  KDL::Wrenches no_wrenches;
  KDL::Frame scratch;

  void add(const KDL::Segment& segment) {
    if (segment.getJoint().getType() != KDL::Joint::Fixed) joint_segment.push_back(chain.getNrOfSegments());
    chain.addSegment(segment);
  }

  void finish(const std::vector<double>& lo, const std::vector<double>& hi) {
    const unsigned int n = chain.getNrOfJoints();
    if (n != lo.size() || n != joint_segment.size()) throw std::logic_error("KdlArm: joint count mismatch");
    lower.resize(n);
    upper.resize(n);
    for (unsigned int i = 0; i < n; ++i) {
      lower(i) = lo[i];
      upper(i) = hi[i];
    }
    fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain);
    jac = std::make_unique<KDL::ChainJntToJacSolver>(chain);
    vel = std::make_unique<KDL::ChainIkSolverVel_pinv>(chain);
    deadline_fk = std::make_unique<DeadlineFkSolver>(chain);
    nr_jl = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(chain, lower, upper, *deadline_fk, *vel,
                                                          options.nr_jl_max_iterations, options.nr_jl_eps);
    lma = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain, lma_weights(options), options.lma_eps,
                                                      options.lma_max_iterations, options.lma_eps_joints);
    rne = std::make_unique<KDL::ChainIdSolver_RNE>(chain, gravity);
    no_wrenches.assign(chain.getNrOfSegments(), KDL::Wrench::Zero());
  }
};

KdlArm::KdlArm(std::unique_ptr<State> state) : s_(std::move(state)) {}
KdlArm::KdlArm(KdlArm&&) noexcept = default;
KdlArm& KdlArm::operator=(KdlArm&&) noexcept = default;
KdlArm::~KdlArm() = default;

KdlArm KdlArm::from_model_file(const std::string& path, const KdlIkOptions& options) {
  const DhTable t = read_dh_table(path);
  auto s = std::make_unique<State>();
  s->options = options;
  std::vector<double> lo, hi;
  const std::size_t n = t.rows.size();
  const auto joint = [](const DhTable::Row& r) {
    return KDL::Joint(r.name, r.prismatic ? KDL::Joint::TransZ : KDL::Joint::RotZ, r.direction);
  };
  if (!t.modified) {
    // Mz(q_i) DH_i per row; the flange after the last row's DH frame.
    for (std::size_t i = 0; i < n; ++i) {
      const DhTable::Row& r = t.rows[i];
      KDL::Frame tip = KDL::Frame::DH(r.a, r.alpha, r.d, r.theta);
      if (i + 1 == n) tip = tip * t.flange;
      s->add(KDL::Segment(r.name + "_segment", joint(r), tip));
    }
  } else {
    // Craig_1, then Mz(q_i) Craig_(i+1), the last joint's motion followed by the flange.
    const DhTable::Row& r0 = t.rows[0];
    s->add(KDL::Segment("base_segment", KDL::Joint("base_fixed", KDL::Joint::Fixed),
                        KDL::Frame::DH_Craig1989(r0.a, r0.alpha, r0.d, r0.theta)));
    for (std::size_t i = 0; i < n; ++i) {
      const DhTable::Row& r = t.rows[i];
      KDL::Frame tip = t.flange;
      if (i + 1 < n) {
        const DhTable::Row& next = t.rows[i + 1];
        tip = KDL::Frame::DH_Craig1989(next.a, next.alpha, next.d, next.theta);
      }
      s->add(KDL::Segment(r.name + "_segment", joint(r), tip));
    }
  }
  for (const DhTable::Row& r : t.rows) {
    lo.push_back(r.lower);
    hi.push_back(r.upper);
  }
  s->finish(lo, hi);
  return KdlArm(std::move(s));
}

namespace {

KDL::RigidBodyInertia kdl_inertia(const MassProperties& m) {
  const Eigen::Matrix3d& I = m.I_Com;
  return KDL::RigidBodyInertia(m.mass, KDL::Vector(m.p_BCom.x(), m.p_BCom.y(), m.p_BCom.z()),
                               KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

}  // namespace

KdlArm KdlArm::from_robot_model(const RobotModel& model, const KdlIkOptions& options, const KdlDynamics& dynamics) {
  auto s = std::make_unique<State>();
  s->options = options;
  s->gravity = KDL::Vector(dynamics.gravity.x(), dynamics.gravity.y(), dynamics.gravity.z());
  std::vector<double> lo, hi;
  const std::size_t n = model.joints.size();
  s->add(KDL::Segment("base_segment", KDL::Joint("base_fixed", KDL::Joint::Fixed), to_frame(model.joints[0].X_PJ)));
  for (std::size_t i = 0; i < n; ++i) {
    const JointModel& j = model.joints[i];
    const KDL::Vector axis(j.axis.x(), j.axis.y(), j.axis.z());
    const double armature = dynamics.armature.empty() ? 0.0 : dynamics.armature[i];
    const KDL::Joint kj(j.name, KDL::Vector::Zero(), axis,
                        j.type == JointType::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis, 1.0, 0.0, armature);
    const KDL::Frame tip = i + 1 < n ? to_frame(model.joints[i + 1].X_PJ) : to_frame(model.X_LF);
    // Link i+1's inertia, given in its link frame, in the segment's tip frame.
    KDL::RigidBodyInertia inertia = KDL::RigidBodyInertia::Zero();
    if (const auto& m = model.links[i + 1].mass) inertia = tip.Inverse() * kdl_inertia(*m);
    if (i + 1 == n)
      for (const CarriedBody& b : dynamics.carried) inertia = inertia + to_frame(b.X_FB) * kdl_inertia(b.mass);
    s->add(KDL::Segment(j.name + "_segment", kj, tip, inertia));
    lo.push_back(j.limits.lower);
    hi.push_back(j.limits.upper);
  }
  s->finish(lo, hi);
  return KdlArm(std::move(s));
}

int KdlArm::dof() const { return static_cast<int>(s_->chain.getNrOfJoints()); }
const KDL::Chain& KdlArm::chain() const { return s_->chain; }
const KDL::JntArray& KdlArm::lower_limits() const { return s_->lower; }
const KDL::JntArray& KdlArm::upper_limits() const { return s_->upper; }

int KdlArm::fk(const KDL::JntArray& q, KDL::Frame& X_BF) { return s_->fk->JntToCart(q, X_BF); }
int KdlArm::jacobian(const KDL::JntArray& q, KDL::Jacobian& J) { return s_->jac->JntToJac(q, J); }

int KdlArm::ik_nr_jl(const KDL::JntArray& seed, const KDL::Frame& X_BF, KDL::JntArray& q_out) {
  s_->deadline_fk->arm(s_->options.nr_jl_time_budget);
  return s_->nr_jl->CartToJnt(seed, X_BF, q_out);
}

int KdlArm::ik_lma(const KDL::JntArray& seed, const KDL::Frame& X_BF, KDL::JntArray& q_out) {
  return s_->lma->CartToJnt(seed, X_BF, q_out);
}

int KdlArm::inverse_dynamics(const KDL::JntArray& q, const KDL::JntArray& qd, const KDL::JntArray& qdd,
                             KDL::JntArray& tau) {
  return s_->rne->CartToJnt(q, qd, qdd, s_->no_wrenches, tau);
}

JointVector KdlArm::inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd) {
  KDL::JntArray tau(static_cast<unsigned int>(dof()));
  if (inverse_dynamics(to_kdl(q), to_kdl(qd), to_kdl(qdd), tau) < 0) throw std::runtime_error("KDL ChainIdSolver_RNE failed");
  return from_kdl(tau);
}

Pose KdlArm::flange_pose(const JointVector& q) {
  const KDL::JntArray k = to_kdl(q);
  KDL::Frame X;
  if (fk(k, X) < 0) throw std::runtime_error("KDL ChainFkSolverPos_recursive failed");
  return to_pose(X);
}

Pose KdlArm::link_pose(const JointVector& q, int link) {
  if (link < 0 || link > dof()) throw std::out_of_range("KdlArm::link_pose: no such link");
  if (link == 0) return Pose::identity();
  const KDL::JntArray k = to_kdl(q);
  const unsigned int seg = s_->joint_segment[static_cast<std::size_t>(link - 1)];
  KDL::Frame before;  // the tip of the segment before the joint's
  if (s_->fk->JntToCart(k, before, static_cast<int>(seg)) < 0) throw std::runtime_error("KDL JntToCart failed");
  return to_pose(before * s_->chain.getSegment(seg).getJoint().pose(q[link - 1]));
}

Jacobian KdlArm::jacobian(const JointVector& q) {
  const KDL::JntArray k = to_kdl(q);
  KDL::Jacobian J(s_->chain.getNrOfJoints());
  if (jacobian(k, J) < 0) throw std::runtime_error("KDL ChainJntToJacSolver failed");
  Jacobian out(6, dof());
  out = J.data;
  return out;
}

KDL::JntArray KdlArm::to_kdl(const JointVector& q) {
  KDL::JntArray k(static_cast<unsigned int>(q.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i) k(static_cast<unsigned int>(i)) = q[i];
  return k;
}

JointVector KdlArm::from_kdl(const KDL::JntArray& q) {
  JointVector v(static_cast<Eigen::Index>(q.rows()));
  for (unsigned int i = 0; i < q.rows(); ++i) v[static_cast<Eigen::Index>(i)] = q(i);
  return v;
}

Pose KdlArm::to_pose(const KDL::Frame& X) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = X.M(r, c);
  return Pose::unchecked(Eigen::Quaterniond(R).normalized(), Eigen::Vector3d(X.p.x(), X.p.y(), X.p.z()));
}

KDL::Frame KdlArm::to_frame(const Pose& X) {
  const Eigen::Matrix3d R = X.rotation_matrix();
  const Eigen::Vector3d& p = X.translation();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

}  // namespace centric::peers
