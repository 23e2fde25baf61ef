#include "centric/trace_csv.hpp"

#include "centric/error.hpp"
#include "centric/number_text.hpp"
#include "centric/output_file.hpp"
#include "centric/recording_checks.hpp"

#include <array>
#include <string_view>

namespace centric::app {
namespace {

constexpr std::string_view kOutput = "trace.csv";
// Enough to reproduce poses to 1e-9 and values to 1e-14 relative, and short for round values.
constexpr int kDigits = 15;
constexpr std::array<std::string_view, 7> kPoseColumns{"x", "y", "z", "qw", "qx", "qy", "qz"};

// A header field, quoted when a name holds CSV's own characters.
void append_field(std::string& line, std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) {
    line += field;
    return;
  }
  line += '"';
  for (char c : field) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

// Names inside a comment line must not end it.
void append_comment_text(std::string& line, std::string_view text) {
  for (char c : text) line += (c == '\n' || c == '\r') ? ' ' : c;
}

// A robot's links follow from its joint positions, so they get no pose columns; fixed bodies
// have their one pose in the comment line.
bool has_pose_columns(const BodyTrack& body) { return !body.fixed && body.kind != "link"; }

std::string comment_lines(const Recording& recording) {
  std::string text = "# centric trace of scene '";
  append_comment_text(text, recording.scene);
  text += "': every ";
  text += std::to_string(recording.decimation);
  text += " control cycle(s) of ";
  append_general(text, recording.cycle, kDigits);
  text += " s\n# fixed bodies (one pose each, not in the columns; x y z qw qx qy qz):";
  bool any_fixed = false;
  for (const BodyTrack& body : recording.bodies) {
    if (!body.fixed) continue;
    text += any_fixed ? "; " : " ";
    any_fixed = true;
    append_comment_text(text, body.name);
    for (double value : body.poses.front()) {
      text += ' ';
      append_general(text, value, kDigits);
    }
  }
  if (!any_fixed) text += " none";
  text += '\n';
  return text;
}

std::string header_line(const Recording& recording) {
  std::string line = "t";
  for (const RobotTrack& robot : recording.robots) {
    for (const JointTrack& joint : robot.joints) {
      line += ',';
      std::string column = robot.name;
      column += '.';
      column += joint.name;
      append_field(line, column);
    }
  }
  for (const BodyTrack& body : recording.bodies) {
    if (!has_pose_columns(body)) continue;
    for (std::string_view component : kPoseColumns) {
      line += ',';
      std::string column = body.name;
      column += '.';
      column += component;
      append_field(line, column);
    }
    if (!body.present.empty()) {
      line += ',';
      append_field(line, body.name + ".present");
    }
  }
  line += '\n';
  return line;
}

void append_row(std::string& line, const Recording& recording, std::size_t sample) {
  append_general(line, recording.t[sample], kDigits);
  for (const RobotTrack& robot : recording.robots) {
    for (const JointTrack& joint : robot.joints) {
      line += ',';
      append_general(line, joint.q[sample], kDigits);
    }
  }
  for (const BodyTrack& body : recording.bodies) {
    if (!has_pose_columns(body)) continue;
    for (double value : body.poses[sample]) {
      line += ',';
      append_general(line, value, kDigits);
    }
    if (!body.present.empty()) line += body.present[sample] ? ",1" : ",0";
  }
  line += '\n';
}

void require_samples(const Recording& recording) {
  require_joint_samples(recording, kOutput, false);
  require_pose_samples(recording, kOutput);
}

}  // namespace

void write_trace_csv(const Recording& recording, std::ostream& out) {
  require_samples(recording);
  out << comment_lines(recording) << header_line(recording);
  std::string line;
  for (std::size_t sample = 0; sample < recording.t.size(); ++sample) {
    line.clear();
    append_row(line, recording, sample);
    out << line;
  }
}

void write_trace_csv(const Recording& recording, const std::string& path) {
  // A recording that cannot be written must not leave an empty file behind.
  require_samples(recording);
  write_output_file(path, "trace.csv", [&](std::ostream& out) { write_trace_csv(recording, out); });
}

}  // namespace centric::app
