// scenes/runtime_obstacle.yaml: the stacking task, unchanged, in the open cell of
// scenes/stacking.yaml; 0.3 s into the task the scene's timeline puts a wall down between the
// boxes, across the line box1 is on. The motion guard finds the running line blocked, the robot
// stops on it within its limits and plans again from there (a detour around the wall). Checked
// independently at every control cycle (support/every_cycle.hpp): no collision, the clearance
// kept, no limit exceeded, the robot at rest between the two motions.
#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/command/motion_monitor.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/every_cycle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;

const std::string kRuntime = std::string(CENTRIC_SOURCE_DIR) + "/scenes/runtime_obstacle.yaml";

void run(SceneCell& scene, Task& task) {
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
}

double box1_on_box2_error(const SceneCell& scene, const Pose& offset = Pose::identity()) {
  const FrameGraph& f = scene.world().frames();
  const Pose e = f.lookup(f.id("box2/top"), f.id("box1/bottom")) * offset.inverse();
  return std::max(e.translation().norm(), angular_distance(e, Pose::identity()));
}

// A task of one PTP: box1 5 cm above box2's top (the wall stands across that path too).
MoveStep ptp_above_box2() {
  MoveStep ptp;
  ptp.frame = "box1/bottom";
  ptp.target = "box2/top";
  ptp.motion = MotionKindName::ptp;
  ptp.offset = Pose::from_translation(0, 0, 0.05);
  return ptp;
}

TEST(RuntimeObstacle, TheRobotStopsOnItsLineAndDetoursAroundTheWallThatAppeared) {
  SceneCell scene(load_scene(kRuntime));
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"wall"});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  EXPECT_LE(box1_on_box2_error(scene), 1e-6);
  // The wall came at 0.3 s and stopped the running line.
  const std::vector<TimelineRecord> log = scene.timeline_log();
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NEAR(log[0].t, 0.3, 1e-9);
  EXPECT_EQ(log[0].what, "wall added");
  EXPECT_EQ(log[0].error, "");
  EXPECT_EQ(log[0].stopped, 1);
  const GuardTotals totals = scene.cell().motion_guard().totals();
  EXPECT_EQ(totals.stops, 1);
  EXPECT_EQ(totals.detours, 1);
  EXPECT_EQ(totals.refused, 0);
  EXPECT_THAT(task.steps[0].command->trace().to_text(), HasSubstr("stopped: the path became blocked (ur10e/"));
  EXPECT_THAT(task.steps[0].command->trace().to_text(), HasSubstr("planned detour"));
  // Independently, at every cycle: nothing collided, 1 cm kept from the wall, no limit exceeded.
  EXPECT_GT(check.cycles(), 3000);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_GE(check.clearance(), 0.01) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
  // It came to rest after the wall appeared and before the line would have reached it (0.854 s
  // into the line: scenes/obstacle.yaml's refusal says so), then moved on.
  bool stopped_in_time = false;
  for (double t : check.rests(0)) stopped_in_time = stopped_in_time || (t > 0.3 && t < 0.854);
  EXPECT_TRUE(stopped_in_time);
}

TEST(RuntimeObstacle, APtpMoveIsStoppedAndPlannedAroundTheWall) {
  SceneDescription d = load_scene(kRuntime);
  const MoveStep ptp = ptp_above_box2();
  d.task = {TaskStep{ptp, {}}};
  SceneCell scene(d);
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"wall"});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  EXPECT_LE(box1_on_box2_error(scene, ptp.offset), 1e-6);
  const GuardTotals totals = scene.cell().motion_guard().totals();
  EXPECT_EQ(totals.stops, 1);
  EXPECT_EQ(totals.planned, 1);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_GE(check.clearance(), 0.01) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
}

