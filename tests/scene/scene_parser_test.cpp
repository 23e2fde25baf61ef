// The scene file parser: a full scene read into the expected values, and every kind of error
// reported at its exact file:line:col, several at once.
#include "centric/scene/scene_parser.hpp"
#include "centric/scene/scene_error.hpp"

#include "support/scene_errors.hpp"
#include "support/test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>
#include <string_view>

namespace centric::scene {
namespace {

using test_support::cat;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kTol = 1e-12;
const double kPi = std::numbers::pi;

using test::errors_of;

std::vector<Diagnostic> diagnostics_of(std::string_view text) {
  try {
    parse_scene(text, "t.yaml");
  } catch (const SceneError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "parsed without error:\n" << text;
  return {};
}

// A workpiece list whose item is `fields` (each line indented by 4).
std::string workpiece(std::string_view fields) { return cat("workpieces:\n  - name: box1\n", fields); }

// --- a full valid scene ----------------------------------------------------------------------

constexpr std::string_view kFullScene = R"(scene: demo
description: two boxes
control:
  cycle: 0.002
  following_error_limit: 0.02
robots:
  - name: ur10e
    model: ur10e
    base: {xyz: [0, 0, 0.8], rpy_deg: [0, 0, 90]}
    joints: [0, -1.5, 1.5, 0, 0, 0]
  - name: arm2
    urdf: models/arm.urdf
grippers:
  - name: suction
    mount: ur10e
    mass: 0.3
    size: [0.05, 0.05, 0.12]
    tcp: {xyz: [0, 0, 0.12]}
  - name: jaws
    kind: parallel_jaw
    mount: arm2
    mount_pose: {rpy: [0, 0, 0.25]}
    stroke: 0.08
    actuation_time: 0.25
    max_payload: 3
    grip_force: 50
workpieces:
  - name: box1
    size: [0.2, 0.3, 0.1]
    mass: 1.5
    pose: {parent: table/top, xyz: [0.1, 0.2, 0.05], rpy: [0, 0, 0.5]}
    frames:
      - {name: handle, xyz: [0, 0, 0.05]}
      - {name: tip, parent: handle, rpy_deg: [180, 0, 0]}
  - name: box2
    size: [0.1, 0.1, 0.1]
    mass: 0.5
    held_by: {gripper: jaws, site: grip_top}
fixtures:
  - name: table
    pose: {xyz: [1, 0, 0]}
    shapes:
      - {box: [1.2, 0.8, 0.05], xyz: [0, 0, 0.725]}
    frames:
      - {name: top, xyz: [0, 0, 0.75]}
obstacles:
  - name: pillar
    shapes:
      - cylinder: {radius: 0.1, length: 2}
        xyz: [0, 0, 1]
      - sphere: {radius: 0.2}
frames:
  - name: drop
    parent: table/top
    xyz: [0.3, 0, 0]
    rpy: [3.141592653589793, 0, 0]
  - name: home
task:
  - move: {frame: suction/tcp, to: box1/grip_top, motion: ptp, speed: 0.5, with: ur10e}
  - grip: box1
  - parallel:
      - move: {frame: box1/bottom, onto: drop, offset: {xyz: [0, 0, 0.01], rpy_deg: [0, 0, 90]}}
      - sequence:
          - wait: 0.5
          - move: {frame: jaws/tcp, onto: home, motion: circ, via: drop}
  - release: {object: box1, onto: drop}
  - grip: {gripper: jaws, object: box2, site: grip_px}
  - release: jaws_not_an_object
)";

TEST(SceneParser, FullSceneReadsIntoTheExpectedValues) {
  const SceneDescription s = parse_scene(kFullScene, "cells/full.yaml");
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.description, "two boxes");
  EXPECT_EQ(s.file, "cells/full.yaml");
  EXPECT_DOUBLE_EQ(s.control.cycle, 0.002);
  EXPECT_DOUBLE_EQ(s.control.following_error_limit, 0.02);

  ASSERT_EQ(s.robots.size(), 2u);
  const RobotDescription& ur = s.robots[0];
  EXPECT_EQ(ur.name, "ur10e");
  EXPECT_EQ(ur.model, "ur10e");
  EXPECT_FALSE(ur.urdf.has_value());
  EXPECT_EQ(ur.base.parent, "");
  EXPECT_TRUE(ur.base.pose.is_approx(Pose::from_xyz_rpy(0, 0, 0.8, 0, 0, kPi / 2), kTol, kTol));
  ASSERT_TRUE(ur.joints.has_value());
  EXPECT_EQ(*ur.joints, (std::vector<double>{0, -1.5, 1.5, 0, 0, 0}));
  EXPECT_EQ(ur.where.to_string(), "cells/full.yaml:7:5");
  EXPECT_EQ(ur.model_where.to_string(), "cells/full.yaml:8:12");
  EXPECT_EQ(ur.joints_where.to_string(), "cells/full.yaml:10:13");
  const RobotDescription& arm = s.robots[1];
  EXPECT_TRUE(arm.model.empty());
  ASSERT_TRUE(arm.urdf.has_value());
  EXPECT_EQ(arm.urdf->file, "models/arm.urdf");
  EXPECT_EQ(arm.urdf->file_resolved, "cells/models/arm.urdf");  // next to the scene file
  EXPECT_EQ(arm.model_where.to_string(), "cells/full.yaml:12:11");
  EXPECT_FALSE(arm.joints.has_value());
  EXPECT_TRUE(arm.base.pose.is_approx(Pose::identity(), 0, 0));

  ASSERT_EQ(s.grippers.size(), 2u);
  const GripperDescription& suction = s.grippers[0];
  EXPECT_EQ(suction.kind, GripperKindName::vacuum);  // the default
  EXPECT_EQ(suction.mount, "ur10e");
  EXPECT_EQ(suction.mount_where.to_string(), "cells/full.yaml:15:12");
  EXPECT_DOUBLE_EQ(suction.mass, 0.3);
  EXPECT_TRUE(suction.size.isApprox(Eigen::Vector3d(0.05, 0.05, 0.12), kTol));
  EXPECT_TRUE(suction.tcp.is_approx(Pose::from_translation(0, 0, 0.12), kTol, kTol));
  EXPECT_DOUBLE_EQ(suction.max_payload, GripperDescription{}.max_payload);
  EXPECT_DOUBLE_EQ(suction.actuation_time, -1.0);  // the kind's default
  const GripperDescription& jaws = s.grippers[1];
  EXPECT_EQ(jaws.kind, GripperKindName::parallel_jaw);
  EXPECT_TRUE(jaws.mount_pose.is_approx(Pose::from_xyz_rpy(0, 0, 0, 0, 0, 0.25), kTol, kTol));
  EXPECT_TRUE(jaws.tcp.is_approx(Pose::from_translation(0, 0, 0.1), kTol, kTol));  // default tcp
  EXPECT_DOUBLE_EQ(jaws.stroke, 0.08);
  EXPECT_DOUBLE_EQ(jaws.actuation_time, 0.25);
  EXPECT_DOUBLE_EQ(jaws.max_payload, 3);
  EXPECT_DOUBLE_EQ(jaws.grip_force, 50);

  ASSERT_EQ(s.workpieces.size(), 2u);
  const WorkpieceDescription& box1 = s.workpieces[0];
  EXPECT_TRUE(box1.size.isApprox(Eigen::Vector3d(0.2, 0.3, 0.1), kTol));
  EXPECT_DOUBLE_EQ(box1.mass, 1.5);
  ASSERT_TRUE(box1.pose.has_value());
  EXPECT_FALSE(box1.held_by.has_value());
  EXPECT_EQ(box1.pose->parent, "table/top");
  EXPECT_EQ(box1.pose->where.to_string(), "cells/full.yaml:31:20");  // the parent
  EXPECT_TRUE(box1.pose->pose.is_approx(Pose::from_xyz_rpy(0.1, 0.2, 0.05, 0, 0, 0.5), kTol, kTol));
  ASSERT_EQ(box1.frames.size(), 2u);
  EXPECT_EQ(box1.frames[0].name, "handle");
  EXPECT_EQ(box1.frames[0].parent, "");
  EXPECT_TRUE(box1.frames[0].pose.is_approx(Pose::from_translation(0, 0, 0.05), kTol, kTol));
  EXPECT_EQ(box1.frames[1].parent, "handle");
  EXPECT_TRUE(box1.frames[1].pose.is_approx(Pose::from_xyz_rpy(0, 0, 0, kPi, 0, 0), kTol, kTol));
  EXPECT_EQ(box1.frames[1].where.to_string(), "cells/full.yaml:34:9");
  const WorkpieceDescription& box2 = s.workpieces[1];
  EXPECT_FALSE(box2.pose.has_value());
  ASSERT_TRUE(box2.held_by.has_value());
  EXPECT_EQ(box2.held_by->gripper, "jaws");
  EXPECT_EQ(box2.held_by->site, "grip_top");
  EXPECT_EQ(box2.held_by->where.to_string(), "cells/full.yaml:38:24");

