// centric's Kinematics against Orocos KDL 1.5 (tests/peers/kdl_peer.hpp) on the built-in models
// and on test models: flange and link poses and Jacobians to 1e-9 on 1000 seeded random joint
// vectors within limits per model; Jacobians of a tool frame against central finite differences.
//
// The KDL chains are built twice: from the model file's DH table with KDL's own DH frames (the
// peer parses the YAML itself, so centric's DH conversion is checked too) and from the RobotModel's
// joints (X_PJ, axis), which also covers models without a DH table.
#include "../support/urdf_writer.hpp"
#include "centric/error.hpp"
#include "centric/robot/kinematics.hpp"
#include "centric/robot/urdf_import.hpp"
#include "kdl_peer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace centric {
namespace {

using peers::KdlArm;

constexpr int kSamples = 1000;
constexpr double kTolM = 1e-9;
constexpr double kTolRad = 1e-9;
constexpr double kTolJacobian = 1e-9;
constexpr double kFdStep = 1e-6;
constexpr double kFdTol = 1e-6;
constexpr int kMaxReported = 5;  // failures printed per check and model
const double kPi = std::numbers::pi;

JointVector random_within_limits(const RobotModel& m, std::mt19937_64& rng) {
  JointVector q(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    const JointLimits& l = m.joints[static_cast<std::size_t>(i)].limits;
    const double lo = std::isfinite(l.lower) ? l.lower : -kPi;
    const double hi = std::isfinite(l.upper) ? l.upper : kPi;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

// prefix followed by the number (no `"lit" + std::to_string(i)`: GCC 12 -Wrestrict false positive).
std::string numbered(const char* prefix, int i) {
  std::string s(prefix);
  s += std::to_string(i);
  return s;
}

std::string joints_text(const JointVector& q) {
  std::string s = "q = [";
  char buffer[40];
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%.17g", i ? ", " : "", q[i]);
    s += buffer;
  }
  s += ']';
  return s;
}

Pose random_pose(std::mt19937_64& rng, double metres) {
  std::uniform_real_distribution<double> u(-metres, metres);
  std::normal_distribution<double> g;
  Eigen::Quaterniond r(g(rng), g(rng), g(rng), g(rng));
  r.normalize();
  return Pose(r, Eigen::Vector3d(u(rng), u(rng), u(rng)));
}

// Largest errors seen over the samples, for the report.
struct Worst {
  double pose_m = 0, pose_rad = 0, jacobian = 0;
};

// centric vs one KDL chain on kSamples random joint vectors: flange, every link, Jacobian.
void cross_check(const Kinematics& kin, KdlArm& kdl, const std::string& label, std::uint64_t seed) {
  SCOPED_TRACE(label);
  ASSERT_EQ(kdl.dof(), kin.dof());
  std::mt19937_64 rng(seed);
  Worst worst;
  int failures = 0;
  Jacobian J;
  for (int s = 0; s < kSamples; ++s) {
    const JointVector q = random_within_limits(kin.model(), rng);
    const auto compare = [&](const Pose& mine, const Pose& theirs, const std::string& what) {
      const double m = translation_distance(mine, theirs);
      const double rad = angular_distance(mine, theirs);
      worst.pose_m = std::max(worst.pose_m, m);
      worst.pose_rad = std::max(worst.pose_rad, rad);
      if ((m > kTolM || rad > kTolRad) && ++failures <= kMaxReported)
        ADD_FAILURE() << what << " differs by " << m << " m, " << rad << " rad at " << joints_text(q) << "\n  centric "
                      << mine << "\n  KDL     " << theirs;
    };
    compare(kin.flange_pose(q), kdl.flange_pose(q), "flange pose");
    for (int link = 0; link <= kin.dof(); ++link)
      compare(kin.link_pose(q, link), kdl.link_pose(q, link), numbered("pose of link ", link));
    kin.jacobian(q, J);
    const Jacobian Jk = kdl.jacobian(q);
    const double dj = (J - Jk).cwiseAbs().maxCoeff();
    worst.jacobian = std::max(worst.jacobian, dj);
    if (dj > kTolJacobian && ++failures <= kMaxReported)
      ADD_FAILURE() << "Jacobian differs by " << dj << " at " << joints_text(q) << "\ncentric\n"
                    << J << "\nKDL\n"
                    << Jk;
  }
  EXPECT_EQ(failures, 0);
  std::printf("  %-34s worst: pose %.2e m %.2e rad, Jacobian %.2e\n", label.c_str(), worst.pose_m, worst.pose_rad,
              worst.jacobian);
}

// Rotation vector of R (angle * axis), accurate for small angles.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Central differences of the pose of X_FT on the flange (or of X_LT on `link` when link >= 0).
Jacobian finite_difference_jacobian(const Kinematics& kin, const JointVector& q, const Pose& X_T, int link) {
  Jacobian J(6, kin.dof());
  const auto pose = [&](const JointVector& x) {
    return (link < 0 ? kin.flange_pose(x) : kin.link_pose(x, link)) * X_T;
  };
  for (int j = 0; j < kin.dof(); ++j) {
    JointVector qp = q, qm = q;
    qp[j] += kFdStep;
    qm[j] -= kFdStep;
    const Pose Xp = pose(qp), Xm = pose(qm);
    J.col(j).head<3>() = (Xp.translation() - Xm.translation()) / (2 * kFdStep);
    J.col(j).tail<3>() = rotation_vector(Xp.rotation_matrix() * Xm.rotation_matrix().transpose()) / (2 * kFdStep);
  }
  return J;
}

// Kinematics::jacobian with a tool X_FT (and the link version) against finite differences, and
// the tool Jacobian against KDL's after Jacobian::changeRefPoint.
void tool_jacobian_check(const Kinematics& kin, KdlArm& kdl, const std::string& label, std::uint64_t seed) {
  SCOPED_TRACE(label);
  std::mt19937_64 rng(seed);
  int failures = 0;
  double worst_fd = 0, worst_link_fd = 0, worst_kdl = 0;
  Jacobian J, JL;
  for (int s = 0; s < kSamples; ++s) {
    const JointVector q = random_within_limits(kin.model(), rng);
    const Pose X_FT = random_pose(rng, 0.3);
    kin.jacobian(q, J, X_FT);
    const double fd = (J - finite_difference_jacobian(kin, q, X_FT, -1)).cwiseAbs().maxCoeff();
    worst_fd = std::max(worst_fd, fd);
    if (fd > kFdTol && ++failures <= kMaxReported)
      ADD_FAILURE() << "tool Jacobian differs from finite differences by " << fd << " at " << joints_text(q)
                    << ", X_FT " << X_FT;

    // KDL: move the reference point from the flange to the tool point (base-frame offset).
    KDL::JntArray qk = KdlArm::to_kdl(q);
    KDL::Jacobian Jk(static_cast<unsigned int>(kin.dof()));
    ASSERT_GE(kdl.jacobian(qk, Jk), 0);
    const Pose X_BF = kin.flange_pose(q);
    const Eigen::Vector3d offset = X_BF.rotation() * X_FT.translation();
    Jk.changeRefPoint(KDL::Vector(offset.x(), offset.y(), offset.z()));
    const double dk = (J - Jacobian(Jk.data)).cwiseAbs().maxCoeff();
    worst_kdl = std::max(worst_kdl, dk);
    if (dk > kTolJacobian && ++failures <= kMaxReported)
      ADD_FAILURE() << "tool Jacobian differs from KDL's (changeRefPoint) by " << dk << " at " << joints_text(q);

    const int link = std::uniform_int_distribution<int>(0, kin.dof())(rng);
    kin.jacobian(q, link, X_FT, JL);
    const double lfd = (JL - finite_difference_jacobian(kin, q, X_FT, link)).cwiseAbs().maxCoeff();
    worst_link_fd = std::max(worst_link_fd, lfd);
    if (lfd > kFdTol && ++failures <= kMaxReported)
      ADD_FAILURE() << "Jacobian of a frame on link " << link << " differs from finite differences by " << lfd
                    << " at " << joints_text(q);
  }
  EXPECT_EQ(failures, 0);
  std::printf("  %-34s worst: tool vs FD %.2e, tool vs KDL %.2e, link vs FD %.2e\n", label.c_str(), worst_fd,
              worst_kdl, worst_link_fd);
}

std::uint64_t seed_of(const std::string& name) { return std::hash<std::string>{}(name) ^ 0x6b646cULL; }

// A model file for the test models, written to the test's temporary directory.
struct DhRowText {
  const char* name;
  double a, alpha, d, theta;
  bool prismatic;
  double lower, upper;
};

std::string write_model(const std::string& name, bool modified, const std::vector<DhRowText>& rows,
                        const double flange_xyz[3], const double flange_rpy[3]) {
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / (name + "_kdl_test.yaml");
  std::ostringstream y;
  y.precision(17);
  y << "name: " << name << "\nmanufacturer: test\npayload: 1.0\nreach: 1.0\nchain: "
    << (modified ? "modified_dh" : "dh") << "\njoints:\n";
  for (const DhRowText& r : rows) {
    y << "  - name: " << r.name << "\n    type: " << (r.prismatic ? "prismatic" : "revolute") << "\n    a: " << r.a
      << "\n    alpha: " << r.alpha << "\n    d: " << r.d << "\n    theta: " << r.theta << "\n    lower: " << r.lower
      << "\n    upper: " << r.upper << "\n    velocity: 1.0\n";
  }
  if (flange_xyz) {
    y << "flange:\n  xyz: [" << flange_xyz[0] << ", " << flange_xyz[1] << ", " << flange_xyz[2] << "]\n  rpy: ["
      << flange_rpy[0] << ", " << flange_rpy[1] << ", " << flange_rpy[2] << "]\n";
  }
  std::ofstream(path) << y.str();
  return path.string();
}

// Both KDL chains of a model file against centric's Kinematics of the same file.
void check_model_file(const std::string& path, const std::string& label) {
  const RobotModel model = RobotModel::load(path);
  const Kinematics kin(model);
  KdlArm from_dh = KdlArm::from_model_file(path);
  KdlArm from_model = KdlArm::from_robot_model(model);
  cross_check(kin, from_dh, label + " (KDL from DH)", seed_of(label));
  cross_check(kin, from_model, label + " (KDL from RobotModel)", seed_of(label) + 1);
  tool_jacobian_check(kin, from_dh, label + " (tool Jacobian)", seed_of(label) + 2);
}

const double h = kPi / 2;

// URDF import end to end: a 6-axis (UR5e) and two 7-axis arms (iiwa14, Panda) written as URDF
// (with fixed joints between the moving ones), imported through urdfdom, against KDL chains
// built from the model files' DH tables: the import shares no code with that chain.
TEST(KinematicsKdl, UrdfImportedArmsMatchKdlFromDh) {
  std::mt19937 rng(31);
  for (const char* name : {"ur5e", "iiwa14", "panda"}) {
    const RobotModel builtin = RobotModel::builtin(name);
    const std::string urdf = test_support::to_urdf(builtin, rng);
    const Kinematics imported(import_urdf(urdf, {}, std::string(name) + ".urdf"));
    ASSERT_EQ(imported.dof(), builtin.dof());
    std::string path = RobotModel::models_directory();
    path += '/';
    path += name;
    path += ".yaml";
    KdlArm from_dh = KdlArm::from_model_file(path);
    const std::string label = std::string(name) + " (URDF import vs KDL from DH)";
    cross_check(imported, from_dh, label, seed_of(label));
    tool_jacobian_check(imported, from_dh, label, seed_of(label) + 1);
  }
}

TEST(KinematicsKdl, BuiltinModels) {
  const std::vector<std::string> names = RobotModel::builtin_names();
  EXPECT_FALSE(names.empty()) << "no built-in models in " << RobotModel::models_directory();
  for (const std::string& n : names) {
    std::string path = RobotModel::models_directory();
    path += '/';
    path += n;
    path += ".yaml";
    check_model_file(path, n);
  }
}

TEST(KinematicsKdl, Ur5eDh) {
  // Universal Robots' published DH parameters of the UR5e; all joints +-2 pi.
  const double r = 2 * kPi;
  const std::string path = write_model("test_ur5e", false,
                                       {{"shoulder_pan", 0, h, 0.1625, 0, false, -r, r},
                                        {"shoulder_lift", -0.425, 0, 0, 0, false, -r, r},
                                        {"elbow", -0.3922, 0, 0, 0, false, -r, r},
                                        {"wrist_1", 0, h, 0.1333, 0, false, -r, r},
                                        {"wrist_2", 0, -h, 0.0997, 0, false, -r, r},
                                        {"wrist_3", 0, 0, 0.0996, 0, false, -r, r}},
                                       nullptr, nullptr);
  EXPECT_TRUE(RobotModel::load(path).ur.has_value());
  check_model_file(path, "test_ur5e");
}

TEST(KinematicsKdl, ModifiedDhArm) {
  // Craig's convention with theta offsets, non-zero a, alpha and d everywhere, a prismatic joint
  // and a flange with both translation and rotation.
  const double xyz[3] = {0.012, -0.034, 0.107};
  const double rpy[3] = {0.3, -0.2, 0.9};
  const std::string path = write_model("test_mdh", true,
                                       {{"j1", 0.0, 0.0, 0.333, 0.1, false, -2.9, 2.9},
                                        {"j2", 0.05, -h, 0.01, -0.4, false, -1.8, 1.8},
                                        {"j3", 0.0, h, 0.316, 0.25, false, -2.9, 2.9},
                                        {"j4", 0.0825, h, 0.02, 0.0, true, -0.1, 0.25},
                                        {"j5", -0.0825, -h, 0.384, 1.2, false, -2.9, 2.9},
                                        {"j6", 0.03, h, -0.015, -0.7, false, -0.1, 3.8},
                                        {"j7", 0.088, 0.4, 0.107, 0.3, false, -2.9, 2.9}},
                                       xyz, rpy);
  check_model_file(path, "test_mdh");
}

TEST(KinematicsKdl, ClassicDhOffsetsPrismaticFlange) {
  // Classic DH with theta offsets, a prismatic row and a flange (what the UR test does not cover).
  const double xyz[3] = {-0.02, 0.05, 0.15};
  const double rpy[3] = {-1.1, 0.6, 2.4};
  const std::string path = write_model("test_dh", false,
                                       {{"j1", 0.15, -h, 0.45, 0.3, false, -3.0, 3.0},
                                        {"j2", 0.6, 0.0, 0.0, -h, false, -2.0, 2.0},
                                        {"j3", 0.12, -h, 0.05, 0.2, true, -0.3, 0.4},
                                        {"j4", 0.0, h, 0.64, 0.0, false, -6.0, 6.0},
                                        {"j5", 0.01, -h, 0.0, -0.5, false, -2.0, 2.0},
                                        {"j6", 0.0, 0.7, 0.1, 1.0, false, -6.0, 6.0}},
                                       xyz, rpy);
  check_model_file(path, "test_dh");
}

TEST(KinematicsKdl, PrismaticAndSkewAxesFromCode) {
  // A RobotModel built in code: random joint frames, random unit axes (none along z), two
  // prismatic joints, one unbounded revolute joint, a rotated and offset flange.
  std::mt19937_64 rng(777);
  std::normal_distribution<double> g;
  RobotModel m;
  m.name = "skew";
  m.links.push_back({"skew_base", {}, std::nullopt, {}});
  const bool prismatic[7] = {false, true, false, false, true, false, false};
  for (int i = 0; i < 7; ++i) {
    JointModel j;
    j.name = numbered("j", i + 1);
    j.type = prismatic[i] ? JointType::Prismatic : JointType::Revolute;
    j.X_PJ = random_pose(rng, 0.4);
    j.axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    if (prismatic[i]) {
      j.limits.lower = -0.2;
      j.limits.upper = 0.3;
    } else if (i != 3) {
      j.limits.lower = -2.5;
      j.limits.upper = 2.8;
    }  // j4: unbounded
    j.limits.velocity = 1.0;
    m.joints.push_back(j);
    m.links.push_back({numbered("skew_link", i + 1), {}, std::nullopt, {}});
  }
  m.X_LF = random_pose(rng, 0.2);
  m.payload = 1.0;
  const Kinematics kin(m);
  KdlArm kdl = KdlArm::from_robot_model(m);
  cross_check(kin, kdl, "skew (KDL from RobotModel)", 9);
  tool_jacobian_check(kin, kdl, "skew (tool Jacobian)", 10);
}

TEST(KinematicsKdl, PeerDhChainMatchesKnownPose) {
  // Guards the peer itself: a planar 2R arm (classic DH) at known joint values.
  const std::string path = write_model("planar", false,
                                       {{"j1", 0.5, 0, 0, 0, false, -3, 3}, {"j2", 0.3, 0, 0, 0, false, -3, 3}},
                                       nullptr, nullptr);
  KdlArm kdl = KdlArm::from_model_file(path);
  JointVector q(2);
  q << h, -h;
  const Pose X = kdl.flange_pose(q);
  EXPECT_TRUE(X.is_approx(Pose::from_translation(0.3, 0.5, 0.0), 1e-12, 1e-12)) << X;
  EXPECT_TRUE(kdl.link_pose(q, 2).is_approx(Pose::from_xyz_rpy(0, 0.5, 0, 0, 0, 0), 1e-12, 1e-12))
      << kdl.link_pose(q, 2);
}

// joint_axes: every joint's axis and point, and the link rotations, against KDL's link frames
// (the frame after joint i's motion is link i + 1, its origin on the axis).
TEST(KinematicsKdl, JointAxesAndPointsMatchKdlLinkFrames) {
  for (const char* name : {"ur10e", "iiwa14", "panda"}) {
    const RobotModel model = RobotModel::builtin(name);
    const Kinematics k(model);
    KdlArm kdl = KdlArm::from_robot_model(model);
    std::mt19937_64 rng(11);
    std::vector<Eigen::Vector3d> axes(static_cast<std::size_t>(k.dof())), points(axes.size());
    std::vector<Eigen::Matrix3d> rotations(axes.size());
    double worst = 0.0;
    for (int s = 0; s < 100; ++s) {
      const JointVector q = random_within_limits(model, rng);
      k.joint_axes(q, axes, points, rotations);
      for (int i = 0; i < k.dof(); ++i) {
        const auto u = static_cast<std::size_t>(i);
        const Pose X = kdl.link_pose(q, i + 1);
        const Eigen::Vector3d axis = X.rotation_matrix() * model.joints[u].axis;
        worst = std::max({worst, (axes[u] - axis).norm(), (points[u] - X.translation()).norm(),
                          (rotations[u] - X.rotation_matrix()).norm()});
      }
    }
    EXPECT_LE(worst, 1e-9) << name;
    EXPECT_THROW(k.joint_axes(JointVector::Zero(k.dof()), std::span(axes).first(1), points), InvalidArgument) << name;
  }
}

}  // namespace
}  // namespace centric
