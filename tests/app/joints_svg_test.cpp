// joints.svg: well-formed, three lines per joint, a dashed line per finite limit, escaped
// names, long runs thinned without losing a peak; and the axis and decimation helpers.
#include "centric/joints_svg.hpp"

#include "centric/error.hpp"
#include "centric/plot_decimation.hpp"
#include "centric/svg_axes.hpp"
#include "support/test_support.hpp"
#include "synthetic_recording.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace centric::app {
namespace {

using test_support::synthetic_joint;
using test_support::synthetic_recording;
using test_support::throws;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Empty when every element is closed in order (and nothing but entities follows '&');
// otherwise what went wrong.
std::string xml_problem(const std::string& xml) {
  std::vector<std::string> open;
  std::size_t i = 0;
  while ((i = xml.find_first_of("<&", i)) != std::string::npos) {
    if (xml[i] == '&') {
      const std::size_t semicolon = xml.find(';', i);
      const std::string entity = xml.substr(i, semicolon == std::string::npos ? 8 : semicolon + 1 - i);
      if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" && entity != "&apos;")
        return test_support::cat("bad entity ", entity);
      ++i;
      continue;
    }
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return "unterminated tag";
    const std::string tag = xml.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos) return test_support::cat("'<' inside tag ", tag);
    i = end + 1;
    if (tag.front() == '?' || tag.front() == '!') continue;
    if (tag.front() == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return test_support::cat("unbalanced </", name, ">");
      open.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
  }
  if (!open.empty()) return test_support::cat("unclosed <", open.back(), ">");
  return {};
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t i = text.find(needle); i != std::string::npos; i = text.find(needle, i + 1)) ++count;
  return count;
}

// The start tags holding `marker` ("<polyline", "class=\"limit\"") in document order.
std::vector<std::string> elements(const std::string& svg, const std::string& marker) {
  std::vector<std::string> found;
  for (std::size_t i = svg.find(marker); i != std::string::npos; i = svg.find(marker, i + 1)) {
    const std::size_t begin = svg.rfind('<', i);
    found.push_back(svg.substr(begin, svg.find('>', i) + 1 - begin));
  }
  return found;
}

std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = test_support::cat(" ", name, "=\"");
  const std::size_t begin = element.find(key);
  if (begin == std::string::npos) return {};
  const std::size_t value = begin + key.size();
  return element.substr(value, element.find('"', value) - value);
}

struct Point {
  double x, y;
};

std::vector<Point> points_of(const std::string& polyline) {
  std::vector<Point> points;
  std::istringstream in(attribute(polyline, "points"));
  for (std::string pair; in >> pair;) {
    const std::size_t comma = pair.find(',');
    points.push_back({std::strtod(pair.substr(0, comma).c_str(), nullptr),
                      std::strtod(pair.substr(comma + 1).c_str(), nullptr)});
  }
  return points;
}

TEST(JointsSvg, IsWellFormedWithThreeLinesPerJoint) {
  const std::string svg = joints_svg(synthetic_recording(300));
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count_of(svg, "<polyline"), 3u * 5u);
  for (const std::string& polyline : elements(svg, "<polyline")) EXPECT_EQ(points_of(polyline).size(), 300u);
  // Titles: the scene, each robot with its model; the units.
  EXPECT_NE(svg.find("scene &apos;demo&apos;"), std::string::npos);
  EXPECT_NE(svg.find("robot &apos;left&apos; (ur5e)"), std::string::npos);
  EXPECT_NE(svg.find("robot &apos;right&apos; (panda)"), std::string::npos);
  EXPECT_EQ(count_of(svg, ">rad/s²</text>"), 2u);
  EXPECT_EQ(count_of(svg, ">time [s]</text>"), 6u);
  // Self-contained.
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("href"), std::string::npos);
  EXPECT_EQ(svg.find("@import"), std::string::npos);
}

TEST(JointsSvg, OneDashedLinePerFiniteLimit) {
  Recording recording = synthetic_recording(20);
  JointTrack& shoulder = recording.robots[0].joints[0];  // 2 position, 2 velocity, no acceleration
  shoulder.max_acceleration = 0;
  JointTrack& elbow = recording.robots[0].joints[1];  // unbounded position: only acceleration
  elbow.lower = -kInf;
  elbow.upper = kInf;
  elbow.max_velocity = 0;
  JointTrack& j1 = recording.robots[1].joints[0];  // lower bound only, velocity "infinite"
  j1.upper = kInf;
  j1.max_velocity = kInf;
  // j2, j3: all six.
  const std::string svg = joints_svg(recording);
  const auto limits = elements(svg, "class=\"limit\"");
  EXPECT_EQ(limits.size(), 4u + 2u + 3u + 6u + 6u);
  EXPECT_EQ(count_of(svg, "stroke-dasharray"), limits.size());
  for (const std::string& line : limits) {
    EXPECT_NE(attribute(line, "stroke-dasharray"), "");
    EXPECT_EQ(attribute(line, "y1"), attribute(line, "y2"));
    EXPECT_FALSE(attribute(line, "stroke").empty());
  }
  EXPECT_EQ(xml_problem(svg), "");
}