  ASSERT_EQ(s.fixtures.size(), 2u);
  const FixtureDescription& table = s.fixtures[0];
  EXPECT_FALSE(table.obstacle);
  EXPECT_TRUE(table.pose.pose.is_approx(Pose::from_translation(1, 0, 0), kTol, kTol));
  ASSERT_EQ(table.shapes.size(), 1u);
  EXPECT_EQ(table.shapes[0].type, ShapeDescription::Type::box);
  EXPECT_TRUE(table.shapes[0].size.isApprox(Eigen::Vector3d(1.2, 0.8, 0.05), kTol));
  EXPECT_TRUE(table.shapes[0].pose.is_approx(Pose::from_translation(0, 0, 0.725), kTol, kTol));
  ASSERT_EQ(table.frames.size(), 1u);
  EXPECT_EQ(table.frames[0].name, "top");  // only 'base' is built into a fixture
  const FixtureDescription& pillar = s.fixtures[1];
  EXPECT_TRUE(pillar.obstacle);
  EXPECT_TRUE(pillar.pose.pose.is_approx(Pose::identity(), 0, 0));
  EXPECT_EQ(pillar.pose.where.to_string(), "cells/full.yaml:47:5");  // the obstacle, no pose written
  ASSERT_EQ(pillar.shapes.size(), 2u);
  EXPECT_EQ(pillar.shapes[0].type, ShapeDescription::Type::cylinder);
  EXPECT_DOUBLE_EQ(pillar.shapes[0].radius, 0.1);
  EXPECT_DOUBLE_EQ(pillar.shapes[0].length, 2);
  EXPECT_TRUE(pillar.shapes[0].pose.is_approx(Pose::from_translation(0, 0, 1), kTol, kTol));
  EXPECT_EQ(pillar.shapes[1].type, ShapeDescription::Type::sphere);
  EXPECT_DOUBLE_EQ(pillar.shapes[1].radius, 0.2);
  EXPECT_EQ(pillar.shapes[1].where.to_string(), "cells/full.yaml:51:9");

  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.frames[0].name, "drop");
  EXPECT_EQ(s.frames[0].pose.parent, "table/top");
  EXPECT_EQ(s.frames[0].pose.where.to_string(), "cells/full.yaml:54:13");
  EXPECT_TRUE(s.frames[0].pose.pose.is_approx(Pose::from_xyz_rpy(0.3, 0, 0, kPi, 0, 0), kTol, kTol));
  EXPECT_EQ(s.frames[1].pose.parent, "");
  EXPECT_EQ(s.frames[1].where.to_string(), "cells/full.yaml:57:5");

  ASSERT_EQ(s.task.size(), 6u);
  const auto* move = std::get_if<MoveStep>(&s.task[0].step);
  ASSERT_NE(move, nullptr);
  EXPECT_EQ(move->frame, "suction/tcp");
  EXPECT_EQ(move->target, "box1/grip_top");
  EXPECT_EQ(move->motion, MotionKindName::ptp);
  EXPECT_DOUBLE_EQ(move->speed, 0.5);
  EXPECT_EQ(move->with, "ur10e");
  EXPECT_EQ(s.task[0].where.to_string(), "cells/full.yaml:59:5");
  EXPECT_EQ(move->frame_where.to_string(), "cells/full.yaml:59:19");
  EXPECT_EQ(move->target_where.to_string(), "cells/full.yaml:59:36");
  EXPECT_EQ(move->with_where.to_string(), "cells/full.yaml:59:82");

  const auto* grip = std::get_if<GripStep>(&s.task[1].step);
  ASSERT_NE(grip, nullptr);
  EXPECT_EQ(grip->object, "box1");
  EXPECT_EQ(grip->gripper, "");
  EXPECT_EQ(grip->object_where.to_string(), "cells/full.yaml:60:11");

  const auto* parallel = std::get_if<ParallelStep>(&s.task[2].step);
  ASSERT_NE(parallel, nullptr);
  ASSERT_EQ(parallel->steps.size(), 2u);
  const auto* lin = std::get_if<MoveStep>(&parallel->steps[0].step);
  ASSERT_NE(lin, nullptr);
  EXPECT_EQ(lin->motion, MotionKindName::lin);  // the default
  EXPECT_DOUBLE_EQ(lin->speed, 1.0);
  EXPECT_EQ(lin->target, "drop");
  EXPECT_TRUE(lin->offset.is_approx(Pose::from_xyz_rpy(0, 0, 0.01, 0, 0, kPi / 2), kTol, kTol));
  const auto* sequence = std::get_if<SequenceStep>(&parallel->steps[1].step);
  ASSERT_NE(sequence, nullptr);
  ASSERT_EQ(sequence->steps.size(), 2u);
  const auto* wait = std::get_if<WaitStep>(&sequence->steps[0].step);
  ASSERT_NE(wait, nullptr);
  EXPECT_DOUBLE_EQ(wait->seconds, 0.5);
  const auto* circ = std::get_if<MoveStep>(&sequence->steps[1].step);
  ASSERT_NE(circ, nullptr);
  EXPECT_EQ(circ->motion, MotionKindName::circ);
  EXPECT_EQ(circ->via, "drop");
  EXPECT_EQ(circ->via_where.to_string(), "cells/full.yaml:65:68");

  const auto* release = std::get_if<ReleaseStep>(&s.task[3].step);
  ASSERT_NE(release, nullptr);
  EXPECT_EQ(release->object, "box1");
  EXPECT_EQ(release->onto, "drop");
  EXPECT_EQ(release->onto_where.to_string(), "cells/full.yaml:66:35");
  const auto* grip2 = std::get_if<GripStep>(&s.task[4].step);
  ASSERT_NE(grip2, nullptr);
  EXPECT_EQ(grip2->gripper, "jaws");
  EXPECT_EQ(grip2->object, "box2");
  EXPECT_EQ(grip2->site, "grip_px");
  const auto* release2 = std::get_if<ReleaseStep>(&s.task[5].step);
  ASSERT_NE(release2, nullptr);
  EXPECT_EQ(release2->object, "jaws_not_an_object");  // the short form names an object
}

TEST(SceneParser, DefaultsApplyToAMinimalScene) {
  const SceneDescription s = parse_scene("robots: []\n", "some/dir/my_cell.yaml");
  EXPECT_EQ(s.name, "my_cell");  // the file's stem
  EXPECT_DOUBLE_EQ(s.control.cycle, 0.001);
  EXPECT_DOUBLE_EQ(s.control.following_error_limit, 0.01);
  EXPECT_TRUE(s.robots.empty());
  EXPECT_TRUE(s.task.empty());
  const SceneDescription empty_lists = parse_scene("robots:\ntask:\nframes: []\n", "t.yaml");
  EXPECT_TRUE(empty_lists.task.empty());
}

TEST(SceneParser, CollisionsSectionReadsWithDefaultsAndNamesBadValues) {
  const SceneDescription defaults = parse_scene("robots: []\n", "t.yaml");
  EXPECT_EQ(defaults.collisions.policy, CollisionPolicy::plan);
  EXPECT_FALSE(defaults.collisions.line_detours);
  EXPECT_DOUBLE_EQ(defaults.collisions.clearance, 0.01);
  EXPECT_DOUBLE_EQ(defaults.collisions.max_move, 0.005);
  EXPECT_DOUBLE_EQ(defaults.collisions.planning_time, 10.0);
  EXPECT_EQ(defaults.collisions.planning_checks, 60000);
  const SceneDescription s = parse_scene(
      "collisions: {policy: check, line_detours: true, detour_approach: 0.2, clearance: 0, max_move: 0.002, "
      "planning_time: 3, planning_checks: 2500}\n",
      "t.yaml");
  EXPECT_EQ(s.collisions.policy, CollisionPolicy::check);
  EXPECT_TRUE(s.collisions.line_detours);
  EXPECT_DOUBLE_EQ(s.collisions.detour_approach, 0.2);
  EXPECT_DOUBLE_EQ(s.collisions.clearance, 0.0);
  EXPECT_DOUBLE_EQ(s.collisions.max_move, 0.002);
  EXPECT_DOUBLE_EQ(s.collisions.planning_time, 3.0);
  EXPECT_EQ(s.collisions.planning_checks, 2500);
  EXPECT_THAT(errors_of("collisions: {planning_checks: 2.5}\n"), HasSubstr("'planning_checks' of 'collisions' must be a whole number"));
  EXPECT_THAT(errors_of("collisions:\n  policy: avoid\n"),
              HasSubstr("t.yaml:2:11: error: 'policy' of 'collisions' must be one of: off, check, plan, got 'avoid'"));
  EXPECT_THAT(errors_of("collisions: {line_detours: maybe}\n"),
              HasSubstr("'line_detours' of 'collisions' must be true or false"));
  EXPECT_THAT(errors_of("collisions: {max_move: 0}\n"), HasSubstr("max_move"));
  EXPECT_THAT(errors_of("collisions: {clearence: 0.02}\n"), HasSubstr("unknown key 'clearence'"));
}

