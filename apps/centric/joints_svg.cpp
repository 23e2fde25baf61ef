#include "centric/joints_svg.hpp"

#include "centric/error.hpp"
#include "centric/name_text.hpp"
#include "centric/number_text.hpp"
#include "centric/output_file.hpp"
#include "centric/plot_decimation.hpp"
#include "centric/recording_checks.hpp"
#include "centric/svg_axes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

namespace centric::app {
namespace {

// Layout [px]: plots on the left, each robot's legend to their right.
constexpr double kWidth = 1200;
constexpr double kPlotLeft = 90;
constexpr double kPlotWidth = 840;
constexpr double kPlotHeight = 170;
constexpr double kPlotStride = kPlotHeight + 66;  // plot, its tick labels, time label, next caption
constexpr double kLegendLeft = kPlotLeft + kPlotWidth + 30;
constexpr double kLegendRow = 18;
constexpr double kTitleHeight = 64;
constexpr double kRobotHeader = 44;
constexpr double kRobotGap = 24;

struct Quantity {
  std::string_view name;
  std::string_view unit;
  std::vector<double> JointTrack::*samples;
};
constexpr std::array<Quantity, 3> kQuantities{{{"position", "rad", &JointTrack::q},
                                               {"velocity", "rad/s", &JointTrack::qd},
                                               {"acceleration", "rad/s²", &JointTrack::qdd}}};

// Finite limits of one quantity of a joint: position bounds, +-max velocity, +-max acceleration.
std::vector<double> limits_of(const JointTrack& joint, std::size_t quantity) {
  std::vector<double> limits;
  auto symmetric = [&](double bound) {
    if (!(bound > 0 && std::isfinite(bound))) return;
    limits.push_back(-bound);
    limits.push_back(bound);
  };
  if (quantity == 0) {
    if (std::isfinite(joint.lower)) limits.push_back(joint.lower);
    if (std::isfinite(joint.upper)) limits.push_back(joint.upper);
  } else {
    symmetric(quantity == 1 ? joint.max_velocity : joint.max_acceleration);
  }
  return limits;
}

// Distinct, dark enough for thin lines on white; beyond the table, hues a golden angle apart.
std::string joint_colour(std::size_t index) {
  constexpr std::array<std::string_view, 8> kPalette{"#1c6fb5", "#e0620d", "#2b8a3e", "#c2255c",
                                                     "#6741d9", "#8f7200", "#0c8599", "#495057"};
  if (index < kPalette.size()) return std::string(kPalette[index]);
  std::string colour = "hsl(";
  append_fixed(colour, std::fmod(static_cast<double>(index) * 137.508, 360.0), 1);
  colour += ",65%,40%)";
  return colour;
}

// Text XML can hold whatever the name: control characters and bytes that are not UTF-8 as
// printable() writes them (XML 1.0 has no way to hold them), U+FFFE and U+FFFF (not characters
// in XML) as U+FFFE, and the markup characters as entities.
void append_escaped(std::string& svg, std::string_view raw) {
  const std::string text = printable(raw);
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = i;
    const std::int32_t c = next_code_point(text, i);
    switch (c) {
      case '&': svg += "&amp;"; break;
      case '<': svg += "&lt;"; break;
      case '>': svg += "&gt;"; break;
      case '"': svg += "&quot;"; break;
      case '\'': svg += "&apos;"; break;
      case 0xfffe: svg += "U+FFFE"; break;
      case 0xffff: svg += "U+FFFF"; break;
      default: svg.append(text, at, i - at);
    }
  }
}

void append_px(std::string& svg, double value) { append_fixed(svg, value, 2); }

// <text x=.. y=.. [attributes]>escaped text</text>
void append_text(std::string& svg, double x, double y, std::string_view attributes, std::string_view text) {
  svg += "<text x=\"";
  append_px(svg, x);
  svg += "\" y=\"";
  append_px(svg, y);
  svg += '"';
  if (!attributes.empty()) {
    svg += ' ';
    svg += attributes;
  }
  svg += '>';
  append_escaped(svg, text);
  svg += "</text>\n";
}

void append_line(std::string& svg, double x1, double y1, double x2, double y2, std::string_view attributes) {
  svg += "<line x1=\"";
  append_px(svg, x1);
  svg += "\" y1=\"";
  append_px(svg, y1);
  svg += "\" x2=\"";
  append_px(svg, x2);
  svg += "\" y2=\"";
  append_px(svg, y2);
  svg += "\" ";
  svg += attributes;
  svg += "/>\n";
}

std::string tick_label(double value, const PlotAxis& axis) {
  std::string label;
  append_fixed(label, value, tick_decimals(axis.step));
  return label;
}

// Widens [lo, hi] to hold the finite ones of `values`.
void widen_range(double& lo, double& hi, const std::vector<double>& values) {
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

PlotAxis time_axis(const Recording& recording) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  widen_range(lo, hi, recording.t);
  if (lo > hi) lo = hi = 0;
  return nice_axis(lo, hi, 0.0, 8);
}

// The value axis of one quantity of a robot: its data and its finite limits, so that the
// limit lines are always in view.
PlotAxis value_axis(const RobotTrack& robot, std::size_t quantity) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const JointTrack& joint : robot.joints) {
    widen_range(lo, hi, joint.*kQuantities[quantity].samples);
    widen_range(lo, hi, limits_of(joint, quantity));
  }
  if (lo > hi) lo = hi = 0;
  return nice_axis(lo, hi, 0.05, 5);
}

