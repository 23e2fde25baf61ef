// CollisionWorld::free_motion: negative exactly where is_free (is_clear) is false, and no
// configuration that moves no point of the arm further than the bound from a free one collides;
// free_span: nothing within it along its motion collides;
// a UR10e holding a box among a wall, a table, a post and a floor.
#include "centric/planning/collision_world.hpp"

#include "arm_cell.hpp"

#include "centric/robot/robot.hpp"
#include "centric/world/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace centric {
namespace {

struct BusyCell : ArmCell {
  BusyCell() {
    world.add_object(block("table", {0.8, 0.8, 0.05}), Pose::from_translation(-0.2, 0.7, 0.3));
    world.add_object(block("post", {0.1, 0.1, 1.2}), Pose::from_translation(-0.5, -0.5, 0.6));
    // 2 mm under the first link's housing, which the base joint turns in place: left out of the
    // bound (else it would be 2 mm everywhere), still checked.
    world.add_object(block("floor", {3.0, 3.0, 0.02}), Pose::from_translation(0, 0, -0.03));
  }
  JointVector draw(std::mt19937_64& rng) const {
    JointVector q(6);
    const JointVector lo = robot.kinematics().lower_limits(), hi = robot.kinematics().upper_limits();
    for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(std::max(lo[i], -3.1), std::min(hi[i], 3.1))(rng);
    return q;
  }
};

// A joint step that moves no point further than `move` by motion_radii: a random direction scaled.
JointVector step(std::mt19937_64& rng, const std::vector<double>& radii, double move) {
  JointVector dq(6);
  double bound = 0.0;
  for (int i = 0; i < 6; ++i) {
    dq[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    bound += radii[static_cast<std::size_t>(i)] * std::abs(dq[i]);
  }
  return dq * (move / bound);
}

TEST(FreeMotion, NegativeExactlyWhereTheArmIsNotFreeOrNotClear) {
  BusyCell c;
  CollisionOptions options;
  options.clearance = 0.03;
  CollisionWorld cw(c.world, {&c.robot}, options);
  std::mt19937_64 rng(11);
  int free = 0, blocked = 0, free_not_clear = 0;
  for (int k = 0; k < 1500; ++k) {
    const JointVector q = c.draw(rng);
    const bool is_free = cw.is_free(c.robot, q), is_clear = cw.is_clear(c.robot, q);
    EXPECT_EQ(cw.free_motion(c.robot, q, 1.0) >= 0.0, is_free) << "at configuration " << k;
    // is_clear's prefilter lets a padded box's corner pass; free_motion does not: never looser.
    if (cw.free_motion(c.robot, q, 1.0, true) >= 0.0) {
      EXPECT_TRUE(is_clear) << "at configuration " << k;
    }
    (is_free ? free : blocked)++;
    if (is_free && !is_clear) ++free_not_clear;
  }
  EXPECT_GT(free, 100);
  EXPECT_GT(blocked, 100);
  EXPECT_GT(free_not_clear, 10);
}

TEST(FreeMotion, NothingWithinTheBoundCollides) {
  BusyCell c;
  CollisionOptions options;
  options.clearance = 0.02;
  CollisionWorld cw(c.world, {&c.robot}, options);
  const std::vector<double> radii = cw.motion_radii(c.robot);
  std::mt19937_64 rng(5);
  std::vector<double> bounds;
  int tried = 0;
  for (int k = 0; k < 1200; ++k) {
    const JointVector q = c.draw(rng);
    for (const bool clear : {false, true}) {
      const double m = cw.free_motion(c.robot, q, 0.5, clear);
      if (m <= 1e-3) continue;
      bounds.push_back(m);
      for (int d = 0; d < 10; ++d) {
        const JointVector dq = step(rng, radii, m * (1.0 - 1e-9));
        for (const double t : {0.5, 1.0}) {
          const JointVector at = q + t * dq;
          EXPECT_TRUE(clear ? cw.is_clear(c.robot, at) : cw.is_free(c.robot, at)) << "configuration " << k << ", step " << d;
          ++tried;
        }
      }
    }
  }
  ASSERT_GT(bounds.size(), 100u);
  std::sort(bounds.begin(), bounds.end());
  // Not a vacuous bound: the median is over 1 cm (the UR's last wrist link, 2 mm from link 4 by
  // design whatever the wrist does, is left out: else it would be 1 mm).
  EXPECT_GT(bounds[bounds.size() / 2], 0.01);
  EXPECT_LE(bounds.back(), 0.5);                // and capped
  EXPECT_GT(tried, 2000);
}

TEST(FreeMotion, OneJointAtATimeTheFirstCollisionLiesBeyondTheBoundAndNotFarBeyond) {
  // Each joint turned alone from a free configuration, scanned at 2 % of the bound up to three
  // times it: the first collision lies beyond the bound (sound), and in some case within 2.5
  // times it (a bound that were 2.5 times too large would be caught).
  BusyCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const std::vector<double> radii = cw.motion_radii(c.robot);
  std::mt19937_64 rng(5);
  double tightest = std::numeric_limits<double>::infinity();
  int met = 0;
  for (int k = 0; k < 1000; ++k) {
    const JointVector q = c.draw(rng);
    const double m = cw.free_motion(c.robot, q, 0.5);
    if (m <= 1e-3) continue;
    for (int j = 0; j < 6; ++j)
      for (const double sign : {-1.0, 1.0}) {
        JointVector dq = JointVector::Zero(6);
        dq[j] = sign * m / radii[static_cast<std::size_t>(j)];
        for (double f = 0.02; f <= 3.0; f += 0.02)
          if (!cw.is_free(c.robot, q + f * dq)) {
            EXPECT_GT(f, 1.0) << "configuration " << k << ", joint " << j;
            tightest = std::min(tightest, f);
            ++met;
            break;
          }
      }
  }
  EXPECT_GE(met, 5);
  EXPECT_LT(tightest, 2.5);
}

TEST(FreeSpan, NothingWithinTheSpanCollidesAndItIsNoLooserThanFreeMotion) {
  // Random straight motions from free configurations: every configuration within the span,
  // either way, is free (scanned at 1 % of it); the first collision beyond it lies, in some
  // case, within 2.5 times it; and the span is never shorter than free_motion's bound over the
  // motion's travel.
  BusyCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const std::vector<double> radii = cw.motion_radii(c.robot);
  std::mt19937_64 rng(9);
  double tightest = std::numeric_limits<double>::infinity();
  int spans = 0;
  for (int k = 0; k < 1500; ++k) {
    const JointVector q = c.draw(rng);
    if (!cw.is_free(c.robot, q)) {
      EXPECT_LT(cw.free_span(c.robot, q, c.draw(rng) - q, 1.0), 0.0);
      continue;
    }
    const JointVector dq = step(rng, radii, 0.3);  // 30 cm of travel
    const double t = cw.free_span(c.robot, q, dq, 1.0);
    ASSERT_GE(t, 0.0);
    EXPECT_GE(t + 1e-12, std::min(1.0, cw.free_motion(c.robot, q, 1.0) / 0.3)) << "configuration " << k;
    if (t < 1e-3) continue;
    ++spans;
    for (int i = -100; i <= 100; ++i) EXPECT_TRUE(cw.is_free(c.robot, q + dq * (t * i / 100.0))) << "configuration " << k;
    for (double f = 1.02; f <= 3.0; f += 0.02)
      if (!cw.is_free(c.robot, q + dq * (t * f))) {
        tightest = std::min(tightest, f);
        break;
      }
  }
  EXPECT_GT(spans, 100);
  EXPECT_LT(tightest, 2.5);
}

TEST(FreeSpan, HoldsForOtherArmsToo) {
  // A KUKA iiwa (its links covered along the chain's segments, joint axes not all along the
  // frames' z) and a Panda among blocks: nothing within the span of a random motion collides.
  for (const char* model : {"iiwa14", "panda"}) {
    World world;
    Robot robot(world, "arm", RobotModel::builtin(model), Pose::identity());
    world.add_object(block("table", {0.6, 1.2, 0.05}), Pose::from_translation(0.55, 0, 0.2));
    world.add_object(block("post", {0.1, 0.1, 1.0}), Pose::from_translation(-0.4, 0.3, 0.5));
    CollisionWorld cw(world, {&robot});
    const JointVector lo = robot.kinematics().lower_limits(), hi = robot.kinematics().upper_limits();
    std::mt19937_64 rng(4);
    const auto draw = [&] {
      JointVector q(robot.dof());
      for (int i = 0; i < robot.dof(); ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
      return q;
    };
    int spans = 0;
    for (int k = 0; k < 800; ++k) {
      const JointVector q = draw();
      if (!cw.is_free(robot, q)) continue;
      const JointVector dq = 0.3 * (draw() - q);
      const double t = cw.free_span(robot, q, dq, 1.0);
      ASSERT_GE(t, 0.0);
      if (t < 1e-3) continue;
      ++spans;
      for (int i = -50; i <= 50; ++i) EXPECT_TRUE(cw.is_free(robot, q + dq * (t * i / 50.0))) << model << " " << k;
    }
    EXPECT_GT(spans, 50) << model;
  }
}

TEST(FreeMotion, TheBoundIsTheGapToTheWallWhenItIsTheNearest) {
  // The held box's bottom face 0.1 m from the wall's face, nothing else nearer: the bound is
  // that gap less the cores' insets (half the contact tolerance each).
  ArmCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const JointVector q = c.robot.joint_positions();
  const double m = cw.free_motion(c.robot, q, 10.0);
  c.robot.set_joint_positions(q);
  cw.update();
  const auto closest = cw.min_clearance();
  ASSERT_TRUE(closest);
  EXPECT_GT(m, 0.0);
  EXPECT_LE(m, closest->distance + 1e-4 + 1e-9);
}

}  // namespace
}  // namespace centric