TEST(SceneParser, TimelineReadsEventsAndNamesBadOnes) {
  const SceneDescription s = parse_scene(R"(obstacles:
  - {name: wall, pose: {xyz: [1, 0, 0]}, shapes: [{box: [0.1, 1, 1]}]}
timeline:
  - at: 0.5
    add_obstacle: {name: crate, pose: {xyz: [0.5, 0.2, 0.1]}, shapes: [{box: [0.2, 0.2, 0.2]}]}
  - {at: 1.25, move_obstacle: {name: crate, pose: {xyz: [0.6, 0.2, 0.1]}}}
  - {at: 2, remove_obstacle: wall}
)",
                                         "t.yaml");
  ASSERT_EQ(s.timeline.size(), 3u);
  EXPECT_EQ(s.timeline[0].kind, TimelineEvent::Kind::add_obstacle);
  EXPECT_DOUBLE_EQ(s.timeline[0].at, 0.5);
  EXPECT_EQ(s.timeline[0].obstacle.name, "crate");
  EXPECT_TRUE(s.timeline[0].obstacle.obstacle);
  ASSERT_EQ(s.timeline[0].obstacle.shapes.size(), 1u);
  EXPECT_EQ(s.timeline[1].kind, TimelineEvent::Kind::move_obstacle);
  EXPECT_EQ(s.timeline[1].name, "crate");
  EXPECT_NEAR(s.timeline[1].pose.pose.translation().x(), 0.6, 1e-15);
  EXPECT_EQ(s.timeline[1].where.line, 6);
  EXPECT_EQ(s.timeline[2].kind, TimelineEvent::Kind::remove_obstacle);
  EXPECT_EQ(s.timeline[2].name, "wall");
  EXPECT_THAT(errors_of("timeline:\n  - {add_obstacle: {name: a}}\n"), HasSubstr("t.yaml:2:5: error: timeline entry 1 has no 'at'"));
  EXPECT_THAT(errors_of("timeline:\n  - {at: -1, remove_obstacle: a}\n"), HasSubstr("'at' of timeline entry 1 must be"));
  EXPECT_THAT(errors_of("timeline:\n  - {at: 1, remove_obstacle: a, move_obstacle: {name: a}}\n"),
              HasSubstr("timeline entry 1 needs exactly one of add_obstacle, move_obstacle, remove_obstacle"));
  EXPECT_THAT(errors_of("timeline:\n  - {at: 1, drop: a}\n"), HasSubstr("unknown key 'drop'"));
  // An added obstacle's name is one of the scene's names.
  EXPECT_THAT(errors_of("frames: [{name: a}]\ntimeline:\n  - {at: 1, add_obstacle: {name: a}}\n"),
              HasSubstr("'a'"));
}

TEST(SceneParser, AbsoluteUrdfPathsStayAsWritten) {
  const SceneDescription s = parse_scene("robots:\n  - {name: r, urdf: /opt/r.urdf}\n", "cells/t.yaml");
  ASSERT_TRUE(s.robots[0].urdf.has_value());
  EXPECT_EQ(s.robots[0].urdf->file_resolved, "/opt/r.urdf");
  const SceneDescription here = parse_scene("robots:\n  - {name: r, urdf: r.urdf}\n", "t.yaml");
  EXPECT_EQ(here.robots[0].urdf.value().file_resolved, "r.urdf");
}

TEST(SceneParser, WorkpieceFramesMayBeNamedLikeFramesOfOtherObjects) {
  EXPECT_NO_THROW(parse_scene(R"(workpieces:
  - {name: a, size: [1, 1, 1], mass: 1, pose: {}, frames: [{name: tip}]}
  - {name: b, size: [1, 1, 1], mass: 1, pose: {}, frames: [{name: tip}]}
)",
                              "t.yaml"));
}

// --- every scene file in the source tree parses --------------------------------------------

TEST(SceneParser, EverySceneFileInTheSourceTreeParses) {
  const std::filesystem::path dir = std::filesystem::path(CENTRIC_SOURCE_DIR) / "scenes";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " does not exist";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    try {
      const SceneDescription s = load_scene(entry.path().string());
      EXPECT_FALSE(s.name.empty());
    } catch (const SceneError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// --- syntax, files, documents -----------------------------------------------------------------

TEST(SceneParserErrors, YamlSyntaxErrorIsReportedAtItsPosition) {
  const auto d = diagnostics_of("robots:\n  - name: r1\n    base: {xyz: [1, 2, 3]]\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].to_string(), "t.yaml:3:26: error: YAML syntax error: illegal flow end");  // the second ']'
  EXPECT_THAT(errors_of("robots:\n  - name: r1\n    model: a: b\n"),
              HasSubstr("t.yaml:3:13: error: YAML syntax error: illegal map value"));
}

TEST(SceneParserErrors, LoadSceneOfAMissingFileNamesThePathAndTheReason) {
  try {
    load_scene("/nonexistent/dir/x.yaml");
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/x.yaml: error: cannot read scene file: No such file or directory");
  }
  try {
    load_scene(CENTRIC_SOURCE_DIR);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr(": error: cannot read scene file: a folder, not a regular file"));
  }
}

TEST(SceneParserErrors, EmptyFileAndSeveralDocuments) {
  EXPECT_THAT(errors_of(""), HasSubstr("t.yaml: error: the scene file is empty (expected a mapping with keys: scene,"));
  EXPECT_THAT(errors_of("# only a comment\n"), HasSubstr("t.yaml: error: the scene file is empty"));
  EXPECT_THAT(errors_of("scene: a\n---\nscene: b\n"),
              HasSubstr("t.yaml:2:1: error: a second YAML document or stray text after the first"));
  // yaml-cpp 0.7's LoadAll never returns on these (see src/scene/yaml_document.hpp).
  EXPECT_THAT(errors_of("{scene: a}, b\n"), HasSubstr("t.yaml:1:11: error: a second YAML document or stray text"));
  EXPECT_THAT(errors_of(","), HasSubstr("t.yaml:1:1: error: a second YAML document or stray text"));
  EXPECT_THAT(errors_of("- a\n- b\n"), HasSubstr("t.yaml:1:1: error: the scene must be a mapping, got a list"));
}

// --- unknown and repeated keys --------------------------------------------------------------

TEST(SceneParserErrors, UnknownKeyNamesTheKeyTheElementAndTheAllowedKeys) {
  EXPECT_THAT(errors_of(workpiece("    sise: [1, 2, 3]\n    size: [1, 1, 1]\n    mass: 1\n    pose: {}\n")),
              HasSubstr("t.yaml:3:5: error: unknown key 'sise' in workpiece 'box1' "
                        "(expected one of: name, size, cylinder, mesh, mass, pose, held_by, frames, grips, derived_grips)"));
}

TEST(SceneParserErrors, UnknownKeysAtTheTopAndInNestedMappings) {
  EXPECT_THAT(errors_of("scene: a\nrobts: []\n"),
              HasSubstr("t.yaml:2:1: error: unknown key 'robts' in the scene (expected one of: scene, description, "
                        "control, robots, grippers, workpieces, fixtures, obstacles, frames, task, task_file, collisions, timeline)"));
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass: 1\n    pose: {xzy: [0, 0, 1]}\n")),
              HasSubstr("t.yaml:5:12: error: unknown key 'xzy' in 'pose' of workpiece 'box1' "
                        "(expected one of: parent, xyz, rpy, rpy_deg)"));
  EXPECT_THAT(errors_of("control:\n  cycel: 0.001\n"),
              HasSubstr("t.yaml:2:3: error: unknown key 'cycel' in 'control' (expected one of: cycle, "
                        "following_error_limit, blend)"));
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a, onto: b, sped: 1}\n"),
              HasSubstr("t.yaml:2:31: error: unknown key 'sped' in move at task[0] (expected one of: frame, onto, to, "
                        "motion, via, offset, speed, blend, with)"));
  EXPECT_THAT(errors_of("fixtures:\n  - name: t\n    shapes:\n      - {box: [1, 1, 1], xyz: [0, 0, 0], colour: red}\n"),
              HasSubstr("t.yaml:4:42: error: unknown key 'colour' in shape at index 0 of fixture 't' "
                        "(expected one of: box, cylinder, sphere, mesh, xyz, rpy, rpy_deg)"));
}

