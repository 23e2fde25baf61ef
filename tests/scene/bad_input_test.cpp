// Files a user gets wrong: a task file that names the scene itself or closes a longer cycle,
// task files nested beyond the limit, devices and oversized files named as scene, task, URDF
// or mesh files. Each is refused at the key that names it, fast: nothing recurses, hangs or
// reads for ever (a watchdog ends the program should a read hang).
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_limits.hpp"
#include "centric/scene/scene_parser.hpp"

#include "support/mesh_files.hpp"
#include "support/scene_errors.hpp"
#include "support/test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>

namespace centric::scene {
namespace {

using test_support::cat;
using ::testing::HasSubstr;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A fresh folder per test, so that files of one test cannot satisfy another.
fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / "centric_bad_input_test" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// The message of load_scene(path)'s SceneError, within a second; a hang ends the program after
// 10 s (a blocked read cannot be interrupted), a crash ends it anyway.
std::string load_error(const fs::path& path) {
  const auto start = Clock::now();
  auto result = std::async(std::launch::async, [&]() -> std::string {
    try {
      load_scene(path.string());
    } catch (const SceneError& e) {
      return e.what();
    }
    return "loaded without error";
  });
  if (result.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    std::fprintf(stderr, "load_scene(%s) still runs after 10 s\n", path.c_str());
    std::_Exit(EXIT_FAILURE);
  }
  const std::string message = result.get();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 1.0) << path;
  return message;
}

TEST(SceneIncludes, ATaskFileNamingTheSceneItselfIsACycle) {
  const fs::path scene = write(test_dir(), "a.yaml", "scene: a\ntask_file: a.yaml\n");
  EXPECT_EQ(load_error(scene), cat(scene.string(), ":2:12: error: task_file 'a.yaml' makes a cycle: a.yaml -> a.yaml"));
}

TEST(SceneIncludes, ACycleOfThreeFilesIsNamedWhereItCloses) {
  const fs::path dir = test_dir();
  const fs::path scene = write(dir, "a.yaml", "scene: a\ntask_file: b.yaml\n");
  write(dir, "b.yaml", "task_file: sub/c.yaml\n");
  fs::create_directories(dir / "sub");
  write(dir, "sub/c.yaml", "# back up\ntask_file: ../a.yaml\n");
  EXPECT_EQ(load_error(scene), cat((dir / "sub/c.yaml").string(),
                                   ":2:12: error: task_file '../a.yaml' makes a cycle: a.yaml -> b.yaml -> sub/c.yaml "
                                   "-> a.yaml"));
}

// scene -> t1.yaml -> ... -> t<depth>.yaml, the last holding the task.
fs::path task_file_chain(const fs::path& dir, int depth) {
  for (int i = 1; i < depth; ++i)
    write(dir, cat("t", std::to_string(i), ".yaml"), cat("task_file: t", std::to_string(i + 1), ".yaml\n"));
  write(dir, cat("t", std::to_string(depth), ".yaml"), "task:\n  - wait: 0.5\n");
  return write(dir, "scene.yaml", "scene: s\ntask_file: t1.yaml\n");
}

// A task file's cell keys and settings would be dropped without a word: each is refused at its
// place in the task file, also when empty.
TEST(SceneIncludes, ATaskFileHoldsOnlyATask) {
  const fs::path dir = test_dir();
  write(dir, "t.yaml", "scene: other\ncontrol: {cycle: 0.01}\nrobots: []\ntask:\n  - wait: 1\n");
  const fs::path scene = write(dir, "s.yaml", "scene: s\ntask_file: t.yaml\n");
  const std::string e = load_error(scene);
  const std::string t = (dir / "t.yaml").string();
  EXPECT_THAT(e, HasSubstr(cat(t, ":1:8: error: 'scene' in a task file (task_file 't.yaml' of ", scene.string(),
                               "): a task file holds only 'task' or 'task_file' (and 'description'); 'scene' belongs "
                               "in the scene")));
  EXPECT_THAT(e, HasSubstr(cat(t, ":2:10: error: 'control' in a task file")));
  EXPECT_THAT(e, HasSubstr(cat(t, ":3:9: error: 'robots' in a task file")));
  // What a task file may hold loads.
  write(dir, "u.yaml", "description: a wait\ntask:\n  - wait: 1\n");
  EXPECT_EQ(load_scene(write(dir, "v.yaml", "scene: v\ntask_file: u.yaml\n").string()).task.size(), 1u);
}

// A timeline obstacle whose name the world cannot hold (a quote) ended the program when the
// cell was built (found by fuzzing): refused at the event, as a scene obstacle's would be.
TEST(SceneTimeline, AnObstacleNameTheWorldRefusesIsAnErrorAtItsEvent) {
  const fs::path scene = write(test_dir(), "quote.yaml",
                               "scene: q\nrobots:\n  - {name: r, model: ur5e}\ntask:\n  - wait: 1\ntimeline:\n"
                               "  - at: 0.3\n    add_obstacle: {name: \"wa'll\", shapes: [{box: [0.1, 0.1, 0.1]}], "
                               "pose: {xyz: [2, 0, 0.05]}}\n");
  try {
    SceneCell cell(load_scene(scene.string()));
    ADD_FAILURE() << "built";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr(cat(scene.string(), ":7:5: error: timeline obstacle 'wa'll': ")));
    EXPECT_THAT(e.what(), HasSubstr("quote"));
  }
}

