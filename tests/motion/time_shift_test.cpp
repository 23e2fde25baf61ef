// remaining, delayed and slowed: a running motion's rest from a time on, a motion that waits at
// its start, and one run at a fraction of its speed. Their knots are the original's states at
// the control cycle (slowed: at s times it, velocities times s, accelerations times s^2), to 1e-12.
#include "centric/motion/time_shift.hpp"

#include "centric/error.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace centric {
namespace {

JointLimits limits() {
  JointLimits l;
  l.lower = -3.0;
  l.upper = 3.0;
  l.velocity = 2.0;
  l.acceleration = 8.0;
  l.jerk = 50.0;
  return l;
}

Trajectory a_ptp() {
  JointVector q0(2), q1(2);
  q0 << 0.1, -0.4;
  q1 << 1.3, 0.7;
  return Trajectory(plan_ptp(q0, q1, std::vector<JointLimits>(2, limits())));
}

TEST(Remaining, HoldsTheOriginalsStatesFromThatTimeOnAtTheCycle) {
  const Trajectory t = a_ptp();
  const double from = 0.4137, dt = 1e-3;
  const SampledTrajectory rest = remaining(t, from, dt);
  EXPECT_DOUBLE_EQ(rest.spacing(), dt);
  EXPECT_GE(rest.duration(), t.duration() - from - 1e-12);
  EXPECT_LT(rest.duration(), t.duration() - from + dt);
  JointVector q(2), qd(2), qdd(2);
  for (int k = 0; k < rest.knots(); k += 37) {
    t.sample(from + k * dt, q, qd, qdd);
    EXPECT_LE((rest.position(k) - q).norm(), 1e-12) << k;
    EXPECT_LE((rest.velocity(k) - qd).norm(), 1e-12) << k;
  }
  EXPECT_LE((rest.goal() - t.goal()).norm(), 1e-12);
  // From past the end: one knot, at rest at the goal.
  const SampledTrajectory after = remaining(t, t.duration() + 1.0, dt);
  EXPECT_EQ(after.knots(), 1);
  EXPECT_LE((after.goal() - t.goal()).norm(), 1e-12);
  EXPECT_THROW(remaining(t, 0.0, 0.0), InvalidArgument);
}

TEST(Delayed, RestsAtTheStartThenRunsTheOriginalAndStaysWithinItsLimits) {
  const Trajectory t = a_ptp();
  const double dt = 1e-3;
  const SampledTrajectory later = delayed(t, 0.25, dt);
  JointVector q(2), qd(2), qdd(2);
  for (int k = 0; k <= 250; k += 25) {
    EXPECT_LE((later.position(k) - t.start()).norm(), 1e-12) << k;
    EXPECT_EQ(later.velocity(k).norm(), 0.0) << k;
  }
  for (int k = 250; k < later.knots(); k += 41) {
    t.sample((k - 250) * dt, q, qd, qdd);
    EXPECT_LE((later.position(k) - q).norm(), 1e-12) << k;
  }
  EXPECT_LE((later.goal() - t.goal()).norm(), 1e-12);
  EXPECT_NEAR(later.duration(), 0.25 + t.duration(), dt);
  EXPECT_TRUE(validate(Trajectory(later), std::vector<JointLimits>(2, limits()), dt, 1e-9).ok());
  EXPECT_THROW(delayed(t, -0.1, dt), InvalidArgument);
}

TEST(Slowed, RunsTheOriginalsPathAtAFractionOfItsSpeedWithinLimitsScaledAlike) {
  const Trajectory t = a_ptp();
  const double dt = 1e-3, s = 0.6;
  const SampledTrajectory slow = slowed(t, s, dt);
  EXPECT_DOUBLE_EQ(slow.spacing(), dt);
  EXPECT_GE(slow.duration(), t.duration() / s - 1e-12);
  EXPECT_LT(slow.duration(), t.duration() / s + dt);
  JointVector q(2), qd(2), qdd(2);
  for (int k = 0; k < slow.knots(); k += 29) {
    t.sample(s * k * dt, q, qd, qdd);
    EXPECT_LE((slow.position(k) - q).norm(), 1e-12) << k;
    EXPECT_LE((slow.velocity(k) - s * qd).norm(), 1e-12) << k;
    EXPECT_LE((slow.acceleration(k) - s * s * qdd).norm(), 1e-12) << k;
  }
  EXPECT_LE((slow.goal() - t.goal()).norm(), 1e-12);
  // Within velocity s v, acceleration s^2 a and jerk s^3 j of the original's limits.
  JointLimits scaled = limits();
  scaled.velocity *= s;
  scaled.acceleration *= s * s;
  scaled.jerk *= s * s * s;
  EXPECT_TRUE(validate(Trajectory(slow), std::vector<JointLimits>(2, scaled), dt, 1e-6).ok());
  scaled.velocity *= 0.95;  // and the original reaches its velocity limit, so this one reaches s v
  EXPECT_FALSE(validate(Trajectory(slow), std::vector<JointLimits>(2, scaled), dt, 1e-6).ok());
  EXPECT_LE((slowed(t, 1.0, dt).goal() - t.goal()).norm(), 1e-12);
  EXPECT_THROW(slowed(t, 0.0, dt), InvalidArgument);
  EXPECT_THROW(slowed(t, 1.5, dt), InvalidArgument);
  EXPECT_THROW(slowed(t, 0.5, 0.0), InvalidArgument);
}

}  // namespace
}  // namespace centric
