// Steps that ask for what the cell cannot do: moving a fixture, releasing a piece onto an object
// it does not touch or onto what moves with a robot, two steps on one piece at once. Each fails at its step with a message naming the objects (and the gap), and
// the world model is as it was before the step.
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The stacking cell (box1 held at grip_top, box2 on the floor) with a table fixture, and `task`.
std::string cell_with(const std::string& task) {
  return R"(robots:
  - {name: ur10e, model: ur10e, joints: [0.3, -1.9, 1.9, -1.57, -1.5707963267948966, 0.0]}
grippers:
  - {name: gripper, mount: ur10e, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 8}
workpieces:
  - {name: box1, size: [0.3, 0.3, 0.2], mass: 2.5, held_by: {gripper: gripper, site: grip_top}}
  - {name: box2, size: [0.4, 0.3, 0.3], mass: 4.0, pose: {xyz: [0.7, -0.35, 0.15], rpy: [0, 0, 0.4]}}
fixtures:
  - {name: table, pose: {xyz: [0.2, 0.8, 0.38]}, shapes: [{box: [0.5, 0.5, 0.04]}], frames: [{name: top, xyz: [0, 0, 0.02]}]}
task:
)" + task;
}

TEST(MisplacedSteps, MovingAFixtureSaysAFixtureDoesNotMove) {
  SceneCell cell(parse_scene(cell_with("  - move: {frame: table/top, to: box2/top}\n"), "t.yaml"));
  const Task task = cell.make_task();
  task.root->execute();
  EXPECT_EQ(task.root->wait(), CommandStatus::failed);
  ASSERT_EQ(task.steps.size(), 1u);
  EXPECT_THAT(task.steps[0].command->reason(), HasSubstr("table is a fixture, and a fixture does not move"));
  EXPECT_THAT(task.steps[0].command->reason(), Not(HasSubstr("grip sites")));
  EXPECT_EQ(task.steps[0].where.line, 11);
}

TEST(MisplacedSteps, ReleaseOntoAnObjectThePieceDoesNotTouchFailsAndChangesNothing) {
  // box1's bottom 5 cm above box2's top, parallel: the shapes are 0.05 m apart.
  SceneCell cell(parse_scene(cell_with("  - move: {frame: box1/bottom, onto: box2/top, offset: {xyz: [0, 0, 0.05]}}\n"
                                       "  - release: {object: box1, onto: box2}\n"),
                             "t.yaml"));
  const Task task = cell.make_task();
  task.root->execute();
  EXPECT_EQ(task.root->wait(), CommandStatus::failed);
  ASSERT_EQ(task.steps.size(), 2u);
  EXPECT_EQ(task.steps[0].command->status(), CommandStatus::succeeded);
  EXPECT_EQ(task.steps[1].command->status(), CommandStatus::failed);
  EXPECT_THAT(task.steps[1].command->reason(),
              HasSubstr("box1 does not touch box2, onto which it is released: they are 0.05 m apart (touching: within "
                        "0.0001 m)"));
  const World& world = cell.world();
  const PhysicalObject& box1 = world.object("box1");
  const Gripper& gripper = *cell.grippers()[0];
  EXPECT_EQ(gripper.held(), &box1);  // still held, where it was
  EXPECT_EQ(world.frames().parent(box1.base()), gripper.tcp());
  const Pose gap = world.frames().lookup(world.object("box2").frame("top"), box1.frame("bottom"));
  EXPECT_NEAR(gap.translation().z(), 0.05, 1e-6);
}

// Released onto the tool that held it, the robot or the piece itself, the world model would
// have the piece ride along unheld (a real one drops): refused, the piece still held.
TEST(MisplacedSteps, ReleaseOntoARobotAToolOrThePieceItselfFailsAndChangesNothing) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"gripper", "box1 is released onto gripper, which belongs to tool gripper: a let-go piece does not ride along"},
      {"ur10e/link6", "box1 is released onto ur10e/link6, which belongs to robot ur10e"},
      {"ur10e", "box1 is released onto ur10e, which belongs to robot ur10e"},
      {"box1/top", "box1 is released onto box1/top, a frame of its own"}};
  for (const auto& [onto, message] : cases) {
    SceneCell cell(parse_scene(cell_with("  - release: {object: box1, onto: " + onto + "}\n"), "t.yaml"));
    const Task task = cell.make_task();
    task.root->execute();
    EXPECT_EQ(task.root->wait(), CommandStatus::failed) << onto;
    EXPECT_THAT(task.steps[0].command->reason(), HasSubstr(message)) << onto;
    EXPECT_EQ(cell.grippers()[0]->held(), &cell.world().object("box1")) << onto;
  }
}

// A release and a move of one piece side by side, or two moves of it: both would run at once
// (the move carried nothing, and both "succeeded"). Refused when the cell is built, naming both.
TEST(MisplacedSteps, TwoStepsOfAParallelBlockOnOnePieceAreRefused) {
  const auto error = [](const std::string& task) -> std::string {
    try {
      SceneCell cell(parse_scene(cell_with(task), "t.yaml"));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "built";
  };
  EXPECT_THAT(error("  - parallel:\n      - release: box1\n      - move: {frame: box1/bottom, onto: box2/top}\n"),
              HasSubstr("t.yaml:13:9: error: this step and the one at line 12 of one parallel block both act on box1: "
                        "they would run at once; put them in a sequence"));
  EXPECT_THAT(error("  - parallel:\n      - move: {frame: box1/bottom, onto: box2/top}\n"
                    "      - sequence:\n          - wait: 1\n          - move: {frame: box1/bottom, to: table/top}\n"),
              HasSubstr("t.yaml:13:9: error: this step and the one at line 12 of one parallel block both act on box1"));
  // Different pieces side by side, or the same one in a sequence, are fine.
  EXPECT_EQ(error("  - parallel:\n      - move: {frame: box1/bottom, onto: box2/top}\n      - wait: 1\n"), "built");
  EXPECT_EQ(error("  - move: {frame: box1/bottom, onto: box2/top}\n  - release: box1\n"), "built");
}

TEST(MisplacedSteps, ReleaseOntoAnObjectThePieceTouchesRestsItThere) {
  SceneCell cell(parse_scene(cell_with("  - move: {frame: box1/bottom, onto: box2/top}\n"
                                       "  - release: {object: box1, onto: box2}\n"),
                             "t.yaml"));
  const Task task = cell.make_task();
  task.root->execute();
  EXPECT_EQ(task.root->wait(), CommandStatus::succeeded) << task.root->reason();
  EXPECT_EQ(cell.world().parent_object(cell.world().object("box1")), &cell.world().object("box2"));
}

}  // namespace
}  // namespace centric::scene
