// scenes/mesh_fixture.yaml: a stand whose shape is a mesh file (models/fixtures/stand.stl, a
// convex frustum, so that its hull is itself), boxes set onto it. A fixture's or obstacle's mesh
// that cannot be used named at its `file` line with the path tried; the collision world's depth
// of a box pushed into the stand against the closed form; the run checked at every cycle.
#include "centric/command/cell.hpp"
#include "centric/planning/collision_world.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"
#include "support/every_cycle.hpp"
#include "support/mesh_files.hpp"
#include "support/scene_build_errors.hpp"
#include "support/test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using test_support::cat;

const std::string kScene = std::string(CENTRIC_SOURCE_DIR) + "/scenes/mesh_fixture.yaml";
const std::string kStand = std::string(CENTRIC_SOURCE_DIR) + "/models/fixtures/stand.stl";

using test::build_errors_of;

TEST(MeshFixtureScene, ReadsTheStandsMeshRelativeToTheSceneFile) {
  const SceneDescription d = load_scene(kScene);
  ASSERT_EQ(d.fixtures.size(), 2u);
  const ShapeDescription& s = d.fixtures[1].shapes.at(0);
  EXPECT_EQ(s.type, ShapeDescription::Type::mesh);
  EXPECT_TRUE(std::filesystem::equivalent(s.mesh.resolved, kStand)) << s.mesh.resolved;
}

TEST(MeshFixtureScene, AMeshThatCannotBeUsedIsNamedAtItsLineWithThePathTried) {
  EXPECT_THAT(build_errors_of("fixtures:\n  - name: t\n    shapes:\n      - {mesh: {file: no/such/stand.stl}}\n"),
              HasSubstr("t.yaml:4:23: error: fixture 't': mesh 'no/such/stand.stl' (tried 'no/such/stand.stl'): "
                        "no such file"));
  EXPECT_THAT(build_errors_of("obstacles:\n  - name: o\n    shapes: [{mesh: {file: rock.txt}}]\n"),
              HasSubstr("t.yaml:3:28: error: obstacle 'o': mesh 'rock.txt' (tried 'rock.txt'): "));
  // One the timeline puts down is checked when the cell is built, not when it is due.
  EXPECT_THAT(build_errors_of("timeline:\n  - at: 1\n    add_obstacle:\n      name: o\n"
                              "      shapes: [{mesh: {file: gone.obj}}]\n"),
              HasSubstr("t.yaml:5:30: error: obstacle 'o': mesh 'gone.obj' (tried 'gone.obj'): no such file"));
}

