// A grip site is offered only if some arm configuration places the piece with it, and backs off
// from the place, clear of the cell: a box that can be taken only at its sides (a shelf above it
// keeps the tool off its top), to be put into a pocket whose walls leave no room for a tool at
// its sides, is refused before anything moves, the refusal naming the pocket at the place.
#include "centric/command/cell.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/stacked_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

const std::string kCell = R"(
scene: pocket
collisions: {policy: plan}
robots:
  - name: ur10e
    model: ur10e
    joints: [0.3, -1.9, 1.9, -1.57, -1.5707963267948966, 0.0]
grippers:
  - {name: gripper, kind: vacuum, mount: ur10e, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 8, grip_force: 300}
obstacles:
  - name: shelf
    pose: {xyz: [0.7, -0.3, 0.52]}
    shapes: [{box: [0.4, 0.4, 0.04]}]
  - name: pocket
    pose: {xyz: [0.7, 0.35, 0.1]}
    shapes:
      - {box: [0.02, 0.3, 0.2], xyz: [0.12, 0, 0]}
      - {box: [0.02, 0.3, 0.2], xyz: [-0.12, 0, 0]}
      - {box: [0.22, 0.02, 0.2], xyz: [0, 0.12, 0]}
      - {box: [0.22, 0.02, 0.2], xyz: [0, -0.12, 0]}
frames:
  - {name: spot, xyz: [0.7, 0.35, 0]}
workpieces:
  - {name: box1, size: [0.2, 0.2, 0.2], mass: 2.0, pose: {xyz: [0.7, -0.3, 0.1]}}
task:
  - move: {frame: box1/bottom, onto: spot}
)";

TEST(BlockedPlace, ASiteWhosePlaceOnlyACollidingToolReachesIsNotOfferedAndNothingMoves) {
  SceneCell scene(parse_scene(kCell, "pocket.yaml"));
  const JointVector q0 = scene.robots().front()->joint_positions();
  const Pose box0 = scene.world().pose(scene.world().object("box1"));
  Task task = scene.make_task();
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
  ASSERT_EQ(task.root->status(), CommandStatus::failed);
  // The side sites the shelf leaves are refused at the place, naming the tool in the pocket (or,
  // for an elbow-down arm, the floor).
  EXPECT_THAT(task.root->reason(), ::testing::HasSubstr("box1 at grip_px is blocked"));
  EXPECT_THAT(task.root->reason(), ::testing::HasSubstr("the place of box1 at grip_nx is blocked: gripper and pocket"));
  EXPECT_THAT(task.root->reason(), ::testing::HasSubstr("the approach to box1 at grip_top is blocked"));
  // Before anything moved.
  EXPECT_LE((scene.robots().front()->joint_positions() - q0).norm(), 1e-12);
  EXPECT_LE(translation_distance(scene.world().pose(scene.world().object("box1")), box0), 1e-12);
  EXPECT_EQ(scene.control().now(), 0.0);
}

// A pick's own lines are the framework's choice, not the issuer's: a bar over the edge of box1,
// clear of the tool at the grip and of the lifted box, blocks the straight lift; the cell keeps
// the issuer's lines straight (no line_detours), yet the pick detours round the bar and finishes.
// The box stands on the floor, 2 cm under the bar, which ends 2 cm under the lifted box: the way
// out is sideways through that gap.
const std::string kBar = R"(
scene: bar
robots:
  - {name: ur10e, model: ur10e, joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]}
grippers:
  - {name: gripper, kind: vacuum, mount: ur10e, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12}
workpieces:
  - {name: box1, size: [0.3, 0.3, 0.2], mass: 2.5, pose: {xyz: [0.7, -0.4, 0.1]}}
  - {name: box2, size: [0.4, 0.3, 0.3], mass: 4.0, pose: {xyz: [0.8, 0.3, 0.15]}}
obstacles:
  - {name: bar, pose: {xyz: [0.8, -0.4, 0.225]}, shapes: [{box: [0.04, 0.5, 0.01]}]}
task:
  - move: {frame: box1/bottom, onto: box2/top}
)";

TEST(BlockedPickLine, ABlockedLiftDetoursAndThePickFinishes) {
  SceneCell scene(parse_scene(kBar, "bar.yaml"));
  ASSERT_FALSE(scene.description().collisions.line_detours);
  test::run_and_expect_stacked(scene, {{"box2/top", "box1/bottom"}}, {"bar"});
  // The straight lift was blocked by the bar and became a detour (the guard detours only a line
  // it found blocked); nothing was refused.
  EXPECT_EQ(scene.cell().motion_guard().totals().detours, 1);
  EXPECT_EQ(scene.cell().motion_guard().totals().refused, 0);
}

}  // namespace
}  // namespace centric::scene
