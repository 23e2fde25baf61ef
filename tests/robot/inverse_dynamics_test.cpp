// InverseDynamics against Orocos KDL's ChainIdSolver_RNE (tests/peers/kdl_peer.hpp) on the
// built-in 6- and 7-axis models given seeded random link masses (the built-in models publish
// none), a rotor inertia per joint and a carried box; against a hand computation of a planar
// two-link arm; a carried body against the same mass added to the last link.
#include "support/allocation_counter.hpp"

#include "centric/error.hpp"
#include "centric/robot/inverse_dynamics.hpp"
#include "kdl_peer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace centric {
namespace {

constexpr int kSamples = 1000;
constexpr double kTol = 1e-9;  // relative, or absolute below 1 Nm
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// A valid random body: a solid box of random size and mass, turned, off the link origin.
MassProperties random_body(std::mt19937_64& rng) {
  MassProperties m = MassProperties::solid_box(uniform(rng, 0.5, 12.0), Eigen::Vector3d(uniform(rng, 0.05, 0.4),
                                                uniform(rng, 0.05, 0.4), uniform(rng, 0.05, 0.4)));
  const Eigen::Matrix3d R = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
  m.I_Com = R * m.I_Com * R.transpose();
  m.p_BCom = Eigen::Vector3d(uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2));
  return m;
}

RobotModel with_random_masses(std::string_view name, std::mt19937_64& rng) {
  RobotModel m = RobotModel::builtin(name);
  for (LinkModel& l : m.links) l.mass = random_body(rng);
  return m;
}

JointVector random_vector(int n, double lo, double hi, std::mt19937_64& rng) {
  JointVector v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(rng, lo, hi);
  return v;
}

JointVector random_within_limits(const RobotModel& m, std::mt19937_64& rng) {
  JointVector q(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    const JointLimits& l = m.joints[static_cast<std::size_t>(i)].limits;
    q[i] = uniform(rng, std::max(l.lower, -std::numbers::pi), std::min(l.upper, std::numbers::pi));
  }
  return q;
}

// Largest |a - b| / max(1, |b|) over the joints.
double relative_error(const JointVector& a, const JointVector& b) {
  double e = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
  return e;
}

class AgainstKdl : public ::testing::TestWithParam<std::string> {};

TEST_P(AgainstKdl, TorquesAgreeOnRandomMotions) {
  std::mt19937_64 rng(24);
  const RobotModel model = with_random_masses(GetParam(), rng);
  const std::vector<double> armature(static_cast<std::size_t>(model.dof()), 0.1);
  const std::vector<CarriedBody> carried{
      {MassProperties::solid_box(6.0, Eigen::Vector3d(0.3, 0.2, 0.25)),
       Pose::from_translation(0.02, -0.01, 0.125) * Pose::from_rotation(Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))) },
      {random_body(rng), Pose::from_translation(0.0, 0.05, 0.02)}};
  const Eigen::Vector3d gravity(0.3, -0.2, -9.81);  // a tilted base, so that no axis is special
  const InverseDynamics dynamics(Kinematics(model), armature, carried);
  peers::KdlArm kdl = peers::KdlArm::from_robot_model(model, {}, {armature, carried, gravity});
  double worst = 0.0, largest = 0.0;
  for (int s = 0; s < kSamples; ++s) {
    const JointVector q = random_within_limits(model, rng);
    const JointVector qd = random_vector(model.dof(), -2.0, 2.0, rng);
    const JointVector qdd = random_vector(model.dof(), -8.0, 8.0, rng);
    const JointVector ours = dynamics.torques(q, qd, qdd, gravity);
    const JointVector theirs = kdl.inverse_dynamics(q, qd, qdd);
    worst = std::max(worst, relative_error(ours, theirs));
    largest = std::max(largest, theirs.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, kTol) << GetParam();
  EXPECT_GT(largest, 50.0) << "the motions load the joints";
}

INSTANTIATE_TEST_SUITE_P(BuiltinModels, AgainstKdl, ::testing::Values("ur10e", "iiwa14", "panda"));

// Two links turning about y, point masses m1, m2 halfway along links of lengths l1, l2 (x).
RobotModel planar_two_link(double m1, double m2, double l1, double l2) {
  RobotModel m;
  m.name = "planar";
  for (int i = 0; i < 2; ++i) {
    JointModel j;
    j.name = i == 0 ? "shoulder" : "elbow";
    j.axis = Eigen::Vector3d::UnitY();
    j.X_PJ = Pose::from_translation(i == 0 ? 0.0 : l1, 0.0, 0.0);
    m.joints.push_back(j);
  }
  MassProperties p1, p2;
  p1.mass = m1;
  p1.p_BCom = Eigen::Vector3d(0.5 * l1, 0, 0);
  p2.mass = m2;
  p2.p_BCom = Eigen::Vector3d(0.5 * l2, 0, 0);
  m.links = {{"base", {}, std::nullopt, {}}, {"upper", {}, p1, {}}, {"fore", {}, p2, {}}};
  m.X_LF = Pose::from_translation(l2, 0, 0);
  return m;
}

