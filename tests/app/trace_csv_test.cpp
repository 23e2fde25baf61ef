// trace.csv: its comment lines and header, one row per sample with the bodies that moved, values
// that read back (read_trace_csv), and tracks of the wrong length refused by name.
#include "centric/trace_csv.hpp"
#include "centric/trace_reader.hpp"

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

constexpr std::size_t kHeader = 4;  // the header's line; the rows follow it

TEST(TraceCsv, HeaderHasTimeThenEveryJointThenTheBodyGroup) {
  const auto lines = lines_of(trace_of(synthetic_recording(5)));
  ASSERT_GE(lines.size(), kHeader + 1);
  const std::vector<std::string> expected{"t",    "left.shoulder", "left.elbow", "right.j1", "right.j2",
                                          "right.j3", "body", "x", "y", "z", "qw", "qx", "qy", "qz", "present"};
  EXPECT_EQ(fields_of(lines[kHeader]), expected);
  EXPECT_EQ(lines[2], "# bodies that come and go (the timeline's): none");
}

TEST(TraceCsv, RobotLinksHaveNoPosesTheirJointsGiveThem) {
  Recording recording = synthetic_recording(5);
  recording.bodies.back().kind = "link";  // right/link1
  const auto lines = lines_of(trace_of(recording));
  ASSERT_GE(lines.size(), kHeader + 2);
  const auto first = fields_of(lines[kHeader + 1]);
  EXPECT_EQ(first.size(), 6u + 9u);
  EXPECT_EQ(std::count(first.begin(), first.end(), "right/link1"), 0);
  EXPECT_EQ(first[6], "box1");
}

TEST(TraceCsv, OneRowPerSampleWithAGroupPerBodyThatMoved) {
  Recording recording = synthetic_recording(37);
  // box1 rests from sample 10 to 19, then moves on.
  for (std::size_t i = 11; i < 20; ++i) recording.bodies[1].poses[i] = recording.bodies[1].poses[10];
  const auto lines = lines_of(trace_of(recording));
  ASSERT_EQ(lines.size(), kHeader + 1 + 37u);
  for (std::size_t i = 0; i < 37; ++i) {
    const auto fields = fields_of(lines[kHeader + 1 + i]);
    const bool box_moved = i <= 10 || i >= 20;
    ASSERT_EQ(fields.size(), 6u + 9u * (box_moved ? 2 : 1)) << lines[kHeader + 1 + i];
    EXPECT_EQ(fields[6], box_moved ? "box1" : "right/link1");
    EXPECT_EQ(fields.back(), "1");
  }
}

