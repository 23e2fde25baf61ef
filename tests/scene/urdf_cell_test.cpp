// A user's own robot in a scene: a URDF package written the way public ones are
// (support/demo_arm_package.hpp: a world root, base/ee_link/tool0 leaves, a hand with prismatic
// fingers, package:// meshes, no acceleration or jerk limits, no payload) runs the same
// pick-and-place task a built-in robot runs, with no keys beyond naming its tip; what the scene
// relies on by default is listed; what is wrong is reported at its line.
#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/demo_arm_package.hpp"
#include "support/mesh_files.hpp"
#include "support/stacked_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

using test::run_and_expect_stacked;

class UrdfCell : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("centric_urdf_cell_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    urdf_ = test_support::write_demo_arm_package(root_ / "src");
  }
  void TearDown() override { fs::remove_all(root_); }

  // The cell of scenes/variations/base.yaml sized for a 0.85 m arm; `urdf` is the robot's key.
  std::string scene(const std::string& urdf, const std::string& extra = "") const {
    return "scene: own-arm\nrobots:\n  - name: arm\n    urdf: " + urdf +
           "\n    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]\n" + extra +
           "grippers:\n"
           "  - {name: cup, kind: vacuum, mount: arm, tcp: {xyz: [0, 0, 0.12]}, mass: 0.4, size: [0.08, 0.08, 0.12], "
           "max_payload: 4}\n"
           "workpieces:\n"
           "  - {name: box1, size: [0.2, 0.2, 0.15], mass: 1.5, pose: {xyz: [0.45, -0.3, 0.075]}}\n"
           "  - {name: box2, size: [0.25, 0.25, 0.2], mass: 2.0, pose: {xyz: [0.4, 0.35, 0.1], rpy: [0, 0, 0.3]}}\n"
           "task:\n  - move: {frame: box1/bottom, onto: box2/top}\n";
  }
  SceneDescription parse(const std::string& text) const { return parse_scene(text, (root_ / "cell.yaml").string()); }
  // Every problem the parser and the cell's checks report, or "".
  std::string problems_of(const std::string& text) const {
    try {
      SceneCell cell(parse(text));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  }

  fs::path root_, urdf_;
};

TEST_F(UrdfCell, ABranchingTreeWithoutTipListsTheLeavesAndNamesTheKey) {
  const std::string what = problems_of((scene(urdf_.string())));
  EXPECT_THAT(what, HasSubstr("demo_arm.urdf:"));
  EXPECT_THAT(what, HasSubstr("the tree below 'world' branches into 4 leaves"));
  for (const char* leaf : {"'base'", "'ee_link'", "'left_finger'", "'right_finger'"}) EXPECT_THAT(what, HasSubstr(leaf));
  EXPECT_THAT(what, HasSubstr("tip_link"));
}

TEST_F(UrdfCell, LoadsWithItsTipAndFillsWhatTheUrdfDoesNotCarry) {
  SceneCell cell(parse(scene("{file: " + urdf_.string() + ", tip_link: tool0}")));
  const Robot& arm = *cell.robots().at(0);
  ASSERT_EQ(arm.dof(), 6);
  const RobotModel& m = arm.kinematics().model();
  for (const JointModel& j : m.joints) {
    EXPECT_DOUBLE_EQ(j.limits.acceleration, 2.0 * j.limits.velocity) << j.name;
    EXPECT_DOUBLE_EQ(j.limits.jerk, 20.0 * j.limits.velocity) << j.name;
  }
  // The fingers and the hand move with the last link; the package's meshes were found.
  const auto& last = m.links.back().collision;
  ASSERT_EQ(last.size(), 4u);  // flange, hand, two fingers
  for (const Geometry& g : last) {
    const auto* mesh = std::get_if<Mesh>(&g.shape);
    ASSERT_NE(mesh, nullptr);
    EXPECT_TRUE(fs::is_regular_file(mesh->path)) << mesh->path;
  }
  // Said, one line each: six joints' limits and the payload.
  const auto& defaults = cell.defaults_used();
  ASSERT_EQ(defaults.size(), 7u);
  EXPECT_THAT(defaults[0], HasSubstr("robot 'arm': joint 'shoulder_pan_joint': acceleration 6.3 rad/s^2 (2 x velocity)"));
  EXPECT_THAT(defaults[0], HasSubstr("jerk 63 rad/s^3 (10 x acceleration)"));
  EXPECT_THAT(defaults[6], HasSubstr("payload"));
  EXPECT_GT(m.payload, 2.0);   // the task's boxes with the cup
  EXPECT_LT(m.payload, 12.0);  // a UR5 is rated 5 kg
}

