// Recorder: samples a running scene for its outputs, in memory bounded by the cell rather than
// by the run's length. Every control cycle it checks every robot's joint state against its
// limits (counting violations) and adds it to joints.svg's envelope; every `trace_every` cycles
// it writes a trace.csv row (to a stream given before the start: the joints, and the bodies that
// moved); every `replay_every` cycles it keeps a replay sample: the joint states, and the pose
// of each body that moved since the sample before. Bodies: each robot's chain (base, links,
// flange), grippers, workpieces, fixtures, obstacles and scene frames with their shapes.
// Workpieces' poses come from the world model, or from a pose source (a physics simulation,
// where the pieces are where it has them).
#pragma once

#include "centric/joint_envelope.hpp"
#include "centric/recording.hpp"
#include "centric/replay_html.hpp"
#include "centric/sample_spill.hpp"
#include "centric/trace_csv.hpp"
#include "centric/scene/scene_cell.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <ostream>
#include <optional>
#include <string>

namespace centric::app {

/// A joint state outside its limits at one cycle.
struct LimitViolation {
  double t = 0;
  std::string robot, joint, quantity;  // quantity: "position", "velocity", "acceleration"
  double value = 0, limit = 0;
};

class Recorder {
 public:
  /// `replay_every` is rounded to a multiple of `trace_every`, as the replay samples the trace.
  Recorder(scene::SceneCell& scene, int trace_every, int replay_every);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Before start(): trace.csv's rows go to `out` while the run goes on (it must outlive the
  /// recording); without one no trace is written.
  void set_trace(std::ostream& out) { trace_out_ = &out; }
  /// Records the state now (before the run starts) and then every cycle of the scene's control.
  void start();
  /// Stops recording (from a thread other than the control's); records the final state.
  void stop();

  /// The step running now, for the replay's caption (index into the task's steps, -1: none).
  void set_step(int step) { step_.store(step); }
  void set_step_texts(std::vector<std::string> texts) { recording_.commands = std::move(texts); }
  /// Where a workpiece is now, if the source knows (called on the control thread at every sample).
  using PoseSource = std::function<std::optional<Pose>(const PhysicalObject& workpiece)>;
  /// Before start().
  void set_workpiece_poses(PoseSource source) { pose_source_ = std::move(source); }

  std::size_t violation_count() const { return violation_count_; }
  /// The first violations found (at most 20), for the error report.
  const std::vector<LimitViolation>& violations() const { return violations_; }

  /// The replay's layout: robots, bodies, shapes, meshes, step texts, fixed bodies' poses; the
  /// samples are in replay_tracks().
  const Recording& layout() const { return recording_; }
  /// The replay's samples (every `replay_every` cycles and the last; bodies where they moved),
  /// kept out of memory while the run goes on.
  const ReplayTracks& replay_tracks() const;
  /// joints.svg's samples: every cycle's joint states, thinned to their extremes.
  Recording joint_recording() const { return centric::app::joint_recording(recording_, envelope_); }

 private:
  void read_states();
  void on_cycle(double t);
  void sample(double t, bool trace, bool replay);
  void read_poses();
  void find_resting();
  void keep_replay_sample(double t);
  class Tracks;
  void write_trace_row(double t);
  void check_limits(double t);

  scene::SceneCell* scene_;
  int trace_every_, replay_every_;
  std::ostream* trace_out_ = nullptr;
  std::unique_ptr<TraceCsvWriter> trace_;
  JointEnvelope envelope_;
  std::unique_ptr<SampleSpill> spill_;  // track 0: times; then every joint; then the bodies
  std::size_t first_body_track_ = 0;
  std::unique_ptr<Tracks> tracks_;
  std::vector<PoseSample> kept_;        // per body: the last pose the replay kept
  std::vector<std::uint32_t> kept_at_;  // and the sample it was kept at (kNone: none yet)
  std::uint32_t replay_samples_ = 0;
  double last_replay_t_ = -1;
  std::vector<double> joint_values_;  // of the cycle being recorded: q, qd, qdd per joint
  std::vector<std::size_t> joint_offset_, joint_count_;  // per robot: where its values are in it
  std::vector<PoseSample> poses_;     // of the sample being recorded, per body
  std::vector<char> present_;         // the same, 1 where the body is in the cell
  std::vector<char> resting_;         // per body: at rest (see find_resting) since revision_
  std::uint64_t revision_ = ~std::uint64_t{0};  // the frame tree's structure_revision then
  std::vector<double> trace_joints_;  // a trace row's joint positions
  double last_sample_t_ = -1;
  long cycles_ = 0;
  int observer_ = -1;
  std::atomic<int> step_{-1};
  Recording recording_;
  std::vector<FrameId> body_frames_;  // invalid for bodies that come and go (timeline obstacles)
  std::vector<const PhysicalObject*> workpieces_;  // per body: the workpiece it shows, or null
  PoseSource pose_source_;
  std::vector<std::pair<std::size_t, std::string>> passing_;  // those: body index, object name
  // Per entry of passing_, read again when the frame tree changed: the object (null while it is
  // not in the cell) and whether it rests (a chain of fixed relations to the world).
  std::vector<std::pair<const PhysicalObject*, bool>> passing_now_;
  std::vector<RobotState> states_;  // of the cycle being recorded, one per robot
  std::size_t violation_count_ = 0;
  std::vector<LimitViolation> violations_;
};

}  // namespace centric::app
