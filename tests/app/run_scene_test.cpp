// `centric run` end to end on the shipped stacking scene: it succeeds, box1 ends on box2, the
// summary names the robot of every step, the four outputs are written; a malformed scene fails
// before anything runs with file:line:col.
#include "centric/run_scene.hpp"
#include "centric/trace_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace centric::app {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kSource = CENTRIC_SOURCE_DIR;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("centric_run_test_" + name);
  fs::remove_all(dir);
  return dir;
}

Pose pose_of(const nlohmann::json& p) {
  const auto& x = p.at("xyz");
  const auto& q = p.at("quat_wxyz");
  return Pose::unchecked(Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()),
                         Eigen::Vector3d(x[0].get<double>(), x[1].get<double>(), x[2].get<double>()));
}

// The text of a shipped scene, scenes/<name>.
std::string shipped_scene_text(const std::string& name) {
  std::ifstream in(kSource + "/scenes/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A copy of a shipped scene elsewhere: its task file named where it is in the source tree.
std::string with_task_file_from_the_source_tree(std::string yaml) {
  const std::string key = "task_file: tasks/";
  const auto at = yaml.find(key);
  if (at != std::string::npos) yaml.replace(at, key.size(), "task_file: " + kSource + "/scenes/tasks/");
  return yaml;
}

TEST(CentricRun, StackingSceneSucceedsAndWritesItsOutputs) {
  const fs::path out = fresh_dir("stacking");
  RunOptions options;
  options.scene = kSource + "/scenes/stacking.yaml";
  options.out = out.string();
  std::ostringstream progress, errors;
  ASSERT_EQ(run_scene(options, progress, errors), exit_ok) << errors.str();
  EXPECT_EQ(errors.str(), "");
  EXPECT_THAT(progress.str(), HasSubstr("[1/3] move box1/bottom onto box2/top (lin)"));
  EXPECT_THAT(progress.str(), HasSubstr("by ur10e, delegated box1/bottom -> box1 -> gripper -> ur10e"));

  for (const char* f : {"summary.json", "trace.csv", "joints.svg", "replay.html"}) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    EXPECT_GT(fs::file_size(out / f), 100u) << f;
  }
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("scene"), "stacking");
  EXPECT_EQ(s.at("status"), "succeeded");
  EXPECT_FALSE(s.contains("error"));
  ASSERT_EQ(s.at("commands").size(), 3u);
  double previous_end = 0;
  for (const auto& c : s.at("commands")) {
    EXPECT_EQ(c.at("status"), "succeeded") << c.dump();
    EXPECT_EQ(c.at("robots"), nlohmann::json::array({"ur10e"})) << c.dump();
    EXPECT_GE(c.at("start_s").get<double>(), previous_end - 1e-12);
    EXPECT_GT(c.at("end_s").get<double>(), c.at("start_s").get<double>());
    previous_end = c.at("end_s").get<double>();
  }
  EXPECT_EQ(s.at("robots_used"), nlohmann::json::array({"ur10e"}));
  EXPECT_NEAR(s.at("sim_duration_s").get<double>(), previous_end, 2e-3);
  EXPECT_EQ(s.at("limit_violations"), 0);
  // box1's bottom on box2's top: box centres 0.1 + 0.15 apart along box2's z, same yaw.
  const Pose box1 = pose_of(s.at("final_poses").at("box1"));
  const Pose box2 = pose_of(s.at("final_poses").at("box2"));
  const Pose bottom_on_top = (box2 * Pose::from_translation(0, 0, 0.15)).inverse() * (box1 * Pose::from_translation(0, 0, -0.1));
  EXPECT_LE(bottom_on_top.translation().norm(), 1e-6);
  EXPECT_LE(angular_distance(bottom_on_top, Pose::identity()), 1e-6);

  // trace.csv: a row every 5 ms of control time by default (plus the start), box1 where it ended.
  const TraceTable trace = read_trace_csv((out / "trace.csv").string());
  EXPECT_NEAR(static_cast<double>(trace.rows()), previous_end / kTraceSpacing + 1, 2.0);
  EXPECT_NEAR(trace.column("box1.x").back(), box1.translation().x(), 1e-9);
  EXPECT_NEAR(trace.column("box1.z").back(), box1.translation().z(), 1e-9);
  EXPECT_EQ(trace.column("ur10e.elbow").size(), trace.rows());
}