TEST(SceneIncludes, TaskFilesNestUpToTheLimit) {
  const SceneDescription d = load_scene(task_file_chain(test_dir(), kMaxTaskFileDepth).string());
  ASSERT_EQ(d.task.size(), 1u);
  EXPECT_EQ(std::get<WaitStep>(d.task[0].step).seconds, 0.5);
}

TEST(SceneIncludes, TaskFilesNestedAHundredDeepAreRefusedAtTheLimit) {
  const fs::path dir = test_dir();
  const std::string e = load_error(task_file_chain(dir, 100));
  EXPECT_THAT(e, HasSubstr(cat((dir / "t8.yaml").string(), ":1:12: error: task_file 't9.yaml' nests too deeply: task "
                                                            "files nest at most 8 below the scene (scene.yaml -> t1.yaml -> ")));
  EXPECT_THAT(e, HasSubstr("-> t8.yaml -> t9.yaml)"));
}

TEST(SceneFiles, ADeviceAsTheSceneOrItsTaskFileIsRefusedUnread) {
  EXPECT_EQ(load_error("/dev/zero"),
            "/dev/zero: error: cannot read scene file: a character device, not a regular file (only regular files "
            "are read)");
  const fs::path scene = write(test_dir(), "a.yaml", "scene: a\ntask_file: /dev/zero\n");
  EXPECT_EQ(load_error(scene), cat(scene.string(), ":2:12: error: task_file '/dev/zero': cannot read scene file: a "
                                                   "character device, not a regular file (only regular files are read)"));
}

TEST(SceneFiles, ADeviceOrAFolderAsAUrdfOrAMeshIsRefusedAtItsKey) {
  const fs::path dir = test_dir();
  const fs::path scene = write(dir, "a.yaml", R"(robots:
  - {name: r, urdf: /dev/zero}
  - name: r2
    urdf: {file: /dev/null}
workpieces:
  - {name: w, mesh: {file: /dev/zero}, mass: 1, pose: {}}
fixtures:
  - {name: f, pose: {}, shapes: [{mesh: {file: .}}]}
)");
  const std::string e = load_error(scene);
  const std::string at = scene.string();
  EXPECT_THAT(e, HasSubstr(cat(at, ":2:21: error: 'urdf' of robot 'r': '/dev/zero' is a character device, not a "
                                   "regular file (only regular files are read)")));
  EXPECT_THAT(e, HasSubstr(cat(at, ":4:11: error: 'urdf' of robot 'r2': '/dev/null' is a character device")));
  EXPECT_THAT(e, HasSubstr(cat(at, ":6:28: error: 'file' of 'mesh' of workpiece 'w': '/dev/zero' is a character device")));
  EXPECT_THAT(e, HasSubstr(cat(at, ":8:48: error: 'file' of 'mesh' of fixture 'f': '.' is a folder, not a regular file")));
}

