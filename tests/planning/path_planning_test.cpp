// Planning around obstacles: the motion bound the checks rely on, the dense trajectory check,
// plan_joint_path (OMPL) with an independent check of what it returns, the timing of waypoint
// paths, and the errors that name what blocks.
#include "centric/planning/joint_path_planner.hpp"
#include "centric/planning/free_configuration.hpp"
#include "centric/planning/path_planning_process.hpp"
#include "centric/planning/plan_around.hpp"
#include "centric/planning/trajectory_check.hpp"

#include "centric/error.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/motion/waypoint_motion.hpp"
#include "centric/robot/model_limits.hpp"

#include "arm_cell.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <random>

namespace centric {
namespace {

std::vector<JointLimits> limits_of(const Robot& robot) { return joint_limits(robot.model()); }

// The box's eight corners and every link origin, in the world, with the robot at q.
std::vector<Eigen::Vector3d> moving_points(ArmCell& c, const JointVector& q) {
  c.robot.set_joint_positions(q);
  std::vector<Eigen::Vector3d> out;
  const Pose X_WB = c.world.frames().world_pose(c.box->base());
  for (int k = 0; k < 8; ++k) out.push_back(X_WB * Eigen::Vector3d(k & 1 ? 0.1 : -0.1, k & 2 ? 0.1 : -0.1, k & 4 ? 0.1 : -0.1));
  for (int i = 0; i <= c.robot.dof(); ++i) out.push_back(c.world.frames().world_pose(c.robot.link(i)).translation());
  out.push_back(c.world.frames().world_pose(c.cup->tcp()).translation());
  return out;
}

TEST(MotionRadii, BoundHowFarAnyPointOfTheArmAndItsLoadMoves) {
  ArmCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const std::vector<double> r = cw.motion_radii(c.robot);
  ASSERT_EQ(r.size(), 6u);
  // The base joint carries the whole arm and the box: over a metre; the last one only the wrist.
  EXPECT_GT(r[0], 1.0);
  EXPECT_LT(r[5], r[0]);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), step(-0.05, 0.05);
  double tightest = 0.0;  // the largest ratio of a real move to its bound
  for (int k = 0; k < 300; ++k) {
    JointVector a(6), b(6);
    for (int i = 0; i < 6; ++i) {
      a[i] = angle(rng);
      b[i] = a[i] + step(rng);
    }
    double bound = 0.0;
    for (int i = 0; i < 6; ++i) bound += r[static_cast<std::size_t>(i)] * std::abs(b[i] - a[i]);
    const auto pa = moving_points(c, a);
    const auto pb = moving_points(c, b);
    for (std::size_t p = 0; p < pa.size(); ++p) {
      const double moved = (pb[p] - pa[p]).norm();
      EXPECT_LE(moved, bound + 1e-12) << "point " << p << " at sample " << k;
      tightest = std::max(tightest, moved / bound);
    }
  }
  EXPECT_GT(tightest, 0.3);  // a bound, not a wild overestimate
}

TEST(DenseTrajectoryCheck, FindsAThinPlateAtTheFirstContactWithinACycle) {
  ArmCell c;
  // A 2 mm plate across the box's way when the arm pans; a 1 ms cycle at the box's 1 m/s moves
  // it 1 mm, so only a check that bounds the move between samples is sure to see it.
  c.world.add_object(block("plate", {0.3, 0.002, 1.0}), Pose::from_translation(-0.45, -0.42, 0.5));
  CollisionWorld cw(c.world, {&c.robot});
  const JointVector home = c.robot.joint_positions();
  JointVector turned = home;
  turned[0] = 1.2;
  const Trajectory pan(plan_ptp(home, turned, limits_of(c.robot)));
  const auto hit = cw.first_collision_within(c.robot, pan, 0.001);
  ASSERT_TRUE(hit);
  EXPECT_TRUE(hit->pair.b == "plate" || hit->pair.a == "plate") << hit->pair.describe();
  // Brute force at 0.1 ms: the first sample that collides.
  JointVector q(6), qd(6), qdd(6);
  double first = -1.0;
  for (double t = 0.0; t <= pan.duration() && first < 0.0; t += 1e-4) {
    pan.sample(t, q, qd, qdd);
    if (!cw.is_free(c.robot, q)) first = t;
  }
  ASSERT_GE(first, 0.0);
  EXPECT_NEAR(hit->time, first, 1e-3);
  EXPECT_TRUE(test_support::throws<InvalidArgument>([&] { cw.first_collision_within(c.robot, pan, 0.0); }, {"> 0"}));
}

// The arm pans its box past a post that stands in the way at the box's height.
struct PostCell : ArmCell {
  JointVector home, goal;
  PostCell() {
    world.add_object(block("post", {0.12, 0.12, 0.5}), Pose::from_translation(-0.306, -0.421, 0.25));
    home = robot.joint_positions();
    goal = home;
    goal[0] = 1.2;
  }
};

// Every segment of the path, checked on its own at 1 mm (no point moves more between checks).
void expect_free_everywhere(const CollisionWorld& cw, const Robot& robot, const JointPath& path) {
  const std::vector<double> r = cw.motion_radii(robot);
  for (std::size_t k = 1; k < path.waypoints.size(); ++k)
    EXPECT_TRUE(segment_is_free(cw, robot, r, path.waypoints[k - 1], path.waypoints[k], 0.001)) << "segment " << k;
}

TEST(PlanJointPath, GoesAroundAPostAndEveryPartOfThePathIsFree) {
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  ASSERT_TRUE(cw.is_free(c.robot, c.home));
  ASSERT_TRUE(cw.is_free(c.robot, c.goal));
  const std::vector<double> r = cw.motion_radii(c.robot);
  ASSERT_FALSE(segment_is_free(cw, c.robot, r, c.home, c.goal, 0.005));  // the straight way hits the post
  const JointPath path = plan_joint_path(cw, c.robot, c.home, c.goal);
  EXPECT_TRUE(path.searched);
  ASSERT_GE(path.waypoints.size(), 3u);
  EXPECT_EQ((path.waypoints.front() - c.home).norm(), 0.0);  // exactly from start to goal
  EXPECT_EQ((path.waypoints.back() - c.goal).norm(), 0.0);
  for (const JointVector& w : path.waypoints) EXPECT_TRUE(c.robot.kinematics().within_limits(w));
  expect_free_everywhere(cw, c.robot, path);
  EXPECT_GT(path.checks, 10);

  // Timed rest to rest through the waypoints: within every limit at the 1 ms cycle, and free
  // when checked again as the control would run it.
  const auto limits = limits_of(c.robot);
  const Trajectory timed(plan_waypoint_motion(path.waypoints, limits, 1e-3));
  EXPECT_TRUE(validate(timed, limits, 1e-3).ok());
  EXPECT_FALSE(cw.first_collision_within(c.robot, timed, 0.002));
  EXPECT_LT((timed.goal() - c.goal).norm(), 1e-12);
}

TEST(PlanJointPath, ASearchAskedToStopEndsAtOnceRefusedAsStopped) {
  // The post's search, with no budget of checks and a minute of time: asked to stop at its
  // 5th question (a task cancelled meanwhile), it ends then.
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  PathPlanningOptions o;
  o.time_limit = 60.0;
  o.max_checks = 0;
  int asked = 0;
  o.stop = [&asked] { return ++asked >= 5; };
  try {
    plan_joint_path(cw, c.robot, c.home, c.goal, o);
    ADD_FAILURE() << "no error";
  } catch (const PathPlanningError& e) {
    EXPECT_EQ(e.reason(), PathPlanningError::Reason::stopped);
    const std::string what = e.what();
    EXPECT_NE(what.find("no path searched to the end: the search was stopped after "), std::string::npos) << what;
    EXPECT_NE(what.find(" s (the task was cancelled)"), std::string::npos) << what;
  }
  EXPECT_EQ(asked, 5);
}

TEST(PlanJointPath, EverySearchFindsAFreePathAndAFreeLineNeedsNoSearch) {
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  for (unsigned seed : {1u, 2u, 3u}) {
    PathPlanningOptions o;
    o.seed = seed;
    const JointPath path = plan_joint_path(cw, c.robot, c.home, c.goal, o);
    EXPECT_TRUE(path.searched);
    expect_free_everywhere(cw, c.robot, path);
  }
  // Panning the other way round the post is a free straight segment.
  JointVector back = c.home;
  back[0] = -0.5;
  const JointPath straight = plan_joint_path(cw, c.robot, c.home, back);
  EXPECT_FALSE(straight.searched);
  EXPECT_EQ(straight.waypoints.size(), 2u);
}

TEST(PlanJointPath, ConservativeAdvancementJudgesStraightSegmentsAsDenseChecksDoWithFewerChecks) {
  // Random free start and goal around the post: the straight segment is the path (no search)
  // exactly when a check at every 1 mm of motion finds it free; with conservative advancement
  // the verdict takes far fewer configurations than with a check every max_move.
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const std::vector<double> r = cw.motion_radii(c.robot);
  std::mt19937_64 rng(3);
  const auto draw = [&] {
    for (;;) {
      JointVector q(6);
      for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
      q[1] -= 1.5;  // the upper arm above the shoulder, mostly
      if (cw.is_free(c.robot, q)) return q;
    }
  };
  int free = 0, blocked = 0;
  long advancing = 0, stepping = 0;
  for (int k = 0; k < 150; ++k) {
    const JointVector a = draw(), b = draw();
    const bool dense = segment_is_free(cw, c.robot, r, a, b, 0.001);
    PathPlanningOptions o;
    o.time_limit = 0.02;
    long checks[2] = {0, 0};
    for (const bool advance : {true, false}) {
      o.conservative_advancement = advance;
      try {
        const JointPath path = plan_joint_path(cw, c.robot, a, b, o);
        EXPECT_EQ(!path.searched, dense) << "segment " << k << (advance ? ", advancing" : ", stepping");
        if (!path.searched) checks[advance ? 0 : 1] = path.checks;
      } catch (const PathPlanningError&) {
        EXPECT_FALSE(dense) << "segment " << k;
      }
    }
    if (dense) {
      advancing += checks[0];
      stepping += checks[1];
    }
    (dense ? free : blocked)++;
  }
  EXPECT_GT(free, 20);
  EXPECT_GT(blocked, 20);
  EXPECT_LT(advancing * 5, stepping);  // at least five times fewer checks on the free segments
}

TEST(PlanJointPath, KeepsTheClearanceFromObstaclesWhenStartAndGoalDo) {
  PostCell c;
  CollisionOptions o;
  o.clearance = 0.03;
  CollisionWorld cw(c.world, {&c.robot}, o);
  cw.set_obstacles({"post"});
  ASSERT_TRUE(cw.is_clear(c.robot, c.home));
  const JointPath path = plan_joint_path(cw, c.robot, c.home, c.goal);
  EXPECT_TRUE(path.kept_clearance);
  // Densely along the timed path, no body of the robot comes within 3 cm of the post.
  const auto limits = limits_of(c.robot);
  const Trajectory timed(plan_waypoint_motion(path.waypoints, limits, 1e-3));
  JointVector q(6), qd(6), qdd(6);
  double closest = 1.0;
  for (double t = 0.0; t <= timed.duration(); t += 2e-3) {
    timed.sample(t, q, qd, qdd);
    c.robot.set_joint_positions(q);
    cw.update();
    if (auto p = cw.min_clearance(0.2)) closest = std::min(closest, p->distance);
  }
  EXPECT_GE(closest, 0.03 - 1e-6);
}

TEST(PlanJointPath, NamesWhatBlocksAndRefusesBadInput) {
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  using Reason = PathPlanningError::Reason;
  // A goal with the box in the wall behind the robot.
  JointVector into_wall = c.home;
  into_wall[0] = 3.141592653589793;
  try {
    plan_joint_path(cw, c.robot, c.home, into_wall);
    ADD_FAILURE() << "no error";
  } catch (const PathPlanningError& e) {
    EXPECT_EQ(e.reason(), Reason::goal_in_collision);
    ASSERT_TRUE(e.blocking());
    EXPECT_EQ(e.blocking()->b, "wall") << e.what();
    EXPECT_NE(std::string(e.what()).find("the goal"), std::string::npos) << e.what();
  }
  try {
    plan_joint_path(cw, c.robot, into_wall, c.home);
    ADD_FAILURE() << "no error";
  } catch (const PathPlanningError& e) {
    EXPECT_EQ(e.reason(), Reason::start_in_collision);
  }
  // A goal inside a closed cage: free there, but no way in.
  CollisionWorld caged_world(c.world, {&c.robot});
  const Pose X_W_box = [&] {
    c.robot.set_joint_positions(c.goal);
    const Pose X = c.world.frames().world_pose(c.box->base());
    c.robot.set_joint_positions(c.home);
    return X;
  }();
  const Eigen::Vector3d centre = X_W_box.translation();
  int side = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d size = Eigen::Vector3d::Constant(0.5);
      size[axis] = 0.01;
      Eigen::Vector3d at = centre;
      at[axis] += sign * 0.24;
      c.world.add_object(block("cage" + std::to_string(side++), size), Pose::from_translation(at));
    }
  caged_world.update();
  PathPlanningOptions quick;
  quick.time_limit = 0.2;
  try {
    plan_joint_path(caged_world, c.robot, c.home, c.goal, quick);
    ADD_FAILURE() << "no error";
  } catch (const PathPlanningError& e) {
    // Either the arm's wrist is in the cage's lid at the goal, or there is no way in.
    EXPECT_TRUE(e.reason() == Reason::no_path || e.reason() == Reason::goal_in_collision) << e.what();
    ASSERT_TRUE(e.blocking()) << e.what();
    EXPECT_EQ(e.blocking()->b.rfind("cage", 0), 0u) << e.what();
  }
  JointVector out_of_range = c.home;
  out_of_range[2] = 4.0;  // the elbow stops at +-180 deg
  try {
    plan_joint_path(cw, c.robot, c.home, out_of_range);
    ADD_FAILURE() << "no error";
  } catch (const PathPlanningError& e) {
    EXPECT_EQ(e.reason(), Reason::outside_limits);
    EXPECT_NE(std::string(e.what()).find("outside the joint limits"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plan_joint_path(cw, c.robot, JointVector::Zero(5), c.goal), InvalidArgument);
  PathPlanningOptions none;
  none.time_limit = 0.0;
  EXPECT_THROW(plan_joint_path(cw, c.robot, c.home, c.goal, none), InvalidArgument);
}

TEST(WaypointMotion, StaysOnEverySegmentAndRestsAtEveryWaypoint) {
  std::vector<JointLimits> limits(2);
  for (JointLimits& l : limits) {
    l.velocity = 1.0;
    l.acceleration = 2.0;
    l.jerk = 20.0;
  }
  limits[1].velocity = 0.5;  // the tighter joint sets the pace where it moves
  std::vector<JointVector> w(4, JointVector::Zero(2));
  w[1] << 1.0, 0.0;
  w[2] << 1.0, 1.0;
  w[3] << 1.0, 1.0;  // a repeat: skipped
  const SampledTrajectory m = plan_waypoint_motion(w, limits, 1e-3);
  EXPECT_LT((m.goal() - w[2]).norm(), 1e-15);
  EXPECT_TRUE(validate(Trajectory(m), limits, 1e-3).ok());
  int rests = 0;
  for (int k = 0; k < m.knots(); ++k) {
    const JointVector q = m.position(k);
    // On the first segment q[1] = 0, on the second q[0] = 1: one of them exactly.
    EXPECT_TRUE(std::abs(q[1]) <= 1e-15 || std::abs(q[0] - 1.0) <= 1e-15) << "knot " << k;
    if (m.velocity(k).norm() == 0.0) ++rests;
  }
  EXPECT_EQ(rests, 3);  // start, the corner, the goal
  // The second segment moves only joint 1, at most at its own limit.
  double fastest = 0.0;
  for (int k = 0; k < m.knots(); ++k) fastest = std::max(fastest, std::abs(m.velocity(k)[1]));
  EXPECT_LE(fastest, 0.5 + 1e-12);
  EXPECT_GT(fastest, 0.49);

  EXPECT_THROW(plan_waypoint_motion({}, limits), InvalidArgument);
  std::vector<JointLimits> bad = limits;
  bad[0].jerk = 0.0;
  EXPECT_THROW(plan_waypoint_motion(w, bad), InvalidArgument);
}

TEST(WaypointMotion, ConcatenatedMotionsMeetAtRestAndKeepTheirKnots) {
  std::vector<JointLimits> limits(1);
  limits[0].velocity = 1.0;
  limits[0].acceleration = 2.0;
  limits[0].jerk = 20.0;
  JointVector a(1), b(1), c(1);
  a << 0.0;
  b << 0.7;
  c << -0.2;
  const std::array<Trajectory, 2> parts{Trajectory(plan_ptp(a, b, limits)), Trajectory(plan_ptp(b, c, limits))};
  const SampledTrajectory joined = concatenate(parts, 1e-3);
  EXPECT_LT(std::abs(joined.goal()[0] - c[0]), 1e-12);
  EXPECT_NEAR(joined.duration(), std::ceil(parts[0].duration() / 1e-3 - 1e-9) * 1e-3 +
                                     std::ceil(parts[1].duration() / 1e-3 - 1e-9) * 1e-3,
              1e-9);
  EXPECT_TRUE(validate(Trajectory(joined), limits, 1e-3).ok());
  const std::array<Trajectory, 2> gap{Trajectory(plan_ptp(a, b, limits)), Trajectory(plan_ptp(a, c, limits))};
  EXPECT_TRUE(test_support::throws<InvalidArgument>([&] { concatenate(gap); }, {"does not start where"}));
}

// The stateless checks the cell's guard runs: a blocked PTP is named (robot, motion, time,
// bodies), planned around (exactly from start to goal, within limits, free), and the branch
// choice skips configurations that collide.
// A configuration on the straight way where the held box is in the post (the first contact).
JointVector in_the_post(const PostCell& c, const CollisionWorld& cw) {
  const Trajectory direct(plan_ptp(c.home, c.goal, limits_of(c.robot)));
  const auto hit = cw.first_collision_within(c.robot, direct, 0.001);
  JointVector q, qd, qdd;
  direct.sample(hit ? hit->time : 0.0, q, qd, qdd);
  return q;
}

TEST(TrajectoryCheck, NamesTheRobotTheMotionTheTimeAndTheBodies) {
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const auto limits = limits_of(c.robot);
  const Trajectory direct(plan_ptp(c.home, c.goal, limits));
  const auto hit = find_collision(cw, c.robot, direct, "ptp to goal", {});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->robot(), "ur10e");
  EXPECT_TRUE(hit->pair().a == "post" || hit->pair().b == "post") << hit->what();
  EXPECT_GT(hit->time(), 0.0);
  EXPECT_LT(hit->time(), direct.duration());
  EXPECT_EQ(std::string(hit->what()).rfind("ur10e: ptp to goal would collide ", 0), 0u) << hit->what();
  const Robot* const robots[] = {&c.robot};
  const auto together = find_collision(cw, robots, std::span<const Trajectory>(&direct, 1), "lin of both", {});
  ASSERT_TRUE(together);
  EXPECT_NEAR(together->time(), hit->time(), 1e-9);
  EXPECT_EQ(std::string(together->what()).rfind("ur10e: lin of both would collide ", 0), 0u) << together->what();
  JointVector aside = c.home;
  aside[0] = -0.3;  // away from the post
  EXPECT_FALSE(find_collision(cw, c.robot, Trajectory(plan_ptp(c.home, aside, limits)), "ptp aside", {}));
}

TEST(PlanAround, GoesAroundWhatBlocksAPtpWithinLimitsFromStartToGoal) {
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const auto limits = limits_of(c.robot);
  const Trajectory timed = plan_around(cw, c.robot, c.home, c.goal, limits, "ptp to goal", {}, {});
  EXPECT_EQ((timed.start() - c.home).norm(), 0.0);
  EXPECT_LT((timed.goal() - c.goal).norm(), 1e-12);
  EXPECT_TRUE(validate(timed, limits, 1e-3).ok());
  EXPECT_FALSE(cw.first_collision_within(c.robot, timed, 0.002));
  // A goal inside the post: no path, and the message says which motion it was.
  const JointVector inside = in_the_post(c, cw);
  ASSERT_FALSE(cw.is_free(c.robot, inside));
  EXPECT_TRUE(test_support::throws<PathPlanningError>(
      [&] { plan_around(cw, c.robot, c.home, inside, limits, "ptp into the post", {}, {}); }, {"ptp into the post: "}));
}

TEST(FreeConfiguration, SkipsTheBranchesThatCollideAndNamesWhatBlocksWhenAllDo) {
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const JointVector inside = in_the_post(c, cw);
  ASSERT_FALSE(cw.is_free(c.robot, inside));
  const std::array<JointVector, 2> candidates{inside, c.home};
  EXPECT_EQ(first_free(cw, c.robot, candidates), std::optional<std::size_t>(1));
  EXPECT_FALSE(first_free(cw, c.robot, std::span<const JointVector>(candidates.data(), 1)));
  // The flange where it is now: free, and the nearest solution is where the arm is.
  const Pose X_here = c.robot.kinematics().flange_pose(c.home);
  const FreeConfiguration here = free_configuration(cw, c.robot, X_here, c.home, Pose::identity());
  ASSERT_TRUE(here.q);
  EXPECT_LT((*here.q - c.home).norm(), 1e-9);
  EXPECT_TRUE(here.blocking.empty());
  // The flange where the box it holds is inside the post: every branch holds it there.
  const FreeConfiguration blocked =
      free_configuration(cw, c.robot, c.robot.kinematics().flange_pose(inside), c.home, Pose::identity());
  EXPECT_FALSE(blocked.q);
  ASSERT_FALSE(blocked.blocking.empty());
  EXPECT_TRUE(std::any_of(blocked.blocking.begin(), blocked.blocking.end(),
                          [](const CollisionPair& p) { return p.a == "post" || p.b == "post"; }));
}

TEST(PathPlanningProcess, IsMadeOnceAndRefusesOtherSettingsAfterwards) {
  PostCell c;
  CollisionWorld cw(c.world, {&c.robot});
  plan_joint_path(cw, c.robot, c.home, c.goal);  // a search made the defaults, if nothing did before
  EXPECT_NO_THROW(set_path_planning_process({}));
  EXPECT_TRUE(test_support::throws<InvalidState>([] { set_path_planning_process({.quiet = true, .seed = 7}); },
                                                 {"made already", "seed 1"}));
}

}  // namespace
}  // namespace centric