TEST_F(UrdfCell, RunsThePickAndPlaceTaskOfABuiltinRobot) {
  SceneCell cell(parse(scene("{file: " + urdf_.string() + ", tip_link: tool0}")));
  run_and_expect_stacked(cell, {{"box2/top", "box1/bottom"}});
}

TEST_F(UrdfCell, ScenesLimitsAndPayloadGoOverTheDefaults) {
  const std::string extra = "    limits: {acceleration: 3.0, jerk: [30, 30, 30, 60, 60, 60], velocity: 2.0}\n    payload: 5\n";
  SceneCell cell(parse(scene("{file: " + urdf_.string() + ", tip_link: tool0}", extra)));
  const RobotModel& m = cell.robots().at(0)->kinematics().model();
  EXPECT_DOUBLE_EQ(m.joints[0].limits.velocity, 2.0);
  EXPECT_DOUBLE_EQ(m.joints[2].limits.acceleration, 3.0);
  EXPECT_DOUBLE_EQ(m.joints[4].limits.jerk, 60.0);
  EXPECT_DOUBLE_EQ(m.payload, 5.0);
  EXPECT_TRUE(cell.defaults_used().empty());
}

TEST_F(UrdfCell, WrongLimitsAreReportedAtTheirLine) {
  const std::string counted = problems_of((scene("{file: " + urdf_.string() + ", tip_link: tool0}",
                                                      "    limits: {acceleration: [1, 2, 3]}\n")));
  EXPECT_THAT(counted, HasSubstr("cell.yaml:6:"));
  EXPECT_THAT(counted, HasSubstr("limits.acceleration gives 3 values for the 6 joints"));
  const std::string faster = problems_of((scene("{file: " + urdf_.string() + ", tip_link: tool0}",
                                                     "    limits: {velocity: 4}\n")));
  EXPECT_THAT(faster, HasSubstr("limits.velocity 4 rad/s of joint 'shoulder_pan_joint' is above the model's own velocity limit 3.15"));
  const std::string negative = problems_of((scene(urdf_.string(), "    limits: {jerk: -1}\n")));
  EXPECT_THAT(negative, HasSubstr("'jerk' of 'limits' of robot 'arm' must be in (0, 100000000] (rad or m per s^3), got -1"));
}

TEST_F(UrdfCell, AMissingMeshNamesTheUrdfLineAndThePathsTried) {
  fs::remove(urdf_.parent_path().parent_path() / "meshes" / "hand.stl");
  const std::string what = problems_of((scene("{file: " + urdf_.string() + ", tip_link: tool0}")));
  const std::string urdf = test_support::demo_arm_urdf();
  const auto line = 1 + std::count(urdf.begin(), urdf.begin() + static_cast<std::ptrdiff_t>(urdf.find("<link name=\"hand\">")), '\n');
  EXPECT_THAT(what, HasSubstr("demo_arm.urdf:" + std::to_string(line) + ": mesh 'package://demo_arm_description/meshes/hand.stl' not found"));
  EXPECT_THAT(what, HasSubstr((root_ / "src" / "demo_arm_description" / "meshes" / "hand.stl").string()));
}

