// trace.csv: its comment lines and header, one row per sample, values that read back, and
// tracks of the wrong length refused by name.
#include "centric/trace_csv.hpp"

#include "centric/error.hpp"
#include "support/test_support.hpp"
#include "synthetic_recording.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace centric::app {
namespace {

using test_support::synthetic_recording;
using test_support::throws;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Splits on commas (the synthetic names hold no quoted fields).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

std::string trace_of(const Recording& recording) {
  std::ostringstream out;
  write_trace_csv(recording, out);
  return out.str();
}

TEST(TraceCsv, CommentLineStatesSceneAndDecimation) {
  const auto lines = lines_of(trace_of(synthetic_recording(5)));
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], "# centric trace of scene 'demo': every 2 control cycle(s) of 0.001 s");
}

TEST(TraceCsv, HeaderHasTimeThenEveryJointThenEveryMovingBodyPose) {
  const auto lines = lines_of(trace_of(synthetic_recording(5)));
  ASSERT_GE(lines.size(), 3u);
  const std::vector<std::string> expected{
      "t",         "left.shoulder", "left.elbow", "right.j1",  "right.j2",  "right.j3",  "box1.x",
      "box1.y",    "box1.z",        "box1.qw",    "box1.qx",   "box1.qy",   "box1.qz",   "right/link1.x",
      "right/link1.y", "right/link1.z", "right/link1.qw", "right/link1.qx", "right/link1.qy", "right/link1.qz"};
  EXPECT_EQ(fields_of(lines[2]), expected);
}

TEST(TraceCsv, RobotLinksHaveNoPoseColumnsTheirJointsGiveThem) {
  Recording recording = synthetic_recording(5);
  recording.bodies.back().kind = "link";  // right/link1
  const auto lines = lines_of(trace_of(recording));
  ASSERT_GE(lines.size(), 3u);
  const auto header = fields_of(lines[2]);
  EXPECT_EQ(header.size(), 13u);
  EXPECT_EQ(std::count(header.begin(), header.end(), "right/link1.x"), 0);
}

TEST(TraceCsv, OneRowPerSampleWithAFieldPerColumn) {
  const auto lines = lines_of(trace_of(synthetic_recording(37)));
  ASSERT_EQ(lines.size(), 3u + 37u);
  for (std::size_t row = 3; row < lines.size(); ++row) EXPECT_EQ(fields_of(lines[row]).size(), 20u) << lines[row];
}

TEST(TraceCsv, EveryValueReadsBackWithin1e12Relative) {
  const Recording recording = synthetic_recording(50);
  const auto lines = lines_of(trace_of(recording));
  ASSERT_EQ(lines.size(), 3u + 50u);
  auto near = [](const std::string& text, double expected) {
    const double parsed = std::strtod(text.c_str(), nullptr);
    return std::abs(parsed - expected) <= 1e-12 * std::max(1.0, std::abs(expected));
  };
  for (std::size_t i = 0; i < 50; ++i) {
    const auto fields = fields_of(lines[3 + i]);
    ASSERT_EQ(fields.size(), 20u);
    std::vector<double> expected{recording.t[i]};
    for (const RobotTrack& robot : recording.robots)
      for (const JointTrack& joint : robot.joints) expected.push_back(joint.q[i]);
    for (const BodyTrack& body : recording.bodies)
      if (!body.fixed) expected.insert(expected.end(), body.poses[i].begin(), body.poses[i].end());
    ASSERT_EQ(expected.size(), fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c)
      EXPECT_TRUE(near(fields[c], expected[c])) << "row " << i << " column " << c << ": " << fields[c];
  }
  // And relative, for a value far from 1: 15 significant digits.
  Recording small = synthetic_recording(1);
  small.robots[0].joints[0].q[0] = std::sqrt(2.0) * 1e-7;
  const auto small_fields = fields_of(lines_of(trace_of(small))[3]);
  const double parsed = std::strtod(small_fields[1].c_str(), nullptr);
  EXPECT_LE(std::abs(parsed / (std::sqrt(2.0) * 1e-7) - 1.0), 1e-12) << small_fields[1];
}

TEST(TraceCsv, FixedBodiesAreListedOnceInTheSecondCommentLine) {
  Recording recording = synthetic_recording(4);
  recording.bodies[2].poses.front() = {1.5, -0.25, 0.72, 1, 0, 0, 0};
  const auto lines = lines_of(trace_of(recording));
  EXPECT_EQ(lines[1],
            "# fixed bodies (one pose each, not in the columns; x y z qw qx qy qz): left/base 0 0 0.75 1 0 0 0; "
            "table 1.5 -0.25 0.72 1 0 0 0");
  EXPECT_EQ(lines[2].find("table."), std::string::npos);
  EXPECT_EQ(lines[2].find("left/base."), std::string::npos);

  recording.bodies = {recording.bodies[1]};
  EXPECT_EQ(lines_of(trace_of(recording))[1],
            "# fixed bodies (one pose each, not in the columns; x y z qw qx qy qz): none");
}

TEST(TraceCsv, TrackOfTheWrongLengthThrowsNamingIt) {
  Recording short_joint = synthetic_recording(10);
  short_joint.robots[1].joints[1].q.pop_back();
  EXPECT_TRUE(throws<Error>([&] { trace_of(short_joint); }, {"trace.csv", "right.j2", "9", "10"}));

  Recording long_body = synthetic_recording(10);
  long_body.bodies[1].poses.push_back({});
  EXPECT_TRUE(throws<Error>([&] { trace_of(long_body); }, {"box1", "11"}));

  Recording fixed_twice = synthetic_recording(10);
  fixed_twice.bodies[2].poses.push_back({});
  EXPECT_TRUE(throws<Error>([&] { trace_of(fixed_twice); }, {"table", "fixed"}));

  Recording fixed_without_pose = synthetic_recording(10);
  fixed_without_pose.bodies[0].poses.clear();
  EXPECT_TRUE(throws<Error>([&] { trace_of(fixed_without_pose); }, {"left/base"}));
}

TEST(TraceCsv, NamesHoldingCsvCharactersAreQuoted) {
  Recording recording = synthetic_recording(2);
  recording.robots[0].joints[0].name = "a,\"b\"";
  const auto lines = lines_of(trace_of(recording));
  EXPECT_EQ(lines[2].rfind("t,\"left.a,\"\"b\"\"\",left.elbow,", 0), 0u) << lines[2];
}

TEST(TraceCsv, EmptyRecordingHasOnlyTheTimeColumn) {
  const auto lines = lines_of(trace_of(Recording{.scene = "empty"}));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2], "t");
}

TEST(TraceCsv, WritesTheFileAndNamesAPathItCannotWrite) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "centric_trace_csv_test.csv";
  const Recording recording = synthetic_recording(12);
  write_trace_csv(recording, path.string());
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), trace_of(recording));
  std::filesystem::remove(path);

  const std::string bad = "/nonexistent-centric-dir/trace.csv";
  EXPECT_TRUE(throws<Error>([&] { write_trace_csv(recording, bad); }, {bad}));
}

}  // namespace
}  // namespace centric::app
