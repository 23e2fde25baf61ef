// Grip sites declared in a scene file (`grips:` of a workpiece): they become frames of the piece
// where the file puts them, they are tried before the derived ones, the tools they name are the
// only ones that take them, and `derived_grips: false` leaves only them.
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

}  // namespace
}  // namespace centric::scene