TEST(JointsSvg, CoincidingLimitsOfJointsInterleaveTheirDashes) {
  Recording recording = synthetic_recording(20);
  recording.robots.resize(1);  // two joints, both with position limits +-3
  const auto limits = elements(joints_svg(recording), "class=\"limit\"");
  ASSERT_EQ(limits.size(), 12u);
  // Position plot: shoulder's two, then elbow's two, on the same y, dashes offset by one dash.
  EXPECT_EQ(attribute(limits[0], "y1"), attribute(limits[2], "y1"));
  EXPECT_EQ(attribute(limits[0], "stroke-dasharray"), "7 7");
  EXPECT_EQ(attribute(limits[0], "stroke-dashoffset"), "0");
  EXPECT_EQ(attribute(limits[2], "stroke-dashoffset"), "7");
}

TEST(JointsSvg, LimitLinesUseTheirJointsColour) {
  Recording recording = synthetic_recording(20);
  recording.robots.resize(1);
  recording.robots[0].joints[1].lower = -kInf;
  recording.robots[0].joints[1].upper = kInf;
  const std::string svg = joints_svg(recording);
  const auto polylines = elements(svg, "<polyline");
  const auto limits = elements(svg, "class=\"limit\"");
  ASSERT_EQ(limits.size(), 2u + 4u + 4u);
  // The position plot's two limit lines are the shoulder's (the elbow's position is unbounded).
  EXPECT_EQ(attribute(limits[0], "stroke"), attribute(polylines[0], "stroke"));
  EXPECT_EQ(attribute(limits[1], "stroke"), attribute(polylines[0], "stroke"));
  EXPECT_NE(attribute(polylines[0], "stroke"), attribute(polylines[1], "stroke"));
}

