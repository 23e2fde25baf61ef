// The paper's claim as a test: one task file (scenes/variations/task.yaml) runs unchanged
// against every cell of the variation matrix. Each cell but the last succeeds with every box
// where the task says, within 1e-6 m; the last fails before anything moves, naming the box and
// why no manipulator can carry it.
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/every_cycle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <variant>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;

const std::string kCells = std::string(CENTRIC_SOURCE_DIR) + "/scenes/variations/";

// bottom of `a` on top of `b`: position and orientation error.
void expect_stacked(const World& world, const std::string& a, const std::string& b) {
  const Pose e = world.frames().lookup(world.object(b).frame("top"), world.object(a).frame("bottom"));
  EXPECT_LE(e.translation().norm(), 1e-6) << a << " on " << b;
  EXPECT_LE(angular_distance(e, Pose::identity()), 1e-6) << a << " on " << b;
  EXPECT_EQ(world.parent_object(world.object(a)), &world.object(b)) << a << " rests on " << b;
}

class VariationMatrix : public ::testing::TestWithParam<std::string> {};

TEST_P(VariationMatrix, TheOneTaskSucceeds) {
  SceneCell cell(load_scene(kCells + GetParam() + ".yaml"));
  const Task task = cell.make_task();
  ASSERT_EQ(task.steps.size(), 3u);  // the parallel block and its two moves
  test::EveryCycle check(cell, {});
  task.root->execute();
  ASSERT_EQ(task.root->wait(), CommandStatus::succeeded) << task.root->reason();
  cell.control().wait_idle();
  expect_stacked(cell.world(), "box1", "box2");
  expect_stacked(cell.world(), "box3", "box4");
  for (const auto& g : cell.grippers()) EXPECT_FALSE(g->holding()) << g->name();
  // Checked independently at every control cycle: nothing collided, robots with each other
  // included, and no robot exceeded its limits.
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Cells, VariationMatrix, ::testing::Values("base", "moved", "resized", "heavy", "two-robots"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(VariationMatrixTwoRobots, EachRobotTakesTheBoxesNextToIt) {
  SceneCell cell(load_scene(kCells + "two-robots.yaml"));
  const Task task = cell.make_task();
  std::string first, second;
  task.root->execute();
  ASSERT_EQ(task.root->wait(), CommandStatus::succeeded) << task.root->reason();
  // Each move names the robot it was given to in its trace.
  const auto robot_of = [&](const Command& c) {
    for (const DelegationStep& s : c.trace().steps())
      if (s.strategy == "Selection") return s.object;
    return std::string();
  };
  first = robot_of(*task.steps[1].command);
  second = robot_of(*task.steps[2].command);
  EXPECT_EQ(first, "left");
  EXPECT_EQ(second, "right");
}

TEST(VariationMatrixHeavy, TwoRobotsShareBox1AndOneOfThemTakesBox3Afterwards) {
  SceneCell cell(load_scene(kCells + "heavy.yaml"));
  const Task task = cell.make_task();
  task.root->execute();
  ASSERT_EQ(task.root->wait(), CommandStatus::succeeded) << task.root->reason();
  int sharing = 0;
  bool shared = false;
  for (const DelegationStep& s : task.steps[1].command->trace().steps()) {
    sharing += s.strategy == "Selection";
    shared = shared || s.action.find("no single manipulator can carry it; shared by") != std::string::npos;
  }
  EXPECT_EQ(sharing, 2);
  EXPECT_TRUE(shared) << task.steps[1].command->trace().to_text();
  // box3 waited for a robot: it started its pick when box1's was done.
  const std::string box3 = task.steps[2].command->trace().to_text();
  EXPECT_NE(box3.find("waiting for a manipulator"), std::string::npos) << box3;
}

TEST(VariationMatrixHeavy, AGripSiteBlockedByNeighboursIsNotOfferedAndTheReasonSaysWhy) {
  // box3 and box4 moved close to the right robot: its only reachable grip site on box1, the +x
  // face, has no arm configuration that reaches it and carries box1 without hitting one of them.
  SceneDescription d = load_scene(kCells + "heavy.yaml");
  for (WorkpieceDescription& w : d.workpieces) {
    if (w.name == "box3") w.pose->pose = Pose::from_translation(1.6, -0.35, 0.1);
    if (w.name == "box4") w.pose->pose = Pose::from_translation(1.6, 0.1, 0.1);
  }
  SceneCell cell(std::move(d));
  const JointVector q_right = cell.robots()[1]->joint_positions();
  const Task task = cell.make_task();
  task.root->execute();
  ASSERT_EQ(task.root->wait(), CommandStatus::failed);
  cell.control().wait_idle();
  EXPECT_THAT(task.root->reason(),
              ::testing::ContainsRegex("no arm configuration carries box1 at grip_px clear of the cell: right/link[0-9] and box[34]"));
  EXPECT_LE((cell.robots()[1]->joint_positions() - q_right).norm(), 1e-12);
}

TEST(VariationMatrixHeavy, AShareWaitsForTheRobotThatIsBusyAndThenBothCarryIt) {
  // The parallel block the other way round: box3 takes a robot first, and box1 (which needs
  // both) waits for it rather than failing.
  SceneDescription d = load_scene(kCells + "heavy.yaml");
  ASSERT_EQ(d.task.size(), 1u);
  auto& block = std::get<ParallelStep>(d.task.front().step).steps;
  ASSERT_EQ(block.size(), 2u);
  std::swap(block[0], block[1]);
  SceneCell cell(std::move(d));
  const Task task = cell.make_task();
  task.root->execute();
  ASSERT_EQ(task.root->wait(), CommandStatus::succeeded) << task.root->reason();
  expect_stacked(cell.world(), "box1", "box2");
  expect_stacked(cell.world(), "box3", "box4");
  const Command& box1 = *task.steps[2].command;
  const std::string trace = box1.trace().to_text();
  EXPECT_NE(trace.find("waiting for a team to share it"), std::string::npos) << trace;
  EXPECT_NE(trace.find("no single manipulator can carry it; shared by"), std::string::npos) << trace;
}

TEST(VariationMatrixResized, SizesMeasuredAtRunTimeNeedNoOtherChange) {
  // The base cell, its boxes then measured (as a vision sensor would) at the resized cell's
  // sizes: each stands where it stood, its frames follow, and the same task stacks them.
  SceneCell cell(load_scene(kCells + "base.yaml"));
  World& world = cell.world();
  const SceneDescription measured = load_scene(kCells + "resized.yaml");
  for (const auto& w : measured.workpieces) {
    const PhysicalObject& box = world.object(w.name);
    const double bottom_z = world.frames().world_pose(box.frame("bottom")).translation().z();
    world.resize_box(box, w.size);
    EXPECT_NEAR(world.frames().world_pose(box.frame("bottom")).translation().z(), bottom_z, 1e-12) << w.name;
    EXPECT_NEAR(world.frames().world_pose(box.frame("top")).translation().z(), bottom_z + w.size.z(), 1e-12)
        << w.name;
  }
  const Task task = cell.make_task();
  task.root->execute();
  ASSERT_EQ(task.root->wait(), CommandStatus::succeeded) << task.root->reason();
  expect_stacked(world, "box1", "box2");
  expect_stacked(world, "box3", "box4");
  // box1 (now 0.12 m high) stands on box2 (now 0.45 m): its centre 0.51 m up.
  EXPECT_NEAR(world.pose(world.object("box1")).translation().z(), 0.45 + 0.06, 1e-6);
}

TEST(VariationMatrixNoCapableRobot, FailsBeforeAnyMotionNamingTheBoxAndTheReason) {
  SceneCell cell(load_scene(kCells + "no-capable-robot.yaml"));
  const Pose box1_before = cell.world().pose(cell.world().object("box1"));
  const Pose box3_before = cell.world().pose(cell.world().object("box3"));
  const Task task = cell.make_task();
  task.root->execute();
  ASSERT_EQ(task.root->wait(), CommandStatus::failed);
  EXPECT_THAT(task.root->reason(), HasSubstr("box1"));
  EXPECT_THAT(task.root->reason(), HasSubstr("payload 11.7 kg < 40 kg"));
  cell.control().wait_idle();
  EXPECT_EQ(cell.control().now(), 0.0);
  EXPECT_TRUE(cell.world().pose(cell.world().object("box1")).is_approx(box1_before, 1e-12, 1e-12));
  EXPECT_TRUE(cell.world().pose(cell.world().object("box3")).is_approx(box3_before, 1e-12, 1e-12));
}

}  // namespace
}  // namespace centric::scene