// A link whose collision mesh is flat (a square in z = 0) is refused at the URDF's line of its
// <mesh> element, naming the link (the hand, fixed to wrist_3_link), in the collision checks'
// terms; the robot's `urdf` key comes first, as context (before: only that key, and the moving
// link the mesh had been folded into).
TEST_F(UrdfCell, AFlatCollisionMeshIsRefusedAtItsUrdfLineNamingTheLink) {
  const fs::path hand = urdf_.parent_path().parent_path() / "meshes" / "hand.stl";
  TriangleMesh square;
  square.vertices = {{0, 0, 0}, {0.05, 0, 0}, {0.05, 0.05, 0}, {0, 0.05, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  test_support::write_stl_ascii(hand.string(), square);
  const std::string urdf = test_support::demo_arm_urdf();
  const std::size_t at = urdf.find("<collision>", urdf.find("<link name=\"hand\">"));
  const auto line = 1 + std::count(urdf.begin(), urdf.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  EXPECT_EQ(problems_of((scene("{file: " + urdf_.string() + ", tip_link: tool0}"))),
            (root_ / "cell.yaml").string() + ":4:11: error: robot 'arm': " + urdf_.string() + ":" + std::to_string(line) +
                ": link 'hand' <collision> mesh 'package://demo_arm_description/meshes/hand.stl' (" +
                hand.lexically_normal().string() +
                "): has no volume (a collision shape needs one): its 4 vertices lie in a plane");
}

TEST_F(UrdfCell, PackagePathsFindAPackageOutsideTheUrdfsFolder) {
  // The URDF moved out of its package: only package_paths (relative to the scene) finds the meshes.
  const fs::path moved = root_ / "robot.urdf";
  fs::rename(urdf_, moved);
  EXPECT_THAT(problems_of((scene("{file: robot.urdf, tip_link: tool0}"))), HasSubstr("not found"));
  SceneCell cell(parse(scene("{file: robot.urdf, tip_link: tool0, package_paths: {demo_arm_description: src/demo_arm_description}}")));
  const auto* mesh = std::get_if<Mesh>(&cell.robots().at(0)->kinematics().model().links.back().collision.at(0).shape);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(fs::path(mesh->path), (root_ / "src" / "demo_arm_description" / "meshes" / "flange.stl").lexically_normal());
}

TEST_F(UrdfCell, ARobotWithoutCollisionGeometryIsRefusedWhereMotionsAreChecked) {
  std::ofstream(root_ / "bare.urdf") << R"(<robot name="bare"><link name="a"/><link name="b"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint></robot>)";
  const std::string text = "robots:\n  - {name: bare, urdf: bare.urdf}\n";
  EXPECT_THAT(problems_of((text)), HasSubstr("robot 'bare' has no collision geometry (none of its links 'a', 'b' has any)"));
  // Its efforts do not hold its links' weight (they have none): a payload is to be given.
  EXPECT_THAT(problems_of((text)), HasSubstr("robot 'bare': its payload is not given and cannot be estimated"));
  EXPECT_EQ(problems_of(("robots:\n  - {name: bare, urdf: bare.urdf, payload: 1}\ncollisions: {policy: off}\n")), "");
}

TEST_F(UrdfCell, PiecesThatInterpenetrateAtTheStartAreRefused) {
  const std::string text =
      "robots:\n  - {name: r, model: ur10e}\n"
      "workpieces:\n  - {name: a, size: [0.2, 0.2, 0.2], mass: 1, pose: {xyz: [0.8, 0, 0.1]}}\n"
      "  - {name: b, size: [0.2, 0.2, 0.2], mass: 1, pose: {xyz: [0.8, 0.15, 0.1]}}\n";
  const std::string what = problems_of((text));
  EXPECT_THAT(what, HasSubstr("cell.yaml:4:"));
  EXPECT_THAT(what, HasSubstr("the cell cannot exist as written: a and b: 50.0 mm deep at the start"));
  // Touching is not interpenetrating: side by side, flush.
  EXPECT_EQ(problems_of((text.substr(0, text.find("0.15")) + "0.2, 0.1]}}\n")), "");
}

// The shipped scene: the package's arm runs the variation matrix's task file (two boxes onto two
// others), checked at every cycle, with the defaults it relies on listed.
TEST(OwnArmScene, RunsTheVariationTaskFileWithTheUrdfArm) {
  SceneCell cell(load_scene(std::string(CENTRIC_SOURCE_DIR) + "/scenes/own_arm.yaml"));
  EXPECT_EQ(cell.defaults_used().size(), 7u);
  run_and_expect_stacked(cell, {{"box2/top", "box1/bottom"}, {"box4/top", "box3/bottom"}});
}

// Continuous joints (no limits, as many URDFs give wrists) in a cell where the transfer must be
// planned around a wall: the planner searches them over a turn either side.
TEST_F(UrdfCell, ContinuousJointsArePlannedAroundAnObstacle) {
  std::string urdf = test_support::demo_arm_urdf();
  for (const char* joint : {"shoulder_pan_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"}) {
    const auto at = urdf.find(std::string("<joint name=\"") + joint + "\" type=\"revolute\"");
    ASSERT_NE(at, std::string::npos) << joint;
    urdf.replace(urdf.find("revolute", at), 8, "continuous");
  }
  std::ofstream(urdf_) << urdf;
  const std::string wall = "obstacles:\n  - {name: wall, pose: {xyz: [0.5, 0.03, 0.2]}, shapes: [{box: [0.4, 0.04, 0.4]}]}\n";
  SceneCell cell(parse(scene("{file: " + urdf_.string() + ", tip_link: tool0}") + wall));
  EXPECT_TRUE(std::isinf(cell.robots().at(0)->kinematics().model().joints[0].limits.upper));
  run_and_expect_stacked(cell, {{"box2/top", "box1/bottom"}});
  EXPECT_GE(cell.cell().motion_guard().totals().planned, 1);
}

}  // namespace
}  // namespace centric::scene