TEST(RuntimeObstacle, AnObstacleAddedThroughTheApiStopsAndReplansTheRunningMotion) {
  // No timeline: a program puts a crate down between two control cycles (from a cycle
  // observer, as a sensor's update would) and tells the guard.
  SceneDescription d = load_scene(kRuntime);
  d.timeline.clear();
  const MoveStep ptp = ptp_above_box2();
  d.task = {TaskStep{ptp, {}}};
  SceneCell scene(d);
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"crate"});
  int stopped = -1;
  const int observer = scene.control().on_cycle([&](double t) {
    if (stopped >= 0 || t < 0.3 - 1e-9) return;
    ObjectDescription crate;
    crate.name = "crate";
    crate.kind = ObjectKind::Fixture;
    crate.geometry.push_back({Box{Eigen::Vector3d(0.04, 0.9, 0.6)}, Pose::identity()});
    scene.world().add_object(std::move(crate), Pose::from_translation(0.40, -0.45, 0.3));
    const std::string names[] = {"crate"};
    stopped = scene.cell().motion_guard().monitor().world_changed(names);
  });
  run(scene, task);
  scene.control().remove_cycle_observer(observer);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  EXPECT_EQ(stopped, 1);
  EXPECT_LE(box1_on_box2_error(scene, ptp.offset), 1e-6);
  EXPECT_EQ(scene.cell().motion_guard().totals().planned, 1);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  // The crate is an obstacle to the guard (named in world_changed): the plan kept 1 cm from it.
  EXPECT_GE(check.clearance(), 0.01) << check.describe();
}

TEST(RuntimeObstacle, WithoutDetoursTheLineFailsAtRestNamingTheWall) {
  SceneDescription d = load_scene(kRuntime);
  d.collisions.line_detours = false;
  SceneCell scene(d);
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"wall"});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::failed);
  EXPECT_THAT(task.root->reason(), HasSubstr(" and wall"));
  EXPECT_THAT(task.root->reason(), HasSubstr("would collide"));
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  // At rest, box1 still in the gripper: the world is as the stop left it.
  EXPECT_FALSE(scene.control().state(*scene.robots().front()).moving);
  EXPECT_EQ(scene.world().parent_object(scene.world().object("box1")), &scene.world().object("gripper"));
}

TEST(RuntimeObstacle, AWallPutDownTooCloseToStopIsNamed) {
  SceneDescription d = load_scene(kRuntime);
  d.timeline[0].at = 0.8;  // the line reaches the wall's place 0.854 s into its motion
  SceneCell scene(d);
  Task task = scene.make_task();
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::failed);
  EXPECT_THAT(task.root->reason(), HasSubstr("the path became blocked (ur10e/"));
  EXPECT_THAT(task.root->reason(), HasSubstr(" and wall"));
  EXPECT_THAT(task.root->reason(), HasSubstr("too close to stop clear of it"));
}

TEST(RuntimeObstacle, AnObstacleOffThePathStopsNothing) {
  SceneDescription d = load_scene(kRuntime);
  d.timeline[0].obstacle.pose.pose = Pose::from_translation(-1.0, 1.0, 0.3);
  SceneCell scene(d);
  Task task = scene.make_task();
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  EXPECT_EQ(scene.timeline_log().at(0).stopped, 0);
  const GuardTotals totals = scene.cell().motion_guard().totals();
  EXPECT_EQ(totals.stops, 0);
  EXPECT_EQ(totals.detours, 0);
  EXPECT_LE(box1_on_box2_error(scene), 1e-6);
}

TEST(RuntimeObstacle, MovesAndRemovalsApplyInTimeOrder) {
  SceneDescription d = load_scene(kRuntime);
  TimelineEvent move;
  move.kind = TimelineEvent::Kind::move_obstacle;
  move.name = "wall";
  move.at = 0.1;
  move.pose.pose = Pose::from_translation(-1.0, 1.0, 0.3);
  TimelineEvent remove;
  remove.kind = TimelineEvent::Kind::remove_obstacle;
  remove.name = "wall";
  remove.at = 0.2;
  d.timeline[0].at = 0.05;
  d.timeline.push_back(remove);  // in file order after the move, in time order too
  d.timeline.insert(d.timeline.begin() + 1, move);
  SceneCell scene(d);
  Task task = scene.make_task();
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  const std::vector<TimelineRecord> log = scene.timeline_log();
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[1].what, "wall moved");
  EXPECT_EQ(log[2].what, "wall removed");
  EXPECT_EQ(scene.world().find_object("wall"), nullptr);
  EXPECT_NEAR(log[1].t, 0.1, 1e-9);
  EXPECT_NEAR(log[2].t, 0.2, 1e-9);
  // Added at 0.05 s in the way, the line stopped and planned again; moving the wall away stops
  // nothing.
  EXPECT_EQ(log[0].stopped, 1);
  EXPECT_EQ(log[1].stopped, 0);
}

