// CollisionWorld: penetration, touching and distance between primitives; a UR10e with its tool
// and a held box against a wall at configurations it is put in by joint values; the allowed
// contacts; and an independent cross-check: is_free at random configurations against the world
// actually moved there and checked whole.
#include "centric/planning/collision_world.hpp"

#include "centric/error.hpp"

#include "centric/motion/joint_trajectory.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include "arm_cell.hpp"
#include "support/test_support.hpp"
#include "support/ur_holding_box.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

namespace centric {
namespace {

TEST(CollisionWorld, PenetrationTouchingAndDistanceOfBoxes) {
  World world;
  world.add_object(block("a", {0.2, 0.2, 0.2}), Pose::identity());
  const PhysicalObject& b = world.add_object(block("b", {0.2, 0.2, 0.2}), Pose::from_translation(0.19, 0, 0));
  CollisionWorld cw(world, {});
  auto hits = cw.collisions();
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].a, "a");
  EXPECT_EQ(hits[0].b, "b");
  EXPECT_NEAR(hits[0].distance, -0.01, 1e-6);
  EXPECT_EQ(hits[0].describe(), "a and b: 10.0 mm deep");

  world.place(b, world.frames().world(), Pose::from_translation(0.2, 0, 0));  // face to face
  cw.update();
  EXPECT_TRUE(cw.collisions().empty());
  world.place(b, world.frames().world(), Pose::from_translation(0.25, 0.0, 0));
  cw.update();
  const auto closest = cw.min_distance();
  ASSERT_TRUE(closest);
  EXPECT_NEAR(closest->distance, 0.05, 1e-9);
  EXPECT_FALSE(cw.min_distance(0.04));  // nothing within 4 cm

  // An obstacle added, then removed: the world model is the one source.
  world.add_object(block("c", {0.1, 0.1, 0.1}), Pose::from_translation(0.0, 0.1, 0));
  cw.update();
  ASSERT_EQ(cw.collisions().size(), 1u);
  EXPECT_EQ(cw.collisions()[0].b, "c");
  world.remove_object("c");
  cw.update();
  EXPECT_TRUE(cw.collisions().empty());
  EXPECT_EQ(cw.bodies(), (std::vector<std::string>{"a", "b", "the floor"}));
}

// Pans the arm from q in steps of 0.01 rad until something collides (with the box held, only
// the box, the lowest and farthest part, reaches the wall); q is left at that pan.
std::optional<CollisionPair> pan_to_first_collision(const CollisionWorld& cw, const Robot& robot, JointVector& q) {
  std::optional<CollisionPair> first;
  for (double pan = 0.0; pan <= 3.2 && !first; pan += 0.01) {
    q[0] = pan;
    first = cw.first_collision(robot, q);
  }
  return first;
}

TEST(CollisionWorld, TheArmItsToolAndTheHeldBoxAgainstAWall) {
  ArmCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const auto names = cw.bodies();
  EXPECT_NE(std::find(names.begin(), names.end(), "ur10e/link3"), names.end());
  EXPECT_TRUE(cw.collisions().empty()) << cw.collisions().front().describe();
  const JointVector home = c.robot.joint_positions();
  EXPECT_TRUE(cw.is_free(c.robot, home));

  // Turned round (pan by pi): the box and the tool go into the wall behind the robot.
  JointVector turned = home;
  turned[0] = 3.141592653589793;
  const auto hit = cw.first_collision(c.robot, turned);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->b, "wall") << hit->describe();
  EXPECT_LT(hit->distance, 0.0);
  // The query did not move the robot.
  EXPECT_TRUE(test_support::poses_near(c.world.frames().world_pose(c.robot.flange()),
                                       c.robot.kinematics().flange_pose(home), 1e-12));
}

