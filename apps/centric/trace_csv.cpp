#include "centric/trace_csv.hpp"

#include "centric/error.hpp"
#include "centric/number_text.hpp"
#include "centric/output_file.hpp"
#include "centric/recording_checks.hpp"

#include <array>
#include <vector>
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

std::string comment_lines(const Recording& recording, int every) {
  std::string text = "# centric trace of scene '";
  append_comment_text(text, recording.scene);
  text += "': every ";
  text += std::to_string(every);
  text += " control cycle(s) of ";
  append_general(text, recording.cycle, kDigits);
  text += " s\n# fixed bodies (one pose each, not in the rows; x y z qw qx qy qz):";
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
  text += "\n# bodies that come and go (the timeline's):";
  bool any_passing = false;
  for (const BodyTrack& body : recording.bodies) {
    if (body.present.empty() && !body.comes_and_goes) continue;
    text += any_passing ? "; " : " ";
    any_passing = true;
    append_comment_text(text, body.name);
  }
  if (!any_passing) text += " none";
  text += "\n# a row per sample: t, every robot's joints, then body,x,y,z,qw,qx,qy,qz,present for each moving "
          "body whose pose or presence changed since the row before (every one in the first row)\n";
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
  line += ",body";
  for (std::string_view component : kPoseColumns) {
    line += ',';
    line += component;
  }
  line += ",present\n";
  return line;
}

void require_samples(const Recording& recording) {
  require_joint_samples(recording, kOutput, false);
  require_pose_samples(recording, kOutput);
}

}  // namespace

TraceCsvWriter::TraceCsvWriter(const Recording& layout, int every, std::ostream& out) : out_(&out) {
  for (const BodyTrack& body : layout.bodies) {
    if (!has_pose_columns(body)) continue;
    std::string name;
    append_field(name, body.name);
    bodies_.push_back({&body - layout.bodies.data(), std::move(name)});
  }
  last_.resize(bodies_.size());
  last_present_.resize(bodies_.size(), 1);
  out << comment_lines(layout, every) << header_line(layout);
}

void TraceCsvWriter::row(double t, std::span<const double> joints, std::span<const PoseSample> poses,
                         std::span<const char> present) {
  line_.clear();
  append_general(line_, t, kDigits);
  for (double q : joints) {
    line_ += ',';
    append_general(line_, q, kDigits);
  }
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const auto b = static_cast<std::size_t>(bodies_[k].index);
    const PoseSample& pose = poses[b];
    const char there = b < present.size() ? present[b] : 1;
    if (rows_ > 0 && pose == last_[k] && there == last_present_[k]) continue;
    last_[k] = pose;
    last_present_[k] = there;
    line_ += ',';
    line_ += bodies_[k].name;
    for (double value : pose) {
      line_ += ',';
      append_general(line_, value, kDigits);
    }
    line_ += there ? ",1" : ",0";
  }
  line_ += '\n';
  out_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
  ++rows_;
}

void write_trace_csv(const Recording& recording, std::ostream& out) {
  require_samples(recording);
  TraceCsvWriter writer(recording, recording.decimation, out);
  std::vector<double> joints;
  std::vector<PoseSample> poses(recording.bodies.size());
  std::vector<char> present(recording.bodies.size(), 1);
  for (std::size_t sample = 0; sample < recording.t.size(); ++sample) {
    joints.clear();
    for (const RobotTrack& robot : recording.robots)
      for (const JointTrack& joint : robot.joints) joints.push_back(joint.q[sample]);
    for (std::size_t b = 0; b < recording.bodies.size(); ++b) {
      const BodyTrack& body = recording.bodies[b];
      if (!has_pose_columns(body)) continue;
      poses[b] = pose_at(body, sample);
      present[b] = body.present.empty() ? 1 : body.present[sample];
    }
    writer.row(recording.t[sample], joints, poses, present);
  }
}

void write_trace_csv(const Recording& recording, const std::string& path) {
  // A recording that cannot be written must not leave an empty file behind.
  require_samples(recording);
  write_output_file(path, "trace.csv", [&](std::ostream& out) { write_trace_csv(recording, out); });
}

}  // namespace centric::app
