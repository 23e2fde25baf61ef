// Numeric inverse kinematics on every built-in model: round trips from random reachable poses,
// limits respected, typed failures for unreachable targets and bad input.
#include "centric/robot/inverse_kinematics.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace centric {
namespace {

using namespace test_support;

// Time budgets here are generous so that the outcome does not depend on the machine's speed
// (or a sanitizer's slowdown); speed is measured by build/bench/ik.
IkOptions generous() {
  IkOptions o;
  o.time_budget = 1.0;
  return o;
}

class NumericIk : public ::testing::TestWithParam<std::string> {};

TEST_P(NumericIk, RoundTripsRandomReachablePoses) {
  const Kinematics k(RobotModel::builtin(GetParam()));
  std::mt19937 rng(11);
  const IkOptions options = generous();
  int solved = 0;
  constexpr int kTargets = 300;
  for (int n = 0; n < kTargets; ++n) {
    const JointVector q_true = random_within_limits(k, rng);
    const Pose target = k.flange_pose(q_true);
    const IkResult r = solve_ik(k, target, k.middle(), options);
    ASSERT_EQ(r.q.size(), k.dof());
    ASSERT_TRUE(r.q.allFinite());
    ASSERT_TRUE(k.within_limits(r.q)) << r.q.transpose();
    if (!r.ok()) continue;
    ++solved;
    const Pose reached = k.flange_pose(r.q);
    EXPECT_LE(translation_distance(reached, target), options.position_tolerance);
    EXPECT_LE(angular_distance(reached, target), options.orientation_tolerance);
    EXPECT_NEAR(r.position_error, translation_distance(reached, target), 1e-12);
  }
  EXPECT_EQ(solved, kTargets) << GetParam();
}

TEST_P(NumericIk, ASeedAtTheSolutionReturnsItUnchanged) {
  const Kinematics k(RobotModel::builtin(GetParam()));
  std::mt19937 rng(5);
  for (int n = 0; n < 50; ++n) {
    const JointVector q = random_within_limits(k, rng);
    const IkResult r = solve_ik(k, k.flange_pose(q), q, generous());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.q, q);
    EXPECT_EQ(r.attempts, 1);
  }
}

TEST_P(NumericIk, PlacesAToolFrameOnTheFlange) {
  const Kinematics k(RobotModel::builtin(GetParam()));
  std::mt19937 rng(9);
  IkOptions options = generous();
  options.X_FT = Pose::from_xyz_rpy(0.02, 0, 0.15, 0.1, 0, 0);
  for (int n = 0; n < 50; ++n) {
    const JointVector q = random_within_limits(k, rng);
    const Pose target = k.flange_pose(q) * options.X_FT;
    const IkResult r = solve_ik(k, target, k.middle(), options);
    ASSERT_TRUE(r.ok()) << to_string(r.status);
    EXPECT_LE(translation_distance(k.flange_pose(r.q) * options.X_FT, target), 1e-5);
  }
}

TEST_P(NumericIk, UnreachableTargetsFailTypedAndFinite) {
  const Kinematics k(RobotModel::builtin(GetParam()));
  IkOptions options;
  options.time_budget = 0.02;
  const Pose far = Pose::from_translation(3.0 * k.model().reach + 1.0, 0, 0.5);
  const IkResult r = solve_ik(k, far, k.middle(), options);
  EXPECT_EQ(r.status, IkStatus::NotConverged);
  EXPECT_TRUE(r.q.allFinite());
  EXPECT_TRUE(k.within_limits(r.q));
  EXPECT_GT(r.position_error, 1.0);
  EXPECT_GT(r.attempts, 1);

  EXPECT_EQ(solve_ik(k, far, JointVector::Zero(k.dof() - 1)).status, IkStatus::InvalidInput);
  JointVector nan_seed = k.middle();
  nan_seed[0] = std::nan("");
  EXPECT_EQ(solve_ik(k, far, nan_seed).status, IkStatus::InvalidInput);
}

INSTANTIATE_TEST_SUITE_P(Builtin, NumericIk, ::testing::Values("ur5e", "ur10e", "iiwa14", "panda"));

// A seed that solves the pose to the default tolerances, with the elbow on its limit: reaching
// 1e-9 would take the elbow 1e-7 rad past it, so the precise solve restarts and may find the
// other turn of the elbow (2 pi away). solve_ik_near keeps the seed's branch.
TEST(SolveIkNear, StaysOnTheSeedsBranchWhereThePreciseSolveCannot) {
  const Kinematics k(RobotModel::builtin("ur5e"));
  JointVector seed(6);
  seed << 0.3, -1.2, std::numbers::pi, -1.4, -1.5, 0.2;  // the elbow at its upper limit
  JointVector past = seed;
  past[2] += 1e-7;
  const Pose target = k.flange_pose(past);
  IkOptions o = generous();
  const IkResult near = solve_ik_near(k, target, seed, o);
  ASSERT_TRUE(near.ok());
  EXPECT_LT((near.q - seed).cwiseAbs().maxCoeff(), 1e-6) << near.q.transpose();
  EXPECT_LE(near.position_error, o.position_tolerance);
  // Away from the limit the precise solution is taken.
  JointVector inside = seed;
  inside[2] = 2.0;
  const Pose reachable = k.flange_pose(inside);
  JointVector off = inside;
  off[0] += 1e-4;
  const IkResult precise = solve_ik_near(k, reachable, off, o);
  ASSERT_TRUE(precise.ok());
  EXPECT_LE(precise.position_error, 1e-9);
  EXPECT_LT((precise.q - inside).cwiseAbs().maxCoeff(), 1e-6) << precise.q.transpose();
}

// A 7-axis arm's solution on a joint limit leaves that joint nothing to move (a line from it leaves
// the range at once): its null space moves the joints towards the middles of their ranges, the
// pose kept (here 0.065 rad inside in 60 steps).
TEST(NumericIkRedundant, ASolutionPinnedOnALimitIsMovedInside) {
  const Kinematics k(RobotModel::builtin("iiwa14"));
  JointVector pinned(7);
  pinned << 0.3, 0.6, -0.2, -1.4, 0.0, 0.9, 0.1;
  pinned[4] = k.upper_limits()[4];  // A5 on its upper limit
  const Pose target = k.flange_pose(pinned);
  const IkResult r = solve_ik(k, target, pinned, generous());
  ASSERT_TRUE(r.ok());
  EXPECT_LE(r.position_error, 1e-5);
  EXPECT_LE(r.orientation_error, 1e-5);
  const JointVector margin = (k.upper_limits() - r.q).cwiseMin(r.q - k.lower_limits());
  EXPECT_GE(margin.minCoeff(), 0.05) << r.q.transpose();
  // Off the limits, a seed at the solution is still returned unchanged.
  JointVector inside = pinned;
  inside[4] = 1.0;
  const IkResult same = solve_ik(k, k.flange_pose(inside), inside, generous());
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same.q, inside);
}

}  // namespace
}  // namespace centric