TEST(JointsSvg, NamesAreEscaped) {
  Recording recording = synthetic_recording(10);
  recording.scene = "pick & place";
  recording.robots[0].name = "arm\"1\"";
  recording.robots[0].model = "<ur5e>";
  recording.robots[0].joints[0].name = "a<b&c";
  const std::string svg = joints_svg(recording);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find(">a&lt;b&amp;c</text>"), std::string::npos);
  EXPECT_NE(svg.find("data-joint=\"a&lt;b&amp;c\""), std::string::npos);
  EXPECT_NE(svg.find("pick &amp; place"), std::string::npos);
  EXPECT_NE(svg.find("arm&quot;1&quot;"), std::string::npos);
  EXPECT_NE(svg.find("&lt;ur5e&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("a<b&c"), std::string::npos);
}

// Empty when every byte sequence of `xml` is a UTF-8 character XML 1.0 allows (tab, newline,
// carriage return, U+0020 to U+D7FF, U+E000 to U+FFFD, U+10000 up); else the first offending byte.
std::string xml_characters_problem(const std::string& xml) {
  for (std::size_t i = 0; i < xml.size();) {
    const auto b = static_cast<unsigned char>(xml[i]);
    const std::size_t n = b < 0x80 ? 1 : b >= 0xf0 && b < 0xf5 ? 4 : b >= 0xe0 ? 3 : b >= 0xc2 && b < 0xe0 ? 2 : 0;
    if (n == 0 || i + n > xml.size()) return "byte " + std::to_string(b) + " at " + std::to_string(i);
    std::uint32_t c = n == 1 ? b : b & (0xffu >> (n + 1));
    for (std::size_t k = 1; k < n; ++k) {
      const auto cont = static_cast<unsigned char>(xml[i + k]);
      if ((cont & 0xc0) != 0x80) return "byte " + std::to_string(cont) + " at " + std::to_string(i + k);
      c = (c << 6) | (cont & 0x3fu);
    }
    const bool allowed = c == 0x9 || c == 0xa || c == 0xd || (c >= 0x20 && c <= 0xd7ff) || (c >= 0xe000 && c <= 0xfffd) ||
                         (c >= 0x10000 && c <= 0x10ffff);
    if (!allowed) return "U+" + std::to_string(c) + " at " + std::to_string(i);
    i += n;
  }
  return "";
}

// Names a URDF or a scene could not give any more (refused at import) still make a file that
// parses: control characters, bytes that are not UTF-8 and non-characters are written as text.
TEST(JointsSvg, NamesXmlCannotHoldAreWrittenAsPrintableText) {
  Recording recording = synthetic_recording(10);
  recording.scene = std::string("cell\x1b[31m\0", 10);
  recording.robots[0].name = "arm\xff\xfe";
  recording.robots[0].joints[0].name = "j\t1\xef\xbf\xbe";  // a tab, U+FFFE
  const std::string svg = joints_svg(recording);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(xml_characters_problem(svg), "");
  EXPECT_NE(svg.find(">j\\t1U+FFFE</text>"), std::string::npos);
  EXPECT_NE(svg.find("arm\\xff\\xfe"), std::string::npos);
  EXPECT_NE(svg.find("cell\\x1b[31mU+0000"), std::string::npos);
}

// One joint at rest but for one sample that touches its upper position limit.
Recording spike_recording(std::size_t n, std::size_t spike_at) {
  Recording recording{.scene = "spike"};
  for (std::size_t i = 0; i < n; ++i) recording.t.push_back(1e-3 * static_cast<double>(i));
  JointTrack joint = synthetic_joint("spiky", n, 0.0);
  joint.lower = -kInf;
  joint.upper = 2.0;
  joint.max_velocity = 0;
  joint.max_acceleration = 0;
  for (std::size_t i = 0; i < n; ++i) joint.q[i] = 0.3 * std::sin(1e-3 * static_cast<double>(i));
  joint.q[spike_at] = 2.0;
  recording.robots.push_back({.name = "arm", .model = "m", .joints = {joint}});
  return recording;
}

TEST(JointsSvg, ThinnedLineStillReachesASpikeAtTheLimit) {
  const std::string svg = joints_svg(spike_recording(100'000, 54'321));
  const auto limits = elements(svg, "class=\"limit\"");
  ASSERT_EQ(limits.size(), 1u);
  const double limit_y = std::strtod(attribute(limits[0], "y1").c_str(), nullptr);
  const auto points = points_of(elements(svg, "<polyline")[0]);
  ASSERT_LE(points.size(), kJointsSvgPointBudget);
  const auto top = std::min_element(points.begin(), points.end(), [](Point a, Point b) { return a.y < b.y; });
  EXPECT_NEAR(top->y, limit_y, 0.011);
  // ... at the spike's time: 54.321 s of 99.999 s along the plot's width.
  const double left = points.front().x, right = points.back().x;
  EXPECT_NEAR((top->x - left) / (right - left), 54.321 / 99.999, 1e-4);
  // Without the spike the line stays far below the limit.
  Recording calm = spike_recording(100'000, 54'321);
  calm.robots[0].joints[0].q[54'321] = 0;
  const auto calm_points = points_of(elements(joints_svg(calm), "<polyline")[0]);
  const double calm_top =
      std::min_element(calm_points.begin(), calm_points.end(), [](Point a, Point b) { return a.y < b.y; })->y;
  EXPECT_GT(calm_top - limit_y, 50.0);
}

TEST(JointsSvg, LongRunStaysWithinThePointBudget) {
  const std::string svg = joints_svg(synthetic_recording(100'000));
  const auto polylines = elements(svg, "<polyline");
  ASSERT_EQ(polylines.size(), 15u);
  for (const std::string& polyline : polylines) {
    const std::size_t n = points_of(polyline).size();
    EXPECT_LE(n, kJointsSvgPointBudget);
    EXPECT_GE(n, kJointsSvgPointBudget / 2);  // thinned, not dropped
  }
  EXPECT_LT(svg.size(), 1'000'000u);
}

TEST(JointsSvg, NoRobotsSaysSo) {
  const std::string svg = joints_svg(Recording{.scene = "empty cell"});
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find("no robots"), std::string::npos);
  EXPECT_EQ(count_of(svg, "<polyline"), 0u);
}

bool all_numbers_finite(const std::string& svg) {
  return svg.find("nan") == std::string::npos && svg.find("inf") == std::string::npos;
}

TEST(JointsSvg, SingleSampleAndConstantDataGiveFinitePointsInsideThePlot) {
  for (std::size_t n : {std::size_t{1}, std::size_t{25}}) {
    Recording recording = synthetic_recording(n);
    for (RobotTrack& robot : recording.robots)
      for (JointTrack& joint : robot.joints) {
        joint.lower = joint.upper = -kInf;
        joint.max_velocity = joint.max_acceleration = 0;
        std::fill(joint.q.begin(), joint.q.end(), 1.5);
        std::fill(joint.qd.begin(), joint.qd.end(), 0.0);
        std::fill(joint.qdd.begin(), joint.qdd.end(), 0.0);
      }
    const std::string svg = joints_svg(recording);
    EXPECT_EQ(xml_problem(svg), "");
    EXPECT_TRUE(all_numbers_finite(svg)) << "n = " << n;
    const auto polylines = elements(svg, "<polyline");
    ASSERT_EQ(polylines.size(), 15u);
    // A one-point line is invisible: each gets a dot.
    EXPECT_EQ(count_of(svg, "<circle"), n == 1 ? 15u : 0u);
    for (const std::string& polyline : polylines) {
      const auto points = points_of(polyline);
      ASSERT_EQ(points.size(), n);
      for (Point p : points) {
        EXPECT_GT(p.x, 0.0);
        EXPECT_LT(p.x, 1200.0);
        EXPECT_EQ(p.y, points.front().y);  // constant data: a flat line
      }
    }
  }
}

TEST(JointsSvg, NonFiniteSamplesAreLeftOut) {
  Recording recording = synthetic_recording(30);
  recording.robots[0].joints[0].qd[7] = std::numeric_limits<double>::quiet_NaN();
  recording.robots[0].joints[0].qdd[8] = kInf;
  const std::string svg = joints_svg(recording);
  EXPECT_TRUE(all_numbers_finite(svg));
  const auto polylines = elements(svg, "<polyline");
  EXPECT_EQ(points_of(polylines[2]).size(), 29u);  // left's velocity plot: shoulder first
  EXPECT_EQ(points_of(polylines[4]).size(), 29u);
}

TEST(JointsSvg, DerivativeTrackOfTheWrongLengthThrowsNamingIt) {
  Recording recording = synthetic_recording(10);
  recording.robots[1].joints[2].qdd.resize(3);
  EXPECT_TRUE(throws<Error>([&] { joints_svg(recording); }, {"joints.svg", "right.j3", "accelerations"}));
}

TEST(JointsSvg, WritesTheFileAndNamesAPathItCannotWrite) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "centric_joints_svg_test.svg";
  const Recording recording = synthetic_recording(40);
  write_joints_svg(recording, path.string());
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), joints_svg(recording));
  std::filesystem::remove(path);

  const std::string bad = "/nonexistent-centric-dir/joints.svg";
  EXPECT_TRUE(throws<Error>([&] { write_joints_svg(recording, bad); }, {bad}));
}

