// What `centric run` says when things go wrong or are unusual: a step that fails or is
// cancelled before it runs is named by its own "[i/n] ..." line, a block that fails by its
// text and place; a task that no robot executed says so; a task that runs longer than
// --max-sim-time is stopped there, a failure with its outputs written; a signal at a random
// moment stops the robots within their limits, writes the outputs and exits with 130.
#include "centric/run_scene.hpp"

#include <nlohmann/json.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>

namespace centric::app {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

const std::string kSource = CENTRIC_SOURCE_DIR;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("centric_bad_input_run_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CentricRunMessages, StepsThatFailOrAreCancelledBeforeTheyRunHaveTheirHeaderLine) {
  RunOptions options;
  options.scene = kSource + "/scenes/variations/no-capable-robot.yaml";
  options.out = (fresh_dir("no_capable") / "out").string();
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_task_failed);
  const std::string task = kSource + "/scenes/variations/task.yaml";
  EXPECT_THAT(progress.str(), HasSubstr("  [1/2] move box1/bottom onto box2/top (lin)  (" + task +
                                        ":7:9)\n        failed at 0.000 s (0.000 s), delegated box1/bottom -> box1: "
                                        "no object could handle"));
  EXPECT_THAT(progress.str(), HasSubstr("  [2/2] move box3/bottom onto box4/top (lin)  (" + task +
                                        ":8:9)\n        cancelled at 0.000 s (0.000 s): cancelled before it started"));
  EXPECT_THAT(progress.str(), HasSubstr("parallel of 2  (" + task + ":6:5)\n      failed at 0.000 s (0.000 s): parallel"));
}

// A block cancelled before it started cancels its steps too (none of them will start): each is
// "cancelled" in summary.json, none is left "created", and the steps by status add up.
TEST(CentricRunMessages, StepsOfABlockCancelledBeforeItStartedAreCancelledInTheSummary) {
  const fs::path dir = fresh_dir("cancelled_block");
  // The first step is out of reach: it fails, and the root cancels the block before it starts.
  std::ofstream(dir / "fail.yaml")
      << "scene: fail\nrobots:\n  - {name: ur10e, model: ur10e}\n"
         "workpieces:\n  - {name: box, size: [0.2, 0.2, 0.2], mass: 1, pose: {xyz: [0.7, 0, 0.1]}}\ntask:\n"
         "  - move: {frame: ur10e/flange, to: box/top, offset: {xyz: [0, 0, -5]}}\n"
         "  - sequence:\n    - wait: 1\n    - parallel:\n      - wait: 2\n      - wait: 3\n";
  RunOptions options;
  options.scene = (dir / "fail.yaml").string();
  options.out = (dir / "out").string();
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_task_failed);
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  std::map<std::string, int> by_status;
  for (const auto& c : s.at("commands")) ++by_status[c.at("status").get<std::string>()];
  EXPECT_EQ(by_status["failed"], 1);
  EXPECT_EQ(by_status["cancelled"], 5);  // the sequence, its wait, the parallel and its two waits
  EXPECT_EQ(by_status.count("created"), 0u);
  EXPECT_EQ(by_status["failed"] + by_status["cancelled"], static_cast<int>(s.at("commands").size()));
  for (const auto& c : s.at("commands")) {
    if (c.at("status") != "cancelled") continue;
    EXPECT_EQ(c.at("reason"), "cancelled before it started") << c.at("text");
  }
  EXPECT_THAT(progress.str(), HasSubstr("[4/4] wait 3 s"));
}

// A scene whose path is not UTF-8 (a valid file name) ended the program when summary.json was
// written (the JSON library threw): the stray byte is written as U+FFFD.
TEST(CentricRunMessages, AScenePathThatIsNotUtf8StillGetsItsSummary) {
  const fs::path dir = fresh_dir("not_utf8") / "cell\xff";
  fs::create_directories(dir);
  std::ofstream(dir / "wait.yaml") << "scene: wait\ntask:\n  - wait: 0.1\n";
  RunOptions options;
  options.scene = (dir / "wait.yaml").string();
  options.out = (dir.parent_path() / "out").string();
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_ok) << errors.str();
  std::ifstream in(dir.parent_path() / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("status"), "succeeded");
  EXPECT_THAT(s.at("file").get<std::string>(), HasSubstr("cell\xef\xbf\xbd/wait.yaml"));
}