// A square in z = 0 (two triangles), written as ASCII STL: a flat mesh.
std::string write_flat(const test_support::TempDir& dir) {
  TriangleMesh square;
  square.vertices = {{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.2, 0}, {0, 0.2, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  test_support::write_stl_ascii(dir.file("flat.stl"), square);
  return dir.file("flat.stl");
}

// A flat mesh bounds nothing a collision check can use: wherever it is a shape, the cell is not
// built, and the problem is at its `file` key in centric's words (no qhull text).
TEST(MeshFixtureScene, AFlatMeshIsRefusedAtItsFileKeyAsAFixtureObstacleOrGripper) {
  test_support::TempDir dir;
  const std::string flat = write_flat(dir);
  const std::string e = build_errors_of(cat(
      "fixtures:\n  - {name: stand, pose: {}, shapes: [{mesh: {file: ", flat, "}}]}\n",
      "obstacles:\n  - {name: wall, pose: {xyz: [2, 0, 0]}, shapes: [{mesh: {file: ", flat, "}}]}\n"));
  const std::string no_volume = "'): has no volume (a collision shape needs one): its 4 vertices lie in a plane";
  EXPECT_THAT(e, HasSubstr(cat("t.yaml:2:52: error: fixture 'stand': mesh '", flat, "' (tried '", flat,
                                             no_volume)));
  EXPECT_THAT(e, HasSubstr(cat("t.yaml:4:65: error: obstacle 'wall': mesh '", flat, "' (tried '", flat, no_volume)));
  EXPECT_THAT(e, Not(HasSubstr("QH")));
  EXPECT_EQ(build_errors_of(cat("grippers:\n  - {name: g, mount: m, mesh: {file: ", flat, "}}\nframes: [{name: m}]\n")),
            cat("t.yaml:2:38: error: gripper 'g': mesh '", flat, "' (tried '", flat, no_volume));
}

// One the timeline puts down is refused when the cell is built (what `centric check` does), so
// that the run never meets it.
TEST(MeshFixtureScene, AFlatMeshOfATimelineObstacleIsRefusedBeforeTheRun) {
  test_support::TempDir dir;
  const std::string flat = write_flat(dir);
  EXPECT_EQ(build_errors_of(cat("timeline:\n  - {at: 0.2, add_obstacle: {name: wall, pose: {xyz: [0.7, "
                                              "-0.4, 0.3]}, shapes: [{mesh: {file: ", flat, "}}]}}\n")),
            cat("t.yaml:2:96: error: obstacle 'wall': mesh '", flat, "' (tried '", flat,
                              "'): has no volume (a collision shape needs one): its 4 vertices lie in a plane"));
}

// A closed cube with one corner moved to 1e38: not flat, but beyond any cell; a workpiece of it is
// refused at its `file` key, saying so.
TEST(MeshFixtureScene, AMeshWithACoordinateBeyondTheBoundIsRefusedSayingWhere) {
  test_support::TempDir dir;
  TriangleMesh cube = test_support::box_mesh(Eigen::Vector3d(0.1, 0.1, 0.1));
  cube.vertices[7] = Eigen::Vector3d(1e38, 1e38, 1e38);
  test_support::write_obj(dir.file("huge.obj"), cube);
  const std::string huge = dir.file("huge.obj");
  const std::string e = build_errors_of(cat(
      "workpieces:\n  - {name: part, mesh: {file: ", huge, "}, mass: 0.5, pose: {}}\n",
      "fixtures:\n  - {name: stand, pose: {xyz: [2, 0, 0]}, shapes: [{mesh: {file: ", huge, "}}]}\n"));
  const std::string beyond = "is at (1e+38, 1e+38, 1e+38) m, beyond the +-1000 m a mesh's coordinates may have";
  EXPECT_THAT(e, HasSubstr(cat("t.yaml:2:31: error: workpiece 'part': mesh '", huge, "' (tried '", huge,
                                             "'): vertex ")));
  EXPECT_THAT(e, HasSubstr(cat("t.yaml:4:66: error: fixture 'stand': mesh '", huge, "' (tried '", huge,
                                             "'): vertex ")));
  EXPECT_THAT(e, HasSubstr(beyond));
  EXPECT_THAT(e, Not(HasSubstr("plane")));
}

// The stand's top at z = 0.1, 240 mm square: a 0.1 m box standing on it touches it, one 5 mm
// lower is 5 mm deep in it, one 1 cm higher is 1 cm clear of it.
TEST(MeshFixtureScene, AGrippersBodyMayBeAMeshWeighedAsABoxOfItsBounds) {
  const SceneDescription d = load_scene(kScene);
  const GripperDescription& g = d.grippers.at(0);
  EXPECT_EQ(g.mesh.file, "../models/fixtures/stand.stl");
  EXPECT_EQ(g.mesh.scale, Eigen::Vector3d(0.1875, 0.1875, 1.2));
  SceneCell cell(d);
  const PhysicalObject& cup = cell.world().object("cup");
  ASSERT_EQ(cup.geometry().size(), 1u);
  const auto* mesh = std::get_if<Mesh>(&cup.geometry()[0].shape);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(mesh->scale, g.mesh.scale);
  // 0.32 m * 0.1875 = 0.06 m square, 0.1 m * 1.2 = 0.12 m long: a 0.6 kg box of that, its middle
  // 60 mm from the flange.
  EXPECT_DOUBLE_EQ(cup.mass().mass, 0.6);
  EXPECT_NEAR(cup.mass().p_BCom.z(), 0.06, 1e-9);
  EXPECT_NEAR(cup.mass().I_Com(2, 2), 0.6 * (0.06 * 0.06 + 0.06 * 0.06) / 12, 1e-9);
  EXPECT_THAT(build_errors_of("grippers:\n  - {name: g, mount: m, mesh: {file: no/tool.obj}}\nframes: [{name: m}]\n"),
              HasSubstr("t.yaml:2:38: error: gripper 'g': mesh 'no/tool.obj' (tried 'no/tool.obj'): no such file"));
}

TEST(MeshFixtureScene, ABoxPushedIntoTheStandCollidesAtTheDepthItIsIn) {
  ObjectDescription stand;
  stand.name = "stand";
  stand.kind = ObjectKind::Fixture;
  stand.geometry = {Geometry{Mesh{kStand}, Pose::identity()}};
  for (const auto& [dz, depth] : {std::pair{0.0, 0.0}, std::pair{-0.005, -0.005}, std::pair{0.01, 0.01}}) {
    World world;
    world.add_object(stand, Pose::identity());
    world.add_object(Workpiece::box("box", {0.1, 0.1, 0.1}, 1.0), Pose::from_translation(0.03, 0.02, 0.15 + dz));
    CollisionWorld cw(world, {});
    const auto closest = cw.min_distance();
    ASSERT_TRUE(closest.has_value());
    EXPECT_NEAR(closest->distance, depth, 1e-6) << closest->describe();
    EXPECT_EQ(cw.collisions().size(), depth < 0.0 ? 1u : 0u) << dz;
  }
}

// The stand's +x side slopes from x = 0.16 at its foot to 0.12 at its top: a 40 mm cube turned
// flush with it and pushed 3 mm in along its normal is 3 mm deep.
TEST(MeshFixtureScene, ACubeFlushWithTheSlopingSidePushedInIsAsDeepAsItWasPushed) {
  ObjectDescription stand;
  stand.name = "stand";
  stand.kind = ObjectKind::Fixture;
  stand.geometry = {Geometry{Mesh{kStand}, Pose::identity()}};
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, 0, 0.04).normalized();  // outward
  const double pitch = -std::atan2(n.z(), n.x());                         // the cube's x along n
  for (const double pushed : {0.0, 0.003}) {
    World world;
    world.add_object(stand, Pose::identity());
    const Eigen::Vector3d at = Eigen::Vector3d(0.14, 0, 0.05) + (0.02 - pushed) * n;
    world.add_object(Workpiece::box("cube", {0.04, 0.04, 0.04}, 1.0),
                     Pose::from_xyz_rpy(at.x(), at.y(), at.z(), 0, pitch, 0));
    CollisionWorld cw(world, {});
    const auto closest = cw.min_distance();
    ASSERT_TRUE(closest.has_value());
    EXPECT_NEAR(closest->distance, -pushed, 1e-5) << closest->describe();
  }
}

TEST(MeshFixtureScene, BothBoxesStandOnTheirPlacesOnTheStandWithoutACollision) {
  SceneCell scene(load_scene(kScene));
  Task task = scene.make_task();
  test::EveryCycle check(scene, {"table", "stand"});
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  const FrameGraph& f = scene.world().frames();
  for (int i = 1; i <= 2; ++i) {
    const std::string box = "box" + std::to_string(i);
    const Pose e = f.lookup(f.id("stand/place" + std::to_string(i)), f.id(box + "/bottom"));
    EXPECT_LE(e.translation().norm(), 1e-9) << box;
    EXPECT_LE(angular_distance(e, Pose::identity()), 1e-9) << box;
  }
  EXPECT_GT(check.cycles(), 10000);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_EQ(scene.cell().motion_guard().totals().refused, 0);
}

}  // namespace
}  // namespace centric::scene
