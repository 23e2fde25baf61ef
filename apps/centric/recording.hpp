// Recording: what a run of a scene leaves behind for its outputs (trace.csv, joints.svg,
// replay.html): samples of every robot's joint state and of every body's world pose, taken every
// `decimation` control cycles, plus what each body looks like. A body's poses may be stored only
// where it moved (`BodyTrack::at`), so that a long run costs what moves, not what rests. Filled
// on the control thread by the run's cycle observer, read after the run.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace centric::app {

/// x, y, z [m], then the unit quaternion w, x, y, z.
using PoseSample = std::array<double, 7>;

struct JointTrack {
  std::string name;
  double lower = 0, upper = 0;               // position limits [rad or m] (may be +-inf)
  double max_velocity = 0, max_acceleration = 0;  // 0: not given
  std::vector<double> q, qd, qdd;            // one value per sample
};

struct RobotTrack {
  std::string name;
  std::string model;
  std::vector<JointTrack> joints;
  /// The bodies (indices into Recording::bodies) of its chain in order: base, link1 .. linkN,
  /// flange; a viewer draws the arm as segments between consecutive origins.
  std::vector<int> chain;
};

struct ShapeSample {
  enum class Type { box, cylinder, sphere, capsule, mesh } type = Type::box;
  /// box: edge lengths; cylinder, capsule: radius, radius, length; sphere: r, r, r; mesh: scale
  std::array<double, 3> size{};
  PoseSample pose{0, 0, 0, 1, 0, 0, 0};  // in the body's frame
  int mesh = -1;                          // a mesh: index into Recording::meshes
};

/// A triangle mesh as a viewer draws it: vertices (x, y, z each) and triangles (three vertex
/// indices each), unscaled, stored once however many shapes use it.
struct MeshSample {
  std::string path;
  std::vector<float> vertices;
  std::vector<std::uint32_t> triangles;
};

struct BodyTrack {
  std::string name;  // frame name: "ur10e/link3", "gripper", "box1", "table"
  /// "link", "gripper", "workpiece", "fixture", "obstacle", "frame"
  std::string kind;
  std::vector<ShapeSample> shapes;
  bool fixed = false;            // a body that never moves has one pose sample
  std::vector<PoseSample> poses;  // one per sample (or one if fixed, or one per entry of `at`)
  /// Empty: `poses` has one pose per sample. Else the sample index of each pose, ascending from
  /// 0: the body is at poses[k] from sample at[k] until the next entry (it rests in between).
  std::vector<std::uint32_t> at;
  /// For a body that comes and goes (an obstacle of the scene's timeline): 1 where it was in the
  /// cell at a sample, 0 where not (its pose there is the one it had or will have). Empty: always.
  std::vector<char> present;
  /// A body of the scene's timeline, whose `present` may not be filled yet (a run's layout).
  bool comes_and_goes = false;
};

/// The body's pose at sample `i` (its last stored pose at or before it).
inline const PoseSample& pose_at(const BodyTrack& body, std::size_t i) {
  if (body.fixed) return body.poses.front();
  if (body.at.empty()) return body.poses[i];
  const auto it = std::upper_bound(body.at.begin(), body.at.end(), static_cast<std::uint32_t>(i));
  return body.poses[static_cast<std::size_t>(it - body.at.begin()) - 1];
}

struct Recording {
  std::string scene;
  double cycle = 1e-3;  // control cycle [s]
  int decimation = 1;   // a sample every `decimation` cycles
  std::vector<double> t;  // sample times [s]
  /// Samples taken, when `t` keeps only some of them (joints.svg's envelope); 0: t.size().
  std::size_t samples_taken = 0;
  std::vector<RobotTrack> robots;
  std::vector<BodyTrack> bodies;
  std::vector<MeshSample> meshes;
  /// Task progress for a viewer's caption: the command running at each sample (index into
  /// `commands`, -1: none).
  std::vector<std::string> commands;
  std::vector<int> command_at;
};

}  // namespace centric::app