TEST(CentricRun, StackingUnderPhysicsSucceedsAndReportsWhatPhysicsFound) {
  const fs::path out = fresh_dir("stacking_physics");
  RunOptions options;
  options.scene = kSource + "/scenes/stacking.yaml";
  options.out = out.string();
  options.physics = true;
  std::ostringstream progress, errors;
  ASSERT_EQ(run_scene(options, progress, errors), exit_ok) << errors.str();
  EXPECT_THAT(progress.str(), HasSubstr("physics.xml}"));
  ASSERT_TRUE(fs::exists(out / "physics.xml"));
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("status"), "succeeded");
  const nlohmann::json& p = s.at("physics");
  EXPECT_GT(p.at("max_tracking_error_rad").get<double>(), 0.0);
  EXPECT_LT(p.at("max_tracking_error_rad").get<double>(), 0.01);
  EXPECT_LE(p.at("final_pose_error_m").at("box1").get<double>(), 5e-3);
  EXPECT_LE(p.at("final_angle_error_deg").at("box1").get<double>(), 2.0);
  EXPECT_LE(p.at("final_pose_error_m").at("box2").get<double>(), 5e-3);
  EXPECT_EQ(p.at("failures").size(), 0u);
  // The task's 6.3 s and one second of settling afterwards.
  EXPECT_NEAR(p.at("simulated_s").get<double>(), s.at("sim_duration_s").get<double>(), 0.01);
  EXPECT_GT(p.at("realtime_factor").get<double>(), 1.0);
  // The world model took box1's pose from physics: within the tolerance of the kinematic claim.
  const Pose box1 = pose_of(s.at("final_poses").at("box1"));
  const Pose box2 = pose_of(s.at("final_poses").at("box2"));
  const Pose bottom_on_top = (box2 * Pose::from_translation(0, 0, 0.15)).inverse() * (box1 * Pose::from_translation(0, 0, -0.1));
  EXPECT_LE(bottom_on_top.translation().norm(), 5e-3);
  EXPECT_GT(bottom_on_top.translation().norm(), 0.0);
}

// The trace shows the pieces where physics has them: box1 let go 10 cm above box2 falls while
// the world model still has it where it was let go, until the release is judged.
TEST(CentricRun, UnderPhysicsTheTraceShowsAPieceFallingWhereTheWorldModelHasItHanging) {
  const fs::path dir = fresh_dir("physics_drop");
  fs::create_directories(dir);
  std::string yaml = shipped_scene_text("stacking.yaml");
  const std::string task_line = "task_file: tasks/stacking.yaml";
  yaml.replace(yaml.find(task_line), task_line.size(),
               "task:\n  - move: {frame: box1/bottom, onto: box2/top, offset: {xyz: [0, 0, 0.1]}}\n"
               "  - release: {object: box1}\n");  // dropped where it is: onto box2 it would be refused
  std::ofstream(dir / "drop.yaml") << yaml;
  RunOptions options;
  options.scene = (dir / "drop.yaml").string();
  options.out = (dir / "out").string();
  options.physics = true;
  std::ostringstream progress, errors;
  ASSERT_EQ(run_scene(options, progress, errors), exit_task_failed);
  EXPECT_THAT(errors.str(), HasSubstr("box1 did not stay where it was placed"));
  std::ifstream summary_in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(summary_in);
  const double judged = s.at("commands").at(1).at("end_s").get<double>();  // the release, after settling
  const double landed = pose_of(s.at("final_poses").at("box1")).translation().z();

  const TraceTable trace = read_trace_csv((dir / "out" / "trace.csv").string());
  const std::vector<double>& t = trace.column("t");
  const std::vector<double>& z = trace.column("box1.z");
  double z_before = 0, z_just_before_judged = 0;
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    if (t[i] <= s.at("commands").at(0).at("end_s").get<double>()) z_before = z[i];
    if (t[i] <= judged - 0.05) z_just_before_judged = z[i];
  }
  // Let go 0.1 m above where it lands; 50 ms before the release is judged it has landed.
  EXPECT_NEAR(z_before - landed, 0.1, 0.01);
  EXPECT_NEAR(z_just_before_judged, landed, 5e-3);
}

