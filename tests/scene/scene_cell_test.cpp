// Building cells from scene files: the shipped stacking scene builds the paper's cell and its
// task stacks the boxes; every check the parser cannot make (unknown frames, cycles, models,
// joint values, grips, robot hints) is reported at its file position, several at once.
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;

const std::string kStacking = std::string(CENTRIC_SOURCE_DIR) + "/scenes/stacking.yaml";

// The SceneError's message for building `yaml` (file "t.yaml"), or "" if it builds.
std::string build_error(const std::string& yaml) {
  try {
    SceneCell cell(parse_scene(yaml, "t.yaml"));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::size_t diagnostics(const std::string& yaml) {
  try {
    SceneCell cell(parse_scene(yaml, "t.yaml"));
  } catch (const SceneError& e) {
    return e.diagnostics().size();
  }
  return 0;
}

const char* kRobotAndGripper = R"(robots:
  - name: ur10e
    model: ur10e
    joints: [0.3, -1.9, 1.9, -1.57, -1.5707963267948966, 0.0]
grippers:
  - {name: gripper, mount: ur10e, tcp: {xyz: [0, 0, 0.12]}, max_payload: 8}
)";

TEST(SceneCell, StackingSceneBuildsThePapersCell) {
  SceneCell cell(load_scene(kStacking));
  ASSERT_EQ(cell.robots().size(), 1u);
  ASSERT_EQ(cell.grippers().size(), 1u);
  const Gripper& gripper = *cell.grippers()[0];
  const PhysicalObject& box1 = cell.world().object("box1");
  const PhysicalObject& box2 = cell.world().object("box2");
  ASSERT_EQ(gripper.held(), &box1);
  EXPECT_EQ(gripper.held_site(), "grip_top");
  // Held: box1's grip frame is on the TCP.
  EXPECT_TRUE(cell.world().frames().lookup(gripper.tcp(), box1.frame("grip_top")).is_approx(Pose::identity(), 1e-12, 1e-12));
  EXPECT_TRUE(cell.world().pose(box2).is_approx(Pose::from_xyz_rpy(0.7, -0.35, 0.15, 0, 0, 0.4), 1e-12, 1e-12));
  // The gripper hangs from the flange, at the TCP offset of the file.
  EXPECT_TRUE(cell.world().frames().lookup(cell.robots()[0]->flange(), gripper.tcp())
                  .is_approx(Pose::from_translation(0, 0, 0.12), 1e-12, 1e-12));
  const Task task = cell.make_task();
  ASSERT_EQ(task.steps.size(), 3u);
  EXPECT_EQ(task.steps[0].text, "move box1/bottom onto box2/top (lin)");
  EXPECT_EQ(task.steps[1].text, "release box1 onto box2");
  EXPECT_EQ(task.steps[0].where.line, 6);  // in tasks/stacking.yaml
  EXPECT_EQ(task.steps[0].where.file.substr(task.steps[0].where.file.size() - 19), "tasks/stacking.yaml");
}

TEST(SceneCell, StackingTaskPutsBox1OnBox2AndLetsGo) {
  SceneCell cell(load_scene(kStacking));
  const Task task = cell.make_task();
  task.root->execute().get();
  const World& world = cell.world();
  const PhysicalObject& box1 = world.object("box1");
  const PhysicalObject& box2 = world.object("box2");
  const Pose error = world.frames().lookup(box2.frame("top"), box1.frame("bottom"));
  EXPECT_LE(error.translation().norm(), 1e-6);
  EXPECT_LE(angular_distance(error, Pose::identity()), 1e-6);
  EXPECT_EQ(world.parent_object(box1), &box2);  // released onto box2
  EXPECT_FALSE(cell.grippers()[0]->holding());
  // The gripper backed off 15 cm above box1's grip frame.
  const Pose tcp_in_grip = world.frames().lookup(box1.frame("grip_top"), cell.grippers()[0]->tcp());
  EXPECT_TRUE(tcp_in_grip.is_approx(Pose::from_translation(0, 0, -0.15), 1e-6, 1e-6));
}

TEST(SceneCell, UnknownParentFrameNamesItsPlaceAndTheClosestName) {
  const std::string e = build_error(std::string(kRobotAndGripper) + R"(workpieces:
  - name: box2
    size: [0.4, 0.3, 0.3]
    mass: 4
    pose: {xyz: [0.7, 0, 0.15]}
  - name: box3
    size: [0.2, 0.2, 0.2]
    mass: 1
    pose: {parent: box2/tpo, xyz: [0, 0, 0.1]}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:15:20: error: "));
  EXPECT_THAT(e, HasSubstr("box2/tpo"));
  EXPECT_THAT(e, HasSubstr("box2/top"));
}

TEST(SceneCell, ParentObjectThatDoesNotExistIsReported) {
  const std::string e = build_error(R"(frames:
  - {name: drop, parent: tabel/top, xyz: [0, 0, 0.1]}
fixtures:
  - name: table
    shapes: [{box: [1, 1, 0.05]}]
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:2:26: error: 'drop' refers to 'tabel', which is not defined; did you mean 'table'?"));
}

TEST(SceneCell, PlacementCycleIsReportedOnce) {
  const std::string yaml = R"(frames:
  - {name: a, parent: b, xyz: [0, 0, 0.1]}
  - {name: b, parent: c}
  - {name: c, parent: a}
)";
  const std::string e = build_error(yaml);
  EXPECT_THAT(e, HasSubstr("placements form a cycle: a -> b -> c -> a"));
  EXPECT_THAT(e, HasSubstr("t.yaml:2:23: error: "));
  EXPECT_EQ(diagnostics(yaml), 1u);
}

TEST(SceneCell, UnknownModelNamesTheLine) {
  const std::string e = build_error("robots:\n  - {name: r1, model: ur11e}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:2:23: error: robot 'r1': "));
  EXPECT_THAT(e, HasSubstr("ur11e"));
}

TEST(SceneCell, JointValuesAreCheckedAgainstTheModel) {
  EXPECT_THAT(build_error("robots:\n  - {name: r1, model: ur5e, joints: [0, 0, 0]}\n"),
              HasSubstr("t.yaml:2:37: error: robot 'r1' has 6 joints, 'joints' gives 3 values"));
  // The ur5e elbow is limited to +-pi: 7 rad is refused, nothing is clamped; the robot is named once.
  const std::string e = build_error("robots:\n  - {name: r1, model: ur5e, joints: [0, 0, 7, 0, 0, 0]}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:2:37: error: robot 'r1' joint 'elbow': value 7 is outside its range "
                           "[-3.141592654, 3.141592654]"));
}

