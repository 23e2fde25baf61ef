// Synchronized PTP: every axis ends together at the slowest axis' optimum, exactly at its goal,
// within its limits (validate at 1 ms); validate finds violations and names them; errors name
// the axis; planning and sampling do not allocate.
#include "centric/motion/joint_trajectory.hpp"

#include "centric/error.hpp"

#include "support/allocation_counter.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

namespace centric {
namespace {

using test_support::g_allocations;
using test_support::throws;

JointLimits limits(double v, double a, double j, double lower = -3.0, double upper = 3.0) {
  JointLimits l;
  l.lower = lower;
  l.upper = upper;
  l.velocity = v;
  l.acceleration = a;
  l.jerk = j;
  return l;
}

std::vector<JointLimits> standard(int dof) { return std::vector<JointLimits>(static_cast<std::size_t>(dof), limits(2.0, 8.0, 50.0)); }

JointVector random_q(int dof, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  JointVector q(dof);
  for (int i = 0; i < dof; ++i) q[i] = pos(rng);
  return q;
}

std::string message_of(const JointVector& a, const JointVector& b, const std::vector<JointLimits>& l) {
  try {
    (void)plan_ptp(a, b, l);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no throw";
}

TEST(JointTrajectory, SynchronizedSweep7Axes) {
  std::mt19937_64 rng(1234);
  const auto lim = standard(7);
  double worst_ratio = 0.0;
  for (int n = 0; n < 100000; ++n) {
    const JointVector q0 = random_q(7, rng), q1 = random_q(7, rng);
    const JointTrajectory traj = plan_ptp(q0, q1, lim);
    ASSERT_EQ(traj.dof(), 7);
    double Tmax = 0.0;
    for (int i = 0; i < 7; ++i) Tmax = std::max(Tmax, time_optimal_rest_to_rest(q0[i], q1[i], lim[0]).duration());
    const double T = traj.duration();
    worst_ratio = std::max(worst_ratio, T / Tmax);
    ASSERT_LE(T / Tmax, 1.000001) << n;
    ASSERT_NEAR(T, Tmax, 1e-12) << n;
    for (int i = 0; i < 7; ++i) {
      const AxisProfile& ax = traj.axis(i);
      ASSERT_NEAR(ax.duration(), T, 1e-12) << n << " axis " << i;
      ASSERT_NEAR(ax.end_position(), q1[i], 1e-12) << n << " axis " << i;
      ASSERT_EQ(ax.start_position(), q0[i]);
      ASSERT_LE(ax.max_abs_velocity(), 2.0 * (1 + 1e-12)) << n << " axis " << i;
      ASSERT_LE(ax.max_abs_acceleration(), 8.0 * (1 + 1e-12)) << n << " axis " << i;
      ASSERT_LE(ax.max_abs_jerk(), 50.0 * (1 + 1e-12)) << n << " axis " << i;
    }
    if (n % 10 == 0) {  // 10k moves sampled at every 1 ms
      const TrajectoryViolation bad = validate(traj, lim);
      ASSERT_TRUE(bad.ok()) << n << ": " << to_string(bad.kind) << " axis " << bad.axis << " t=" << bad.time
                            << " value " << bad.value;
    }
  }
  EXPECT_LE(worst_ratio, 1.0 + 1e-12);
}

TEST(JointTrajectory, SampleStartGoalAndMiddle) {
  std::mt19937_64 rng(3);
  const auto lim = standard(6);
  const JointVector q0 = random_q(6, rng), q1 = random_q(6, rng);
  const JointTrajectory traj = plan_ptp(q0, q1, lim);
  JointVector q, qd, qdd;
  traj.sample(-1.0, q, qd, qdd);
  EXPECT_EQ(q, q0);
  EXPECT_EQ(qd.norm(), 0.0);
  traj.sample(traj.duration(), q, qd, qdd);
  EXPECT_LE((q - q1).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(qd.norm(), 0.0);
  EXPECT_EQ(qdd.norm(), 0.0);
  traj.sample(traj.duration() * (1 - 1e-12), q, qd, qdd);  // just before the end: almost there
  EXPECT_LE((q - q1).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE(qd.cwiseAbs().maxCoeff(), 1e-6);
  traj.sample(traj.duration() / 2, q, qd, qdd);  // every axis symmetric: half way at half time
  EXPECT_LE((q - 0.5 * (q0 + q1)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(traj.start(), q0);
  EXPECT_LE((traj.goal() - q1).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(JointTrajectory, MixedLimitsAndZeroMoves) {
  // Different limits per axis; axis 1 does not move; the slowest axis sets the duration.
  const std::vector<JointLimits> lim = {limits(2.0, 8.0, 50.0), limits(1.0, 1.0, 1.0), limits(0.5, 10.0, 25.0),
                                        limits(100.0, 1000.0, 1e5)};
  JointVector q0(4), q1(4);
  q0 << 0.0, 1.0, -1.0, 2.0;
  q1 << 1.0, 1.0, 1.0, -2.0;
  const JointTrajectory traj = plan_ptp(q0, q1, lim);
  // Axis 2: v*j = 12.5 < a^2: tj = sqrt(v/j), ta = 2 tj, T = h/v + ta = 4 + 2 sqrt(0.02).
  EXPECT_NEAR(traj.duration(), 4.0 + 2.0 * std::sqrt(0.02), 1e-12);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(traj.axis(i).duration(), traj.duration(), 1e-12);
  EXPECT_EQ(traj.axis(1).max_abs_velocity(), 0.0);
  EXPECT_TRUE(validate(traj, lim).ok());

  const JointTrajectory still = plan_ptp(q0, q0, lim);
  EXPECT_EQ(still.duration(), 0.0);
  JointVector q, qd, qdd;
  still.sample(0.5, q, qd, qdd);
  EXPECT_EQ(q, q0);
  EXPECT_TRUE(validate(still, lim).ok());

  const JointTrajectory none = plan_ptp(JointVector(0), JointVector(0), {});
  EXPECT_EQ(none.dof(), 0);
  EXPECT_EQ(none.duration(), 0.0);
}

TEST(JointTrajectory, ErrorsNameTheAxis) {
  std::mt19937_64 rng(9);
  const JointVector q0 = random_q(6, rng), q1 = random_q(6, rng);
  auto lim = standard(6);
  EXPECT_NE(message_of(q0, random_q(5, rng), lim).find("same size"), std::string::npos);
  EXPECT_NE(message_of(q0, q1, standard(7)).find("same size"), std::string::npos);
  JointVector bad = q1;
  bad[2] = std::nan("");
  EXPECT_NE(message_of(q0, bad, lim).find("axis 2"), std::string::npos);
  bad = q0;
  bad[4] = INFINITY;
  const std::string m = message_of(bad, q1, lim);
  EXPECT_NE(m.find("axis 4"), std::string::npos) << m;
  EXPECT_NE(m.find("start"), std::string::npos) << m;
  lim[3].jerk = 0.0;
  const std::string mj = message_of(q0, q1, lim);
  EXPECT_NE(mj.find("axis 3"), std::string::npos) << mj;
  EXPECT_NE(mj.find("jerk"), std::string::npos) << mj;
  lim = standard(6);
  lim[5].acceleration = 0.0;
  EXPECT_NE(message_of(q0, q1, lim).find("axis 5: acceleration"), std::string::npos);
  lim = standard(6);
  lim[0].velocity = -2.0;
  EXPECT_NE(message_of(q0, q1, lim).find("axis 0: velocity"), std::string::npos);
  // Given the joints' names (a robot's planning passes its model's), the axis is named.
  const std::vector<std::string> names{"a1", "a2", "a3", "a4", "a5", "a6"};
  EXPECT_TRUE(throws<InvalidArgument>([&] { (void)plan_ptp(q0, q1, lim, names); },
                                      {"plan_ptp: joint 'a1' (axis 0): velocity limit must be finite and > 0, got -2.000000"}));
  lim = standard(6);
  EXPECT_TRUE(throws<InvalidArgument>(
      [&] { (void)plan_ptp(q0, JointVector::Constant(6, 0.1), JointVector::Zero(6), bad, lim, names); },
      {"plan_ptp: joint 'a5' (axis 4): goal position is not finite, got inf"}));

  const JointTrajectory traj = plan_ptp(q0, q1, standard(6));
  EXPECT_THROW((void)validate(traj, standard(5)), InvalidArgument);
  EXPECT_THROW((void)validate(traj, standard(6), 0.0), InvalidArgument);
  std::vector<AxisProfile> many(11);
  EXPECT_THROW(JointTrajectory(many, 1.0), InvalidArgument);
}

TEST(JointTrajectory, ValidateReportsTheFirstViolation) {
  JointVector q0(3), q1(3);
  q0 << 0.0, 0.0, 0.0;
  q1 << 0.5, -3.0, 0.2;
  const auto lim = standard(3);
  const JointTrajectory traj = plan_ptp(q0, q1, lim);  // axis 1 is the slowest: 3/2 + 0.41 s
  ASSERT_NEAR(traj.duration(), 1.91, 1e-12);
  ASSERT_TRUE(validate(traj, lim).ok());

  // Velocity: axis 1 cruises at 2 rad/s from t = 0.41; a limit of 1.5 is crossed while
  // accelerating (v = 1.5 reached at some t in (0.16, 0.41)).
  auto tight = lim;
  tight[1].velocity = 1.5;
  tight[1].jerk = 1000.0;  // only the velocity is at fault
  TrajectoryViolation v = validate(traj, tight);
  EXPECT_EQ(v.kind, TrajectoryViolation::Kind::velocity);
  EXPECT_EQ(v.axis, 1);
  EXPECT_GT(v.time, 0.16);
  EXPECT_LT(v.time, 0.41);
  EXPECT_GT(v.value, 1.5);
  EXPECT_LT(v.value, 1.5 + 8.0 * 1e-3);  // exceeded by less than one sample's worth
  EXPECT_EQ(v.limit, 1.5);
  // The first sample above 1.5 indeed: the one before is within.
  double p, vel, a;
  traj.axis(1).at(v.time - 1e-3, p, vel, a);
  EXPECT_LE(std::abs(vel), 1.5);

  // Acceleration on axis 0 (its stretched profile still reaches some acceleration > 1).
  tight = lim;
  tight[0].acceleration = 1.0;
  v = validate(traj, tight);
  EXPECT_EQ(v.kind, TrajectoryViolation::Kind::acceleration);
  EXPECT_EQ(v.axis, 0);
  EXPECT_GT(v.value, 1.0);

  // Jerk: exact from the phases, at the first phase (t = 0) on axis 2.
  tight = lim;
  tight[2].jerk = 10.0;
  v = validate(traj, tight);
  EXPECT_EQ(v.kind, TrajectoryViolation::Kind::jerk);
  EXPECT_EQ(v.axis, 2);
  EXPECT_EQ(v.time, 0.0);
  EXPECT_NEAR(v.value, 50.0, 1e-9);

  // Position: axis 1 leaves [-2, 3] at some time; the reported position is below -2.
  tight = lim;
  tight[1].lower = -2.0;
  v = validate(traj, tight);
  EXPECT_EQ(v.kind, TrajectoryViolation::Kind::position);
  EXPECT_EQ(v.axis, 1);
  EXPECT_LT(v.value, -2.0);
  EXPECT_EQ(v.limit, -2.0);
  traj.axis(1).at(v.time - 1e-3, p, vel, a);
  EXPECT_GE(p, -2.0 - 2e-12);  // validate's tolerance: 1e-12 * max(1, |bound|)
  // A goal outside the range is found at the end.
  tight = lim;
  tight[2].upper = 0.1;
  v = validate(traj, tight);
  EXPECT_EQ(v.kind, TrajectoryViolation::Kind::position);
  EXPECT_EQ(v.axis, 2);
}

// Per-axis stretching inside plan_ptp is exercised by the sweep; here a slow axis forces the
// others to much longer durations (up to 10x their optimum and beyond).
TEST(JointTrajectory, StrongStretchWithinLimits) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> small(-0.3, 0.3);
  auto lim = standard(6);
  lim[0] = limits(0.2, 8.0, 50.0);  // slow axis 0 moving far
  for (int n = 0; n < 200; ++n) {
    JointVector q0(6), q1(6);
    q0[0] = -3.0;
    q1[0] = 3.0;
    for (int i = 1; i < 6; ++i) {
      q0[i] = small(rng);
      q1[i] = small(rng);
    }
    const JointTrajectory traj = plan_ptp(q0, q1, lim);
    // v*j = 10 < a^2: triangular acceleration, ta = 2 sqrt(v/j), T = h/v + ta.
    ASSERT_NEAR(traj.duration(), 30.0 + 2.0 * std::sqrt(0.2 / 50.0), 1e-12);
    const TrajectoryViolation bad = validate(traj, lim);
    ASSERT_TRUE(bad.ok()) << n << ": " << to_string(bad.kind) << " axis " << bad.axis << " t=" << bad.time;
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(traj.axis(i).end_position(), q1[i], 1e-12);
  }
}

TEST(JointTrajectory, PlanningAndSamplingDoNotAllocate) {
  std::mt19937_64 rng(11);
  const auto lim = standard(7);
  std::vector<JointVector> starts, goals;
  for (int n = 0; n < 1000; ++n) {
    starts.push_back(random_q(7, rng));
    goals.push_back(random_q(7, rng));
  }
  JointVector q(7), qd(7), qdd(7);
  double sum = 0.0;
  const long before = g_allocations.load();
  for (std::size_t n = 0; n < starts.size(); ++n) {
    const JointTrajectory traj = plan_ptp(starts[n], goals[n], lim);
    traj.sample(0.3 * traj.duration(), q, qd, qdd);
    sum += q.sum() + traj.duration();
    sum += validate(traj, lim, 0.01).ok() ? 1.0 : 0.0;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace centric