TEST(CentricRun, MalformedSceneFailsBeforeAnythingRunsWithItsPosition) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  const fs::path scene = dir / "bad.yaml";
  std::ofstream(scene) << "robots:\n  - name: r1\n    model: ur5e\n    colour: red\n";
  RunOptions options;
  options.scene = scene.string();
  options.out = (dir / "out").string();
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_bad_scene);
  EXPECT_THAT(errors.str(), HasSubstr(scene.string() + ":4:5: error: unknown key 'colour'"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CentricRun, FailingTaskExitsNonZeroAndSaysWhichStepAndWhy) {
  const fs::path dir = fresh_dir("unreachable");
  fs::create_directories(dir);
  const fs::path scene = dir / "far.yaml";
  std::string yaml = with_task_file_from_the_source_tree(shipped_scene_text("stacking.yaml"));
  // box2 out of reach: 5 m away.
  yaml.replace(yaml.find("[0.7, -0.35, 0.15]"), 18, "[5.0, -0.35, 0.15]");
  std::ofstream(scene) << yaml;
  RunOptions options;
  options.scene = scene.string();
  options.out = (dir / "out").string();
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_task_failed);
  EXPECT_THAT(errors.str(), HasSubstr("scenes/tasks/stacking.yaml:6:"));  // the step, in the task file
  EXPECT_THAT(errors.str(), HasSubstr("step 'move box1/bottom onto box2/top (lin)' failed"));
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("status"), "failed");
  EXPECT_THAT(s.at("error").get<std::string>(), HasSubstr("ur10e"));
  EXPECT_EQ(s.at("commands")[0].at("status"), "failed");
  EXPECT_EQ(s.at("commands")[1].at("status"), "cancelled");
  // Nothing moved: box1 is still in the gripper where it started.
  EXPECT_EQ(s.at("sim_duration_s").get<double>(), 0.0);
}

TEST(CentricRun, SummaryNamesTheRobotsOfEveryCommandAndHowTheyWereChosen) {
  const fs::path out = fresh_dir("two_robots");
  RunOptions options;
  options.scene = kSource + "/scenes/variations/two-robots.yaml";
  options.out = out.string();
  options.quiet = true;
  std::ostringstream progress, errors;
  ASSERT_EQ(run_scene(options, progress, errors), exit_ok) << errors.str();
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const auto& commands = s.at("commands");
  ASSERT_EQ(commands.size(), 3u);  // the parallel block and its two moves
  EXPECT_EQ(commands[0].at("robots"), nlohmann::json::array({"left", "right"}));
  EXPECT_EQ(commands[1].at("robots"), nlohmann::json::array({"left"}));
  EXPECT_EQ(commands[2].at("robots"), nlohmann::json::array({"right"}));
  // Both moves ran at once.
  EXPECT_EQ(commands[1].at("start_s"), commands[2].at("start_s"));
  ASSERT_TRUE(commands[1].contains("selection")) << commands[1].dump();
  EXPECT_THAT(commands[1].at("selection")[0].get<std::string>(), HasSubstr("box1: selected left+left_cup at "));
  EXPECT_EQ(s.at("robots_used"), nlohmann::json::array({"left", "right"}));
}

