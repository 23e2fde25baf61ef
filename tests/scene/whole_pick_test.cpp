// A pick planned whole before its first motion: its transfer is checked with the piece in the
// gripper, its retreat with the piece on its place, its place line down to the end. Random cells
// of bench/picks (seed 24) that failed half-way, after the robot had moved, while the pick was
// checked with the piece where it stood: cell 95 (the transfer's goal put the held box into the
// arm's upper link), cell 219 (the retreat ran the arm into the box it had just set down) now
// finish; cell 181 (with the approach and lift asked for, the line down onto the place is
// blocked by the arm's upper link at every site that reaches it, and no detour gets in) was
// refused, and now finishes with a shorter approach and lift, checked whole as well; cell 409 (a
// goal blocked for the moment by another robot at work) waits for it. Of seed 2027: cell 23 (the
// one robot's second pick judged from where it stands now, inside the first pick's placed box)
// and cell 88 (a tall box near the edge of the reach, no lift height asked for reachable) were
// refused and now finish.
#include "centric/command/cell.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/stacked_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

const std::string kTransferIntoTheArm = R"(
scene: picks-95
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
workpieces:
  - {name: box1, size: [0.3158, 0.2266, 0.3802], mass: 7.784, pose: {xyz: [0.4644, -0.2705, 0.1901], rpy: [0, 0, 0.007252]}}
  - {name: box2, size: [0.2972, 0.1943, 0.2842], mass: 0.930, pose: {xyz: [0.5007, 0.1535, 0.1421], rpy: [0, 0, -0.132366]}}
  - {name: box3, size: [0.3129, 0.3398, 0.2427], mass: 3.086, pose: {xyz: [-1.0407, -0.1116, 0.1214], rpy: [0, 0, 1.628162]}}
  - {name: box4, size: [0.3643, 0.3122, 0.2577], mass: 8.674, pose: {xyz: [0.2840, 0.4492, 0.1288], rpy: [0, 0, 0.673749]}}
task:
  - parallel:
      - move: {frame: box1/bottom, onto: box2/top}
      - move: {frame: box3/bottom, onto: box4/top}
)";

TEST(WholePick, ATransferCheckedWithThePieceHeldFinishes) {
  SceneCell scene(parse_scene(kTransferIntoTheArm, "cell95.yaml"));
  test::run_and_expect_stacked(scene, {{"box2/top", "box1/bottom"}, {"box4/top", "box3/bottom"}});
}

const std::string kRetreatIntoThePlacedPiece = R"(
scene: picks-219
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
  - name: r2
    model: ur10e
    base: {xyz: [1.9346, -0.1610, 0.3252], rpy: [0, 0, 3.141593]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
  - {name: r2_cup, kind: vacuum, mount: r2, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
fixtures:
  - name: pedestal2
    pose: {xyz: [1.9346, -0.1610, 0.1626], rpy: [0, 0, 3.141593]}
    shapes: [{box: [0.3, 0.3, 0.3252]}]
workpieces:
  - {name: box1, size: [0.2184, 0.3086, 0.2637], mass: 5.488, pose: {xyz: [0.5257, -0.3511, 0.1318], rpy: [0, 0, 1.079512]}}
  - {name: box2, size: [0.2913, 0.1583, 0.3592], mass: 3.870, pose: {xyz: [1.2788, -0.5156, 0.1796], rpy: [0, 0, -0.409492]}}
  - {name: box3, size: [0.1672, 0.1882, 0.3398], mass: 7.241, pose: {xyz: [2.3900, -0.9358, 0.1699], rpy: [0, 0, -2.243656]}}
  - {name: box4, size: [0.3934, 0.3469, 0.1710], mass: 7.713, pose: {xyz: [2.6505, -0.1372, 0.0855], rpy: [0, 0, -1.462552]}}
task:
  - parallel:
      - move: {frame: box1/bottom, onto: box2/top}
      - move: {frame: box3/bottom, onto: box4/top}
)";

TEST(WholePick, ARetreatCheckedWithThePiecePlacedFinishes) {
  SceneCell scene(parse_scene(kRetreatIntoThePlacedPiece, "cell219.yaml"));
  test::run_and_expect_stacked(scene, {{"box2/top", "box1/bottom"}, {"box4/top", "box3/bottom"}});
}

const std::string kBlockedPlaceLine = R"(
scene: picks-181
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
workpieces:
  - {name: box1, size: [0.3767, 0.3517, 0.3777], mass: 8.982, pose: {xyz: [0.1673, 0.8293, 0.1889], rpy: [0, 0, 0.600558]}}
  - {name: box2, size: [0.1661, 0.3376, 0.3094], mass: 1.852, pose: {xyz: [-0.2991, 0.3768, 0.1547], rpy: [0, 0, -1.404159]}}
task:
  - move: {frame: box1/bottom, onto: box2/top}
)";

TEST(WholePick, APlaceLineBlockedAtTheLiftAskedForFinishesWithAShorterOne) {
  SceneCell scene(parse_scene(kBlockedPlaceLine, "cell181.yaml"));
  test::run_and_expect_stacked(scene, {{"box2/top", "box1/bottom"}});
}