TEST(SceneParserErrors, RepeatedKeyIsAnError) {
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass: 1\n    mass: 2\n    pose: {}\n")),
              HasSubstr("t.yaml:5:5: error: key 'mass' appears twice in workpiece 'box1' (first at t.yaml:4:5)"));
}

// --- wrong types ---------------------------------------------------------------------------

TEST(SceneParserErrors, WrongTypesNameTheKeyTheElementAndTheValue) {
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass: heavy\n    pose: {}\n")),
              HasSubstr("t.yaml:4:11: error: 'mass' of workpiece 'box1' must be a number, got 'heavy'"));
  EXPECT_THAT(errors_of(workpiece("    size: [1, 2]\n    mass: 1\n    pose: {}\n")),
              HasSubstr("t.yaml:3:11: error: 'size' of workpiece 'box1' must be a list of 3 numbers, got a list of 2"));
  EXPECT_THAT(errors_of(workpiece("    size: [1, x, 1]\n    mass: 1\n    pose: {}\n")),
              HasSubstr("t.yaml:3:15: error: 'size[1]' of workpiece 'box1' must be a number, got 'x'"));
  EXPECT_THAT(errors_of("robots:\n  - name: [r]\n    model: ur10e\n"),
              HasSubstr("t.yaml:2:11: error: 'name' of robot at index 0 must be a string, got a list"));
  EXPECT_THAT(errors_of("robots: ur10e\n"),
              HasSubstr("t.yaml:1:9: error: 'robots' of the scene must be a list, got 'ur10e'"));
  EXPECT_THAT(errors_of("robots:\n  - {name: r, model: ur10e, joints: [0, a]}\n"),
              HasSubstr("t.yaml:2:41: error: 'joints[1]' of robot 'r' must be a number, got 'a'"));
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass: 1\n    pose: [0, 0, 1]\n")),
              HasSubstr("t.yaml:5:11: error: 'pose' of workpiece 'box1' must be a mapping, got a list"));
  EXPECT_THAT(
      errors_of("grippers:\n  - {name: g, mount: r, kind: suction}\n"),
      HasSubstr("t.yaml:2:31: error: 'kind' of gripper 'g' must be one of: vacuum, parallel_jaw, got 'suction'"));
  EXPECT_THAT(
      errors_of("task:\n  - move: {frame: a, onto: b, motion: spline}\n"),
      HasSubstr("t.yaml:2:39: error: 'motion' of move at task[0] must be one of: lin, ptp, circ, got 'spline'"));
  EXPECT_THAT(errors_of("task: {move: {frame: a, onto: b}}\n"),
              HasSubstr("t.yaml:1:7: error: 'task' must be a list of steps, got a mapping"));
}

TEST(SceneParserErrors, EmptyValueIsReportedAtItsKey) {
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass:\n    pose: {}\n")),
              HasSubstr("t.yaml:4:5: error: 'mass' of workpiece 'box1' must be a number, got nothing"));
}

// --- missing required keys ---------------------------------------------------------------------

TEST(SceneParserErrors, MissingRequiredKeyIsReportedAtTheMappingThatLacksIt) {
  const std::string text = R"(workpieces:
  - {name: a, size: [1, 1, 1], mass: 1, pose: {}}
  - {name: b, size: [1, 1, 1], mass: 1, pose: {}}
  - size: [1, 1, 1]
    mass: 1
    pose: {}
  - name: c
    pose: {}
)";
  const std::string e = errors_of(text);
  EXPECT_THAT(e, HasSubstr("t.yaml:4:5: error: workpiece at index 2 has no 'name'"));
  EXPECT_THAT(e, HasSubstr("t.yaml:7:5: error: workpiece 'c' has no shape (give 'size' for a box, 'cylinder' "
                           "for a cylinder or 'mesh' for a mesh file)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:7:5: error: workpiece 'c' has no 'mass'"));
  EXPECT_THAT(errors_of("grippers:\n  - name: g\n"), HasSubstr("t.yaml:2:5: error: gripper 'g' has no 'mount'"));
  EXPECT_THAT(errors_of("task:\n  - move: {onto: b}\n"),
              HasSubstr("t.yaml:2:11: error: move at task[0] has no 'frame'"));
  EXPECT_THAT(errors_of("fixtures:\n  - name: t\n    shapes:\n      - cylinder: {radius: 1}\n"),
              HasSubstr("t.yaml:4:19: error: 'cylinder' of shape at index 0 of fixture 't' has no 'length'"));
  EXPECT_THAT(errors_of("workpieces:\n  - {name: w, size: [1, 1, 1], mass: 1, held_by: {site: grip_top}}\n"),
              HasSubstr("t.yaml:2:50: error: 'held_by' of workpiece 'w' has no 'gripper'"));
}

TEST(SceneParserErrors, RobotNeedsModelOrUrdfButNotBoth) {
  EXPECT_THAT(errors_of("robots:\n  - name: r\n"),
              HasSubstr("t.yaml:2:5: error: robot 'r' has neither 'model' nor 'urdf' (give one)"));
  EXPECT_THAT(errors_of("robots:\n  - name: r\n    model: ur10e\n    urdf: r.urdf\n"),
              HasSubstr("t.yaml:4:11: error: robot 'r' has both 'model' and 'urdf' (give one)"));
}

// --- values out of range -----------------------------------------------------------------------

TEST(SceneParserErrors, NonPositiveAndNonFiniteSizesAndMasses) {
  EXPECT_THAT(errors_of(workpiece("    size: [0.2, -0.2, 0.1]\n    mass: 1\n    pose: {}\n")),
              HasSubstr("t.yaml:3:17: error: 'size[1]' of workpiece 'box1' must be in (0, 1000] m (a cell's plausible size), got -0.2"));
  EXPECT_THAT(errors_of(workpiece("    size: [0.2, 0.2, 0]\n    mass: 1\n    pose: {}\n")),
              HasSubstr("t.yaml:3:22: error: 'size[2]' of workpiece 'box1' must be in (0, 1000] m (a cell's plausible size), got 0"));
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass: 0\n    pose: {}\n")),
              HasSubstr("t.yaml:4:11: error: 'mass' of workpiece 'box1' must be in (0, 100000] kg, got 0"));
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass: .inf\n    pose: {}\n")),
              HasSubstr("t.yaml:4:11: error: 'mass' of workpiece 'box1' must be a finite number, got .inf"));
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, .nan]\n    mass: 1\n    pose: {}\n")),
              HasSubstr("t.yaml:3:18: error: 'size[2]' of workpiece 'box1' must be a finite number, got .nan"));
  EXPECT_THAT(
      errors_of(workpiece("    size: [1, 1, 1]\n    mass: 1\n    pose: {xyz: [0, -.inf, 0]}\n")),
      HasSubstr("t.yaml:5:21: error: 'xyz[1]' of 'pose' of workpiece 'box1' must be a finite number, got -.inf"));
}

TEST(SceneParserErrors, NonPositiveRadiiAndLengths) {
  const std::string e = errors_of(R"(obstacles:
  - name: o
    shapes:
      - cylinder: {radius: 0, length: 1}
      - sphere: {radius: -1}
      - cylinder: {radius: 1, length: -2}
)");
  EXPECT_THAT(
      e,
      HasSubstr("t.yaml:4:28: error: 'radius' of 'cylinder' of shape at index 0 of obstacle 'o' must be in (0, 1000] m (a cell's plausible size), got 0"));
  EXPECT_THAT(
      e, HasSubstr("t.yaml:5:26: error: 'radius' of 'sphere' of shape at index 1 of obstacle 'o' must be in (0, 1000] m (a cell's plausible size), got -1"));
  EXPECT_THAT(
      e,
      HasSubstr("t.yaml:6:39: error: 'length' of 'cylinder' of shape at index 2 of obstacle 'o' must be in (0, 1000] m (a cell's plausible size), got -2"));
}