TEST(CollisionWorld, AHeldBoxMovesWithTheArmAndAReleasedOneStays) {
  ArmCell c;
  CollisionWorld cw(c.world, {&c.robot});
  JointVector q = c.robot.joint_positions();
  const std::optional<CollisionPair> first = pan_to_first_collision(cw, c.robot, q);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->a, "box");
  EXPECT_EQ(first->b, "wall");
  // Released where it is: it stays, so the same pan is free of it (the tool is not in the wall).
  c.cup->release();
  cw.update();
  const auto after = cw.first_collision(c.robot, q);
  EXPECT_TRUE(!after || after->a != "box") << after->describe();
}

// The lowest point of a body's shapes in the world.
double lowest_point(const World& world, const PhysicalObject& o) {
  double z = std::numeric_limits<double>::infinity();
  const Pose X_WB = world.frames().world_pose(o.base());
  for (const Geometry& g : o.geometry()) {
    const Eigen::Vector3d h = 0.5 * std::get<Box>(g.shape).size;
    for (int c = 0; c < 8; ++c)
      z = std::min(z, (X_WB * g.X_BG * Eigen::Vector3d(c & 1 ? h.x() : -h.x(), c & 2 ? h.y() : -h.y(),
                                                       c & 4 ? h.z() : -h.z())).z());
  }
  return z;
}

// Lowers the held box by joint `joint` in steps of 1 mrad until something collides: the pair, and
// the box's lowest point at the last free step and at the collision.
struct Lowered {
  std::optional<CollisionPair> hit;
  double z_free = 0.0, z_hit = 0.0;
};
Lowered lower_until_collision(test_support::UrHoldingBox& c, const CollisionWorld& cw, int joint) {
  const JointVector home = c.robot.joint_positions();
  JointVector q = home;
  Lowered out;
  out.z_free = lowest_point(c.world, *c.box);
  for (int k = 0; k < 3000 && !out.hit; ++k) {
    q[joint] += 0.001;
    out.hit = cw.first_collision(c.robot, q);
    c.robot.set_joint_positions(q);
    (out.hit ? out.z_hit : out.z_free) = lowest_point(c.world, *c.box);
  }
  c.robot.set_joint_positions(home);
  return out;
}

// A cell stands on a floor, as physics has one: a held box lowered into it collides once it is a
// contact tolerance deep; a box resting on it does not. A fixture whose feet stand lower sets the
// floor there. The floor is a body (listed).
TEST(CollisionWorld, TheFloorStopsAHeldBoxButNotOneRestingOnIt) {
  test_support::UrHoldingBox c("box", {0.2, 0.2, 0.2}, 2.0);
  CollisionWorld cw(c.world, {&c.robot});
  const auto names = cw.bodies();
  EXPECT_NE(std::find(names.begin(), names.end(), "the floor"), names.end());
  EXPECT_TRUE(cw.collisions().empty());
  const Lowered at_zero = lower_until_collision(c, cw, 2);  // by the elbow
  ASSERT_TRUE(at_zero.hit);
  EXPECT_EQ(at_zero.hit->a + " | " + at_zero.hit->b, "box | the floor") << at_zero.hit->describe();
  EXPECT_GE(at_zero.z_free, -1e-4 - 1e-9);  // free: at most the tolerance deep
  EXPECT_LT(at_zero.z_hit, -1e-4 + 1e-9);   // collides: deeper than that
  EXPECT_LT(at_zero.z_free - at_zero.z_hit, 0.002);
  // Released on the floor: it rests there, touching, not colliding.
  c.cup->release();
  const Pose X_bottom_base = c.world.frames().lookup(c.box->frame("bottom"), c.box->base());
  c.world.place(*c.box, c.world.frames().world(), Pose::from_translation(0.6, 0.3, 0) * X_bottom_base);
  cw.update();
  EXPECT_TRUE(cw.collisions().empty());

  // A stand whose feet are 0.3 m down, away from the arm: the box goes down to there.
  test_support::UrHoldingBox deep("box", {0.2, 0.2, 0.2}, 2.0);
  deep.world.add_object(block("stand", {0.4, 0.4, 0.3}), Pose::from_translation(-2.0, 0, -0.15));
  CollisionWorld lower(deep.world, {&deep.robot});
  const Lowered at_feet = lower_until_collision(deep, lower, 1);  // by the shoulder
  ASSERT_TRUE(at_feet.hit);
  EXPECT_EQ(at_feet.hit->a + " | " + at_feet.hit->b, "box | the floor") << at_feet.hit->describe();
  EXPECT_GE(at_feet.z_free, -0.3 - 1e-4 - 1e-9);
  EXPECT_LT(at_feet.z_hit, -0.3 - 1e-4 + 1e-9);
}