// The wall of scenes/runtime_obstacle.yaml as a cube of `size` put down at `xyz` at time `at`.
SceneDescription with_post(double at, const Eigen::Vector3d& xyz, double size) {
  SceneDescription d = load_scene(kRuntime);
  TimelineEvent& e = d.timeline[0];
  e.at = at;
  e.name = e.obstacle.name = "post";
  e.obstacle.pose.pose = Pose::from_translation(xyz.x(), xyz.y(), xyz.z());
  e.obstacle.shapes = {e.obstacle.shapes[0]};
  e.obstacle.shapes[0].size = Eigen::Vector3d::Constant(size);
  e.where = {"t.yaml", 41, 5};
  return d;
}

std::string build_error(const SceneDescription& d) {
  try {
    SceneCell scene(d);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

const Eigen::Vector3d kBox1AtStart(-0.4196, -0.3121, 0.4239);  // box1's centre as the robot holds it

TEST(RuntimeObstacle, AnObstacleThatWouldAppearInsideWhatStandsStillIsRefusedWhenTheCellIsBuilt) {
  // In the robot's base (which never moves) at 0.3 s; in the held box1 at 0 s, before anything moved.
  EXPECT_EQ(build_error(with_post(0.3, {0, 0, 0.05}, 0.05)),
            "t.yaml:41:5: error: timeline obstacle 'post' (add_obstacle at 0.3 s) would be 7.6 mm deep inside ur10e "
            "at 0.300 s (touching is up to 0.1 mm)");
  EXPECT_EQ(build_error(with_post(0.0, kBox1AtStart, 0.05)),
            "t.yaml:41:5: error: timeline obstacle 'post' (add_obstacle at 0 s) would be 125.0 mm deep inside box1 "
            "at 0.000 s (touching is up to 0.1 mm)");
  // Beside the base, touching it is not inside it: built.
  EXPECT_EQ(build_error(with_post(0.3, {3, 3, 0.3}, 0.05)), "");
}

TEST(RuntimeObstacle, AnObstacleThatWouldAppearInsideTheHeldBoxIsRefusedAndFailsTheTimeline) {
  // At 0.3 s box1 has moved a few centimetres from its start: the 20 cm cube put down around
  // where it was is inside it then (not known when the cell is built).
  SceneCell scene(with_post(0.3, kBox1AtStart, 0.2));
  Task task = scene.make_task();
  run(scene, task);
  const std::vector<TimelineRecord> log = scene.timeline_log();
  ASSERT_EQ(log.size(), 1u);
  EXPECT_THAT(log[0].error, HasSubstr("t.yaml:41:5: timeline obstacle 'post' (add_obstacle at 0.3 s) would be "));
  EXPECT_THAT(log[0].error, HasSubstr(" mm deep inside box1 at 0.300 s (touching is up to 0.1 mm)"));
  ASSERT_TRUE(scene.timeline_failure().has_value());
  EXPECT_EQ(*scene.timeline_failure(), log[0].error);
  EXPECT_EQ(log[0].stopped, 0);
  // Refused: the world as it was, no post in it.
  EXPECT_EQ(scene.world().find_object("post"), nullptr);
}

TEST(RuntimeObstacle, TimelineMistakesAreNamedWhereTheyAreWritten) {
  SceneDescription d = load_scene(kRuntime);
  TimelineEvent move;
  move.kind = TimelineEvent::Kind::move_obstacle;
  move.name = "crate";
  move.at = 1.0;
  move.name_where = {"t.yaml", 9, 3};
  d.timeline.push_back(move);
  try {
    SceneCell scene(d);
    FAIL() << "built";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.yaml:9:3"));
    EXPECT_THAT(e.what(), HasSubstr("no obstacle 'crate' is in the cell at 1 s to be moved (obstacles then: wall)"));
  }
  SceneDescription fixture = load_scene(kRuntime);
  TimelineEvent remove;
  remove.kind = TimelineEvent::Kind::remove_obstacle;
  remove.name = "box2";
  fixture.timeline.push_back(remove);
  EXPECT_THROW(SceneCell{fixture}, SceneError);
  SceneDescription parent = load_scene(kRuntime);
  parent.timeline[0].obstacle.pose.parent = "shelf/top";
  try {
    SceneCell scene(parent);
    FAIL() << "built";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("shelf/top"));
  }
}

}  // namespace
}  // namespace centric::scene