TEST(SceneParserErrors, GripperValuesOutOfRange) {
  const std::string e = errors_of(R"(grippers:
  - name: g
    mount: r
    mass: 0
    size: [0.1, 0, 0.1]
    max_payload: -1
    grip_force: -2
    stroke: -0.1
    actuation_time: -0.5
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:4:11: error: 'mass' of gripper 'g' must be in (0, 100000] kg, got 0"));
  EXPECT_THAT(e, HasSubstr("t.yaml:5:17: error: 'size[1]' of gripper 'g' must be in (0, 1000] m (a cell's plausible size), got 0"));
  EXPECT_THAT(e, HasSubstr("t.yaml:6:18: error: 'max_payload' of gripper 'g' must be in [0, 100000] kg, got -1"));
  EXPECT_THAT(e, HasSubstr("t.yaml:7:17: error: 'grip_force' of gripper 'g' must be in (0, 100000] N, got -2"));
  EXPECT_THAT(e, HasSubstr("t.yaml:8:13: error: 'stroke' of gripper 'g' must be in [0, 1000] m (a cell's plausible size), got -0.1"));
  EXPECT_THAT(e, HasSubstr("t.yaml:9:21: error: 'actuation_time' of gripper 'g' must be in [0, 86400] s (a day of control time), got -0.5"));
  EXPECT_NO_THROW(
      parse_scene("grippers:\n  - {name: g, mount: r, max_payload: 0, stroke: 0, actuation_time: 0}\n", "t.yaml"));
}

// A gripper's I/O for robot programs: whole channel numbers, an output required, the input
// optional.
TEST(SceneParser, GripperIoChannels) {
  const SceneDescription s = parse_scene(R"(grippers:
  - {name: a, mount: r, io: {output: 3, input: 4}}
  - {name: b, mount: r, io: {output: 0}}
  - {name: c, mount: r}
)", "t.yaml");
  ASSERT_EQ(s.grippers.size(), 3u);
  ASSERT_TRUE(s.grippers[0].io.has_value());
  EXPECT_EQ(s.grippers[0].io->output, 3);
  EXPECT_EQ(s.grippers[0].io->input, std::optional<int>(4));
  EXPECT_EQ(s.grippers[0].io->where.to_string(), "t.yaml:2:29");
  ASSERT_TRUE(s.grippers[1].io.has_value());
  EXPECT_EQ(s.grippers[1].io->output, 0);
  EXPECT_FALSE(s.grippers[1].io->input.has_value());
  EXPECT_FALSE(s.grippers[2].io.has_value());
}

TEST(SceneParserErrors, GripperIoThatIsNotAChannel) {
  const std::string e = errors_of(R"(grippers:
  - {name: a, mount: r, io: {output: 1.5}}
  - {name: b, mount: r, io: {output: -1, input: 70000}}
  - {name: c, mount: r, io: {input: 2}}
  - {name: d, mount: r, io: {output: 1, inptu: 2}}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:2:38: error: 'output' of 'io' of gripper 'a' must be a whole number, got 1.5"));
  EXPECT_THAT(e, HasSubstr("t.yaml:3:38: error: 'output' of 'io' of gripper 'b' must be in [0, 65535] (a digital channel's number), got -1"));
  EXPECT_THAT(e, HasSubstr("'input' of 'io' of gripper 'b' must be in [0, 65535] (a digital channel's number), got 70000"));
  EXPECT_THAT(e, HasSubstr("t.yaml:4:29: error: 'io' of gripper 'c' has no 'output'"));
  EXPECT_THAT(e, HasSubstr("inptu"));
}

// Below 0.1 % a motion takes hours (1e-6: a line of a metre in 12 days, sampled every cycle).
TEST(SceneParserErrors, SpeedOutsideAThousandthToOne) {
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a, onto: b, speed: 1.5}\n"),
              HasSubstr("t.yaml:2:38: error: 'speed' of move at task[0] must be in [0.001, 1] (a fraction of the robot's limits, 0.1 % to 100 %), got 1.5"));
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a, onto: b, speed: 0}\n"),
              HasSubstr("t.yaml:2:38: error: 'speed' of move at task[0] must be in [0.001, 1] (a fraction of the robot's limits, 0.1 % to 100 %), got 0"));
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a, onto: b, speed: 1e-6}\n"),
              HasSubstr("t.yaml:2:38: error: 'speed' of move at task[0] must be in [0.001, 1] (a fraction of the robot's limits, 0.1 % to 100 %), got 1e-6"));
  EXPECT_NO_THROW(parse_scene("task:\n  - move: {frame: a, onto: b, speed: 0.001}\n", "t.yaml"));
  EXPECT_NO_THROW(parse_scene("task:\n  - move: {frame: a, onto: b, speed: 1}\n", "t.yaml"));
}

TEST(SceneParserErrors, CycleAndFollowingErrorLimitMustBePositive) {
  const std::string e = errors_of("control:\n  cycle: 0\n  following_error_limit: -1\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:2:10: error: 'cycle' of 'control' must be in [0.0001, 0.1] s (10 kHz to 10 Hz), got 0"));
  EXPECT_THAT(e, HasSubstr("t.yaml:3:26: error: 'following_error_limit' of 'control' must be in (0, pi] (rad or m), got -1"));
}

TEST(SceneParserErrors, NegativeWait) {
  EXPECT_THAT(errors_of("task:\n  - wait: -1\n"),
              HasSubstr("t.yaml:2:11: error: 'wait' at task[0] must be in [0, 86400] s (a day of control time), got -1"));
  EXPECT_THAT(errors_of("task:\n  - wait: soon\n"),
              HasSubstr("t.yaml:2:11: error: 'wait' at task[0] must be a number, got 'soon'"));
  EXPECT_NO_THROW(parse_scene("task:\n  - wait: 0\n", "t.yaml"));
}

// --- names -------------------------------------------------------------------------------------