TEST(CentricRun, TheCollisionCheckFindsAPlateInTheWayAndPassesTheShippedScene) {
  // The shipped scene is clear: the boxes touch at the end, nothing penetrates.
  {
    const fs::path out = fresh_dir("collisions_stacking");
    RunOptions options;
    options.scene = kSource + "/scenes/stacking.yaml";
    options.out = out.string();
    options.quiet = true;
    options.collisions_every = 5;
    std::ostringstream progress, errors;
    ASSERT_EQ(run_scene(options, progress, errors), exit_ok) << errors.str();
    std::ifstream in(out / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    EXPECT_EQ(s.at("collision_check").at("collisions").size(), 0u) << s.at("collision_check").dump();
    EXPECT_EQ(s.at("collision_check").at("every_cycles"), 5);
    // Placing and gripping are contacts, not clearance: the wrist keeps a cup's length above box1.
    EXPECT_NEAR(s.at("min_clearance_m").get<double>(), 0.12, 2e-3);
  }
  // The same cell with a plate 10 cm above box2: box1 goes through it on its way down (the
  // trajectories unchecked, so that the independent check is what finds it).
  const fs::path out = fresh_dir("collisions_plate");
  fs::create_directories(out);
  std::stringstream text;
  text << with_task_file_from_the_source_tree(shipped_scene_text("stacking.yaml")) << "\ncollisions: {policy: off}\n"
       << "\nobstacles:\n  - name: plate\n    pose: {xyz: [0.7, -0.35, 0.4], rpy: [0, 0, 0.4]}\n"
          "    shapes:\n      - box: [0.5, 0.5, 0.02]\n";
  const fs::path scene = out / "plate.yaml";
  std::ofstream(scene) << text.str();
  RunOptions options;
  options.scene = scene.string();
  options.out = (out / "run").string();
  options.quiet = true;
  options.collisions_every = 1;
  std::ostringstream progress, errors;
  ASSERT_EQ(run_scene(options, progress, errors), exit_task_failed);
  EXPECT_THAT(errors.str(), HasSubstr("collision: "));
  EXPECT_THAT(errors.str(), HasSubstr("plate"));
  std::ifstream in(out / "run" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("status"), "failed");
  bool box_in_plate = false;
  for (const auto& c : s.at("collision_check").at("collisions")) {
    const bool pair = (c.at("a") == "box1" && c.at("b") == "plate") || (c.at("a") == "plate" && c.at("b") == "box1");
    if (!pair) continue;
    box_in_plate = true;
    EXPECT_GT(c.at("deepest_m").get<double>(), 1e-3);
    EXPECT_GT(c.at("last_s").get<double>(), c.at("first_s").get<double>());
  }
  EXPECT_TRUE(box_in_plate) << s.at("collision_check").dump();
  EXPECT_LT(s.at("min_clearance_m").get<double>(), 0.0);
}

// scenes/obstacle.yaml's wall with the trajectories unchecked, under --physics: the check counts
// up to 1 mm as physics' own contact, and a real interpenetration is still found, deeper than
// that: the arm's upper link runs through the wall, which physics does not see at all (robots
// have no contacts there), and later box1 is carried into it.
TEST(CentricRun, UnderPhysicsABoxDrivenIntoAWallIsStillACollision) {
  const fs::path out = fresh_dir("collisions_wall_physics");
  fs::create_directories(out);
  const fs::path scene = out / "wall.yaml";
  std::string text = with_task_file_from_the_source_tree(shipped_scene_text("obstacle.yaml"));
  const std::string guarded = "collisions:\n  policy: plan";
  ASSERT_NE(text.find(guarded), std::string::npos);
  text.replace(text.find(guarded), guarded.size(), "collisions:\n  policy: off");
  std::ofstream(scene) << text;
  RunOptions options;
  options.scene = scene.string();
  options.out = (out / "run").string();
  options.quiet = true;
  options.physics = true;
  options.collisions_every = 1;
  std::ostringstream progress, errors;
  ASSERT_EQ(run_scene(options, progress, errors), exit_task_failed);
  std::ifstream in(out / "run" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("collision_check").at("contact_tolerance_m").get<double>(), 1e-3);
  bool link_in_wall = false, box_in_wall = false;
  for (const auto& c : s.at("collision_check").at("collisions")) {
    EXPECT_GT(c.at("deepest_m").get<double>(), 1e-3) << c.dump();
    const std::string a = c.at("a"), b = c.at("b");
    if (a != "wall" && b != "wall") continue;
    const std::string other = a == "wall" ? b : a;
    link_in_wall = link_in_wall || other.starts_with("ur10e/link");
    box_in_wall = box_in_wall || other == "box1";
  }
  EXPECT_TRUE(link_in_wall) << s.at("collision_check").dump();
  EXPECT_TRUE(box_in_wall) << s.at("collision_check").dump() << errors.str();
}

// A heavy box set on a small light one under physics: MuJoCo's soft contact lets it sink about
// 0.1 mm into the small one while the arm still holds it; that is contact, not a collision,
// and the pick succeeds with the collision check on every cycle.
// bench/picks cell 5 (seed 24): an 8 kg box picked 1 m out from a UR10e on a pedestal. At the
// planned speed the transfer needs more than the drives give (it saturated: "r1 joint 'elbow'
// saturates"); planned against the drives' dynamics with the box (RobotControl::drives) it is
// slowed until every drive keeps its 10 % margin, and finishes.
TEST(CentricRun, AHeavyBoxFarOutIsCarriedSlowerWithinTheDrivesUnderPhysics) {
  const fs::path dir = fresh_dir("heavy_far_out");
  fs::create_directories(dir);
  std::ofstream(dir / "heavy.yaml") << R"(
scene: picks-5
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    base: {xyz: [0.0000, 0.0000, 0.3584], rpy: [0, 0, 0.000000]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
fixtures:
  - name: pedestal1
    pose: {xyz: [0.0000, 0.0000, 0.1792], rpy: [0, 0, 0.000000]}
    shapes: [{box: [0.3, 0.3, 0.3584]}]
workpieces:
  - {name: box1, size: [0.2929, 0.3312, 0.1465], mass: 8.044, pose: {xyz: [-0.2712, -0.9938, 0.0732], rpy: [0, 0, 0.854916]}}
  - {name: box2, size: [0.3762, 0.3256, 0.2956], mass: 9.268, pose: {xyz: [0.0865, 0.8978, 0.1478], rpy: [0, 0, 0.502340]}}
task:
  - move: {frame: box1/bottom, onto: box2/top}
)";
  const auto run = [&](bool physics, const std::string& out) {
    RunOptions options;
    options.scene = (dir / "heavy.yaml").string();
    options.out = (dir / out).string();
    options.quiet = true;
    options.physics = physics;
    std::ostringstream progress, errors;
    EXPECT_EQ(run_scene(options, progress, errors), exit_ok) << errors.str();
    std::ifstream in(dir / out / "summary.json");
    return nlohmann::json::parse(in);
  };
  const nlohmann::json kinematic = run(false, "kinematic");
  const nlohmann::json s = run(true, "physics");
  ASSERT_EQ(s.at("status"), "succeeded") << s.dump();
  EXPECT_EQ(s.at("physics").at("failures").size(), 0u);
  const double ratio = s.at("physics").at("max_torque_ratio").get<double>();
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 0.85);  // slowed to the margin, not far below it
  // The kinematic control models no drives: there it runs at the planned speed.
  EXPECT_GT(s.at("sim_duration_s").get<double>(), kinematic.at("sim_duration_s").get<double>() + 0.5);
}