TEST(CentricRunMessages, TimelineEventsAfterTheTaskEndedAreToldAsNotReached) {
  const fs::path dir = fresh_dir("late_timeline");
  std::ofstream(dir / "late.yaml") << "scene: late\n"
                                      "task:\n"
                                      "  - wait: 0.5\n"
                                      "timeline:\n"
                                      "  - {at: 0.1, add_obstacle: {name: crate, shapes: [{box: [0.1, 0.1, 0.1]}]}}\n"
                                      "  - {at: 60, remove_obstacle: crate}\n"
                                      "  - {at: 50, move_obstacle: {name: crate, pose: {xyz: [1, 0, 0]}}}\n";
  RunOptions options;
  options.scene = (dir / "late.yaml").string();
  options.out = (dir / "out").string();
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_ok);
  // One warning per event not reached, in time order, at the event's place.
  EXPECT_EQ(errors.str(), options.scene + ":7:5: warning: timeline event move_obstacle 'crate' at 50 s not reached: "
                                          "the task ended at 0.501 s\n" +
                              options.scene + ":6:5: warning: timeline event remove_obstacle 'crate' at 60 s not "
                                              "reached: the task ended at 0.501 s\n");
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["timeline"].size(), 1u);
  EXPECT_EQ(s["timeline"][0]["name"], "crate");
  EXPECT_EQ(s["timeline"][0]["kind"], "add_obstacle");
  EXPECT_EQ(s["timeline"][0]["at_s"], 0.1);
  EXPECT_EQ(s["timeline"][0]["where"], options.scene + ":5:5");
  EXPECT_EQ(s["timeline"][0]["event"], "crate added");
  ASSERT_EQ(s["timeline_not_reached"].size(), 2u);
  EXPECT_EQ(s["timeline_not_reached"][0],
            (nlohmann::json{{"name", "crate"}, {"kind", "move_obstacle"}, {"at_s", 50.0}, {"where", options.scene + ":7:5"}}));
  EXPECT_EQ(s["timeline_not_reached"][1],
            (nlohmann::json{{"name", "crate"}, {"kind", "remove_obstacle"}, {"at_s", 60.0}, {"where", options.scene + ":6:5"}}));
}

TEST(CentricRunMessages, ATaskThatNoRobotExecutedSaysSo) {
  const fs::path dir = fresh_dir("no_robot");
  std::ofstream(dir / "wait.yaml") << "scene: wait\ntask:\n  - wait: 0.5\n";
  RunOptions options;
  options.scene = (dir / "wait.yaml").string();
  options.out = (dir / "out").string();
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_ok);
  EXPECT_THAT(progress.str(), HasSubstr("succeeded: 1 step(s) by no robot, 0.50"));
  EXPECT_THAT(progress.str(), Not(HasSubstr("by ,")));
}

TEST(CentricRunMessages, ATaskLongerThanTheMaximumSimulatedTimeStopsThereWithItsOutputs) {
  const fs::path out = fresh_dir("max_sim_time") / "out";
  RunOptions options;
  options.scene = kSource + "/scenes/stacking.yaml";  // about 6 s of control time
  options.out = out.string();
  options.max_sim_time = 0.5;
  std::ostringstream progress, errors;
  EXPECT_EQ(run_scene(options, progress, errors), exit_task_failed);
  const std::string why = "the task ran longer than --max-sim-time 0.5 s of control time: cancelled at 0.501 s, at rest at ";
  EXPECT_THAT(errors.str(), HasSubstr("centric: task failed: " + why));
  for (const char* file : {"summary.json", "trace.csv", "joints.svg", "replay.html"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("status"), "failed");
  EXPECT_THAT(s.at("error").get<std::string>(), HasSubstr(why));
  // Stopped within the robot's limits, well before the task's end.
  EXPECT_EQ(s.at("limit_violations").get<int>(), 0);
  EXPECT_GT(s.at("sim_duration_s").get<double>(), 0.5);
  EXPECT_LT(s.at("sim_duration_s").get<double>(), 1.5);
  EXPECT_EQ(s.at("commands")[0].at("status"), "cancelled");
}

TEST(CentricRunMessages, ASignalAtARandomMomentStopsTheRobotsWithinTheirLimitsAndWritesTheOutputs) {
  const fs::path out = fresh_dir("interrupted") / "out";
  RunOptions options;
  options.scene = kSource + "/scenes/stacking.yaml";  // about 6 s, paced at wall time
  options.out = out.string();
  options.realtime = true;
  options.quiet = true;
  std::atomic<int> signal{0};
  options.interrupt = &signal;
  std::random_device seed;
  const int delay = std::uniform_int_distribution<int>(200, 2500)(seed);
  SCOPED_TRACE("SIGINT after " + std::to_string(delay) + " ms");
  std::thread sender([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    signal.store(SIGINT);
  });
  std::ostringstream progress, errors;
  const int code = run_scene(options, progress, errors);
  sender.join();
  EXPECT_EQ(code, exit_interrupted);
  EXPECT_THAT(errors.str(), HasSubstr("centric: interrupted by SIGINT: cancelled at "));
  for (const char* file : {"summary.json", "trace.csv", "joints.svg", "replay.html"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s.at("status"), "interrupted");
  EXPECT_THAT(s.at("error").get<std::string>(), HasSubstr("interrupted by SIGINT: cancelled at "));
  EXPECT_EQ(s.at("limit_violations").get<int>(), 0);
  // Consistent: nothing left running, and the first step (running when the signal came, or
  // before it started) cancelled.
  EXPECT_EQ(s.at("commands")[0].at("status"), "cancelled");
  for (const auto& c : s.at("commands")) EXPECT_NE(c.at("status"), "running") << c.at("text");
}

}  // namespace
}  // namespace centric::app