TEST(CollisionWorld, ACylinderStandingOnABlockTouchesItAndOnePushedIntoAnotherCollides) {
  World world;
  // A can (r 0.04, h 0.12) standing on a block's top face, its side 1 cm into a second block.
  world.add_object(block("floor", {1.0, 1.0, 0.1}), Pose::from_translation(0, 0, -0.05));
  world.add_object(Workpiece::cylinder("can", 0.04, 0.12, 0.4), Pose::from_translation(0, 0, 0.06));
  world.add_object(block("post", {0.1, 0.1, 0.3}), Pose::from_translation(0.04 + 0.05 - 0.01, 0, 0.2));
  CollisionWorld cw(world, {});
  const auto hits = cw.collisions();
  ASSERT_EQ(hits.size(), 1u) << (hits.empty() ? std::string("no collision") : hits.front().describe());
  EXPECT_EQ(hits[0].a == "can" ? hits[0].b : hits[0].a, "post") << hits[0].describe();
  EXPECT_NEAR(hits[0].distance, -0.01, 1e-4) << hits[0].describe();
}

TEST(CollisionWorld, AHeldCylinderMovesWithTheArmAndAReleasedOneStays) {
  // The UR10e's tool pointing down, parallel jaws holding a can by its side: the can lies across
  // below the TCP, its axis horizontal.
  World world;
  Robot robot{world, "ur10e", RobotModel::builtin("ur10e"), Pose::identity()};
  JointVector q(6);
  q << 0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0;
  robot.set_joint_positions(q);
  GripperSpec s;
  s.name = "jaws";
  s.kind = GripperKind::ParallelJaw;
  s.stroke = 0.1;
  s.X_BT = Pose::from_translation(0, 0, 0.14);
  s.max_payload = 3;
  s.geometry = {Geometry{Box{{0.04, 0.04, 0.1}}, Pose::from_translation(0, 0, 0.05)}};  // narrower than the can
  Gripper jaws(world, s, robot.flange());
  const PhysicalObject& can = world.add_object(Workpiece::cylinder("can", 0.04, 0.12, 0.4), Pose::identity());
  world.place(can, jaws.tcp(), world.frames().lookup(can.frame("grip_side_0"), can.base()));
  jaws.grip(can, "grip_side_0");
  world.add_object(block("wall", {0.05, 2.0, 2.0}), Pose::from_translation(0.6, 0, 1.0));
  CollisionWorld cw(world, {&robot});
  EXPECT_TRUE(cw.collisions().empty()) << cw.collisions().front().describe();
  // Pan until the can, the lowest and farthest part, reaches the wall.
  std::optional<CollisionPair> first;
  for (double pan = 0.0; pan <= 3.2 && !first; pan += 0.01) {
    q[0] = pan;
    first = cw.first_collision(robot, q);
  }
  ASSERT_TRUE(first);
  EXPECT_EQ(first->a, "can") << first->describe();
  EXPECT_EQ(first->b, "wall") << first->describe();
  EXPECT_LT(first->distance, 0.0);
  // Released where it was: the arm alone at that pan is clear of the wall.
  jaws.release();
  cw.update();
  const auto after = cw.first_collision(robot, q);
  EXPECT_TRUE(!after || after->a != "can") << after->describe();
}