// Runs `scene` under physics with the collision check every cycle, expecting it to succeed
// (exit_ok); its summary.json.
nlohmann::json run_under_physics_checked(const fs::path& scene, const fs::path& out) {
  RunOptions options;
  options.scene = scene.string();
  options.out = out.string();
  options.quiet = true;
  options.physics = true;
  options.collisions_every = 1;
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_ok) << errors.str();
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

// bench/picks cell 63 (seed 2027): two tall boxes carried in turn by one UR10e under physics.
// The planner had no floor where physics has one: a transfer swung box1's bottom 1 mm into it,
// the box caught there, and the drives saturated tearing it free (failed after motion). The
// collision world stands on the same floor, and the run finishes with nothing saturated.
TEST(CentricRun, UnderPhysicsNoTransferCarriesABoxIntoTheFloor) {
  const fs::path dir = fresh_dir("into_the_floor");
  fs::create_directories(dir);
  std::ofstream(dir / "cell63.yaml") << R"(
scene: picks-63
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
workpieces:
  - {name: box1, size: [0.2520, 0.1668, 0.3664], mass: 8.248, pose: {xyz: [0.6562, 0.3818, 0.1832], rpy: [0, 0, 3.069711]}}
  - {name: box2, size: [0.1296, 0.3958, 0.1845], mass: 1.263, pose: {xyz: [-0.8951, 0.2942, 0.0923], rpy: [0, 0, 2.785565]}}
  - {name: box3, size: [0.1487, 0.2629, 0.3778], mass: 6.187, pose: {xyz: [0.6039, 0.7696, 0.1889], rpy: [0, 0, -2.042307]}}
  - {name: box4, size: [0.2974, 0.2788, 0.3703], mass: 3.748, pose: {xyz: [0.3953, -0.5598, 0.1851], rpy: [0, 0, 1.482245]}}
task:
  - parallel:
      - move: {frame: box1/bottom, onto: box2/top}
      - move: {frame: box3/bottom, onto: box4/top}
)";
  const nlohmann::json s = run_under_physics_checked(dir / "cell63.yaml", dir / "out");
  ASSERT_EQ(s.at("status"), "succeeded") << s.dump();
  EXPECT_EQ(s.at("physics").at("failures").size(), 0u) << s.at("physics").dump();
  EXPECT_LT(s.at("physics").at("max_torque_ratio").get<double>(), 1.0);
  EXPECT_EQ(s.at("collision_check").at("collisions").size(), 0u);
}

