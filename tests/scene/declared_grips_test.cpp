// Grip sites declared in a scene file (`grips:` of a workpiece): they become frames of the piece
// where the file puts them, they are tried before the derived ones, the tools they name are the
// only ones that take them, `derived_grips: false` leaves only them, and two robots sharing a
// piece take two of them, each the one nearer its own base.
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "centric/world/world.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

namespace centric::scene {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A UR10e with a vacuum cup and a box on the floor in front of it; `box` is the box's extra keys.
std::string cell(const std::string& box) {
  return R"(scene: declared-grips
collisions: {policy: off}
robots:
  - {name: ur10e, model: ur10e, joints: [0.3, -1.9, 1.9, -1.57, -1.5707963267948966, 0.0]}
grippers:
  - {name: cup, kind: vacuum, mount: ur10e, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 8}
workpieces:
  - name: box
    size: [0.4, 0.3, 0.3]
    mass: 4.0
    pose: {xyz: [0.7, -0.35, 0.15]}
)" + box;
}

constexpr const char* kGrips = R"(    grips:
      - {name: grip_jaws, parent: top, xyz: [0.1, 0, 0], rpy_deg: [180, 0, 0], tools: parallel_jaw, jaw_width: 0.3}
      - {name: grip_corner, parent: top, xyz: [-0.1, 0.05, 0], rpy_deg: [180, 0, 0], tools: vacuum}
)";

std::vector<std::string> site_names(const PhysicalObject& piece) {
  std::vector<std::string> names;
  for (const GripSite& s : piece.grip_sites()) names.push_back(s.frame);
  return names;
}

Selection select_for(SceneCell& scene) {
  const PhysicalObject& box = scene.world().object("box");
  PickRequest request;
  request.object = &box;
  request.X_W_place = Pose::from_translation(0, 0.3, 0) * scene.world().frames().world_pose(box.base());
  return scene.directory().select(request);
}

TEST(DeclaredGrips, AreFramesOfThePieceTriedBeforeTheDerivedOnes) {
  SceneCell scene(parse_scene(cell(kGrips), "t.yaml"));
  const PhysicalObject& box = scene.world().object("box");
  EXPECT_THAT(site_names(box),
              ElementsAre("grip_jaws", "grip_corner", "grip_top", "grip_px", "grip_nx", "grip_py", "grip_ny"));
  // On the top face, 0.1 m back and 0.05 m aside of its centre, z down into the box.
  const Pose X_W_corner = scene.world().frames().world_pose(box.frame("grip_corner"));
  EXPECT_TRUE(X_W_corner.is_approx(Pose::from_xyz_rpy(0.6, -0.3, 0.3, std::numbers::pi, 0, 0), 1e-12, 1e-12));
  const GripSite& jaws = box.grip_sites().front();
  EXPECT_EQ(jaws.tools, ToolKinds::ParallelJaw);
  EXPECT_DOUBLE_EQ(jaws.jaw_width, 0.3);
}

TEST(DeclaredGrips, SelectionTakesTheFirstDeclaredSiteTheToolAccepts) {
  SceneCell scene(parse_scene(cell(kGrips), "t.yaml"));
  const Selection s = select_for(scene);
  ASSERT_EQ(s.ranked.size(), 1u);
  // grip_jaws comes first but takes parallel jaws only: the cup is given grip_corner.
  EXPECT_EQ(s.ranked.front().site, "grip_corner");
}

TEST(DeclaredGrips, WithoutTheDerivedOnesAToolNoDeclaredSiteAcceptsIsRejectedSayingWhy) {
  SceneCell scene(parse_scene(cell(R"(    derived_grips: false
    grips:
      - {name: grip_jaws, parent: top, rpy_deg: [180, 0, 0], tools: parallel_jaw, jaw_width: 0.3}
)"),
                              "t.yaml"));
  EXPECT_THAT(site_names(scene.world().object("box")), ElementsAre("grip_jaws"));
  const Selection s = select_for(scene);
  EXPECT_TRUE(s.ranked.empty());
  ASSERT_EQ(s.rejected.size(), 1u);
  EXPECT_THAT(s.rejected.front().reason, HasSubstr("grip site 'box/grip_jaws' does not accept a vacuum gripper"));
}

// Two UR10e facing each other across a 20 kg box that neither cup holds alone (12 kg each); the
// box declares two sites on its top, the one nearer `right` listed first.
constexpr const char* kShared = R"(scene: shared-declared-grips
collisions: {policy: off}
robots:
  - {name: left, model: ur10e, base: {xyz: [0.2, 0, 0]}, joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]}
  - {name: right, model: ur10e, base: {xyz: [1.8, 0, 0], rpy: [0, 0, 3.141592653589793]},
     joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]}
grippers:
  - {name: left_cup, kind: vacuum, mount: left, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12}
  - {name: right_cup, kind: vacuum, mount: right, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12}
workpieces:
  - name: box
    size: [0.8, 0.3, 0.3]
    mass: 20.0
    pose: {xyz: [1.0, -0.45, 0.15]}
    derived_grips: false
    grips:
      - {name: grip_right_end, parent: top, xyz: [0.2, 0, 0], rpy_deg: [180, 0, 0], tools: vacuum}
      - {name: grip_left_end, parent: top, xyz: [-0.2, 0, 0], rpy_deg: [180, 0, 0], tools: vacuum}
)";

TEST(DeclaredGrips, ATeamTakesTwoDeclaredSitesEachRobotTheOneNearerIt) {
  SceneCell scene(parse_scene(kShared, "t.yaml"));
  const PhysicalObject& box = scene.world().object("box");
  PickRequest request;
  request.object = &box;
  request.X_W_place = Pose::from_translation(0, 0.9, 0) * scene.world().frames().world_pose(box.base());
  EXPECT_TRUE(scene.directory().select(request).ranked.empty());  // 20 kg: no cup alone
  const TeamSelection team = scene.directory().select_team(request);
  ASSERT_EQ(team.ranked.size(), 1u);
  std::vector<std::string> held;
  for (const Candidate& c : team.ranked.front().members) held.push_back(c.manipulator.robot->name() + " at " + c.site);
  // `left` is offered first and the right end is listed first, yet the arms do not cross.
  EXPECT_THAT(held, ::testing::UnorderedElementsAre("left at grip_left_end", "right at grip_right_end"));
}

}  // namespace
}  // namespace centric::scene
