// A mesh workpiece in the collision checks: its hull, standing on a block (touching, no
// collision) or pushed into a post (the depth measured), and held on a cup, moving with the arm
// until it reaches a wall.
#include "centric/planning/collision_world.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include "arm_cell.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace centric {
namespace {

// The shipped flanged part: a 60 mm square flange 10 mm thick under a hexagonal boss, 40 mm high.
const Mesh kPart{std::string(CENTRIC_SOURCE_DIR) + "/models/parts/flanged_hex.obj"};

TEST(MeshPieceCollision, APartStandingOnABlockTouchesItAndOnePushedIntoAPostCollides) {
  World world;
  world.add_object(block("floor", {1.0, 1.0, 0.1}), Pose::from_translation(0, 0, -0.05));
  world.add_object(Workpiece::mesh("part", kPart, 0.2), Pose::identity());
  // The flange's +x side at x = 0.03: the post's face 5 mm inside it, standing on the floor.
  world.add_object(block("post", {0.1, 0.1, 0.3}), Pose::from_translation(0.03 + 0.05 - 0.005, 0, 0.15));
  CollisionWorld cw(world, {});
  const auto hits = cw.collisions();
  ASSERT_EQ(hits.size(), 1u) << (hits.empty() ? std::string("no collision") : hits.front().describe());
  EXPECT_EQ(hits[0].a == "part" ? hits[0].b : hits[0].a, "post") << hits[0].describe();
  EXPECT_NEAR(hits[0].distance, -0.005, 1e-4) << hits[0].describe();
}

TEST(MeshPieceCollision, AHeldPartMovesWithTheArmAndAReleasedOneStays) {
  // The UR10e's tool pointing down, a cup holding the part by its top.
  World world;
  Robot robot{world, "ur10e", RobotModel::builtin("ur10e"), Pose::identity()};
  JointVector q(6);
  q << 0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0;
  robot.set_joint_positions(q);
  GripperSpec s;
  s.name = "cup";
  s.kind = GripperKind::Vacuum;
  s.X_BT = Pose::from_translation(0, 0, 0.12);
  s.max_payload = 2;
  s.geometry = {Geometry{Box{{0.04, 0.04, 0.12}}, Pose::from_translation(0, 0, 0.06)}};
  Gripper cup(world, s, robot.flange());
  const PhysicalObject& part = world.add_object(Workpiece::mesh("part", kPart, 0.2), Pose::identity());
  world.place(part, cup.tcp(), world.frames().lookup(part.frame("grip_top"), part.base()));
  cup.grip(part, "grip_top");
  // A low wall along y, 30 mm high within the part's 40 mm (below the cup), its face 10 mm inside
  // the circle the part's outer side sweeps when the arm pans.
  const Eigen::Vector3d at = world.pose(part).translation();
  const double reach = at.head<2>().norm() + 0.03;
  world.add_object(block("wall", {0.05, 2.0, 0.03}), Pose::from_translation(reach - 0.01 + 0.025, 0, at.z() + 0.02));
  CollisionWorld cw(world, {&robot});
  EXPECT_TRUE(cw.collisions().empty()) << cw.collisions().front().describe();
  // Pan until the part, the lowest and farthest thing, reaches the low wall.
  std::optional<CollisionPair> first;
  for (double pan = 0.0; pan <= 3.2 && !first; pan += 0.01) {
    q[0] = pan;
    first = cw.first_collision(robot, q);
  }
  ASSERT_TRUE(first);
  EXPECT_EQ(first->a, "part") << first->describe();
  EXPECT_EQ(first->b, "wall") << first->describe();
  EXPECT_LT(first->distance, 0.0);
  cup.release();
  cw.update();
  const auto after = cw.first_collision(robot, q);
  EXPECT_TRUE(!after || after->a != "part") << after->describe();
}

}  // namespace
}  // namespace centric