TEST(TraceCsv, EveryValueReadsBackWithin1e12Relative) {
  Recording recording = synthetic_recording(50);
  for (std::size_t i = 21; i < 30; ++i) recording.bodies[1].poses[i] = recording.bodies[1].poses[20];
  std::istringstream in(trace_of(recording));
  const TraceTable table = read_trace_csv(in, "trace.csv");
  ASSERT_EQ(table.rows(), 50u);
  ASSERT_EQ(table.columns.size(), 6u + 2u * 7u);
  auto near = [](double parsed, double expected) {
    return std::abs(parsed - expected) <= 1e-12 * std::max(1.0, std::abs(expected));
  };
  for (std::size_t i = 0; i < 50; ++i) {
    EXPECT_TRUE(near(table.column("t")[i], recording.t[i]));
    for (const RobotTrack& robot : recording.robots)
      for (const JointTrack& joint : robot.joints)
        EXPECT_TRUE(near(table.column(robot.name + "." + joint.name)[i], joint.q[i])) << joint.name << " row " << i;
    const char* pose[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    for (const BodyTrack& body : recording.bodies) {
      if (body.fixed) continue;
      for (std::size_t c = 0; c < 7; ++c)
        EXPECT_TRUE(near(table.column(body.name + "." + pose[c])[i], body.poses[i][c])) << body.name << " row " << i;
    }
  }
  // And relative, for a value far from 1: 15 significant digits.
  Recording small = synthetic_recording(1);
  small.robots[0].joints[0].q[0] = std::sqrt(2.0) * 1e-7;
  const auto small_fields = fields_of(lines_of(trace_of(small))[kHeader + 1]);
  const double parsed = std::strtod(small_fields[1].c_str(), nullptr);
  EXPECT_LE(std::abs(parsed / (std::sqrt(2.0) * 1e-7) - 1.0), 1e-12) << small_fields[1];
}

TEST(TraceCsv, PosesKeptWhereTheyMovedWriteAsTheSamePosesEverySample) {
  Recording dense = synthetic_recording(30);
  for (std::size_t i = 6; i < 30; ++i) dense.bodies[1].poses[i] = dense.bodies[1].poses[5];
  Recording sparse = dense;
  sparse.bodies[1].poses.assign(dense.bodies[1].poses.begin(), dense.bodies[1].poses.begin() + 6);
  sparse.bodies[1].at = {0, 1, 2, 3, 4, 5};
  EXPECT_EQ(trace_of(sparse), trace_of(dense));
  sparse.bodies[1].at = {0, 1, 2, 3, 5, 4};
  EXPECT_TRUE(throws<Error>([&] { trace_of(sparse); }, {"trace.csv", "box1"}));
}

TEST(TraceCsv, BodiesOfTheTimelineHaveAPresentColumnWhenRead) {
  Recording recording = synthetic_recording(8);
  recording.bodies[1].present = {0, 0, 0, 1, 1, 1, 0, 0};
  const std::string text = trace_of(recording);
  EXPECT_EQ(lines_of(text)[2], "# bodies that come and go (the timeline's): box1");
  std::istringstream in(text);
  const TraceTable table = read_trace_csv(in, "trace.csv");
  EXPECT_EQ(table.column("box1.present"), (std::vector<double>{0, 0, 0, 1, 1, 1, 0, 0}));
  EXPECT_TRUE(throws<Error>([&] { table.column("right/link1.present"); }, {"right/link1.present"}));
}

TEST(TraceCsv, TheReaderNamesTheLineOfARowItCannotRead) {
  std::string text = trace_of(synthetic_recording(4));
  text += "0.5,1,2,3\n";
  std::istringstream in(text);
  EXPECT_TRUE(throws<Error>([&] { read_trace_csv(in, "run/trace.csv"); }, {"run/trace.csv:10:", "4 fields"}));
  std::istringstream no_header("# only a comment\n");
  EXPECT_TRUE(throws<Error>([&] { read_trace_csv(no_header, "x.csv"); }, {"x.csv", "header"}));
  std::istringstream bad_number(trace_of(synthetic_recording(1)) + "0.1,a,2,3,4,5\n");
  EXPECT_TRUE(throws<Error>([&] { read_trace_csv(bad_number, "y.csv"); }, {"y.csv:7:", "'a'"}));
}

TEST(TraceCsv, FixedBodiesAreListedOnceInTheSecondCommentLine) {
  Recording recording = synthetic_recording(4);
  recording.bodies[2].poses.front() = {1.5, -0.25, 0.72, 1, 0, 0, 0};
  const auto lines = lines_of(trace_of(recording));
  EXPECT_EQ(lines[1],
            "# fixed bodies (one pose each, not in the rows; x y z qw qx qy qz): left/base 0 0 0.75 1 0 0 0; "
            "table 1.5 -0.25 0.72 1 0 0 0");
  for (std::size_t i = kHeader + 1; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].find("table"), std::string::npos);
    EXPECT_EQ(lines[i].find("left/base"), std::string::npos);
  }

  recording.bodies = {recording.bodies[1]};
  EXPECT_EQ(lines_of(trace_of(recording))[1],
            "# fixed bodies (one pose each, not in the rows; x y z qw qx qy qz): none");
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
  EXPECT_EQ(lines[kHeader].rfind("t,\"left.a,\"\"b\"\"\",left.elbow,", 0), 0u) << lines[kHeader];
}

TEST(TraceCsv, EmptyRecordingHasOnlyTheTimeAndTheBodyGroup) {
  const auto lines = lines_of(trace_of(Recording{.scene = "empty"}));
  ASSERT_EQ(lines.size(), kHeader + 1);
  EXPECT_EQ(lines[kHeader], "t,body,x,y,z,qw,qx,qy,qz,present");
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