TEST(CollisionWorld, IsFreeAgreesWithTheWorldMovedThereAtRandomConfigurations) {
  ArmCell c;
  CollisionWorld cw(c.world, {&c.robot});
  std::mt19937_64 rng(7);
  const JointVector lo = c.robot.kinematics().lower_limits(), hi = c.robot.kinematics().upper_limits();
  int free = 0, blocked = 0;
  for (int k = 0; k < 300; ++k) {
    JointVector q(6);
    for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(std::max(lo[i], -3.2), std::min(hi[i], 3.2))(rng);
    const bool quick = cw.is_free(c.robot, q);
    c.robot.set_joint_positions(q);
    cw.update();
    // The whole world as it is now, restricted to pairs with a moving body.
    bool whole = true;
    for (const CollisionPair& p : cw.collisions())
      if (p.a.rfind("ur10e", 0) == 0 || p.a == "cup" || p.a == "box" || p.b.rfind("ur10e", 0) == 0 || p.b == "cup" ||
          p.b == "box")
        whole = false;
    EXPECT_EQ(quick, whole) << "at configuration " << k;
    (quick ? free : blocked)++;
  }
  // Both outcomes occur, so the comparison says something.
  EXPECT_GT(free, 30);
  EXPECT_GT(blocked, 30);
}

TEST(CollisionWorld, APtpIsCheckedDenselyAndTheFirstCollisionIsTimed) {
  ArmCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const std::vector<JointLimits> limits = joint_limits(c.robot.model());
  const JointVector home = c.robot.joint_positions();
  JointVector aside = home, round = home;
  aside[0] = 0.5;
  round[0] = 3.141592653589793;
  EXPECT_FALSE(cw.first_collision_within(c.robot, Trajectory(plan_ptp(home, aside, limits)), 1e-3));
  const Trajectory into_wall(plan_ptp(home, round, limits));
  const auto hit = cw.first_collision_within(c.robot, into_wall, 1e-3);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->pair.b, "wall");
  EXPECT_GT(hit->time, 0.0);
  EXPECT_LT(hit->time, into_wall.duration());
  // The earliest: one cycle before, the arm is free.
  JointVector q(6), qd(6), qdd(6);
  into_wall.sample(hit->time - 1e-3, q, qd, qdd);
  EXPECT_TRUE(cw.is_free(c.robot, q));
  into_wall.sample(hit->time, q, qd, qdd);
  EXPECT_FALSE(cw.is_free(c.robot, q));
  EXPECT_TRUE(test_support::throws<InvalidArgument>([&] { cw.first_collision_within(c.robot, into_wall, 0.0); }, {"> 0"}));
}

// A cell that gains obstacles one by one (a timeline of thousands of events): an update after
// each costs the pairs of what was added, a check of what one of them blocks costs its pairs,
// however many obstacles there already are (counted, not timed: the work a return to a table
// of every pair per update, or to checking every pair per event, would show at once).
TEST(CollisionWorld, AddingAnObstacleOrCheckingItCostsItsPairsNotThoseOfTheWholeCell) {
  ArmCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const std::vector<JointLimits> limits = joint_limits(c.robot.model());
  const JointVector home = c.robot.joint_positions();
  JointVector aside = home;
  aside[0] = 0.5;
  const Trajectory turn(plan_ptp(home, aside, limits));
  const std::size_t moving = 7 + 2;  // the arm's links with a base, the cup and the held box
  std::vector<long> listed, looked;  // per obstacle added: what its update and its check cost
  for (int i = 0; i < 400; ++i) {
    const std::string name = "crate" + std::to_string(i);
    c.world.add_object(block(name, {0.05, 0.05, 0.05}), Pose::from_translation(3.0 + 0.1 * (i % 20), 0.1 * (i / 20), 0.5));
    const CollisionWorld::Counts before = cw.counts();
    cw.update();
    const std::string names[] = {name};
    const Robot* const robots[] = {&c.robot};
    EXPECT_FALSE(cw.first_collision_involving(robots, std::span<const Trajectory>(&turn, 1), names, 1e-3));
    listed.push_back(cw.counts().pairs_listed - before.pairs_listed);
    looked.push_back(cw.counts().pairs_looked_at - before.pairs_looked_at);
  }
  ASSERT_EQ(cw.bodies().size(), moving + 2 + 400);  // and the wall, the floor
  // The same at the 400th as at the 10th: the moving bodies against the new one, once to
  // amend the plan and once to list the check's pairs, and the check's configurations.
  EXPECT_EQ(listed[9], static_cast<long>(2 * moving));
  EXPECT_EQ(listed[399], listed[9]);
  EXPECT_GT(looked[9], 0);
  EXPECT_EQ(looked[399], looked[9]);
  // Removing one costs no new pairs; a full check still sees every obstacle.
  c.world.remove_object("crate0");
  const long before_remove = cw.counts().pairs_listed;
  cw.update();
  EXPECT_EQ(cw.counts().pairs_listed, before_remove);
  c.world.add_object(block("crate0", {0.05, 0.05, 0.05}), c.world.pose(*c.box));  // in the held box
  cw.update();
  const auto hit = cw.first_collision_within(c.robot, turn, 1e-3);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->pair.b, "crate0");
}