struct PlotFrame {
  double top;
  PlotAxis time, value;
  double x(double t) const { return kPlotLeft + (t - time.lo) / (time.hi - time.lo) * kPlotWidth; }
  double y(double v) const { return top + kPlotHeight - (v - value.lo) / (value.hi - value.lo) * kPlotHeight; }
};

void append_axes(std::string& svg, const PlotFrame& frame, const Quantity& quantity) {
  const double bottom = frame.top + kPlotHeight;
  const double right = kPlotLeft + kPlotWidth;
  svg += "<rect x=\"";
  append_px(svg, kPlotLeft);
  svg += "\" y=\"";
  append_px(svg, frame.top);
  svg += "\" width=\"";
  append_px(svg, kPlotWidth);
  svg += "\" height=\"";
  append_px(svg, kPlotHeight);
  svg += "\" fill=\"#ffffff\" stroke=\"#868e96\"/>\n";
  for (double v : axis_ticks(frame.value)) {
    const double y = frame.y(v);
    append_line(svg, kPlotLeft, y, right, y, "stroke=\"#e9ecef\"");
    append_line(svg, kPlotLeft - 5, y, kPlotLeft, y, "stroke=\"#868e96\"");
    append_text(svg, kPlotLeft - 8, y + 4, "text-anchor=\"end\"", tick_label(v, frame.value));
  }
  for (double t : axis_ticks(frame.time)) {
    const double x = frame.x(t);
    append_line(svg, x, frame.top, x, bottom, "stroke=\"#e9ecef\"");
    append_line(svg, x, bottom, x, bottom + 5, "stroke=\"#868e96\"");
    append_text(svg, x, bottom + 18, "text-anchor=\"middle\"", tick_label(t, frame.time));
  }
  std::string caption(quantity.name);
  caption += " [";
  caption += quantity.unit;
  caption += ']';
  append_text(svg, kPlotLeft, frame.top - 8, "font-weight=\"bold\"", caption);
  // The unit again along the value axis, where a reader's eye is when reading a tick.
  const double label_x = kPlotLeft - 62, label_y = frame.top + kPlotHeight / 2;
  std::string rotate = "text-anchor=\"middle\" fill=\"#495057\" transform=\"rotate(-90 ";
  append_px(rotate, label_x);
  rotate += ' ';
  append_px(rotate, label_y);
  rotate += ")\"";
  append_text(svg, label_x, label_y, rotate, quantity.unit);
  append_text(svg, right, bottom + 36, "text-anchor=\"end\" fill=\"#495057\"", "time [s]");
}

// Joints often share limits (+-2 pi): each joint's dashes take their own slot of a common
// period, so coinciding limit lines show every joint's colour instead of the last one drawn.
std::string dash_attributes(std::size_t joint, std::size_t joints) {
  constexpr int kDash = 7;
  const std::size_t gap = joints > 1 ? kDash * (joints - 1) : 5;
  std::string attributes = "stroke-dasharray=\"";
  attributes += std::to_string(kDash);
  attributes += ' ';
  attributes += std::to_string(gap);
  attributes += "\" stroke-dashoffset=\"";
  attributes += std::to_string(kDash * joint);
  attributes += '"';
  return attributes;
}

void append_limit_lines(std::string& svg, const PlotFrame& frame, const RobotTrack& robot, std::size_t j,
                        std::size_t quantity) {
  for (double limit : limits_of(robot.joints[j], quantity)) {
    std::string attributes = "class=\"limit\" stroke=\"";
    attributes += joint_colour(j);
    attributes += "\" stroke-width=\"1.4\" ";
    attributes += dash_attributes(j, robot.joints.size());
    const double y = frame.y(limit);
    append_line(svg, kPlotLeft, y, kPlotLeft + kPlotWidth, y, attributes);
  }
}

