// The category-2 stop's time scaling: the ramp's shape, stops from full speed within every
// limit and at rest, the same path timing for several motions, stops that must wait for the
// motion's own deceleration, and stops at rest or near the end.
#include "centric/control/stop_ramp.hpp"

#include "centric/error.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/robot/robot_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace centric {
namespace {

constexpr double kDt = 1e-3;

std::vector<JointLimits> ur10e_limits() { return joint_limits(RobotModel::builtin("ur10e")); }

JointVector vec(std::initializer_list<double> v) {
  JointVector q(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

// Every knot is the original at the plan's path time, and the plan is within limits at rest.
void expect_on_path(const Trajectory& original, const SampledTrajectory& stop, const StopPlan& plan,
                    const std::vector<JointLimits>& lim) {
  ASSERT_EQ(stop.knots(), plan.cycles + 1);
  ASSERT_EQ(plan.path.size(), static_cast<std::size_t>(stop.knots()));
  JointVector q, qd, qdd;
  for (int n = 0; n < stop.knots(); ++n) {
    original.sample(plan.path[static_cast<std::size_t>(n)], q, qd, qdd);
    EXPECT_LT((stop.position(n) - q).cwiseAbs().maxCoeff(), 1e-12) << "knot " << n;
    if (n > 0) {
      EXPECT_GE(plan.path[static_cast<std::size_t>(n)], plan.path[static_cast<std::size_t>(n - 1)]);
    }
  }
  EXPECT_EQ(stop.velocity(stop.knots() - 1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(stop.acceleration(stop.knots() - 1).cwiseAbs().maxCoeff(), 0.0);
  const TrajectoryViolation v = validate(Trajectory(stop), lim, kDt);
  EXPECT_TRUE(v.ok()) << to_string(v.kind) << " axis " << v.axis << " at " << v.time << ": " << v.value << " > "
                      << v.limit;
}

// The same ramp, one cycle shorter, built by hand: it must break a limit (the plan is shortest).
bool shorter_ramp_fails(const Trajectory& original, const StopPlan& plan, double tau,
                        const std::vector<JointLimits>& lim) {
  const StopRamp ramp{plan.ramp.delay, plan.ramp.duration - kDt};
  const auto n = static_cast<int>(std::lround((ramp.delay + ramp.duration) / kDt));
  SampledTrajectory st(original.dof(), kDt);
  JointVector q, qd, qdd;
  for (int k = 0; k <= n; ++k) {
    double ds, r, rd;
    ramp.at(k * kDt, ds, r, rd);
    original.sample(std::min(tau + ds, original.duration()), q, qd, qdd);
    const JointVector v = qd * r, a = qdd * (r * r) + qd * rd;
    st.append(q, v, a);
  }
  return !validate(Trajectory(st), lim, kDt).ok();
}

TEST(StopRamp, RateFallsSmoothlyFromOneToZero) {
  const StopRamp ramp{0.1, 0.8};
  double s, r, rd;
  ramp.at(0.05, s, r, rd);
  EXPECT_EQ(s, 0.05);
  EXPECT_EQ(r, 1.0);
  ramp.at(0.1 + 1e-12, s, r, rd);
  EXPECT_NEAR(r, 1.0, 1e-12);
  EXPECT_NEAR(rd, 0.0, 1e-10);
  ramp.at(0.9, s, r, rd);
  EXPECT_NEAR(s, ramp.path_length(), 1e-12);
  EXPECT_NEAR(s, 0.5, 1e-12);
  EXPECT_NEAR(r, 0.0, 1e-12);
  EXPECT_NEAR(rd, 0.0, 1e-12);
  // ds/dt = r and dr/dt = rd, by central differences inside the ramp.
  for (double t = 0.15; t < 0.9; t += 0.05) {
    const double h = 1e-6;
    double s0, r0, rd0, s1, r1, rd1;
    ramp.at(t - h, s0, r0, rd0);
    ramp.at(t + h, s1, r1, rd1);
    ramp.at(t, s, r, rd);
    EXPECT_NEAR((s1 - s0) / (2 * h), r, 1e-8);
    EXPECT_NEAR((r1 - r0) / (2 * h), rd, 1e-6);
  }
}

TEST(StopRamp, FromFullSpeedWithinLimitsAtRestShortest) {
  const auto lim = ur10e_limits();
  const Trajectory original = plan_ptp(vec({0, 0, 0, 0, 0, 0}), vec({6.0, -1.0, 1.5, 0.5, -0.5, 1.0}), lim);
  // Axis 0 cruises at its velocity limit, long enough before its own deceleration for a ramp.
  const double tau = 1.2;
  JointVector q, qd, qdd;
  original.sample(tau, q, qd, qdd);
  ASSERT_NEAR(std::abs(qd[0]), lim[0].velocity, 1e-9);
  const StopMotion m{&original, lim};
  const StopPlan plan = plan_stop({&m, 1}, tau, kDt);
  ASSERT_FALSE(plan.follows_original);
  EXPECT_FALSE(plan.reaches_end);
  EXPECT_EQ(plan.ramp.delay, 0.0);
  // The ramp's deceleration peak 1.5 v / T is the binding limit here: T >= 1.5 v / a.
  EXPECT_GE(plan.ramp.duration, 1.5 * lim[0].velocity / lim[0].acceleration - kDt);
  EXPECT_LE(plan.ramp.duration, 1.5 * lim[0].velocity / lim[0].acceleration + 2 * kDt);
  EXPECT_EQ(plan.path.front(), tau);
  expect_on_path(original, plan.trajectories[0], plan, lim);
  EXPECT_TRUE(shorter_ramp_fails(original, plan, tau, lim));
}

TEST(StopRamp, SeveralMotionsShareOneTiming) {
  const auto lim = ur10e_limits();
  const Trajectory fast = plan_ptp(vec({0, 0, 0, 0, 0, 0}), vec({6.0, 0, 0, 0, 0, 0}), lim);
  const Trajectory slow = plan_ptp(vec({0, 0, 0, 0, 0, 0}), vec({0, 0.5, 0, 0, 0, 0}), lim);
  const StopMotion ms[] = {{&fast, lim}, {&slow, lim}};
  const StopPlan plan = plan_stop(ms, 0.9, kDt);
  ASSERT_FALSE(plan.follows_original);
  ASSERT_EQ(plan.trajectories.size(), 2u);
  expect_on_path(fast, plan.trajectories[0], plan, lim);
  expect_on_path(slow, plan.trajectories[1], plan, lim);
}

TEST(StopRamp, WhileTheMotionDeceleratesItWaitsOrRunsToTheEnd) {
  const auto lim = ur10e_limits();
  const Trajectory original = plan_ptp(vec({0, 0, 0, 0, 0, 0}), vec({3.0, 0, 0, 0, 0, 0}), lim);
  const double T = original.duration();
  // Near or in its own deceleration no extra slowing fits (the ramp's added deceleration
  // q' dr/dt grows faster than r^2 lowers the motion's own): a delay, or the motion's own end.
  for (double tau : {T - 0.5, T - 0.3, T - 0.05}) {
    const StopMotion m{&original, lim};
    const StopPlan plan = plan_stop({&m, 1}, tau, kDt);
    if (plan.follows_original) {
      EXPECT_TRUE(plan.reaches_end);
      continue;
    }
    expect_on_path(original, plan.trajectories[0], plan, lim);
  }
}

TEST(StopRamp, AtRestOrAtTheEnd) {
  const auto lim = ur10e_limits();
  const Trajectory original = plan_ptp(vec({0, 0, 0, 0, 0, 0}), vec({1.0, 0, 0, 0, 0, 0}), lim);
  const StopMotion m{&original, lim};
  const StopPlan at_start = plan_stop({&m, 1}, 0.0, kDt);
  ASSERT_FALSE(at_start.follows_original);
  EXPECT_EQ(at_start.cycles, 0);
  const StopPlan at_end = plan_stop({&m, 1}, original.duration(), kDt);
  EXPECT_TRUE(at_end.follows_original);
  EXPECT_TRUE(at_end.reaches_end);
  EXPECT_THROW(plan_stop({}, 0.0, kDt), InvalidArgument);
  EXPECT_THROW(plan_stop({&m, 1}, 0.0, 0.0), InvalidArgument);
}

}  // namespace
}  // namespace centric
