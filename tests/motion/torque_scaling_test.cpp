// torque_scaling: the speed fraction that keeps every drive within its effort limit, on
// one-joint arms whose torques follow by hand: a turntable (inertia only) and a pendulum (gravity
// and inertia), within limits, and a static load beyond the limit.
#include "centric/error.hpp"
#include "centric/motion/torque_scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace centric {
namespace {

// One revolute joint about `axis`, a link whose mass properties are given, the effort limit.
RobotModel one_joint(const Eigen::Vector3d& axis, const MassProperties& link, double effort) {
  RobotModel m;
  m.name = "arm";
  JointModel j;
  j.name = "shoulder";
  j.axis = axis;
  j.limits.effort = effort;
  m.joints.push_back(j);
  m.links = {{"base", {}, std::nullopt, {}}, {"link", {}, link, {}}};
  return m;
}

// A pendulum about y: 2 kg at 0.5 m along x; gravity holds it with -9.81 cos(q) Nm, its inertia
// about the axis is 0.5 kg m^2.
InverseDynamics pendulum(double effort) {
  MassProperties p;
  p.mass = 2.0;
  p.p_BCom = Eigen::Vector3d(0.5, 0.0, 0.0);
  return InverseDynamics(Kinematics(one_joint(Eigen::Vector3d::UnitY(), p, effort)));
}

// Constant acceleration a from rest at q = 0 for `duration`, slowed by speed fraction s.
Trajectory constant_acceleration(double a, double duration, double s = 1.0) {
  return SampledTrajectory::from_function(1, duration / s, 0.01, [=](double t, JointVector& q, JointVector& qd, JointVector& qdd) {
    const double u = s * t;
    q[0] = 0.5 * a * u * u;
    qd[0] = s * a * u;
    qdd[0] = s * s * a;
  });
}

TEST(TorqueScaling, TurntableInertiaScalesWithTheSquareOfTheSpeed) {
  MassProperties disc = MassProperties::solid_cylinder(4.0, 0.5, 0.1);  // Izz = 0.5 kg m^2
  const InverseDynamics table(Kinematics(one_joint(Eigen::Vector3d::UnitZ(), disc, 30.0)));
  // 100 rad/s^2 takes 50 Nm; 90 % of 30 Nm is 27: s^2 = 27 / 50.
  const TorqueScaling r = torque_scaling(table, constant_acceleration(100.0, 0.2));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.speed_fraction, std::sqrt(0.54), 1e-9);
  EXPECT_EQ(r.joint, 0);
  EXPECT_NEAR(r.worst_ratio, 50.0 / 30.0, 1e-9);
}

TEST(TorqueScaling, PendulumSlowedSoThatGravityAndInertiaFitTheLimit) {
  const InverseDynamics arm = pendulum(20.0);
  // Lifting at 40 rad/s^2 from horizontal: tau(0) = -9.81 - 0.5 * 40 = -29.81 Nm, the worst sample
  // (cos q only falls). Within 18 Nm: -9.81 + s^2 (-20) >= -18, s^2 = 8.19 / 20.
  const TorqueScaling r = torque_scaling(arm, constant_acceleration(-40.0, 0.3));
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.speed_fraction, std::sqrt(0.4095), 1e-9);
  EXPECT_EQ(r.joint, 0);
  EXPECT_DOUBLE_EQ(r.time, 0.0);
  EXPECT_NEAR(r.worst_ratio, 29.81 / 20.0, 1e-9);
  // The slowed motion uses exactly the limit at its start and never more.
  const TorqueScaling slowed = torque_scaling(arm, constant_acceleration(-40.0, 0.3, r.speed_fraction));
  EXPECT_NEAR(slowed.worst_ratio, 18.0 / 20.0, 1e-9);
  EXPECT_NEAR(slowed.speed_fraction, 1.0, 1e-9);
}

TEST(TorqueScaling, FullSpeedWhenWithinLimits) {
  const TorqueScaling r = torque_scaling(pendulum(20.0), constant_acceleration(-10.0, 0.3));
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.speed_fraction, 1.0);
  EXPECT_EQ(r.joint, -1);
  EXPECT_NEAR(r.worst_ratio, 14.81 / 20.0, 1e-9);
  // An effort of 0 (not given) is not checked.
  const TorqueScaling unknown = torque_scaling(pendulum(0.0), constant_acceleration(-400.0, 0.3));
  EXPECT_EQ(unknown.speed_fraction, 1.0);
  EXPECT_EQ(unknown.worst_joint, -1);
}

TEST(TorqueScaling, StaticOverloadIsRefusedNamingJointTorqueAndLimit) {
  // Holding 9.81 Nm against 90 % of 10 Nm: no speed helps.
  const TorqueScaling r = torque_scaling(pendulum(10.0), constant_acceleration(-1.0, 0.3));
  ASSERT_FALSE(r.feasible());
  EXPECT_EQ(r.speed_fraction, 0.0);
  EXPECT_EQ(r.overload->joint, 0);
  EXPECT_NEAR(r.overload->torque, -9.81, 1e-12);
  EXPECT_NEAR(r.overload->limit, 9.0, 1e-12);
  const std::string m = r.overload->message("arm", 0.1);
  EXPECT_NE(m.find("joint 'shoulder' must hold -9.81 Nm at 0.000 s"), std::string::npos) << m;
  EXPECT_NE(m.find("limit 9.00 Nm (90 % of its effort 10.00 Nm)"), std::string::npos) << m;
  // With no margin the same load fits (9.81 < 10), slowed.
  const TorqueScaling bare = torque_scaling(pendulum(10.0), constant_acceleration(-1.0, 0.3), {.margin = 0.0});
  ASSERT_TRUE(bare.feasible());
  EXPECT_NEAR(bare.speed_fraction, std::sqrt((10.0 - 9.81) / 0.5), 1e-9);
}

TEST(TorqueScaling, RefusesBadOptions) {
  const InverseDynamics arm = pendulum(20.0);
  const Trajectory t = constant_acceleration(-10.0, 0.3);
  EXPECT_THROW((void)torque_scaling(arm, t, {.cycle = 0.0}), InvalidArgument);
  EXPECT_THROW((void)torque_scaling(arm, t, {.margin = 1.0}), InvalidArgument);
  EXPECT_THROW((void)torque_scaling(arm, SampledTrajectory::from_function(2, 0.1, 0.01, [](double, JointVector& q, JointVector& qd, JointVector& qdd) {
    q.setZero(); qd.setZero(); qdd.setZero();
  })), InvalidArgument);
}

}  // namespace
}  // namespace centric
