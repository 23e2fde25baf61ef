// remaining and delayed: a running motion's rest from a time on, and a motion that waits at its
// start. Their knots are the original's states at the control cycle, to 1e-12.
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

}  // namespace
}  // namespace centric