void append_polyline(std::string& svg, const PlotFrame& frame, const std::vector<double>& t,
                     const std::vector<double>& values, const JointTrack& joint, const std::string& colour) {
  svg += "<polyline class=\"joint\" data-joint=\"";
  append_escaped(svg, joint.name);
  svg += "\" fill=\"none\" stroke=\"";
  svg += colour;
  svg += "\" stroke-width=\"1.4\" stroke-linejoin=\"round\" points=\"";
  std::size_t drawn = 0, last = 0;
  for (std::size_t i : decimate_min_max(values, kJointsSvgPointBudget)) {
    if (!std::isfinite(t[i])) continue;
    if (drawn++ > 0) svg += ' ';
    last = i;
    append_px(svg, frame.x(t[i]));
    svg += ',';
    append_px(svg, frame.y(values[i]));
  }
  svg += "\"/>\n";
  // A line through one point draws nothing.
  if (drawn != 1) return;
  svg += "<circle class=\"single-sample\" cx=\"";
  append_px(svg, frame.x(t[last]));
  svg += "\" cy=\"";
  append_px(svg, frame.y(values[last]));
  svg += "\" r=\"3\" fill=\"";
  svg += colour;
  svg += "\"/>\n";
}

void append_legend(std::string& svg, const RobotTrack& robot, double top) {
  append_text(svg, kLegendLeft, top - 8, "font-weight=\"bold\"", "joints");
  double y = top + 8;
  for (std::size_t j = 0; j < robot.joints.size(); ++j, y += kLegendRow) {
    std::string stroke = "stroke=\"";
    stroke += joint_colour(j);
    stroke += "\" stroke-width=\"3\"";
    append_line(svg, kLegendLeft, y, kLegendLeft + 22, y, stroke);
    append_text(svg, kLegendLeft + 28, y + 4, "", robot.joints[j].name);
  }
  append_text(svg, kLegendLeft, y + 8, "fill=\"#495057\"", "dashed: limits");
}

double legend_height(const RobotTrack& robot) {
  return 8 + static_cast<double>(robot.joints.size() + 1) * kLegendRow;
}

double robot_block_height(const RobotTrack& robot) {
  return kRobotHeader + std::max(3 * kPlotStride, legend_height(robot)) + kRobotGap;
}

void append_robot(std::string& svg, const Recording& recording, const RobotTrack& robot, double top) {
  std::string heading = "robot '";
  heading += robot.name;
  heading += "' (";
  heading += robot.model.empty() ? "model not given" : robot.model;
  heading += "), ";
  heading += std::to_string(robot.joints.size());
  heading += robot.joints.size() == 1 ? " joint" : " joints";
  append_text(svg, 16, top + 18, "font-size=\"16\" font-weight=\"bold\"", heading);
  const double first_plot = top + kRobotHeader;
  append_legend(svg, robot, first_plot);
  const PlotAxis time = time_axis(recording);
  for (std::size_t quantity = 0; quantity < kQuantities.size(); ++quantity) {
    const PlotFrame frame{first_plot + static_cast<double>(quantity) * kPlotStride, time, value_axis(robot, quantity)};
    append_axes(svg, frame, kQuantities[quantity]);
    for (std::size_t j = 0; j < robot.joints.size(); ++j) append_limit_lines(svg, frame, robot, j, quantity);
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
      const JointTrack& joint = robot.joints[j];
      append_polyline(svg, frame, recording.t, joint.*kQuantities[quantity].samples, joint, joint_colour(j));
    }
  }
}

std::string subtitle(const Recording& recording) {
  const std::size_t taken = recording.samples_taken > 0 ? recording.samples_taken : recording.t.size();
  std::string text = std::to_string(taken);
  text += taken == 1 ? " sample" : " samples";
  if (!recording.t.empty()) {
    text += " from ";
    append_general(text, recording.t.front(), 6);
    text += " s to ";
    append_general(text, recording.t.back(), 6);
    text += " s";
  }
  text += ", one every ";
  text += std::to_string(recording.decimation);
  text += " control cycle(s) of ";
  append_general(text, recording.cycle, 6);
  text += " s";
  return text;
}

}  // namespace

std::string joints_svg(const Recording& recording) {
  require_joint_samples(recording, "joints.svg", true);
  double height = kTitleHeight;
  for (const RobotTrack& robot : recording.robots) height += robot_block_height(robot);
  if (recording.robots.empty()) height += 40;

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  append_px(svg, kWidth);
  svg += "\" height=\"";
  append_px(svg, height);
  svg += "\" viewBox=\"0 0 ";
  append_px(svg, kWidth);
  svg += ' ';
  append_px(svg, height);
  svg += "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#212529\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";

  std::string title = "scene '";
  title += recording.scene;
  title += "': joint position, velocity and acceleration";
  append_text(svg, 16, 28, "font-size=\"20\" font-weight=\"bold\"", title);
  append_text(svg, 16, 48, "fill=\"#495057\"", subtitle(recording));

  double top = kTitleHeight;
  for (const RobotTrack& robot : recording.robots) {
    append_robot(svg, recording, robot, top);
    top += robot_block_height(robot);
  }
  if (recording.robots.empty()) append_text(svg, 16, top + 20, "font-size=\"16\"", "no robots in this scene");
  svg += "</svg>\n";
  return svg;
}

void write_joints_svg(const Recording& recording, const std::string& path) {
  const std::string svg = joints_svg(recording);
  write_output_file(path, "joints.svg", [&](std::ostream& out) { out << svg; });
}

}  // namespace centric::app