// Cell 409: r2 takes box1 from beside r1 over to box2 while r1 carries box3 to box4. r1's
// transfer was judged with r2 moved on (as it will have), but when it starts r2 still holds box1
// in the air where r1's upper arm must pass: its goal collides with box1 for the moment only. It
// waits for r2 to move out of the way and plans again (it failed there, after r1 had moved).
const std::string kGoalBlockedForAMoment = R"(
scene: picks-409
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    base: {xyz: [0.0000, 0.0000, 0.0000], rpy: [0, 0, 0.000000]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
  - name: r2
    model: ur10e
    base: {xyz: [1.8203, -0.1545, 0.0000], rpy: [0, 0, 3.141593]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
  - {name: r2_cup, kind: vacuum, mount: r2, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
workpieces:
  - {name: box1, size: [0.2612, 0.2027, 0.2098], mass: 5.088, pose: {xyz: [0.7220, 0.1789, 0.1049], rpy: [0, 0, 0.896281]}}
  - {name: box2, size: [0.3794, 0.2064, 0.3656], mass: 3.617, pose: {xyz: [2.0150, -0.7247, 0.1828], rpy: [0, 0, 3.004709]}}
  - {name: box3, size: [0.2266, 0.3123, 0.1785], mass: 2.190, pose: {xyz: [0.5071, -0.6164, 0.0893], rpy: [0, 0, -1.113477]}}
  - {name: box4, size: [0.1496, 0.1668, 0.2373], mass: 2.670, pose: {xyz: [1.4580, 0.3313, 0.1186], rpy: [0, 0, 1.661923]}}
task:
  - parallel:
      - move: {frame: box1/bottom, onto: box2/top}
      - move: {frame: box3/bottom, onto: box4/top}
)";

TEST(WholePick, AGoalBlockedByAnotherRobotAtWorkWaitsForItToMoveOn) {
  SceneCell scene(parse_scene(kGoalBlockedForAMoment, "cell409.yaml"));
  test::run_and_expect_stacked(scene, {{"box2/top", "box1/bottom"}, {"box4/top", "box3/bottom"}});
}

// Cell 23 (seed 2027): one robot, two picks in parallel. The second waits for the robot; judged
// from the joints it has now, its cup would stand in box1 once box1 is on box2, so the move to
// its approach had no start. It starts where the first pick leaves it: only a free approach
// configuration is asked for now, the move is planned once the robot is free.
const std::string kOneRobotTwoPicks = R"(
scene: picks-23
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
workpieces:
  - {name: box1, size: [0.2626, 0.2173, 0.1796], mass: 5.097, pose: {xyz: [-0.5663, -0.6499, 0.0898], rpy: [0, 0, -2.349365]}}
  - {name: box2, size: [0.2140, 0.3504, 0.3655], mass: 9.711, pose: {xyz: [-0.6085, -0.2307, 0.1827], rpy: [0, 0, 1.932195]}}
  - {name: box3, size: [0.3790, 0.1860, 0.1883], mass: 3.398, pose: {xyz: [-0.1195, 0.6131, 0.0941], rpy: [0, 0, -2.885126]}}
  - {name: box4, size: [0.3949, 0.1458, 0.2304], mass: 4.250, pose: {xyz: [0.1582, -0.7959, 0.1152], rpy: [0, 0, 2.947717]}}
task:
  - parallel:
      - move: {frame: box1/bottom, onto: box2/top}
      - move: {frame: box3/bottom, onto: box4/top}
)";

TEST(WholePick, TheSecondPickOfABusyRobotIsJudgedFromWhereTheFirstLeavesIt) {
  SceneCell scene(parse_scene(kOneRobotTwoPicks, "cell23.yaml"));
  test::run_and_expect_stacked(scene, {{"box2/top", "box1/bottom"}, {"box4/top", "box3/bottom"}});
}

// Cell 88 (seed 2027): a 0.38 m tall box 0.97 m out, onto a box as tall. Lifted by its height
// plus the clearance, or by half that, it is out of reach at every site that reaches both ends;
// a quarter of it still clears the floor, and the pick finishes.
const std::string kTallBoxFarOut = R"(
scene: picks-88
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
workpieces:
  - {name: box1, size: [0.1756, 0.2148, 0.3802], mass: 8.330, pose: {xyz: [0.2487, 0.9356, 0.1901], rpy: [0, 0, -1.058835]}}
  - {name: box2, size: [0.1733, 0.2524, 0.3894], mass: 6.307, pose: {xyz: [0.3620, -0.9267, 0.1947], rpy: [0, 0, -1.006713]}}
task:
  - move: {frame: box1/bottom, onto: box2/top}
)";

TEST(WholePick, ATallBoxNearTheEdgeOfTheReachIsLiftedLess) {
  SceneCell scene(parse_scene(kTallBoxFarOut, "cell88.yaml"));
  test::run_and_expect_stacked(scene, {{"box2/top", "box1/bottom"}});
}

}  // namespace
}  // namespace centric::scene
