// Picks that finish: a pick is chosen only where its straight lines can be followed, so a lift
// that would run into a singularity takes another grip site before anything moves; and a
// parallel block whose piece no manipulator could ever take is refused before its other piece
// has moved, not after. The cells are random ones of bench/picks (seed 24, cells 24 and 27).
#include "centric/command/cell.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/stacked_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <string>

namespace centric::scene {
namespace {

// One UR10e; box1 taken at its first site would lift into a singularity at 89 % of the lift.
const std::string kSingularLift = R"(
scene: picks-24
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    base: {xyz: [0.0000, 0.0000, 0.0000], rpy: [0, 0, 0.000000]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
workpieces:
  - {name: box1, size: [0.1690, 0.1611, 0.3072], mass: 7.426, pose: {xyz: [0.3952, 0.7708, 0.1536], rpy: [0, 0, 2.409350]}}
  - {name: box2, size: [0.3289, 0.2050, 0.3463], mass: 9.933, pose: {xyz: [0.6098, 0.0252, 0.1731], rpy: [0, 0, -1.387360]}}
  - {name: box3, size: [0.3163, 0.2881, 0.1656], mass: 5.578, pose: {xyz: [0.7412, -0.5941, 0.0828], rpy: [0, 0, -0.422581]}}
task:
  - move: {frame: box1/bottom, onto: box2/top}
)";

TEST(PickLines, ALiftIntoASingularityTakesAnotherSiteAndThePickFinishes) {
  SceneCell scene(parse_scene(kSingularLift, "cell24.yaml"));
  test::run_and_expect_stacked(scene, {{"box2/top", "box1/bottom"}});
}

// Two UR10e; box1 on box2 for r1 in parallel with box3 on box4, which neither robot reaches.
const std::string kUnreachableInABlock = R"(
scene: picks-27
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    base: {xyz: [0.0000, 0.0000, 0.2557], rpy: [0, 0, 0.000000]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
  - name: r2
    model: ur10e
    base: {xyz: [2.2117, -0.1914, 0.0000], rpy: [0, 0, 3.141593]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
  - {name: r2_cup, kind: vacuum, mount: r2, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
fixtures:
  - name: pedestal1
    pose: {xyz: [0.0000, 0.0000, 0.1279], rpy: [0, 0, 0.000000]}
    shapes: [{box: [0.3, 0.3, 0.2557]}]
workpieces:
  - {name: box1, size: [0.1732, 0.2120, 0.1723], mass: 4.905, pose: {xyz: [0.5907, -0.8603, 0.0862], rpy: [0, 0, -1.781961]}}
  - {name: box2, size: [0.1998, 0.1909, 0.1679], mass: 0.710, pose: {xyz: [0.5276, -0.3207, 0.0840], rpy: [0, 0, 0.994941]}}
  - {name: box3, size: [0.1211, 0.2876, 0.1941], mass: 7.702, pose: {xyz: [-0.8159, 0.2539, 0.0970], rpy: [0, 0, -2.355327]}}
  - {name: box4, size: [0.3562, 0.1282, 0.2259], mass: 8.621, pose: {xyz: [2.1553, -0.8902, 0.1130], rpy: [0, 0, 0.543294]}}
task:
  - parallel:
      - move: {frame: box1/bottom, onto: box2/top}
      - move: {frame: box3/bottom, onto: box4/top}
)";

TEST(PickLines, ABlockWhosePieceNobodyCanTakeIsRefusedBeforeAnythingMoves) {
  SceneCell scene(parse_scene(kUnreachableInABlock, "cell27.yaml"));
  std::map<std::string, JointVector> q0;
  for (const auto& r : scene.robots()) q0[r->name()] = r->joint_positions();
  const Pose box1 = scene.world().pose(scene.world().object("box1"));
  Task task = scene.make_task();
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
  ASSERT_EQ(task.root->status(), CommandStatus::failed);
  // r1 is busy with box1 when box3 asks, but could not take box3 even when free: no waiting.
  EXPECT_THAT(task.root->reason(), ::testing::HasSubstr("r1+r1_cup: busy with box1, and free it could not take it either"));
  EXPECT_THAT(task.root->reason(), ::testing::HasSubstr("no manipulator can carry box3"));
  // box1's pick was cancelled within its first cycle, before any robot moved.
  for (const auto& r : scene.robots()) EXPECT_EQ((r->joint_positions() - q0[r->name()]).norm(), 0.0) << r->name();
  EXPECT_EQ(translation_distance(scene.world().pose(scene.world().object("box1")), box1), 0.0);
  EXPECT_LE(scene.control().now(), scene.control().cycle() + 1e-12);
}

}  // namespace
}  // namespace centric::scene
