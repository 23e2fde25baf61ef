// Two robots in one cell, checked independently at every control cycle. scenes/crossing.yaml:
// two robots in parallel whose motions would meet in the middle of the cell; the motion guard
// checks the second in time against the first's running motion and lets it wait at its start.
// Without the guard the same task collides (the check can fail). scenes/load_sharing.yaml: two
// robots carry one box; the selection chose arm configurations that clear box2 at the place.
#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/every_cycle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;

const std::string kCrossing = std::string(CENTRIC_SOURCE_DIR) + "/scenes/crossing.yaml";

void run(SceneCell& scene, Task& task) {
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
}

double tcp_error(const SceneCell& scene, const std::string& tcp, const std::string& goal) {
  const FrameGraph& f = scene.world().frames();
  const Pose e = f.lookup(f.id(goal), f.id(tcp));
  return std::max(e.translation().norm(), angular_distance(e, Pose::identity()));
}

TEST(Crossing, TheSecondRobotWaitsForTheFirstToPassAndNothingTouches) {
  SceneCell scene(load_scene(kCrossing));
  Task task = scene.make_task();
  test::EveryCycle check(scene, {});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  EXPECT_LE(tcp_error(scene, "left_cup/tcp", "left_goal"), 1e-6);
  EXPECT_LE(tcp_error(scene, "right_cup/tcp", "middle"), 1e-6);
  EXPECT_EQ(scene.cell().motion_guard().totals().waits, 1);
  // The parallel block's second move (right) waited; the first (left) did not.
  const TaskEntry& left = task.steps[3];
  const TaskEntry& right = task.steps[4];
  EXPECT_THAT(right.command->trace().to_text(), HasSubstr("waits "));
  EXPECT_THAT(right.command->trace().to_text(), HasSubstr(" s at its start for another robot to pass"));
  EXPECT_THAT(left.command->trace().to_text(), ::testing::Not(HasSubstr("waits ")));
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_GT(check.clearance(), 0.0) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
}

TEST(Crossing, WithoutTheGuardTheSameTaskCollides) {
  SceneDescription d = load_scene(kCrossing);
  d.collisions.policy = CollisionPolicy::off;
  SceneCell scene(d);
  Task task = scene.make_task();
  test::EveryCycle check(scene, {});
  run(scene, task);
  EXPECT_GT(check.collisions(), 0u);
  EXPECT_THAT(check.describe(), HasSubstr("left_cup and right_cup"));
}

TEST(LoadSharingScene, TheSharedBoxGoesOntoBox2WithNothingTouchingAtAnyCycle) {
  SceneCell scene(load_scene(std::string(CENTRIC_SOURCE_DIR) + "/scenes/load_sharing.yaml"));
  ASSERT_EQ(scene.description().collisions.policy, CollisionPolicy::plan);
  Task task = scene.make_task();
  test::EveryCycle check(scene, {});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  const FrameGraph& f = scene.world().frames();
  const Pose e = f.lookup(f.id("box2/top"), f.id("box1/bottom"));
  EXPECT_LE(e.translation().norm(), 1e-6);
  EXPECT_LE(angular_distance(e, Pose::identity()), 1e-6);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
}

TEST(LoadSharingScene, ASharedLineBlockedWhileItRunsStopsAndFailsNamingWhatBlocksIt) {
  SceneDescription d = load_scene(std::string(CENTRIC_SOURCE_DIR) + "/scenes/load_sharing.yaml");
  // 5.5 s into the task the shared box is on its way to box2 (its line runs from 4.9 s to 9.1 s);
  // a crate is put down where it would pass at about 8 s.
  TimelineEvent crate;
  crate.kind = TimelineEvent::Kind::add_obstacle;
  crate.at = 5.5;
  crate.name = crate.obstacle.name = "crate";
  crate.obstacle.obstacle = true;
  crate.obstacle.pose.pose = Pose::from_translation(1.0, 0.3, 0.75);
  ShapeDescription box;
  box.size = {0.2, 0.1, 0.2};
  crate.obstacle.shapes = {box};
  d.timeline = {crate};
  SceneCell scene(d);
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"crate"});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::failed);
  EXPECT_THAT(task.root->reason(), HasSubstr("stopped, the path became blocked (box1 and crate"));
  EXPECT_THAT(task.root->reason(), HasSubstr("a shared line is not planned again"));
  EXPECT_EQ(scene.timeline_log().at(0).stopped, 1);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
  for (const auto& r : scene.robots()) EXPECT_FALSE(scene.control().state(*r).moving) << r->name();
}

}  // namespace
}  // namespace centric::scene