TEST(CollisionWorld, TwoRobotsReachingIntoEachOther) {
  World world;
  Robot left{world, "left", RobotModel::builtin("ur10e"), Pose::identity()};
  // Facing each other: left's tool points to -x, right (turned round) to +x.
  Robot right{world, "right", RobotModel::builtin("ur10e"), Pose::from_xyz_rpy(-1.2, 0, 0, 0, 0, 3.141592653589793)};
  JointVector q(6);
  q << 0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0;
  left.set_joint_positions(q);
  right.set_joint_positions(q);
  CollisionWorld cw(world, {&left, &right});
  EXPECT_TRUE(cw.is_free(left, q));
  JointVector stretched = q;
  stretched[1] = 0.0;  // the arm straight out, 1.2 m towards the other robot
  stretched[2] = 0.0;
  const auto hit = cw.first_collision(left, stretched);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->b.rfind("right", 0), 0u) << hit->describe();
}

TEST(CollisionWorld, EveryTrackedHolderOfASharedPieceMayTouchIt) {
  // Two cups whose bodies reach 2 cm into the box they hold from its two ends; the second holds
  // it as a constraint, which only the grippers know.
  World world;
  const PhysicalObject& box = world.add_object(Workpiece::box("box", {0.8, 0.3, 0.3}, 20.0), Pose::identity());
  const auto cup_at = [&](const std::string& name, const char* site) {
    GripperSpec s;
    s.name = name;
    s.X_BT = Pose::from_translation(0, 0, 0.1);
    s.max_payload = 25;
    s.geometry = {Geometry{Box{{0.1, 0.1, 0.12}}, Pose::from_translation(0, 0, 0.06)}};
    const Pose X_W_site = world.frames().world_pose(box.frame(site));
    return std::make_unique<Gripper>(world, s, world.frames().world(), X_W_site * s.X_BT.inverse());
  };
  auto a = cup_at("cup_a", "grip_nx");
  auto b = cup_at("cup_b", "grip_px");
  a->grip(box, "grip_nx");
  b->grip(box, "grip_px");
  ASSERT_TRUE(b->constrained());
  CollisionWorld cw(world, {});
  const auto before = cw.collisions();
  ASSERT_EQ(before.size(), 1u);  // the constraint's holder: the frame graph does not show it
  EXPECT_EQ(before[0].a == "cup_b" || before[0].b == "cup_b", true) << before[0].describe();
  EXPECT_NEAR(before[0].distance, -0.02, 1e-6);
  cw.track_grippers({a.get(), b.get()});
  EXPECT_TRUE(cw.collisions().empty());
}

TEST(CollisionWorld, AToolMountedLaterMayTouchItsLink) {
  World world;
  Robot robot{world, "ur10e", RobotModel::builtin("ur10e"), Pose::identity()};
  JointVector q(6);
  q << 0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0;
  robot.set_joint_positions(q);
  CollisionWorld cw(world, {&robot});
  GripperSpec s;
  s.name = "cup";
  s.X_BT = Pose::from_translation(0, 0, 0.12);
  s.max_payload = 10;
  s.geometry = {Geometry{Box{{0.1, 0.1, 0.12}}, Pose::from_translation(0, 0, 0.06)}};  // into the wrist's capsule
  Gripper cup(world, s, robot.flange());
  cw.update();
  const auto names = cw.bodies();
  EXPECT_NE(std::find(names.begin(), names.end(), "cup"), names.end());
  EXPECT_TRUE(cw.collisions().empty()) << cw.collisions().front().describe();
  EXPECT_TRUE(cw.is_free(robot, q));
}