TEST(SceneParserErrors, DuplicateNamesAcrossAllKindsOfElements) {
  const std::string e = errors_of(R"(robots:
  - {name: ur10e, model: ur10e}
grippers:
  - {name: box1, mount: ur10e}
workpieces:
  - {name: box1, size: [1, 1, 1], mass: 1, pose: {}}
fixtures:
  - name: ur10e
obstacles:
  - name: wall
frames:
  - name: wall
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:6:12: error: duplicate name 'box1' (first defined at t.yaml:4:12)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:8:11: error: duplicate name 'ur10e' (first defined at t.yaml:2:12)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:12:11: error: duplicate name 'wall' (first defined at t.yaml:10:11)"));
}

TEST(SceneParserErrors, FirstDefinitionIsTheOneHigherUpTheFile) {
  EXPECT_THAT(errors_of("frames:\n  - name: a\nrobots:\n  - {name: a, model: m}\n"),
              HasSubstr("t.yaml:4:12: error: duplicate name 'a' (first defined at t.yaml:2:11)"));
}

TEST(SceneParserErrors, DuplicateAndBuiltInFrameNamesOfAnObject) {
  const std::string e = errors_of(R"(workpieces:
  - name: box1
    size: [1, 1, 1]
    mass: 1
    pose: {}
    frames:
      - {name: tip}
      - {name: tip, xyz: [0, 0, 1]}
      - {name: top}
      - {name: grip_px}
fixtures:
  - name: table
    frames:
      - {name: base}
)");
  EXPECT_THAT(
      e, HasSubstr("t.yaml:8:16: error: duplicate frame 'tip' in workpiece 'box1' (first defined at t.yaml:7:16)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:9:16: error: frame 'top' in workpiece 'box1' is reserved (built-in frames of a "
                           "workpiece: base, center, top, bottom, grip_top, grip_px, grip_nx, grip_py, grip_ny)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:10:16: error: frame 'grip_px' in workpiece 'box1' is reserved"));
  EXPECT_THAT(e,
              HasSubstr("t.yaml:14:16: error: frame 'base' in fixture 'table' is reserved (the object's base frame)"));
}

TEST(SceneParserErrors, NamesMustBeNonEmptyWithoutSlashAndNotWorld) {
  const std::string e = errors_of(R"(frames:
  - name: ""
  - name: a/b
  - name: world
workpieces:
  - {name: box1, size: [1, 1, 1], mass: 1, pose: {}, frames: [{name: "x/y"}]}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:2:11: error: 'name' of frame at index 0 must not be empty"));
  EXPECT_THAT(e, HasSubstr("t.yaml:3:11: error: 'name' of frame 'a/b' must not contain '/' (it separates object and "
                           "frame in frame names)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:4:11: error: name 'world' is reserved (the world frame)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:6:70: error: 'name' of frame 'x/y' of workpiece 'box1' must not contain '/'"));
}

// --- declared grip sites ------------------------------------------------------------------------

TEST(SceneParser, DeclaredGripsReadIntoTheirFramesToolsAndWidths) {
  const SceneDescription s = parse_scene(R"(workpieces:
  - name: crate
    size: [1.2, 0.4, 0.3]
    mass: 30
    pose: {}
    derived_grips: false
    frames:
      - {name: lid, parent: top, xyz: [0.1, 0, 0]}
    grips:
      - {name: grip_left, parent: top, xyz: [-0.3, 0, 0], rpy_deg: [180, 0, 0], tools: vacuum}
      - {name: grip_lid, parent: lid, rpy: [3.141592653589793, 0, 0], tools: [parallel_jaw, vacuum], jaw_width: 0.4}
      - {name: grip_end, xyz: [0.6, 0, 0], rpy_deg: [0, -90, 0], tools: parallel_jaw, jaw_width: 0.4}
  - {name: can, cylinder: {radius: 0.04, length: 0.12}, mass: 0.4, pose: {},
     grips: [{name: grip_rim, xyz: [0.04, 0, 0.03], rpy_deg: [0, -90, 0], tools: vacuum}]}
)",
                                         "t.yaml");
  const WorkpieceDescription& crate = s.workpieces[0];
  EXPECT_FALSE(crate.derived_grips);
  ASSERT_EQ(crate.grips.size(), 3u);
  const GripDescription& left = crate.grips[0];
  EXPECT_EQ(left.name, "grip_left");
  EXPECT_EQ(left.parent, "top");
  EXPECT_TRUE(left.pose.is_approx(Pose::from_xyz_rpy(-0.3, 0, 0, kPi, 0, 0), kTol, kTol));
  EXPECT_EQ(left.tools, std::vector<GripperKindName>{GripperKindName::vacuum});
  EXPECT_DOUBLE_EQ(left.jaw_width, 0.0);
  EXPECT_EQ(left.where.to_string(), "t.yaml:10:9");
  EXPECT_EQ(crate.grips[1].parent, "lid");
  EXPECT_EQ(crate.grips[1].tools, (std::vector<GripperKindName>{GripperKindName::parallel_jaw, GripperKindName::vacuum}));
  EXPECT_DOUBLE_EQ(crate.grips[1].jaw_width, 0.4);
  EXPECT_EQ(crate.grips[2].parent, "");  // the base
  EXPECT_TRUE(s.workpieces[1].derived_grips);  // the default: grips add to the derived ones
  ASSERT_EQ(s.workpieces[1].grips.size(), 1u);
  EXPECT_EQ(s.workpieces[1].grips[0].name, "grip_rim");
}

TEST(SceneParserErrors, DeclaredGripsOffTheSurfaceOrFacingOutAreRefused) {
  const std::string e = errors_of(R"(workpieces:
  - name: crate
    size: [1.2, 0.4, 0.3]
    mass: 30
    pose: {}
    grips:
      - {name: up, parent: top, xyz: [0.3, 0, 0], tools: vacuum}
      - {name: above, parent: top, xyz: [0.3, 0, 0.01], rpy_deg: [180, 0, 0], tools: vacuum}
      - {name: inside, xyz: [0.3, 0, 0.1], rpy_deg: [180, 0, 0], tools: vacuum}
      - {name: along, xyz: [0.6, 0, 0], rpy_deg: [0, 90, 0], tools: vacuum}
      - {name: edge, parent: top, xyz: [0.6, 0, 0], rpy_deg: [0, 90, 0], tools: vacuum}
      - {name: near, parent: top, xyz: [0, 0, 0.0009], rpy_deg: [180, 0, 0], tools: vacuum}
  - name: can
    cylinder: {radius: 0.05, length: 0.2}
    mass: 1
    pose: {}
    grips:
      - {name: out, xyz: [0.05, 0, 0], rpy_deg: [0, 90, 0], tools: parallel_jaw, jaw_width: 0.1}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:7:9: error: grip 'up' of workpiece 'crate' is no grip frame: its z axis (0, 0, 1) "
                           "does not point into the piece at its +z (top) face (a grip frame's z points into the piece)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:8:9: error: grip 'above' of workpiece 'crate' is no grip frame: its origin (0.3, 0, "
                           "0.16) lies 10.0 mm from the piece's surface (at most 1.0 mm)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:9:9: error: grip 'inside' of workpiece 'crate' is no grip frame: its origin (0.3, 0, "
                           "0.1) lies 50.0 mm from the piece's surface"));
  EXPECT_THAT(e, HasSubstr("t.yaml:10:9: error: grip 'along' of workpiece 'crate' is no grip frame: its z axis (1, 0, "
                           "0) does not point into the piece at its +x face"));
  // On the edge of the top and the +x end: z must point into the piece across both faces.
  EXPECT_THAT(e, HasSubstr("t.yaml:11:9: error: grip 'edge' of workpiece 'crate' is no grip frame: its z axis (1, 0, "
                           "0) does not point into the piece at its +x face"));
  EXPECT_THAT(e, Not(HasSubstr("'near'")));  // within the 1 mm tolerance
  EXPECT_THAT(e, HasSubstr("t.yaml:18:9: error: grip 'out' of workpiece 'can' is no grip frame: its z axis (1, 0, 0) "
                           "does not point into the piece at its side face"));
}

TEST(SceneParserErrors, DeclaredGripNamesToolsWidthsAndParents) {
  const std::string e = errors_of(R"(workpieces:
  - name: crate
    size: [1.2, 0.4, 0.3]
    mass: 30
    pose: {}
    frames:
      - {name: lid, parent: top}
    grips:
      - {name: grip_top, parent: top, rpy_deg: [180, 0, 0], tools: vacuum}
      - {name: lid, parent: top, rpy_deg: [180, 0, 0], tools: vacuum}
      - {name: g1, parent: nowhere, tools: vacuum}
      - {name: g2, parent: top, rpy_deg: [180, 0, 0], tools: [vacuum, suction]}
      - {name: g3, parent: top, rpy_deg: [180, 0, 0], tools: parallel_jaw}
      - {name: g4, parent: top, rpy_deg: [180, 0, 0], tools: vacuum, jaw_width: 0.1}
      - {name: g5, parent: lid, rpy_deg: [180, 0, 0]}
      - {name: g6, parent: lid, rpy_deg: [180, 0, 0], tools: vacuum, color: red}
      - {name: g7, parent: top, rpy_deg: [180, 0, 0], tools: [vacuum, vacuum]}
      - {name: g8, parent: top, rpy_deg: [180, 0, 0], tools: parallel_jaw, jaw_width: -0.1}
      - {name: g8, parent: top, rpy_deg: [180, 0, 0], tools: vacuum}
  - {name: b, size: [1, 1, 1], mass: 1, pose: {}, derived_grips: false}
  - {name: c, size: [1, 1, 1], mass: 1, pose: {}, derived_grips: maybe}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:9:16: error: frame 'grip_top' in workpiece 'crate' is reserved (built-in frames of a "
                           "workpiece: base, center, top, bottom, grip_top, grip_px, grip_nx, grip_py, grip_ny)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:10:16: error: duplicate frame 'lid' in workpiece 'crate' (first defined at "
                           "t.yaml:7:16)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:11:28: error: 'parent' of grip 'g1' of workpiece 'crate' is 'nowhere', which is not "
                           "a frame of workpiece 'crate'"));
  EXPECT_THAT(e, HasSubstr("t.yaml:12:71: error: 'tools' of grip 'g2' of workpiece 'crate' must be vacuum, "
                           "parallel_jaw or a list of them, got 'suction'"));
  EXPECT_THAT(e, HasSubstr("t.yaml:13:9: error: grip 'g3' of workpiece 'crate' takes parallel jaws but has no "
                           "'jaw_width' (the width they close over along the grip frame's y [m])"));
  EXPECT_THAT(e, HasSubstr("t.yaml:14:81: error: 'jaw_width' of grip 'g4' of workpiece 'crate' is for parallel jaws, "
                           "and its tools are vacuum only"));
  EXPECT_THAT(e, HasSubstr("t.yaml:15:9: error: grip 'g5' of workpiece 'crate' has no 'tools'"));
  EXPECT_THAT(e, HasSubstr("t.yaml:16:70: error: unknown key 'color' in grip 'g6' of workpiece 'crate' (expected one "
                           "of: name, parent, xyz, rpy, rpy_deg, tools, jaw_width)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:17:71: error: 'tools' of grip 'g7' of workpiece 'crate' names vacuum twice"));
  EXPECT_THAT(e, HasSubstr("t.yaml:18:87: error: 'jaw_width' of grip 'g8' of workpiece 'crate' must be"));
  EXPECT_THAT(e, HasSubstr("t.yaml:19:16: error: duplicate frame 'g8' in workpiece 'crate' (first defined at "
                           "t.yaml:18:16)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:20:66: error: workpiece 'b' has 'derived_grips: false' and no 'grips': nothing "
                           "could take it"));
  EXPECT_THAT(e, HasSubstr("t.yaml:21:66: error: 'derived_grips' of workpiece 'c' must be true or false, got 'maybe'"));
}