TEST(PlotAxis, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_axis(0, 9.3).step, 2.0);
  EXPECT_DOUBLE_EQ(nice_axis(0, 0.7).step, 0.2);
  EXPECT_DOUBLE_EQ(nice_axis(-3, 3).step, 2.0);
  EXPECT_DOUBLE_EQ(nice_axis(0, 250).step, 50.0);
  EXPECT_DOUBLE_EQ(nice_axis(0, 100, 0.0, 8).step, 20.0);
  const std::vector<double> ticks = axis_ticks(nice_axis(-0.35, 0.65));
  ASSERT_EQ(ticks.size(), 5u);
  EXPECT_NEAR(ticks.front(), -0.2, 1e-12);
  EXPECT_NEAR(ticks.back(), 0.6, 1e-12);
  EXPECT_EQ(tick_decimals(0.2), 1);
  EXPECT_EQ(tick_decimals(0.05), 2);
  EXPECT_EQ(tick_decimals(50), 0);
}

TEST(PlotAxis, ZeroSpanIsWidened) {
  const PlotAxis constant = nice_axis(1.5, 1.5);
  EXPECT_LT(constant.lo, 1.5);
  EXPECT_GT(constant.hi, 1.5);
  const PlotAxis zero = nice_axis(0, 0);
  EXPECT_DOUBLE_EQ(zero.lo, -1.0);
  EXPECT_DOUBLE_EQ(zero.hi, 1.0);
  EXPECT_FALSE(axis_ticks(zero).empty());
  const PlotAxis broken = nice_axis(0, kInf);
  EXPECT_LT(broken.lo, broken.hi);
}

TEST(PlotDecimation, KeepsEndpointsAndExtremesWithinBudget) {
  std::vector<double> values(50'001);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::sin(1e-3 * static_cast<double>(i));
  values[12'345] = 7.0;
  values[40'000] = -9.0;
  const auto kept = decimate_min_max(values, 500);
  ASSERT_LE(kept.size(), 500u);
  EXPECT_GE(kept.size(), 400u);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_EQ(std::adjacent_find(kept.begin(), kept.end()), kept.end());
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), values.size() - 1);
  EXPECT_NE(std::find(kept.begin(), kept.end(), 12'345u), kept.end());
  EXPECT_NE(std::find(kept.begin(), kept.end(), 40'000u), kept.end());
}

TEST(PlotDecimation, ShortSignalIsKeptWholeButForNonFiniteSamples) {
  std::vector<double> values{0, 1, std::numeric_limits<double>::quiet_NaN(), 3, kInf};
  const std::vector<std::size_t> expected{0, 1, 3};
  EXPECT_EQ(decimate_min_max(values, 10), expected);
}

}  // namespace
}  // namespace centric::app
