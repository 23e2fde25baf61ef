// scenes/obstacle.yaml: the stacking task, unchanged, in a cell with a wall between the boxes.
// The line is a detour around the wall, checked here independently of the planner: a
// CollisionWorld of its own reads the world at every control cycle of the run. A line that may
// not detour, and a goal inside an obstacle, fail before anything moves, naming what blocks.
#include "centric/command/cell.hpp"
#include "centric/planning/collision_world.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/every_cycle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace centric::scene {
namespace {

const std::string kObstacle = std::string(CENTRIC_SOURCE_DIR) + "/scenes/obstacle.yaml";
const std::string kStacking = std::string(CENTRIC_SOURCE_DIR) + "/scenes/stacking.yaml";

void run(SceneCell& scene, Task& task) {
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
}

TEST(ObstacleScene, RunsTheStackingTaskFileUnchanged) {
  const SceneDescription obstacle = load_scene(kObstacle);
  const SceneDescription stacking = load_scene(kStacking);
  EXPECT_EQ(std::filesystem::canonical(obstacle.task_file_resolved),
            std::filesystem::canonical(stacking.task_file_resolved));
  ASSERT_EQ(obstacle.task.size(), stacking.task.size());
}

TEST(ObstacleScene, GoesAroundTheWallWithoutTouchingItAndStacksTheBox) {
  SceneCell scene(load_scene(kObstacle));
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"wall"});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  // Where the task put it.
  const FrameGraph& f = scene.world().frames();
  const Pose e = f.lookup(f.id("box2/top"), f.id("box1/bottom"));
  EXPECT_LE(e.translation().norm(), 1e-6);
  EXPECT_LE(angular_distance(e, Pose::identity()), 1e-6);
  // Independently, at every cycle: nothing collided, the robot kept 1 cm from the wall.
  EXPECT_GT(check.cycles(), 3000);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_GE(check.clearance(), 0.01) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
  // The line was a detour: a planned path, then the last stretch straight.
  const GuardTotals totals = scene.cell().motion_guard().totals();
  EXPECT_EQ(totals.detours, 1);
  EXPECT_GE(totals.planned, 1);
  EXPECT_EQ(totals.refused, 0);
  EXPECT_THAT(task.steps[0].command->trace().to_text(), ::testing::HasSubstr("planned detour"));
}

// The robot's joints and box1's pose, to see that nothing moved.
struct Snapshot {
  JointVector q;
  Pose box1;
  explicit Snapshot(SceneCell& s)
      : q(s.robots().front()->joint_positions()), box1(s.world().pose(s.world().object("box1"))) {}
  bool same_as(const Snapshot& o) const {
    return (q - o.q).norm() <= 1e-12 && box1.translation().isApprox(o.box1.translation(), 1e-12);
  }
};

TEST(ObstacleScene, ALineThatMayNotDetourFailsNamingTheWallAndTheTime) {
  SceneDescription d = load_scene(kObstacle);
  d.collisions.line_detours = false;
  SceneCell scene(d);
  Task task = scene.make_task();
  const Snapshot before(scene);
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::failed);
  EXPECT_THAT(task.root->reason(), ::testing::HasSubstr(" and wall"));
  EXPECT_THAT(task.root->reason(), ::testing::ContainsRegex("would collide [0-9.]+ s into its [0-9.]+ s"));
  EXPECT_TRUE(Snapshot(scene).same_as(before));
  EXPECT_EQ(scene.cell().motion_guard().totals().refused, 1);
}

TEST(ObstacleScene, AGoalInsideAnObstacleFailsBeforeAnythingMoves) {
  SceneDescription d = load_scene(kObstacle);
  // A second wall over box2's top, where box1 is to go.
  FixtureDescription lid = d.fixtures.front();
  lid.name = "lid";
  lid.pose.pose = Pose::from_translation(0.7, -0.35, 0.45);
  lid.shapes.front().size = {0.5, 0.5, 0.1};
  d.fixtures.push_back(lid);
  SceneCell scene(d);
  Task task = scene.make_task();
  const Snapshot before(scene);
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::failed);
  EXPECT_THAT(task.root->reason(), ::testing::HasSubstr("the goal collides in every arm configuration"));
  EXPECT_THAT(task.root->reason(), ::testing::HasSubstr(" and lid"));
  EXPECT_TRUE(Snapshot(scene).same_as(before));
}

}  // namespace
}  // namespace centric::scene