TEST(SceneFiles, FilesOverTheSizeLimitAreRefusedUnread) {
  const fs::path dir = test_dir();
  write(dir, "big_task.yaml", "task: []\n");
  fs::resize_file(dir / "big_task.yaml", kMaxSceneFileBytes + 1);  // sparse: nothing written
  write(dir, "big.urdf", "<robot/>");
  fs::resize_file(dir / "big.urdf", kMaxUrdfFileBytes + 1);
  const fs::path task_scene = write(dir, "a.yaml", "scene: a\ntask_file: big_task.yaml\n");
  EXPECT_EQ(load_error(task_scene), cat(task_scene.string(), ":2:12: error: task_file 'big_task.yaml': cannot read "
                                                             "scene file: larger than the limit of 16777216 bytes (16 "
                                                             "MiB): 16777217 bytes"));
  const fs::path urdf_scene = write(dir, "b.yaml", "robots:\n  - {name: r, urdf: big.urdf}\n");
  EXPECT_EQ(load_error(urdf_scene), cat(urdf_scene.string(), ":2:21: error: 'urdf' of robot 'r': 'big.urdf' is larger "
                                                             "than the limit of 16777216 bytes (16 MiB): 16777217 bytes"));
}

TEST(SceneFiles, ASymbolicLinkLoopAsAUrdfOrAMeshIsNamedAsOne) {
  const fs::path dir = test_dir();
  for (const char* ext : {".urdf", ".stl"}) {
    fs::create_symlink(cat("b", ext), dir / cat("a", ext));
    fs::create_symlink(cat("a", ext), dir / cat("b", ext));
  }
  const fs::path scene = write(dir, "s.yaml", R"(robots:
  - {name: r, urdf: a.urdf}
fixtures:
  - {name: f, pose: {}, shapes: [{mesh: {file: a.stl}}]}
)");
  const std::string e = load_error(scene);
  const std::string at = scene.string();
  EXPECT_THAT(e, HasSubstr(cat(at, ":2:21: error: 'urdf' of robot 'r': 'a.urdf' is a loop of symbolic links (Too many "
                                   "levels of symbolic links)")));
  EXPECT_THAT(e, HasSubstr(cat(at, ":4:48: error: 'file' of 'mesh' of fixture 'f': 'a.stl' is a loop of symbolic links "
                                   "(Too many levels of symbolic links)")));
}

// An OBJ's `mtllib` naming a FIFO: the mesh reader opens only regular files, so the cell is
// built from the geometry (a FIFO opened for reading would block for ever; the watchdog ends
// the program after 10 s).
TEST(SceneFiles, AMeshWhoseMaterialLibraryIsAFifoIsBuiltWithoutOpeningIt) {
  const fs::path dir = test_dir();
  ASSERT_EQ(::mkfifo((dir / "fifo.mtl").c_str(), 0600), 0);
  test_support::write_obj((dir / "plain.obj").string(), test_support::box_mesh(Eigen::Vector3d(0.1, 0.2, 0.4)));
  std::stringstream body;
  body << std::ifstream(dir / "plain.obj").rdbuf();
  std::ofstream(dir / "part.obj") << "mtllib fifo.mtl\n" << body.str();
  const fs::path scene = write(dir, "s.yaml", "workpieces:\n  - {name: part, mesh: {file: part.obj}, mass: 0.5, "
                                              "pose: {xyz: [0, 0, 0.2]}}\n");
  auto built = std::async(std::launch::async, [&] {
    SceneCell cell(load_scene(scene.string()));
    return cell.world().object("part").geometry().size();
  });
  if (built.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    std::fprintf(stderr, "building %s still runs after 10 s\n", scene.c_str());
    std::_Exit(EXIT_FAILURE);
  }
  EXPECT_EQ(built.get(), 1u);
}

