// Blending: PTP-PTP (joint radius), LIN-LIN and LIN-PTP (Cartesian radius) are shorter than
// stop-and-go, do not stop near the via point, stay within the joint limits (stop-and-go when no
// transition can) and end exactly at the second motion's goal.
#include "centric/motion/blend.hpp"

#include "centric/error.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/motion/lin.hpp"
#include "centric/robot/model_limits.hpp"

#include "cartesian_checks.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

namespace centric {
namespace {

using test_support::model_limits;
using test_support::throws;

JointVector q6(double a, double b, double c, double d, double e, double f) {
  JointVector q(6);
  q << a, b, c, d, e, f;
  return q;
}

// The speed where the blend passes closest to the via point.
double speed_nearest(const Trajectory& t, const JointVector& via) {
  JointVector q, qd, qdd;
  double best = std::numeric_limits<double>::infinity(), speed = 0.0;
  for (double s = 0.0; s <= t.duration(); s += 1e-3) {
    t.sample(s, q, qd, qdd);
    if ((q - via).norm() < best) {
      best = (q - via).norm();
      speed = qd.norm();
    }
  }
  return speed;
}

void expect_good_blend(const BlendedMotion& b, const Trajectory& first, const Trajectory& second,
                       std::span<const JointLimits> limits) {
  EXPECT_GT(b.transition, 0.0);
  EXPECT_GT(b.saved, 0.01);
  EXPECT_NEAR(b.trajectory.duration(), first.duration() + second.duration() - b.saved, 1e-9);
  const TrajectoryViolation v = validate(b.trajectory, limits);
  EXPECT_TRUE(v.ok()) << to_string(v.kind) << " axis " << v.axis << " " << v.value << " > " << v.limit;
  EXPECT_LT((b.trajectory.goal() - second.goal()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((b.trajectory.start() - first.start()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(speed_nearest(b.trajectory, first.goal()), 1e-2);
  JointVector q, qd, qdd;
  b.trajectory.sample(b.trajectory.duration(), q, qd, qdd);
  EXPECT_LT(qd.norm(), 1e-12);
}

// Moves planned at 70% of the acceleration and jerk limits (as at a reduced override): the
// transition has room to keep the full limits.
std::vector<JointLimits> reduced(std::vector<JointLimits> l) {
  for (JointLimits& j : l) {
    j.acceleration *= 0.7;
    j.jerk *= 0.7;
  }
  return l;
}

// A UR10e's PTPs a -> b -> c, b the corner, and the arm's limits.
struct PtpCorner {
  std::vector<JointLimits> limits = model_limits(Kinematics(RobotModel::builtin("ur10e")));
  JointVector a = q6(0.0, -1.6, 1.7, -1.4, -1.5, 0.4), b = q6(0.8, -1.2, 1.2, -1.6, -1.4, 0.9),
              c = q6(1.4, -1.7, 1.9, -1.2, -1.6, 0.2);
};

TEST(Blend, PtpToPtpByJointDistance) {
  const PtpCorner corner;
  const auto& [limits, a, b, c] = corner;
  const Trajectory first = plan_ptp(a, b, reduced(limits)), second = plan_ptp(b, c, reduced(limits));
  const BlendedMotion m = blend(first, second, 0.3, limits);
  expect_good_blend(m, first, second, limits);
  std::printf("PTP-PTP: %.3f s blended vs %.3f s stop-and-go (transition %.3f s, %d tries)\n", m.trajectory.duration(),
              first.duration() + second.duration(), m.transition, m.tries);
}

TEST(Blend, TimeOptimalPtpsAtTheJerkLimitFallBackToStopAndGo) {
  // Both moves end and start with a jerk phase at the limit: no transition keeps the limits, so
  // the blend stops at the via point rather than exceed them.
  const PtpCorner corner;
  const auto& [limits, a, b, c] = corner;
  const Trajectory first = plan_ptp(a, b, limits), second = plan_ptp(b, c, limits);
  const BlendedMotion m = blend(first, second, 0.3, limits);
  EXPECT_TRUE(validate(m.trajectory, limits).ok());
  EXPECT_EQ(m.transition, 0.0);
  EXPECT_LT((m.trajectory.goal() - c).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE(m.trajectory.duration(), first.duration() + second.duration() + 3e-3);  // held to whole cycles
}

// The largest change of velocity and acceleration [per s, per s^2] across t (C1, C2 continuity).
std::pair<double, double> jump_at(const Trajectory& t, double at) {
  JointVector q0, qd0, qdd0, q1, qd1, qdd1;
  t.sample(at - 1e-7, q0, qd0, qdd0);
  t.sample(at + 1e-7, q1, qd1, qdd1);
  return {(qd1 - qd0).cwiseAbs().maxCoeff(), (qdd1 - qdd0).cwiseAbs().maxCoeff()};
}

TEST(Blend, TimeOptimalPtpsBlendIntoTheSecondFromTheMovingState) {
  // The same two time-optimal PTPs: blended into the second as a PTP from the moving state where
  // the first enters the radius, they do not stop, keep every limit at every cycle and are
  // shorter than stop-and-go.
  const PtpCorner corner;
  const auto& [limits, a, b, c] = corner;
  const Trajectory first = plan_ptp(a, b, limits), second = plan_ptp(b, c, limits);
  const double radius = 0.3;
  const BlendedMotion m = blend_into_ptp(first, c, radius, limits);
  ASSERT_GT(m.transition, 0.0);
  const double stop_and_go = first.duration() + second.duration();
  EXPECT_GT(m.saved, 0.1) << m.trajectory.duration() << " s vs " << stop_and_go << " s";
  EXPECT_NEAR(m.trajectory.duration(), std::ceil((m.leave_time + m.transition) / 1e-3 - 1e-9) * 1e-3, 1e-9);
  const TrajectoryViolation v = validate(m.trajectory, limits);
  EXPECT_TRUE(v.ok()) << to_string(v.kind) << " axis " << v.axis << " " << v.value << " > " << v.limit;
  EXPECT_LT((m.trajectory.start() - a).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((m.trajectory.goal() - c).cwiseAbs().maxCoeff(), 1e-12);
  // Up to the leave point it is the first motion; it leaves inside the radius, moving.
  JointVector q, qd, qdd, q1, qd1, qdd1;
  for (double t = 0.0; t <= m.leave_time; t += 0.01) {
    m.trajectory.sample(t, q, qd, qdd);
    first.sample(t, q1, qd1, qdd1);
    EXPECT_LT((q - q1).cwiseAbs().maxCoeff(), 1e-12) << t;
  }
  m.trajectory.sample(m.leave_time, q, qd, qdd);
  EXPECT_LE((q - b).norm(), radius + 1e-9);
  EXPECT_GT((q - b).norm(), 0.5 * radius);  // not near the via point: at the radius
  EXPECT_GT(qd.norm(), 0.1);
  // Position, velocity and acceleration continuous where it leaves; no stop until the goal.
  const auto [dv, da] = jump_at(m.trajectory, m.leave_time);
  EXPECT_LT(dv, 1e-4);
  EXPECT_LT(da, 1e-3);
  double slowest = std::numeric_limits<double>::infinity();
  for (double t = m.leave_time; t < m.trajectory.duration() - 0.2; t += 1e-3) {
    m.trajectory.sample(t, q, qd, qdd);
    slowest = std::min(slowest, qd.norm());
  }
  EXPECT_GT(slowest, 0.05);
  // The polynomial transition cannot do this: it stops at the via point.
  EXPECT_GT(m.saved, blend(first, second, radius, limits).saved + 0.1);
  std::printf("time-optimal PTP-PTP: %.3f s blended from the moving state vs %.3f s stop-and-go (leaves at %.3f s)\n",
              m.trajectory.duration(), stop_and_go, m.leave_time);
  EXPECT_TRUE(throws<InvalidArgument>([&] { blend_into_ptp(first, q6(0, 0, 0, 0, 0, 0).head(5), radius, limits); }));
}

// A UR10e's line of 0.22 m (its TCP 0.12 m from the flange), then a PTP to `goal`.
struct LineIntoPtp {
  const Kinematics kin{RobotModel::builtin("ur10e")};
  const std::vector<JointLimits> limits = model_limits(kin);
  const JointVector q0 = q6(0.3, -1.6, 1.7, -1.4, -1.5, 0.4);
  const Pose X_FT = Pose::from_translation(0, 0, 0.12);
  const Pose X1 = Pose::from_translation(0.0, 0.2, 0.1) * kin.flange_pose(q0) * X_FT;
  const CartesianMotion l1 = plan_lin(kin, q0, X1, X_FT);
  const JointVector goal = q6(1.0, -1.2, 1.5, -1.7, -1.3, 0.0);
  const double radius = 0.04;
};

TEST(Blend, LinIntoPtpByCartesianDistance) {
  const LineIntoPtp c;
  const auto& [kin, limits, q0, X_FT, X1, l1, goal, radius] = c;
  const BlendedMotion m = blend_into_ptp(l1.trajectory, goal, kin, X_FT, radius);
  ASSERT_GT(m.transition, 0.0);
  EXPECT_GT(m.saved, 0.05);
  EXPECT_TRUE(validate(m.trajectory, limits).ok());
  EXPECT_LT((m.trajectory.goal() - goal).cwiseAbs().maxCoeff(), 1e-12);
  // On the line until it leaves, 4 cm or less before the via point.
  JointVector q, qd, qdd;
  const Eigen::Vector3d p0 = (kin.flange_pose(q0) * X_FT).translation(), u = (X1.translation() - p0).normalized();
  for (double t = 0.0; t <= m.leave_time; t += 0.01) {
    m.trajectory.sample(t, q, qd, qdd);
    const Eigen::Vector3d r = (kin.flange_pose(q) * X_FT).translation() - p0;
    EXPECT_LT((r - r.dot(u) * u).norm(), 1e-6) << t;
  }
  m.trajectory.sample(m.leave_time, q, qd, qdd);
  EXPECT_LE(((kin.flange_pose(q) * X_FT).translation() - X1.translation()).norm(), radius + 1e-9);
  const auto [dv, da] = jump_at(m.trajectory, m.leave_time);
  EXPECT_LT(dv, 1e-4);
  EXPECT_LT(da, 1e-3);
}

// A running motion is handed over at a cycle still to come: the blend leaves no earlier than
// asked, follows the first motion exactly until then, and radius_entry_time says where the point
// enters the radius for good.
TEST(Blend, LeavesNoEarlierThanAskedAndFollowsTheFirstUntilThen) {
  const LineIntoPtp c;
  const auto& [kin, limits, q0, X_FT, X1, l1, goal, radius] = c;
  const double entry = radius_entry_time(l1.trajectory, kin, X_FT, radius, 1e-3);
  JointVector q, qd, qdd;
  l1.trajectory.sample(entry, q, qd, qdd);
  EXPECT_LT(((kin.flange_pose(q) * X_FT).translation() - X1.translation()).norm(), radius);
  l1.trajectory.sample(entry - 1e-3, q, qd, qdd);
  EXPECT_GE(((kin.flange_pose(q) * X_FT).translation() - X1.translation()).norm(), radius);
  BlendOptions later;
  later.earliest_leave = entry + 0.0305;  // not on a cycle: rounded up to 0.031 s after the entry
  const BlendedMotion m = blend_into_ptp(l1.trajectory, goal, kin, X_FT, radius, later);
  ASSERT_GT(m.transition, 0.0);
  EXPECT_NEAR(m.leave_time, entry + 0.031, 1e-9);
  EXPECT_TRUE(validate(m.trajectory, limits).ok());
  JointVector p, pd, pdd;
  for (double t = 0.0; t <= m.leave_time + 1e-12; t += 1e-3) {
    m.trajectory.sample(t, q, qd, qdd);
    l1.trajectory.sample(t, p, pd, pdd);
    ASSERT_LT((q - p).cwiseAbs().maxCoeff(), 1e-9) << t;
    ASSERT_LT((qd - pd).cwiseAbs().maxCoeff(), 1e-9) << t;
  }
  // Past the first motion's end there is nothing to leave: stop-and-go.
  later.earliest_leave = l1.trajectory.duration() + 0.01;
  EXPECT_EQ(blend_into_ptp(l1.trajectory, goal, kin, X_FT, radius, later).transition, 0.0);
}

TEST(Blend, LinToLinByCartesianDistance) {
  const Kinematics kin(RobotModel::builtin("ur10e"));
  const JointVector q0 = q6(0.3, -1.6, 1.7, -1.4, -1.5, 0.4);
  const Pose X0 = kin.flange_pose(q0);
  const Pose X1 = Pose::from_translation(0.25, 0.0, 0.0) * X0;
  const Pose X2 = Pose::from_translation(0.25, 0.2, 0.05) * X0;
  const CartesianMotion l1 = plan_lin(kin, q0, X1);
  const CartesianMotion l2 = plan_lin(kin, l1.trajectory.goal(), X2);
  const BlendedMotion m = blend(l1.trajectory, l2.trajectory, kin, Pose::identity(), 0.05);
  expect_good_blend(m, l1.trajectory, l2.trajectory, model_limits(kin));
  // Away from the blend window the motion is the lines themselves.
  JointVector q, qd, qdd;
  m.trajectory.sample(0.0, q, qd, qdd);
  EXPECT_TRUE(kin.flange_pose(q).is_approx(X0, 1e-9, 1e-9));  // it starts where the first line does
  m.trajectory.sample(0.5 * m.leave_time, q, qd, qdd);
  const Eigen::Vector3d p = kin.flange_pose(q).translation();
  const Eigen::Vector3d u = (X1.translation() - X0.translation()).normalized(), r = p - X0.translation();
  EXPECT_LT((r - r.dot(u) * u).norm(), 1e-6);
  // Leaves the first line no earlier than 5 cm before the via point.
  m.trajectory.sample(m.leave_time, q, qd, qdd);
  EXPECT_LE((kin.flange_pose(q).translation() - X1.translation()).norm(), 0.05 + 1e-9);
}

TEST(Blend, LinToPtp) {
  const Kinematics kin(RobotModel::builtin("ur10e"));
  const auto limits = model_limits(kin);
  const JointVector q0 = q6(0.3, -1.6, 1.7, -1.4, -1.5, 0.4);
  const CartesianMotion l1 = plan_lin(kin, q0, Pose::from_translation(0.0, 0.2, 0.1) * kin.flange_pose(q0));
  const Trajectory second = plan_ptp(l1.trajectory.goal(), q6(1.0, -1.2, 1.5, -1.7, -1.3, 0.0), limits);
  expect_good_blend(blend(l1.trajectory, second, kin, Pose::identity(), 0.04), l1.trajectory, second, limits);
}

TEST(Blend, LargeRadiusStaysWithinLimits) {
  // Both moves in the same direction at full speed, the radius covering both whole moves: the
  // transition must not exceed the limits (it is shortened or the radius shrunk).
  std::vector<JointLimits> limits(2);
  for (JointLimits& l : limits) {
    l.lower = -10;
    l.upper = 10;
    l.velocity = 1.0;
    l.acceleration = 2.0;
    l.jerk = 20.0;
  }
  JointVector a(2), b(2), c(2);
  a << 0, 0;
  b << 3, 0.5;
  c << 6, 1.0;
  const Trajectory first = plan_ptp(a, b, limits), second = plan_ptp(b, c, limits);
  const BlendedMotion m = blend(first, second, 10.0, limits);
  expect_good_blend(m, first, second, limits);
  std::printf("large radius: saved %.3f s of %.3f s, %d tries\n", m.saved, first.duration() + second.duration(),
              m.tries);
}

TEST(Blend, BadInputs) {
  const Kinematics kin(RobotModel::builtin("ur10e"));
  const auto limits = model_limits(kin);
  const JointVector a = q6(0, -1.6, 1.7, -1.4, -1.5, 0.4), b = q6(0.5, -1.6, 1.7, -1.4, -1.5, 0.4);
  const Trajectory first = plan_ptp(a, b, limits), elsewhere = plan_ptp(a, b, limits);
  EXPECT_TRUE(throws<InvalidArgument>([&] { (void)blend(first, elsewhere, 0.1, limits); }, {"axis 0", "starts"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { (void)blend(first, first, -1.0, limits); }, {"radius"}));
  // With the joints' names (given, or the model's in the Cartesian blend) the axis is named.
  const std::vector<std::string> names = joint_names(kin.model());
  BlendOptions named;
  named.names = names;
  EXPECT_TRUE(throws<InvalidArgument>([&] { (void)blend(first, elsewhere, 0.1, limits, named); },
                                      {"blend: joint 'shoulder_pan' (axis 0): the second motion starts at 0.000000"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { (void)blend(first, elsewhere, kin, Pose::identity(), 0.1); },
                                      {"blend: joint 'shoulder_pan' (axis 0): the second motion starts"}));
}

}  // namespace
}  // namespace centric