// --- exclusive keys ----------------------------------------------------------------------------

TEST(SceneParserErrors, WorkpieceNeedsExactlyOneOfPoseAndHeldBy) {
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass: 1\n    pose: {}\n    held_by: {gripper: g}\n")),
              HasSubstr("t.yaml:6:14: error: workpiece 'box1' has both 'pose' and 'held_by' (give one)"));
  EXPECT_THAT(errors_of(workpiece("    size: [1, 1, 1]\n    mass: 1\n")),
              HasSubstr("t.yaml:2:5: error: workpiece 'box1' has neither 'pose' nor 'held_by' (give one)"));
}

TEST(SceneParserErrors, MoveNeedsExactlyOneOfOntoAndTo) {
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a, onto: b, to: c}\n"),
              HasSubstr("t.yaml:2:35: error: move at task[0] has both 'onto' and 'to' (give one)"));
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a}\n"),
              HasSubstr("t.yaml:2:11: error: move at task[0] has neither 'onto' nor 'to' (give one)"));
}

TEST(SceneParserErrors, RpyAndRpyDegTogether) {
  EXPECT_THAT(errors_of("frames:\n  - {name: f, rpy: [0, 0, 1], rpy_deg: [0, 0, 90]}\n"),
              HasSubstr("t.yaml:2:40: error: frame 'f' has both 'rpy' and 'rpy_deg' (give one)"));
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a, onto: b, offset: {rpy: [0, 0, 1], rpy_deg: [0, 0, 1]}}\n"),
              HasSubstr("t.yaml:2:65: error: 'offset' of move at task[0] has both 'rpy' and 'rpy_deg' (give one)"));
}

TEST(SceneParserErrors, ViaOnlyWithCirc) {
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a, onto: b, via: c}\n"),
              HasSubstr("t.yaml:2:36: error: 'via' of move at task[0] needs 'motion: circ'"));
  EXPECT_THAT(errors_of("task:\n  - move: {frame: a, onto: b, motion: circ}\n"),
              HasSubstr("t.yaml:2:11: error: move at task[0] is a circ motion but has no 'via'"));
}

TEST(SceneParserErrors, ShapeNeedsExactlyOneKind) {
  const std::string e = errors_of(
      "fixtures:\n  - name: t\n    shapes:\n      - {xyz: [0, 0, 1]}\n"
      "      - {box: [1, 1, 1], sphere: {radius: 1}}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:4:9: error: shape at index 0 of fixture 't' has no shape (give exactly one of: box, "
                           "cylinder, sphere, mesh)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:5:9: error: shape at index 1 of fixture 't' has more than one shape"));
}

TEST(SceneParser, AFixtureOrObstacleShapeMayBeAMeshFileRelativeToTheScene) {
  const SceneDescription d = parse_scene(
      "fixtures:\n  - name: stand\n    shapes:\n      - {mesh: {file: parts/stand.stl}, xyz: [0, 0, 0.1]}\n"
      "obstacles:\n  - name: rock\n    shapes:\n      - mesh: {file: /abs/rock.obj, scale: [0.001, 0.002, 0.003]}\n"
      "      - {mesh: {file: rock.dae, scale: 0.5}}\n",
      "cells/t.yaml");
  ASSERT_EQ(d.fixtures.size(), 2u);
  const ShapeDescription& stand = d.fixtures[0].shapes.at(0);
  EXPECT_EQ(stand.type, ShapeDescription::Type::mesh);
  EXPECT_EQ(stand.mesh.file, "parts/stand.stl");
  EXPECT_EQ(stand.mesh.resolved, "cells/parts/stand.stl");
  EXPECT_EQ(stand.mesh.scale, Eigen::Vector3d::Ones());
  EXPECT_EQ(stand.mesh.where.line, 4);
  EXPECT_EQ(stand.mesh.where.column, 23);
  EXPECT_EQ(stand.pose.translation().z(), 0.1);
  const ShapeDescription& rock = d.fixtures[1].shapes.at(0);
  EXPECT_EQ(rock.mesh.resolved, "/abs/rock.obj");
  EXPECT_EQ(rock.mesh.scale, Eigen::Vector3d(0.001, 0.002, 0.003));
  EXPECT_EQ(d.fixtures[1].shapes.at(1).mesh.scale, Eigen::Vector3d::Constant(0.5));
}

TEST(SceneParserErrors, AGripperHasASizeOrAMeshNotBoth) {
  EXPECT_THAT(errors_of("grippers:\n  - {name: g, mount: world, size: [1, 1, 1], mesh: {file: g.stl}}\n"),
              HasSubstr("error: gripper 'g' has both 'size' and 'mesh' (give one)"));
  EXPECT_THAT(errors_of("grippers:\n  - {name: g, mount: world, mesh: {file: g.stl, scale: -2}}\n"),
              HasSubstr("t.yaml:2:56: error: 'scale' of 'mesh' of gripper 'g' must be in (0, 1000], got -2"));
  const SceneDescription d =
      parse_scene("grippers:\n  - {name: g, mount: world, mesh: {file: tools/g.stl, scale: 0.001}}\n", "c/t.yaml");
  EXPECT_EQ(d.grippers.at(0).mesh.resolved, "c/tools/g.stl");
  EXPECT_EQ(d.grippers.at(0).mesh.scale, Eigen::Vector3d::Constant(0.001));
  EXPECT_EQ(d.grippers.at(0).mesh.where.column, 42);
}

TEST(SceneParserErrors, AMeshShapesKeysAreCheckedWithTheirPositions) {
  const std::string head = "fixtures:\n  - name: t\n    shapes:\n";
  EXPECT_THAT(errors_of(head + "      - {mesh: {scale: 2}}\n"),
              HasSubstr("t.yaml:4:16: error: 'mesh' of shape at index 0 of fixture 't' has no 'file'"));
  EXPECT_THAT(errors_of(head + "      - {mesh: {file: ''}}\n"),
              HasSubstr("t.yaml:4:23: error: 'file' of 'mesh' of shape at index 0 of fixture 't' must not be empty"));
  EXPECT_THAT(errors_of(head + "      - {mesh: {file: s.stl, scale: 0}}\n"),
              HasSubstr("t.yaml:4:37: error: 'scale' of 'mesh' of shape at index 0 of fixture 't' must be in (0, 1000], got 0"));
  EXPECT_THAT(errors_of(head + "      - {mesh: {file: s.stl, scale: [1, 2]}}\n"),
              HasSubstr("t.yaml:4:37: error: 'scale' of 'mesh' of shape at index 0 of fixture 't' must be a list of 3 "
                        "numbers, got a list of 2"));
  EXPECT_THAT(errors_of(head + "      - {mesh: {file: s.stl, units: mm}}\n"),
              HasSubstr("t.yaml:4:30: error: unknown key 'units' in 'mesh' of shape at index 0 of fixture 't' "
                        "(expected one of: file, scale)"));
  EXPECT_THAT(errors_of(head + "      - {mesh: s.stl}\n"),
              HasSubstr("t.yaml:4:16: error: 'mesh' of shape at index 0 of fixture 't' must be a mapping, got 's.stl'"));
  EXPECT_THAT(errors_of(head + "      - {box: [1, 1, 1], mesh: {file: s.stl}}\n"),
              HasSubstr("t.yaml:4:9: error: shape at index 0 of fixture 't' has more than one shape"));
}

