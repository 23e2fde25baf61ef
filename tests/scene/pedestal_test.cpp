// A UR10e standing on a pedestal whose top is flush with its base picks a box from a table and
// places it beside, under the default collision policy (plan). The robot's shapes stand on the
// mounting plane, so the pedestal is never touched: an independent CollisionWorld sees no
// collision at any control cycle, and the box ends where the task put it.
#include "centric/command/cell.hpp"
#include "centric/planning/collision_world.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/every_cycle.hpp"

#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

// The pedestal's top is at z = 0.8, the robot's base stands on it.
const std::string kCell = R"(
scene: pedestal
collisions: {policy: plan}
robots:
  - name: ur10e
    model: ur10e
    base: {xyz: [0, 0, 0.8]}
    joints: [0.3, -1.9, 1.9, -1.57, -1.5707963267948966, 0.0]
grippers:
  - {name: gripper, kind: vacuum, mount: ur10e, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 8, grip_force: 300}
fixtures:
  - name: plinth
    pose: {xyz: [0, 0, 0.4]}
    shapes: [{box: [0.3, 0.3, 0.8]}]
  - name: table
    pose: {xyz: [0.75, 0, 0.35]}
    shapes: [{box: [0.5, 1.0, 0.7]}]
    frames: [{name: spot, xyz: [-0.1, 0.3, 0.35]}]
workpieces:
  - {name: box1, size: [0.2, 0.2, 0.15], mass: 2.0, pose: {xyz: [0.65, -0.3, 0.775]}}
task:
  - move: {frame: box1/bottom, onto: table/spot}
)";

TEST(Pedestal, AUr10eFlushOnAPedestalPicksAndPlacesWithoutTouchingIt) {
  SceneCell scene(parse_scene(kCell, "pedestal.yaml"));
  const FrameGraph& f = scene.world().frames();
  // Flush: the base frame is at the pedestal's top.
  EXPECT_NEAR(f.world_pose(scene.robots().front()->base()).translation().z(), 0.8, 1e-12);
  {
    CollisionWorld at_start(scene.world(), {scene.robots().front().get()});
    EXPECT_TRUE(at_start.collisions().empty()) << at_start.collisions().front().describe();
  }
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"plinth", "table"});
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  const Pose e = f.lookup(f.id("table/spot"), f.id("box1/bottom"));
  EXPECT_LE(e.translation().norm(), 1e-6);
  EXPECT_LE(angular_distance(e, Pose::identity()), 1e-6);
  EXPECT_GT(check.cycles(), 2000);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
}

}  // namespace
}  // namespace centric::scene