TEST(SceneCell, SeveralProblemsAreReportedTogether) {
  const std::string yaml = R"(robots:
  - {name: r1, model: ur5e, joints: [0, 0, 0]}
  - {name: r2, model: nosuchrobot}
frames:
  - {name: drop, parent: nowhere/top}
)";
  EXPECT_EQ(diagnostics(yaml), 3u);
}

TEST(SceneCell, HeldWorkpieceMustFitItsGripper) {
  const std::string e = build_error(std::string(kRobotAndGripper) + R"(workpieces:
  - name: heavy
    size: [0.3, 0.3, 0.2]
    mass: 20
    held_by: {gripper: gripper}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:11:24: error: gripper 'gripper' fits no grip site of 'heavy'"));
  EXPECT_THAT(build_error(std::string(kRobotAndGripper) + R"(workpieces:
  - {name: b, size: [0.3, 0.3, 0.2], mass: 1, held_by: {gripper: ur10e}}
)"),
              HasSubstr("t.yaml:8:66: error: workpiece 'b' is held by 'ur10e', which is not a gripper of this scene"));
}

TEST(SceneCell, TaskFramesAndRobotHintsAreChecked) {
  const std::string yaml = std::string(kRobotAndGripper) + R"(workpieces:
  - {name: box1, size: [0.3, 0.3, 0.2], mass: 1, held_by: {gripper: gripper}}
  - {name: box2, size: [0.3, 0.3, 0.2], mass: 1, pose: {xyz: [0.7, 0, 0.1]}}
task:
  - move: {frame: box1/botom, onto: box2/top}
  - move: {frame: box1/bottom, onto: box2/top, with: ur5}
  - release: {object: box3}
)";
  const std::string e = build_error(yaml);
  EXPECT_THAT(e, HasSubstr("t.yaml:11:19: error: unknown frame 'box1/botom'; did you mean 'box1/bottom'?"));
  EXPECT_THAT(e, HasSubstr("box1/bottom"));
  EXPECT_THAT(e, HasSubstr("t.yaml:12:54: error: 'with: ur5' names no robot of this scene"));
  EXPECT_THAT(e, HasSubstr("t.yaml:13:23: error: 'box3' is not a workpiece of this scene; did you mean 'box1'?"));
  EXPECT_EQ(diagnostics(yaml), 3u);
}

TEST(SceneCell, FixturesObstaclesAndFramesArePlacedRelativeToEachOther) {
  SceneCell cell(parse_scene(R"(fixtures:
  - name: table
    pose: {xyz: [1, 0, 0.4]}
    shapes: [{box: [1, 0.8, 0.05]}]
    frames: [{name: surface, xyz: [0, 0, 0.025]}]
obstacles:
  - name: post
    pose: {parent: table/surface, xyz: [0.3, 0, 0.25]}
    shapes: [{cylinder: {radius: 0.05, length: 0.5}}]
frames:
  - {name: drop, parent: table/surface, xyz: [-0.2, 0.1, 0], rpy_deg: [0, 0, 90]}
workpieces:
  - {name: box, size: [0.2, 0.2, 0.2], mass: 1, pose: {parent: drop, xyz: [0, 0, 0.1]}}
)",
                             "t.yaml"));
  const World& w = cell.world();
  EXPECT_TRUE(w.pose(w.object("post")).is_approx(Pose::from_translation(1.3, 0, 0.675), 1e-12, 1e-12));
  EXPECT_TRUE(w.pose(w.object("box")).is_approx(Pose::from_xyz_rpy(0.8, 0.1, 0.525, 0, 0, M_PI / 2), 1e-12, 1e-12));
  ASSERT_EQ(cell.objects().size(), 4u);
  EXPECT_EQ(cell.objects()[0].role, SceneObjectRole::fixture);  // built in dependency order
}

}  // namespace
}  // namespace centric::scene