// Scene text from memory (what the cell fuzzer reads) is read as the file it names: its task
// files from that file's folder, a task file naming it a cycle, the same size bound.
TEST(SceneFiles, SceneTextFromMemoryIsReadAsTheFileItNames) {
  const fs::path dir = test_dir();
  write(dir, "t.yaml", "task:\n  - wait: 1.5\n  - wait: 2\n");
  const SceneDescription d = load_scene_text("scene: a\ntask_file: t.yaml\n", (dir / "a.yaml").string());
  ASSERT_EQ(d.task.size(), 2u);
  EXPECT_EQ(d.task[0].where.file, (dir / "t.yaml").string());
  const std::string self = (dir / "self.yaml").string();
  try {
    (void)load_scene_text("scene: s\ntask_file: self.yaml\n", self);
    ADD_FAILURE() << "a task file naming the scene text's own file was read";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), cat(self, ":2:12: error: task_file 'self.yaml' makes a cycle: self.yaml -> self.yaml"));
  }
  EXPECT_THROW((void)load_scene_text(std::string(kMaxSceneFileBytes + 1, ' '), self), SceneError);
}

}  // namespace
}  // namespace centric::scene

// Numbers beyond what a cell can mean are refused with the range, not clamped or wrapped.
namespace centric::scene {
namespace {

using test::errors_of;

TEST(SceneRanges, AWaitOrATimelineTimeBeyondADayIsRefused) {
  EXPECT_EQ(errors_of("task:\n  - wait: 1e300\n"),
            "t.yaml:2:11: error: 'wait' at task[0] must be in [0, 86400] s (a day of control time), got 1e300");
  EXPECT_THAT(errors_of("timeline:\n  - {at: 86401, remove_obstacle: o}\n"),
              HasSubstr("t.yaml:2:10: error: 'at' of timeline entry 1 must be in [0, 86400] s (a day of control time), "
                        "got 86401"));
  EXPECT_NO_THROW(parse_scene("task:\n  - wait: 86400\n", "t.yaml"));
}

TEST(SceneRanges, AControlCycleOutsideTenHzToTenKHzIsRefused) {
  EXPECT_EQ(errors_of("control: {cycle: 1e-9}\n"),
            "t.yaml:1:18: error: 'cycle' of 'control' must be in [0.0001, 0.1] s (10 kHz to 10 Hz), got 1e-9");
  EXPECT_EQ(errors_of("control: {cycle: 0.5}\n"),
            "t.yaml:1:18: error: 'cycle' of 'control' must be in [0.0001, 0.1] s (10 kHz to 10 Hz), got 0.5");
  EXPECT_EQ(parse_scene("control: {cycle: 0.0001}\n", "t.yaml").control.cycle, 0.0001);
  EXPECT_EQ(parse_scene("control: {cycle: 0.1}\n", "t.yaml").control.cycle, 0.1);
}

TEST(SceneRanges, PositionsAndSizesBeyondACellsPlausibleSizeAreRefused) {
  const std::string e = errors_of(R"(workpieces:
  - {name: box1, size: [0.1, 1e5, 0.1], mass: 1, pose: {xyz: [1e308, 0, 0]}}
task:
  - move: {frame: box1, onto: box1, offset: {xyz: [0, 0, -1000.5]}}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:2:30: error: 'size[1]' of workpiece 'box1' must be in (0, 1000] m (a cell's plausible "
                           "size), got 1e5"));
  EXPECT_THAT(e, HasSubstr("t.yaml:2:63: error: 'xyz[0]' of 'pose' of workpiece 'box1' must be within [-1000, 1000] m "
                           "(a cell's plausible size), got 1e308"));
  EXPECT_THAT(e, HasSubstr("t.yaml:4:58: error: 'xyz[2]' of 'offset' of move at task[0] must be within [-1000, 1000] m"));
  EXPECT_NO_THROW(parse_scene("frames:\n  - {name: far, xyz: [1000, -1000, 0]}\n", "t.yaml"));
}

TEST(SceneRanges, AnglesScalesForcesAndJointLimitsBeyondAnyCellAreRefused) {
  const std::string e = errors_of(R"(control: {following_error_limit: 7}
robots:
  - {name: r, model: ur5e, limits: {velocity: 1e300, acceleration: [1, 2, 3, 4, 5, 1e6], jerk: 0}}
grippers:
  - {name: g, kind: parallel_jaw, mount: r, grip_force: 1e9, stroke: 1e4}
workpieces:
  - {name: w, mesh: {file: w.stl, scale: 1e5}, mass: 1, pose: {rpy: [0, 1e300, 0]}}
frames:
  - {name: f, rpy_deg: [0, 0, 721]}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:1:34: error: 'following_error_limit' of 'control' must be in (0, pi] (rad or m), got 7"));
  EXPECT_THAT(e, HasSubstr("t.yaml:3:47: error: 'velocity' of 'limits' of robot 'r' must be in [0.001, 1000] (rad or m "
                           "per s), got 1e300"));
  // As slow as a URDF's velocity may be, no slower (1e-9 rad/s: a degree in half a year).
  EXPECT_THAT(errors_of("robots:\n  - {name: r, model: ur5e, limits: {velocity: [1, 1, 1, 1, 1, 1e-9]}}\n"),
              HasSubstr("t.yaml:2:63: error: 'velocity[5]' of 'limits' of robot 'r' must be in [0.001, 1000] (rad or m "
                        "per s), got 1e-9"));
  EXPECT_THAT(e, HasSubstr("error: 'acceleration[5]' of 'limits' of robot 'r' must be in (0, 100000] (rad or m per "
                           "s^2), got 1e6"));
  EXPECT_THAT(e, HasSubstr("error: 'jerk' of 'limits' of robot 'r' must be in (0, 100000000] (rad or m per s^3), got 0"));
  EXPECT_THAT(e, HasSubstr("error: 'grip_force' of gripper 'g' must be in (0, 100000] N, got 1e9"));
  EXPECT_THAT(e, HasSubstr("error: 'stroke' of gripper 'g' must be in [0, 1000] m (a cell's plausible size), got 1e4"));
  EXPECT_THAT(e, HasSubstr("error: 'scale' of 'mesh' of workpiece 'w' must be in (0, 1000], got 1e5"));
  EXPECT_THAT(e, HasSubstr("error: 'rpy[1]' of 'pose' of workpiece 'w' must be within [-4 pi, 4 pi] rad (two turns "
                           "either way), got 1e300"));
  EXPECT_THAT(e, HasSubstr("error: 'rpy_deg[2]' of frame 'f' must be within [-720, 720] deg (two turns either way), "
                           "got 721"));
  // At the bounds: accepted.
  EXPECT_NO_THROW(parse_scene(R"(control: {following_error_limit: 3.14159}
robots:
  - {name: r, model: ur5e, limits: {velocity: 1000, acceleration: 1e5, jerk: 1e8}}
frames:
  - {name: f, rpy_deg: [-720, 0, 720], xyz: [0, 0, 0]}
  - {name: h, rpy: [12.566, 0, -12.566]}
)",
                              "t.yaml"));
}

TEST(SceneRanges, ABlendRadiusIsADistance) {
  const std::string e = errors_of(R"(control: {blend: -0.01}
task:
  - move: {frame: a, onto: b, blend: 2000}
  - move: {frame: a, onto: b, blend: .nan}
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:1:18: error: 'blend' of 'control' must be in [0, 1000] m (a cell's plausible size), got -0.01"));
  EXPECT_THAT(e, HasSubstr("t.yaml:3:38: error: 'blend' of move at task[0] must be in [0, 1000] m"));
  EXPECT_THAT(e, HasSubstr("t.yaml:4:38: error: 'blend' of move at task[1] must be a finite number, got .nan"));
  EXPECT_NO_THROW(parse_scene("control: {blend: 0.05}\ntask:\n  - move: {frame: a, onto: b, blend: 0}\n", "t.yaml"));
}

TEST(SceneRanges, AJointValueOutsideItsRangeNamesTheRobotOnce) {
  try {
    SceneCell cell(parse_scene("robots:\n  - {name: r, model: ur5e, joints: [9, 0, 0, 0, 0, 0]}\n", "t.yaml"));
    ADD_FAILURE() << "built";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:2:36: error: robot 'r' joint 'shoulder_pan': value 9 is outside its range "
                           "[-6.283185307, 6.283185307]");
  }
}

TEST(SceneRanges, MassesAndTheSearchBoundsOfCollisionsHaveRanges) {
  EXPECT_EQ(errors_of("workpieces:\n  - {name: w, size: [0.1, 0.1, 0.1], mass: 1e300, pose: {}}\n"),
            "t.yaml:2:44: error: 'mass' of workpiece 'w' must be in (0, 100000] kg, got 1e300");
  // A step of 1e-300 m between checks would check one path for ever.
  const std::string e = errors_of("collisions: {max_move: 1e-300, planning_time: 1e300, clearance: 2000}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:1:24: error: 'max_move' of 'collisions' must be in [0.0001, 1] m, got 1e-300"));
  EXPECT_THAT(e, HasSubstr("t.yaml:1:47: error: 'planning_time' of 'collisions' must be in (0, 600] s, got 1e300"));
  EXPECT_THAT(e, HasSubstr("t.yaml:1:65: error: 'clearance' of 'collisions' must be in [0, 1000] m"));
}

// A payload of 0, or none a URDF lets be estimated, would have let the tool alone decide what the
// robot carries (before: a robot with `payload: 0` carried a 2.5 kg box).
TEST(SceneRanges, ARobotThatCarriesNothingIsRefusedNotLeftToItsTool) {
  EXPECT_EQ(errors_of("robots:\n  - {name: r, model: ur5e, payload: 0}\n"),
            "t.yaml:2:37: error: 'payload' of robot 'r' must be in (0, 100000] kg, got 0");
  const fs::path dir = fs::temp_directory_path() / "centric_bad_input_test" / "payload";
  fs::create_directories(dir);
  const std::string joint = "<limit lower='-1' upper='1' velocity='1' effort='0'/></joint>";
  std::ofstream(dir / "no_efforts.urdf") << "<robot name='n'><link name='a'><collision><geometry><box size='0.1 0.1 0.1'/>"
                                            "</geometry></collision></link><link name='b'/><joint name='j' type='revolute'>"
                                            "<parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
                                         << joint << "</robot>";
  const std::string scene = (dir / "s.yaml").string();
  try {
    SceneCell cell(parse_scene("robots:\n  - {name: r, urdf: no_efforts.urdf}\n", scene));
    ADD_FAILURE() << "built";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              cat(scene, ":2:21: error: robot 'r': its payload is not given and cannot be estimated from its joints' "
                         "effort limits (none bounds a load at the flange): give 'payload' [kg]"));
  }
  EXPECT_NO_THROW(SceneCell(parse_scene("robots:\n  - {name: r, urdf: no_efforts.urdf, payload: 2}\n", scene)));
  fs::remove_all(dir);
}

// The scene's name is the default output folder (out/<scene>): `scene: ../../x` wrote outside it.
TEST(SceneRanges, TheSceneNameIsANameNotAPath) {
  const std::string rule = "error: 'scene' must be a name (it names the output folder out/<scene>): not empty, not '.' or "
                           "'..', without '/' or control characters, got ";
  EXPECT_EQ(errors_of("scene: ../../escaped\n"), cat("t.yaml:1:8: ", rule, "'../../escaped'"));
  EXPECT_EQ(errors_of("scene: ..\n"), cat("t.yaml:1:8: ", rule, "'..'"));
  EXPECT_EQ(errors_of("scene: \"\"\n"), cat("t.yaml:1:8: ", rule, "''"));
  EXPECT_NO_THROW(parse_scene("scene: cell 1 (night shift)\n", "t.yaml"));
}

// Names with control characters were echoed raw into messages and outputs (an ESC recoloured
// the terminal); names that are not UTF-8 were accepted. Every name a scene declares or refers
// to is refused at its value, saying which character.
TEST(SceneNames, ControlCharactersAndBytesThatAreNotUtf8AreRefusedAtTheName) {
  const std::string e = errors_of(std::string(R"(robots:
  - {name: "r\t1", model: ur5e}
grippers:
  - {name: "g\e[31m", mount: r}
workpieces:
  - {name: "w\0", size: [0.1, 0.1, 0.1], mass: 1, pose: {}, grips: [{name: "top\n", xyz: [0, 0, 0.05]}]}
fixtures:
  - {name: "f\u0085", pose: {}, shapes: [{box: [1, 1, 1]}]}
obstacles:
  - {name: "o)") + "\xff" + R"(", pose: {}, shapes: [{box: [1, 1, 1]}]}
frames:
  - {name: "place\x01", parent: "w\x7f"}
task:
  - move: {frame: "w/bottom\t", onto: place}
  - release: {object: w, onto: "f\e"}
  - grip: "w\n"
)");
  EXPECT_THAT(e, HasSubstr("t.yaml:2:12: error: 'name' of robot 'r\\t1' contains the control character \\t at character 2 "
                           "(names are printable text)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:4:12: error: 'name' of gripper 'g\\x1b[31m' contains the control character \\x1b at "
                           "character 2"));
  EXPECT_THAT(e, HasSubstr("t.yaml:6:12: error: 'name' of workpiece 'wU+0000' contains the control character U+0000"));
  EXPECT_THAT(e, HasSubstr("t.yaml:6:76: error: 'name' of grip 'top\\n' of workpiece 'wU+0000' contains the control character \\n "
                           "at character 4"));
  EXPECT_THAT(e, HasSubstr("t.yaml:8:12: error: 'name' of fixture 'fU+0085' contains the control character U+0085"));
  EXPECT_THAT(e, HasSubstr("t.yaml:10:12: error: 'name' of obstacle 'o\\xff' is not valid UTF-8 (byte \\xff at character 2)"));
  EXPECT_THAT(e, HasSubstr("t.yaml:12:12: error: 'name' of frame 'place\\x01' contains the control character \\x01"));
  EXPECT_THAT(e, HasSubstr("t.yaml:12:33: error: 'parent' of frame 'place\\x01' 'w\\x7f' contains the control character \\x7f"));
  EXPECT_THAT(e, HasSubstr("t.yaml:14:19: error: 'frame' of move at task[0] 'w/bottom\\t' contains the control character \\t "
                           "at character 9"));
  EXPECT_THAT(e, HasSubstr("t.yaml:15:32: error: 'onto' of release at task[1] 'f\\x1b' contains the control character \\x1b"));
  EXPECT_THAT(e, HasSubstr("t.yaml:16:11: error: 'grip' at task[2] 'w\\n' contains the control character \\n"));
  for (const char raw : {'\t', '\x1b', '\0', '\n'}) EXPECT_EQ(e.find(std::string("w") + raw + "'"), std::string::npos);
  EXPECT_EQ(e.find('\x1b'), std::string::npos);
  EXPECT_EQ(e.find('\xff'), std::string::npos);
  // A description is free text: tabs and line breaks are fine there, and names of any script.
  EXPECT_NO_THROW(parse_scene("description: \"two lines,\\n\\tindented\"\nrobots:\n  - {name: \"Roboter-\u00e4\u03c0\", model: ur5e}\n",
                              "t.yaml"));
}

TEST(SceneRanges, AnEmptyTaskFileOrUrdfNamesNothingAndIsRefused) {
  // Before, `task_file: ""` ran a task of no steps and reported success.
  EXPECT_EQ(errors_of("task_file: \"\"\n"), "t.yaml:1:12: error: 'task_file' of the scene must not be empty");
  EXPECT_EQ(errors_of("robots:\n  - {name: r, urdf: \"\"}\n"), "t.yaml:2:21: error: 'urdf' of robot 'r' must not be empty");
  EXPECT_EQ(errors_of("robots:\n  - {name: r, urdf: {file: \"\"}}\n"),
            "t.yaml:2:28: error: 'file' of 'urdf' of robot 'r' must not be empty");
  // An empty base_link was taken as "the root", an empty tip_link as "the only leaf" (then
  // reported as a tree of several leaves): given, a link name must name a link.
  EXPECT_EQ(errors_of("robots:\n  - {name: r, urdf: {file: a.urdf, base_link: \"\"}}\n"),
            "t.yaml:2:47: error: 'base_link' of 'urdf' of robot 'r' must not be empty (leave it out for the URDF's root link)");
  EXPECT_EQ(errors_of("robots:\n  - {name: r, urdf: {file: a.urdf, tip_link: ''}}\n"),
            "t.yaml:2:46: error: 'tip_link' of 'urdf' of robot 'r' must not be empty (leave it out for the only leaf)");
}

}  // namespace
}  // namespace centric::scene