TEST(SceneParserErrors, GripAndReleaseNeedAnObjectOrAGripper) {
  EXPECT_THAT(errors_of("task:\n  - grip: {site: grip_top}\n"),
              HasSubstr("t.yaml:2:11: error: grip at task[0] has neither 'object' nor 'gripper' (give at least one)"));
  EXPECT_THAT(
      errors_of("task:\n  - release: {onto: table}\n"),
      HasSubstr("t.yaml:2:14: error: release at task[0] has neither 'object' nor 'gripper' (give at least one)"));
}

// --- task steps ----------------------------------------------------------------------------------

TEST(SceneParserErrors, StepWithZeroOrTwoKeys) {
  EXPECT_THAT(errors_of("task:\n  - {}\n"),
              HasSubstr("t.yaml:2:5: error: task step task[0] must be a mapping with exactly one key (one of: move, "
                        "grip, release, wait, sequence, parallel), got no key"));
  EXPECT_THAT(errors_of("task:\n  - wait: 1\n  - grip: a\n    release: a\n"),
              HasSubstr("t.yaml:3:5: error: task step task[1] must be a mapping with exactly one key (one of: move, "
                        "grip, release, wait, sequence, parallel), got 2 keys"));
  EXPECT_THAT(errors_of("task:\n  - grip\n"), HasSubstr("t.yaml:2:5: error: task step task[0] must be a mapping with "
                                                        "exactly one key (one of: move, grip, release, wait, sequence, "
                                                        "parallel), got 'grip'"));
}

TEST(SceneParserErrors, UnknownStepKindListsTheKinds) {
  EXPECT_THAT(errors_of("task:\n  - sequence:\n      - mvoe: {frame: a, onto: b}\n"),
              HasSubstr("t.yaml:3:9: error: unknown task step 'mvoe' at task[0].sequence[0] (expected one of: move, "
                        "grip, release, wait, sequence, parallel)"));
}

TEST(SceneParserErrors, EmptySequenceOrParallel) {
  EXPECT_THAT(errors_of("task:\n  - sequence: []\n"),
              HasSubstr("t.yaml:2:15: error: 'task[0].sequence' must not be empty"));
  EXPECT_THAT(errors_of("task:\n  - wait: 1\n  - parallel:\n"),
              HasSubstr("t.yaml:3:5: error: 'task[1].parallel' must be a list of steps, got nothing"));
  EXPECT_THAT(errors_of("task:\n  - parallel: {wait: 1}\n"),
              HasSubstr("t.yaml:2:15: error: 'task[0].parallel' must be a list of steps, got a mapping"));
}

TEST(SceneParserErrors, NestingDeeperThanTheLimitIsReportedNotRecursedInto) {
  std::string text = "task:\n";
  std::string indent = "  ";
  for (int level = 0; level < 70; ++level) {
    text += indent + "- sequence:\n";
    indent += "    ";
  }
  text += indent + "- wait: 1\n";
  const auto d = diagnostics_of(text);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_THAT(d[0].message, HasSubstr("are nested deeper than 64 levels"));
  EXPECT_EQ(d[0].where.line, 66);  // the value of the 64th sequence (on line 65)
  const std::string shallow = "task:\n  - sequence:\n      - sequence:\n          - wait: 1\n";
  EXPECT_NO_THROW(parse_scene(shallow, "t.yaml"));
}

TEST(SceneParserErrors, SelfReferentialAliasEndsAtTheDepthLimit) {
  // yaml-cpp resolves `*a` inside the node anchored `&a` to that node itself: a cycle.
  EXPECT_THAT(errors_of("task:\n  - sequence: &a [{sequence: *a}]\n"), HasSubstr("nested deeper than 64 levels"));
}

TEST(SceneParserErrors, AliasesThatMultiplyStepsAreBounded) {
  // Each level repeats the previous ten times: 10^6 steps from a few lines.
  std::string text = "task:\n  - &l0 {wait: 0}\n";
  for (int level = 1; level <= 6; ++level) {
    const std::string prev = cat("*l", std::to_string(level - 1));
    text += cat("  - &l", std::to_string(level), " {sequence: [", prev);
    for (int i = 1; i < 10; ++i) text += cat(", ", prev);
    text += "]}\n";
  }
  EXPECT_THAT(errors_of(text), HasSubstr("the task has more than 10000 steps"));
}

TEST(SceneParserErrors, DeepYamlNestingIsASceneError) {
  EXPECT_THAT(errors_of(std::string(10000, '[')), HasSubstr("error: YAML nested too deeply"));
  EXPECT_THAT(errors_of(cat("task: ", std::string(10000, '{'))), HasSubstr("error: YAML nested too deeply"));
}

// --- several errors at once ------------------------------------------------------------------

TEST(SceneParserErrors, ThreeDistinctErrorsAreReportedTogether) {
  const std::string text = R"(scene: three
workpieces:
  - name: box1
    size: [1, 1, 1]
    mass: -2
    pose: {}
robots:
  - name: r
    model: ur10e
    colour: blue
task:
  - move: {frame: box1, onto: r, speed: 2}
)";
  const auto d = diagnostics_of(text);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].to_string(), "t.yaml:5:11: error: 'mass' of workpiece 'box1' must be in (0, 100000] kg, got -2");
  EXPECT_EQ(d[1].to_string(),
            "t.yaml:10:5: error: unknown key 'colour' in robot 'r' (expected one of: name, model, urdf, base, joints, "
            "limits, payload, joint_names)");
  EXPECT_EQ(d[2].to_string(), "t.yaml:12:41: error: 'speed' of move at task[0] must be in [0.001, 1] (a fraction of the robot's limits, 0.1 % to 100 %), got 2");
  try {
    parse_scene(text, "t.yaml");
  } catch (const SceneError& e) {  // what() lists them one per line
    EXPECT_EQ(std::string(e.what()), cat(d[0].to_string(), "\n", d[1].to_string(), "\n", d[2].to_string()));
  }
}

TEST(SceneParserErrors, ManyErrorsStopAtTheLimit) {
  std::string text = "workpieces:\n  - name: w\n";
  for (int i = 0; i < 300; ++i) text += cat("    k", std::to_string(i), ": 1\n");
  const auto d = diagnostics_of(text);
  ASSERT_EQ(d.size(), 101u);
  EXPECT_EQ(d.back().to_string(), "t.yaml: error: too many errors (100), stopping");
  EXPECT_THAT(d.front().message, Not(HasSubstr("too many")));
}

}  // namespace
}  // namespace centric::scene

// A task kept in its own file, so that one task runs unchanged against several cells.
namespace centric::scene {
namespace {

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "centric_task_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

TEST(SceneTaskFile, LoadsTheTaskWithItsOwnFilePositions) {
  write_file("task.yaml", "# one task\ntask:\n  - wait: 0.5\n  - release: box1\n");
  const auto scene = write_file("cell.yaml", "scene: c\ntask_file: task.yaml\n");
  const SceneDescription d = load_scene(scene.string());
  EXPECT_EQ(d.task_file, "task.yaml");
  ASSERT_EQ(d.task.size(), 2u);
  EXPECT_EQ(d.task[1].where.file, (scene.parent_path() / "task.yaml").string());
  EXPECT_EQ(d.task[1].where.line, 4);
  EXPECT_EQ(d.task[1].where.column, 5);
}

TEST(SceneTaskFile, TaskAndTaskFileTogetherAreAnError) {
  EXPECT_THAT(errors_of("task_file: t2.yaml\ntask: []\n"), HasSubstr("t.yaml:"));
  EXPECT_THAT(errors_of("task_file: t2.yaml\ntask: []\n"), HasSubstr("task_file"));
}

TEST(SceneTaskFile, AMissingTaskFileIsReportedWhereItIsNamed) {
  const auto scene = write_file("cell2.yaml", "scene: c\ntask_file: nowhere.yaml\n");
  try {
    load_scene(scene.string());
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr(scene.string() + ":2:12: error: task_file 'nowhere.yaml': cannot read scene file"));
  }
}

TEST(SceneTaskFile, ATaskFileWithACellInItIsRefused) {
  write_file("not_a_task.yaml", "robots:\n  - {name: r, model: ur5e}\ntask: []\n");
  const auto scene = write_file("cell3.yaml", "scene: c\ntask_file: not_a_task.yaml\n");
  try {
    load_scene(scene.string());
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    // At the key in the task file, naming the scene that asked for it.
    EXPECT_THAT(e.what(), HasSubstr("not_a_task.yaml:2:3: error: 'robots' in a task file (task_file 'not_a_task.yaml' "
                                    "of "));
    EXPECT_THAT(e.what(), HasSubstr("cell3.yaml): a task file holds only 'task' or 'task_file' (and 'description')"));
  }
}

}  // namespace
}  // namespace centric::scene