// The checks a pick makes before its first motion: a piece assumed in the gripper moves with
// the arm exactly as a gripped one does, one assumed placed rests there, absent bodies are in no
// one's way, and the next update() reads the world as it is again.
TEST(CollisionWorld, APieceAssumedHeldCollidesAsAGrippedOneAndUpdateForgetsIt) {
  ArmCell c;
  CollisionWorld cw(c.world, {&c.robot});
  const FrameGraph& frames = c.world.frames();
  const Pose X_TP = frames.lookup(c.cup->object().base(), c.box->base());
  JointVector q = c.robot.joint_positions();
  const std::optional<CollisionPair> gripped = pan_to_first_collision(cw, c.robot, q);
  ASSERT_TRUE(gripped);
  ASSERT_EQ(gripped->a, "box");

  c.cup->release();  // the box stays where it is, held by nothing
  cw.update();
  const auto released = cw.first_collision(c.robot, q);
  EXPECT_TRUE(!released || released->a != "box") << released->describe();

  AssumedState held;
  held.held.push_back({c.box, &c.cup->object(), X_TP});
  cw.assume(held);
  const auto assumed = cw.first_collision(c.robot, q);
  ASSERT_TRUE(assumed);
  EXPECT_EQ(assumed->a, "box");
  EXPECT_EQ(assumed->b, "wall");
  EXPECT_NEAR(assumed->distance, gripped->distance, 1e-9);
  // The piece may touch the tool that holds it: at the start nothing collides.
  EXPECT_TRUE(cw.is_free(c.robot, c.robot.joint_positions()));

  cw.update();  // as it is: the box is not held
  const auto again = cw.first_collision(c.robot, q);
  EXPECT_TRUE(!again || again->a != "box") << again->describe();

  // Placed where the arm reaches through it at the start; then the wall left out.
  AssumedState placed;
  placed.placed.push_back({c.box, frames.world_pose(c.robot.link(3))});
  cw.assume(placed);
  const auto through = cw.first_collision(c.robot, c.robot.joint_positions());
  ASSERT_TRUE(through);
  EXPECT_EQ(through->b, "box") << through->describe();
  cw.update();
  EXPECT_TRUE(cw.is_free(c.robot, c.robot.joint_positions()));
  AssumedState no_wall;
  no_wall.absent_objects.push_back(c.wall);
  cw.assume(no_wall);
  const auto turned = cw.first_collision(c.robot, q);
  EXPECT_TRUE(!turned || turned->b != "wall") << turned->describe();

  AssumedState bad;
  bad.held.push_back({c.box, c.wall, X_TP});
  EXPECT_TRUE(test_support::throws<InvalidArgument>([&] { cw.assume(bad); }, {"'wall' is no tool a robot carries"}));
}

TEST(CollisionWorld, AllowedPairsAndBadInput) {
  World world;
  world.add_object(block("a", {0.2, 0.2, 0.2}), Pose::identity());
  world.add_object(block("b", {0.2, 0.2, 0.2}), Pose::from_translation(0.1, 0, 0));
  CollisionWorld cw(world, {});
  EXPECT_EQ(cw.collisions().size(), 1u);
  cw.allow("a", "b");
  EXPECT_TRUE(cw.collisions().empty());
  EXPECT_TRUE(test_support::throws<InvalidArgument>([&] { cw.allow("a", "c"); }, {"no body 'c'"}));
  EXPECT_THROW(CollisionWorld(world, {nullptr}), InvalidArgument);
  CollisionOptions bad;
  bad.contact_tolerance = -1;
  EXPECT_THROW(CollisionWorld(world, {}, bad), InvalidArgument);
}

}  // namespace
}  // namespace centric
