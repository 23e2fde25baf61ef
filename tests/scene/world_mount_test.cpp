// `world` names the world frame wherever a scene places something: a robot's base parent, and
// a gripper's mount (a tool standing in the cell, a clamp). Both stand exactly where their
// poses say in the world.
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

TEST(WorldMount, RobotBaseOnTheWorldFrameStandsAtItsPose) {
  SceneCell cell(parse_scene(R"(robots:
  - name: ur10e
    model: ur10e
    base: {parent: world, xyz: [0.1, 0.2, 0.3], rpy: [0.1, -0.2, 0.5]}
)", "t.yaml"));
  const Pose X_WB = cell.world().pose(cell.robots()[0]->object());
  EXPECT_TRUE(X_WB.is_approx(Pose::from_xyz_rpy(0.1, 0.2, 0.3, 0.1, -0.2, 0.5), 1e-12, 1e-12)) << X_WB;
}

TEST(WorldMount, GripperMountedOnTheWorldStandsAtItsMountPose) {
  SceneCell cell(parse_scene(R"(robots:
  - {name: ur10e, model: ur10e}
grippers:
  - {name: clamp, mount: world, mount_pose: {xyz: [0.4, -0.5, 0.25], rpy: [0, 0, 0.7]}, tcp: {xyz: [0, 0, 0.1]}}
)", "t.yaml"));
  ASSERT_EQ(cell.grippers().size(), 1u);
  const Gripper& clamp = *cell.grippers()[0];
  EXPECT_TRUE(cell.world().pose(clamp.object()).is_approx(Pose::from_xyz_rpy(0.4, -0.5, 0.25, 0, 0, 0.7), 1e-12, 1e-12));
  EXPECT_EQ(cell.world().frames().parent(clamp.object().base()), cell.world().frames().world());
}

}  // namespace
}  // namespace centric::scene
