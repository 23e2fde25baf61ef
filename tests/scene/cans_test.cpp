// scenes/cans.yaml: cylinders taken from the side by parallel jaws and set into a tray. The
// scene file's `cylinder:` key read strictly; the run checked independently at every control
// cycle (a CollisionWorld of its own, the held can included); jaws that open less than a can's
// diameter refused before anything moves, naming why.
#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/every_cycle.hpp"
#include "support/scene_errors.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;

const std::string kCans = std::string(CENTRIC_SOURCE_DIR) + "/scenes/cans.yaml";

using test::errors_of;

void run(SceneCell& scene, Task& task) {
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
}

TEST(CansScene, ReadsItsCylinders) {
  const SceneDescription d = load_scene(kCans);
  ASSERT_EQ(d.workpieces.size(), 4u);
  const double radii[] = {0.033, 0.04, 0.05, 0.04};
  for (std::size_t i = 0; i < 4; ++i) {
    const WorkpieceDescription& w = d.workpieces[i];
    EXPECT_EQ(w.shape, WorkpieceDescription::Shape::cylinder) << w.name;
    EXPECT_EQ(w.radius, radii[i]) << w.name;
    EXPECT_EQ(w.length, 0.12) << w.name;
  }
  EXPECT_EQ(d.grippers.at(0).stroke, 0.11);
  EXPECT_EQ(d.collisions.policy, CollisionPolicy::plan);  // the default
}

TEST(CansScene, CylinderKeysAreCheckedWithTheirPositions) {
  EXPECT_THAT(errors_of("workpieces:\n  - {name: c, cylinder: {radius: 0.04}, mass: 1, pose: {xyz: [0, 0, 0]}}\n"),
              HasSubstr("t.yaml:2:25: error: 'cylinder' of workpiece 'c' has no 'length'"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: c, cylinder: {radius: -0.04, length: 0.1}, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:34: error: 'radius' of 'cylinder' of workpiece 'c' must be in (0, 1000] m (a cell's "
                        "plausible size), got -0.04"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: c, cylinder: {radius: 0.04, length: 0.1, height: 0.1}, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:53: error: unknown key 'height' in 'cylinder' of workpiece 'c' (expected one of: "
                        "radius, length)"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: c, size: [1, 1, 1], cylinder: {radius: 1, length: 1}, mass: 1, pose: {}}\n"),
              HasSubstr("error: workpiece 'c' has both 'size' and 'cylinder' (give one)"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: c, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:5: error: workpiece 'c' has no shape (give 'size' for a box, 'cylinder' for a "
                        "cylinder or 'mesh' for a mesh file)"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: c, cylinder: 0.04, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:25: error: 'cylinder' of workpiece 'c' must be a mapping, got '0.04'"));
}

TEST(CansScene, ACylindersGripFramesAreReservedNames) {
  const std::string e = errors_of(
      "workpieces:\n  - name: c\n    cylinder: {radius: 0.04, length: 0.1}\n    mass: 1\n    pose: {}\n"
      "    frames:\n      - {name: grip_side_30}\n      - {name: grip_px}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:7:16: error: frame 'grip_side_30' in workpiece 'c' is reserved (built-in frames "
                           "of a cylinder: base, center, top, bottom, grip_side_0, grip_side_30, grip_side_60"));
  EXPECT_THAT(e, HasSubstr("grip_side_330, grip_top)"));
  // A box's side frames are free names on a cylinder.
  EXPECT_THAT(e, ::testing::Not(HasSubstr("'grip_px'")));
}

TEST(CansScene, EveryCanIsTakenFromTheSideAndStandsOnItsPlaceWithoutACollision) {
  SceneCell scene(load_scene(kCans));
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"table", "tray"});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  const FrameGraph& f = scene.world().frames();
  // The side grips that meet the arm most nearly head-on at the pick and at the place (the
  // cans stand with the world's yaw; grip_side_180 faces the robot's base from +x).
  const char* sites[] = {"grip_side_180", "grip_side_180", "grip_side_210", "grip_side_180"};
  for (int i = 1; i <= 4; ++i) {
    const std::string can = "can" + std::to_string(i);
    const Pose e = f.lookup(f.id("tray/place" + std::to_string(i)), f.id(can + "/bottom"));
    EXPECT_LE(e.translation().norm(), 1e-6) << can;
    EXPECT_LE(angular_distance(e, Pose::identity()), 1e-6) << can;
    // Taken from the side: the jaws closed across the diameter.
    EXPECT_THAT(task.steps[static_cast<std::size_t>(i - 1)].command->trace().to_text(),
                HasSubstr(std::string("selected ur10e+jaws at ") + sites[i - 1]))
        << can;
  }
  // Independently, at every cycle: nothing collided, not even the can in the jaws (the cans
  // touch what they stand on, which is no collision).
  EXPECT_GT(check.cycles(), 30000);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
  EXPECT_EQ(scene.cell().motion_guard().totals().refused, 0);
}

TEST(CansScene, JawsThatOpenLessThanTheCanIsWideAreRefusedBeforeAnythingMoves) {
  SceneDescription d = load_scene(kCans);
  d.grippers.at(0).stroke = 0.09;  // can3 is 0.1 m across
  d.task.erase(d.task.begin(), d.task.begin() + 2);  // can3 first
  SceneCell scene(d);
  Task task = scene.make_task();
  const JointVector q0 = scene.robots().front()->joint_positions();
  const PhysicalObject& can3 = scene.world().object("can3");
  const Pose X0 = scene.world().pose(can3);
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::failed);
  EXPECT_THAT(task.root->reason(), HasSubstr("no manipulator can carry can3"));
  EXPECT_THAT(task.root->reason(),
              HasSubstr("grip site 'can3/grip_side_0' is 0.1 m wide, the jaws of 'jaws' open 0.09 m"));
  EXPECT_THAT(task.root->reason(), HasSubstr("grip site 'can3/grip_top' is 0.1 m wide"));
  EXPECT_LE((scene.robots().front()->joint_positions() - q0).norm(), 1e-12);
  EXPECT_LE(translation_distance(scene.world().pose(can3), X0), 1e-12);
  EXPECT_EQ(scene.control().now(), 0.0);
}

}  // namespace
}  // namespace centric::scene
