// IkSolver: one answer to "which joint values put this frame there?" for every robot — every
// closed-form solution, nearest the seed first, where the arm has them; the numeric solver's
// one from the seed where it has not.
#include "centric/robot/ik_solver.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <random>

namespace centric {
namespace {

using test_support::random_within_limits;

TEST(IkSolver, ClosedFormGivesEverySolutionNearestTheSeedFirst) {
  std::mt19937 rng(5);
  const Pose X_FT = Pose::from_translation(0, 0, 0.2);
  for (const char* name : {"ur5e", "kr210_r2700_2"}) {
    const Kinematics k(RobotModel::builtin(name));
    const IkSolver ik(k);
    ASSERT_TRUE(ik.closed_form()) << name;
    for (int n = 0; n < 200; ++n) {
      const JointVector q = random_within_limits(k, rng);
      const JointVector seed = random_within_limits(k, rng);
      const Pose target = k.flange_pose(q) * X_FT;
      IkSolver::Candidates all;
      const int count = ik.candidates(target, seed, all, X_FT);
      ASSERT_GE(count, 1) << name;
      for (int i = 0; i < count; ++i) {
        const JointVector& c = all[static_cast<std::size_t>(i)];
        EXPECT_LE(translation_distance(k.flange_pose(c) * X_FT, target), 1e-9) << name;
        EXPECT_LE(angular_distance(k.flange_pose(c) * X_FT, target), 1e-9) << name;
        EXPECT_TRUE(k.within_limits(c)) << name;
        if (i > 0) {
          EXPECT_LE((all[static_cast<std::size_t>(i - 1)] - seed).norm(), (c - seed).norm() + 1e-12) << name;
        }
      }
      const IkResult nearest = ik.nearest(target, seed, X_FT);
      ASSERT_TRUE(nearest.ok()) << name;
      EXPECT_LE((nearest.q - all[0]).norm(), 1e-12) << name;
    }
  }
}

TEST(IkSolver, NumericGivesTheOneItConvergesToAtTheRequestedPrecision) {
  std::mt19937 rng(9);
  const Pose X_FT = Pose::from_translation(0, 0, 0.1);
  const Kinematics k(RobotModel::builtin("iiwa14"));
  const IkSolver ik(k);
  ASSERT_FALSE(ik.closed_form());
  IkOptions o = IkSolver::exact();
  o.time_budget = 1.0;
  int solved = 0;
  for (int n = 0; n < 50; ++n) {
    const JointVector q = random_within_limits(k, rng);
    const Pose target = k.flange_pose(q) * X_FT;
    IkSolver::Candidates all;
    const int count = ik.candidates(target, k.middle(), all, X_FT, o);
    ASSERT_LE(count, 1);
    if (count == 0) continue;
    ++solved;
    EXPECT_LE(translation_distance(k.flange_pose(all[0]) * X_FT, target), 1e-9);
    EXPECT_LE(angular_distance(k.flange_pose(all[0]) * X_FT, target), 1e-9);
    EXPECT_TRUE(k.within_limits(all[0]));
  }
  EXPECT_EQ(solved, 50);
  // Beyond reach: no candidate, and nothing made up.
  IkSolver::Candidates none;
  EXPECT_EQ(ik.candidates(Pose::from_translation(5, 0, 0), k.middle(), none, X_FT), 0);
}

}  // namespace
}  // namespace centric
