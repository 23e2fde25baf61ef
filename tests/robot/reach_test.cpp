// Reach queries: the distance bound never rejects a reachable pose, far poses are rejected
// without IK, and the answer comes from the closed form or the numeric solver.
#include "centric/robot/reach.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <random>

namespace centric {
namespace {

using test_support::random_within_limits;

TEST(Reach, BoundHoldsForEveryConfigurationOfEveryModel) {
  std::mt19937 rng(17);
  const Pose X_FT = Pose::from_translation(0.03, 0, 0.2);
  for (const std::string& name : RobotModel::builtin_names()) {
    const Kinematics k(RobotModel::builtin(name));
    const IkSolver ik(k);
    const Reach reach(ik);
    for (int n = 0; n < 5000; ++n) {
      const JointVector q = random_within_limits(k, rng);
      ASSERT_LE((k.flange_pose(q) * X_FT).translation().norm(), reach.bound(X_FT.translation().norm()) + 1e-12) << name;
    }
  }
}

TEST(Reach, AnswersReachableAndUnreachablePoses) {
  std::mt19937 rng(23);
  const Pose X_FT = Pose::from_translation(0, 0, 0.15);
  for (const char* name : {"ur5e", "iiwa14", "kr210_r2700_2"}) {
    const Kinematics k(RobotModel::builtin(name));
    const IkSolver ik(k);
    const Reach reach(ik);
    IkOptions generous;
    generous.time_budget = 1.0;
    for (int n = 0; n < 100; ++n) {
      const JointVector q = random_within_limits(k, rng);
      const Pose target = k.flange_pose(q) * X_FT;
      const IkResult r = reach.solve(target, k.middle(), X_FT, generous);
      ASSERT_TRUE(r.ok()) << name << ": " << to_string(r.status);
      EXPECT_LE(translation_distance(k.flange_pose(r.q) * X_FT, target), 1e-5);
      EXPECT_TRUE(k.within_limits(r.q));
    }
    const Pose far = Pose::from_translation(reach.bound(0.15) + 0.01, 0, 0);
    const IkResult r = reach.solve(far, k.middle(), X_FT);
    EXPECT_EQ(r.status, IkStatus::Unreachable) << name;
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.q, k.middle());
    EXPECT_GT(r.position_error, 0.01);
    EXPECT_FALSE(reach.can_reach(far, k.middle(), X_FT));
    EXPECT_EQ(reach.solve(far, JointVector::Zero(k.dof() + 1), X_FT).status, IkStatus::InvalidInput);
  }
}

}  // namespace
}  // namespace centric
