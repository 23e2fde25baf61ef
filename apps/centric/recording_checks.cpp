#include "centric/recording_checks.hpp"

#include "centric/error.hpp"

#include <string>

namespace centric::app {
namespace {

[[noreturn]] void throw_mismatch(std::string_view output, std::string_view kind, std::string_view track,
                                 std::string_view what, std::size_t have, std::size_t want) {
  std::string message(output);
  message += ": ";
  message += kind;
  message += " track '";
  message += track;
  message += "' has ";
  message += std::to_string(have);
  message += ' ';
  message += what;
  message += ", expected ";
  message += std::to_string(want);
  message += kind == "fixed body" ? " (a fixed body has one pose)" : " (one per sample time)";
  throw Error(message);
}

}  // namespace

void require_joint_samples(const Recording& recording, std::string_view output, bool with_derivatives) {
  const std::size_t n = recording.t.size();
  for (const RobotTrack& robot : recording.robots) {
    for (const JointTrack& joint : robot.joints) {
      std::string track = robot.name;
      track += '.';
      track += joint.name;
      if (joint.q.size() != n) throw_mismatch(output, "joint", track, "positions", joint.q.size(), n);
      if (!with_derivatives) continue;
      if (joint.qd.size() != n) throw_mismatch(output, "joint", track, "velocities", joint.qd.size(), n);
      if (joint.qdd.size() != n) throw_mismatch(output, "joint", track, "accelerations", joint.qdd.size(), n);
    }
  }
}

void require_pose_samples(const Recording& recording, std::string_view output) {
  for (const BodyTrack& body : recording.bodies) {
    if (!body.fixed && !body.at.empty()) {
      // Stored where it moved: a pose per entry, the entries ascending from sample 0.
      bool ordered = body.at.front() == 0 && body.at.back() < recording.t.size();
      for (std::size_t k = 1; ordered && k < body.at.size(); ++k) ordered = body.at[k - 1] < body.at[k];
      if (!ordered || body.poses.size() != body.at.size())
        throw_mismatch(output, "body", body.name, "poses", body.poses.size(), body.at.size());
      continue;
    }
    const std::size_t want = body.fixed ? 1 : recording.t.size();
    if (body.poses.size() != want)
      throw_mismatch(output, body.fixed ? "fixed body" : "body", body.name, "poses", body.poses.size(), want);
    if (!body.present.empty() && body.present.size() != recording.t.size())
      throw_mismatch(output, "body", body.name, "presence flags", body.present.size(), recording.t.size());
  }
}

}  // namespace centric::app
