// scenes/mesh_part.yaml: flanged parts whose shape is a mesh file, taken by a vacuum cup on the
// flat top above their centre of mass and set onto a plate. The scene file's `mesh:` key read
// strictly, a file that cannot be used named with the path tried at its line; the run checked
// independently at every control cycle (the held part checked as its mesh's hull).
#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"
#include "centric/world/workpiece.hpp"
#include "support/every_cycle.hpp"
#include "support/scene_build_errors.hpp"
#include "support/scene_errors.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;

const std::string kScene = std::string(CENTRIC_SOURCE_DIR) + "/scenes/mesh_part.yaml";
const std::string kPart = std::string(CENTRIC_SOURCE_DIR) + "/models/parts/flanged_hex.obj";

using test::errors_of;

void run(SceneCell& scene, Task& task) {
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
}

using test::build_errors_of;

TEST(MeshPartScene, ReadsItsMeshesRelativeToTheSceneFile) {
  const SceneDescription d = load_scene(kScene);
  ASSERT_EQ(d.workpieces.size(), 4u);
  for (const WorkpieceDescription& w : d.workpieces) {
    EXPECT_EQ(w.shape, WorkpieceDescription::Shape::mesh) << w.name;
    EXPECT_EQ(w.mesh.file, "../models/parts/flanged_hex.obj") << w.name;
    EXPECT_TRUE(std::filesystem::equivalent(w.mesh.resolved, kPart)) << w.mesh.resolved;
    EXPECT_EQ(w.mesh.scale, Eigen::Vector3d::Ones()) << w.name;
    EXPECT_EQ(w.mass, 0.2) << w.name;
  }
  EXPECT_EQ(d.collisions.policy, CollisionPolicy::plan);  // the default
  // A scale: one factor for every axis, or one per axis.
  const SceneDescription one = parse_scene("workpieces:\n  - {name: p, mesh: {file: p.obj, scale: 0.001}, mass: 1, pose: {}}\n", "t.yaml");
  EXPECT_EQ(one.workpieces.at(0).mesh.scale, Eigen::Vector3d::Constant(0.001));
  const SceneDescription three = parse_scene("workpieces:\n  - {name: p, mesh: {file: p.obj, scale: [1, 2, 3]}, mass: 1, pose: {}}\n", "t.yaml");
  EXPECT_EQ(three.workpieces.at(0).mesh.scale, Eigen::Vector3d(1, 2, 3));
}

TEST(MeshPartScene, MeshKeysAreCheckedWithTheirPositions) {
  EXPECT_THAT(errors_of("workpieces:\n  - {name: p, mesh: {scale: 2}, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:21: error: 'mesh' of workpiece 'p' has no 'file'"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: p, mesh: {file: p.obj, scale: -1}, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:42: error: 'scale' of 'mesh' of workpiece 'p' must be in (0, 1000], got -1"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: p, mesh: {file: p.obj, scale: [1, 1]}, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:42: error: 'scale' of 'mesh' of workpiece 'p' must be a list of 3 numbers, got a list of 2"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: p, mesh: {file: p.obj, units: mm}, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:35: error: unknown key 'units' in 'mesh' of workpiece 'p' (expected one of: file, scale)"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: p, size: [1, 1, 1], mesh: {file: p.obj}, mass: 1, pose: {}}\n"),
              HasSubstr("error: workpiece 'p' has both 'size' and 'mesh' (give one)"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: p, mesh: p.obj, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:21: error: 'mesh' of workpiece 'p' must be a mapping, got 'p.obj'"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: p, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:5: error: workpiece 'p' has no shape (give 'size' for a box, 'cylinder' for a "
                        "cylinder or 'mesh' for a mesh file)"));
}

TEST(MeshPartScene, AMeshsGripFramesAreReservedNames) {
  const std::string e = errors_of(
      "workpieces:\n  - name: p\n    mesh: {file: p.obj}\n    mass: 1\n    pose: {}\n"
      "    frames:\n      - {name: grip_px}\n      - {name: top}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:7:16: error: frame 'grip_px' in workpiece 'p' is reserved (built-in frames of a "
                           "mesh workpiece: base, center, top, bottom, grip_top, grip_px, grip_nx, grip_py, grip_ny "
                           "(its grip frames where the mesh has them))"));
  EXPECT_THAT(e, HasSubstr("t.yaml:8:16: error: frame 'top' in workpiece 'p' is reserved"));
}

TEST(MeshPartScene, AMeshThatCannotBeUsedIsNamedAtItsLineWithThePathTried) {
  EXPECT_THAT(build_errors_of("workpieces:\n  - {name: p, mesh: {file: no/such/part.obj}, mass: 1, pose: {}}\n"),
              HasSubstr("t.yaml:2:28: error: workpiece 'p': mesh 'no/such/part.obj' (tried 'no/such/part.obj'): no such file"));
  const std::string scene = "workpieces:\n  - {name: p, mesh: {file: " + kPart.substr(0, kPart.size() - 3) +
                            "txt}, mass: 1, pose: {}}\n";
  EXPECT_THAT(build_errors_of(scene), HasSubstr("t.yaml:2:28: error: workpiece 'p': mesh '"));
  EXPECT_THAT(build_errors_of(scene), HasSubstr("unknown mesh format '.txt'"));
}

TEST(MeshPartScene, EveryPartIsTakenOnItsTopAndStandsOnItsPlaceWithoutACollision) {
  SceneCell scene(load_scene(kScene));
  const PhysicalObject& part1 = scene.world().object("part1");
  EXPECT_NEAR(part1.mass().p_BCom.z(), 0.0152339, 1e-6);  // the mesh's solid, 0.2 kg
  ASSERT_EQ(part1.grip_sites().size(), 1u);
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"table", "plate"});
  run(scene, task);
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  const FrameGraph& f = scene.world().frames();
  for (int i = 1; i <= 4; ++i) {
    const std::string part = "part" + std::to_string(i);
    // The world model has the part's bottom on its place, turned with it.
    const Pose e = f.lookup(f.id("plate/place" + std::to_string(i)), f.id(part + "/bottom"));
    EXPECT_LE(e.translation().norm(), 1e-9) << part;
    EXPECT_LE(angular_distance(e, Pose::identity()), 1e-9) << part;
    const double yaw = (i - 1) * std::numbers::pi / 12;
    const Pose X_WB = scene.world().pose(scene.world().object(part));
    EXPECT_LE(angular_distance(X_WB, Pose::from_xyz_rpy(0, 0, 0, 0, 0, yaw)), 1e-9) << part;
    EXPECT_THAT(task.steps[static_cast<std::size_t>(i - 1)].command->trace().to_text(),
                HasSubstr("selected ur10e+cup at grip_top"))
        << part;
  }
  // Independently, at every cycle: nothing collided, not even the part on the cup (the parts
  // touch what they stand on, and the cup the part, which is no collision).
  EXPECT_GT(check.cycles(), 20000);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
  EXPECT_EQ(scene.cell().motion_guard().totals().refused, 0);
}

}  // namespace
}  // namespace centric::scene
