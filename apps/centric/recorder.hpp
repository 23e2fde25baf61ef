// Recorder: samples a running scene into a Recording. Every control cycle it checks every
// robot's joint state against its limits (counting violations); every `every` cycles it stores
// the joint states and the world pose of every moving body. Bodies: each robot's chain (base,
// links, flange), grippers, workpieces, fixtures, obstacles and scene frames with their shapes.
// Workpieces' poses come from the world model, or from a pose source (a physics simulation,
// where the pieces are where it has them).
#pragma once

#include "centric/recording.hpp"
#include "centric/scene/scene_cell.hpp"

#include <atomic>
#include <functional>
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
  Recorder(scene::SceneCell& scene, int every);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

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

  const Recording& recording() const { return recording_; }

 private:
  void read_states();
  void on_cycle(double t);
  void sample(double t);
  void check_limits(double t);

  scene::SceneCell* scene_;
  int every_;
  long cycles_ = 0;
  int observer_ = -1;
  std::atomic<int> step_{-1};
  Recording recording_;
  std::vector<FrameId> body_frames_;  // invalid for bodies that come and go (timeline obstacles)
  std::vector<const PhysicalObject*> workpieces_;  // per body: the workpiece it shows, or null
  PoseSource pose_source_;
  std::vector<std::pair<std::size_t, std::string>> passing_;  // those: body index, object name
  std::vector<RobotState> states_;  // of the cycle being recorded, one per robot
  std::size_t violation_count_ = 0;
  std::vector<LimitViolation> violations_;
};

/// Every `factor`-th sample of a recording (and the last), e.g. for a replay at 50 Hz.
Recording decimate(const Recording& recording, int factor);

}  // namespace centric::app