TEST(InverseDynamics, GravityOfAPlanarArmAsComputedByHand) {
  const InverseDynamics dynamics(Kinematics(planar_two_link(3.0, 2.0, 0.5, 0.4)));
  // Stretched out horizontally: tau = -g (m1 l1/2 + m2 (l1 + l2/2)), -g m2 l2/2 (about +y,
  // turning x down is positive, so holding it up takes a negative torque).
  JointVector q = JointVector::Zero(2);
  JointVector tau = dynamics.gravity_torques(q, kGravity);
  EXPECT_NEAR(tau[0], -21.0915, 1e-12);
  EXPECT_NEAR(tau[1], -3.924, 1e-12);
  // Bent: the horizontal lever arms are l/2 cos of the absolute angles.
  q << 0.3, 0.5;
  tau = dynamics.gravity_torques(q, kGravity);
  const double x1 = 0.25 * std::cos(0.3), x2 = 0.5 * std::cos(0.3) + 0.2 * std::cos(0.8);
  EXPECT_NEAR(tau[0], -9.81 * (3.0 * x1 + 2.0 * x2), 1e-12);
  EXPECT_NEAR(tau[1], -9.81 * 2.0 * 0.2 * std::cos(0.8), 1e-12);
  // Straight up: no lever, no torque.
  q << -std::numbers::pi / 2, 0.0;
  EXPECT_LT(dynamics.gravity_torques(q, kGravity).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(InverseDynamics, ArmatureAddsItsInertiaTimesAcceleration) {
  const RobotModel model = planar_two_link(3.0, 2.0, 0.5, 0.4);
  const std::vector<double> armature{0.1, 0.25};
  const InverseDynamics bare{Kinematics(model)}, geared(Kinematics(model), armature);
  JointVector q(2), qd(2), qdd(2);
  q << 0.2, -0.7;
  qd << 1.0, -0.5;
  qdd << 3.0, -4.0;
  const JointVector d = geared.torques(q, qd, qdd, kGravity) - bare.torques(q, qd, qdd, kGravity);
  EXPECT_NEAR(d[0], 0.3, 1e-12);
  EXPECT_NEAR(d[1], -1.0, 1e-12);
}

TEST(InverseDynamics, ACarriedBodyActsAsMassOnTheLastLink) {
  std::mt19937_64 rng(7);
  RobotModel model = with_random_masses("ur10e", rng);
  model.links.back().mass.reset();
  // A 4 kg point mass 0.15 m out along the flange's z and off its axis.
  MassProperties point;
  point.mass = 4.0;
  point.p_BCom = Eigen::Vector3d(0.01, 0.0, 0.02);
  const CarriedBody held{point, Pose::from_translation(0.03, -0.02, 0.13)};
  const InverseDynamics carrying(Kinematics(model), {}, std::vector<CarriedBody>{held});
  RobotModel heavier = model;
  MassProperties on_link = point;
  on_link.p_BCom = model.X_LF * (held.X_FB * point.p_BCom);
  heavier.links.back().mass = on_link;
  const InverseDynamics loaded{Kinematics(heavier)}, empty{Kinematics(model)};
  double worst = 0.0, effect = 0.0;
  for (int s = 0; s < 200; ++s) {
    const JointVector q = random_within_limits(model, rng);
    const JointVector qd = random_vector(6, -2.0, 2.0, rng), qdd = random_vector(6, -8.0, 8.0, rng);
    const JointVector a = carrying.torques(q, qd, qdd, kGravity);
    worst = std::max(worst, relative_error(a, loaded.torques(q, qd, qdd, kGravity)));
    effect = std::max(effect, (a - empty.torques(q, qd, qdd, kGravity)).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(effect, 10.0) << "4 kg on the flange changes the torques";
  EXPECT_NEAR(carrying.last_link_mass().mass, 4.0, 0.0);
}

TEST(InverseDynamics, EvaluatesWithoutAllocating) {
  std::mt19937_64 rng(3);
  const InverseDynamics dynamics(Kinematics(with_random_masses("iiwa14", rng)));
  const JointVector q = random_vector(7, -1.0, 1.0, rng), qd = random_vector(7, -1.0, 1.0, rng);
  JointVector tau;
  dynamics.torques(q, qd, qd, kGravity, tau);
  const long before = test_support::g_allocations.load();
  for (int i = 0; i < 100; ++i) dynamics.torques(q, qd, qd, kGravity, tau);
  EXPECT_EQ(test_support::g_allocations.load(), before);
}

TEST(InverseDynamics, RefusesBadInput) {
  const Kinematics k(RobotModel::builtin("ur10e"));
  const std::vector<double> five(5, 0.1), negative{0.1, 0.1, -0.1, 0.1, 0.1, 0.1};
  EXPECT_THROW(InverseDynamics(k, five), InvalidArgument);
  try {
    InverseDynamics bad(k, negative);
    FAIL() << "a negative armature was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("armature"), std::string::npos) << e.what();
  }
  MassProperties negative_mass;
  negative_mass.mass = -1.0;
  EXPECT_THROW(InverseDynamics(k, {}, std::vector<CarriedBody>{{negative_mass, Pose::identity()}}), InvalidArgument);
  const InverseDynamics d(k);
  EXPECT_THROW((void)d.torques(JointVector::Zero(6), JointVector::Zero(5), JointVector::Zero(6), kGravity), InvalidArgument);
}

}  // namespace
}  // namespace centric