TEST(CentricRun, AHeavyBoxSetOnASmallOneUnderPhysicsIsContactNotCollision) {
  const fs::path dir = fresh_dir("heavy_on_small");
  fs::create_directories(dir);
  std::ofstream(dir / "heavy.yaml") << R"(
scene: heavy-on-small
collisions: {policy: plan}
robots:
  - name: r1
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: r1_cup, kind: vacuum, mount: r1, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}
workpieces:
  - {name: big, size: [0.36, 0.32, 0.3], mass: 9.5, pose: {xyz: [0.75, -0.3, 0.15]}}
  - {name: small, size: [0.14, 0.14, 0.14], mass: 0.6, pose: {xyz: [0.7, 0.35, 0.07], rpy: [0, 0, 0.4]}}
task:
  - move: {frame: big/bottom, onto: small/top}
)";
  const nlohmann::json s = run_under_physics_checked(dir / "heavy.yaml", dir / "out");
  const nlohmann::json& check = s.at("collision_check");
  EXPECT_EQ(check.at("collisions").size(), 0u) << check.dump();
  EXPECT_EQ(check.at("contact_tolerance_m").get<double>(), 1e-3);
  EXPECT_EQ(s.at("physics").at("failures").size(), 0u);
  EXPECT_LE(s.at("physics").at("final_pose_error_m").at("big").get<double>(), 5e-3);
  EXPECT_LE(s.at("physics").at("final_pose_error_m").at("small").get<double>(), 5e-3);
  // Sitting on the small box's top, within physics' sink.
  const Pose big = pose_of(s.at("final_poses").at("big"));
  const Pose small = pose_of(s.at("final_poses").at("small"));
  const double bottom = big.translation().z() - 0.15, top = small.translation().z() + 0.07;
  EXPECT_NEAR(bottom, top, 1e-3);
}

TEST(CentricRun, TheTimelineIsShownAndRecordedAndItsObstacleOnlyWhileItIsThere) {
  const fs::path out = fresh_dir("runtime_obstacle");
  RunOptions options;
  options.scene = kSource + "/scenes/runtime_obstacle.yaml";
  options.out = out.string();
  options.collisions_every = 1;
  options.trace_every = 1;
  std::ostringstream progress, errors;
  ASSERT_EQ(run_scene(options, progress, errors), exit_ok) << errors.str();
  EXPECT_THAT(progress.str(), HasSubstr("timeline at 0.300 s: wall added; 1 running motion(s) stopped, planning again"));
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary.at("timeline").size(), 1u);
  EXPECT_NEAR(summary["timeline"][0]["t_s"].get<double>(), 0.3, 1e-9);
  EXPECT_EQ(summary["timeline"][0]["event"], "wall added");
  EXPECT_EQ(summary["timeline"][0]["stopped_motions"], 1);
  EXPECT_EQ(summary["collision_guard"]["stopped_when_blocked"], 1);
  EXPECT_GE(summary["min_clearance_m"].get<double>(), 0.01);
  // trace.csv (a row per cycle): the wall's columns, present from 0.3 s on, at its place.
  const TraceTable trace = read_trace_csv((out / "trace.csv").string());
  const std::vector<double>& t = trace.column("t");
  const std::vector<double>& present = trace.column("wall.present");
  const std::vector<double>& x = trace.column("wall.x");
  int before = 0, after = 0, wrong = 0;
  const auto rows = static_cast<int>(trace.rows());
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    EXPECT_NEAR(x[i], 0.40, 1e-12);
    if (t[i] < 0.2995) before += present[i] == 0;
    if (t[i] > 0.3005) after += present[i] == 1;
    wrong += (t[i] < 0.2995 && present[i] != 0) || (t[i] > 0.3005 && present[i] != 1);
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(before, 250);
  EXPECT_GT(after, 4000);
  EXPECT_GT(rows, before + after);
}

}  // namespace
}  // namespace centric::app
