// What DdsControl keeps: the remote robots with their last joint states, the executions on their
// way (submitted, sent, stopping), the topics. One mutex guards all of it; the clock's cycle
// observer does the work, the RobotControl calls only queue.
#pragma once

#include "centric/control/execution_state.hpp"
#include "centric/dds/dds_control.hpp"
#include "centric/robot/model_limits.hpp"

#include "dds/participant.hpp"
#include "dds/transform_publisher.hpp"
#include "dds/wire.hpp"

#include <condition_variable>
#include <mutex>
#include <string_view>
#include <thread>
#include <unordered_map>

namespace centric::dds {

struct RemoteRobot {
  const Robot* robot;
  std::vector<std::string> joints;
  std::vector<JointLimits> limits;
  Entity trajectories;
  bool heard = false, changed = false;
  bool in_message = false;       // named by the joint state being read
  JointVector q, qd;
  double stamp = 0;              // the controller's time of the last joint state [s]
  long long received_ns = 0;     // steady clock at its arrival
  const ExecutionState* busy = nullptr;  // the execution it is part of
};

struct RemoteGripper {
  Gripper* gripper;
  Entity commands, results;
};

struct Run {
  std::shared_ptr<ExecutionState> state;
  bool motion = true;
  // A motion: its robots and trajectories.
  std::vector<std::size_t> robots;
  std::vector<Trajectory> trajectories;
  double duration = 0;
  // A gripper action.
  std::size_t gripper = 0;
  uint32_t id = 0;
  GripperAction action = GripperAction::grip;
  const PhysicalObject* object = nullptr;
  std::string site;
  FrameId onto;
  // Progress.
  long long sent_ns = 0;  // 0 while not yet sent
  double sent_stamp = 0;  // the controller's time [s] when it was sent (its last joint state's)
  long long stop_ns = 0;  // when stop/cancel was asked (0: not)
  ExecutionStatus stop_status = ExecutionStatus::stopped;
};

// Wire names looked up as they arrive (char*), without a std::string made per joint and message.
struct NameHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

struct DdsControl::Impl {
  World& world;
  SimControl& clock;
  DdsControlOptions options;
  Participant participant;
  std::vector<RemoteRobot> robots;
  std::vector<RemoteGripper> grippers;
  std::unordered_map<std::string, std::pair<std::size_t, int>, NameHash, std::equal_to<>>
      joint_index;  // wire name -> robot, axis
  std::vector<FrameId> edit_frames;  // write_world's edit, kept from cycle to cycle
  std::vector<double> edit_values;
  Entity joint_states, heartbeats;

  mutable std::mutex mutex;
  std::vector<Run> runs;  // submitted, sent or stopping
  int holds = 0;
  uint32_t next_id = 1;
  std::mutex beat_mutex;
  std::condition_variable beat_wake;
  bool beat_stop = false;
  std::thread beats;
  int observer = -1;
  std::unique_ptr<TransformPublisher> transforms;  // null with tf_rate 0
  Execution keep_alive;  // a wait on the clock that keeps it cycling while runs are on their way

  void keep_cycling();  // starts keep_alive unless it runs
  // The joint states that arrived, into the world model too: the clock cycles only while there
  // is work, and a robot moved while none ran (a controller started again) must show there.
  void refresh() {
    take_joint_states(steady_ns());
    write_world();
  }

  Impl(World& w, SimControl& c, DdsControlOptions o) : world(w), clock(c), options(std::move(o)), participant(options.domain) {}

  std::size_t robot_index(const Robot& robot) const;  // ControlError if not ours
  // No joint state from `r` within the state timeout, judged at cycles: the silence counts from
  // the cycle that took the last state (up to a cycle after it arrived), and it is overdue at the
  // last cycle before the timeout would pass, so a loss is reported within the timeout of the last
  // state's arrival, not up to two cycles on.
  bool overdue(const RemoteRobot& r, long long now_ns) const {
    return static_cast<double>(now_ns - r.received_ns) * 1e-9 + 2.0 * clock.cycle() > options.state_timeout;
  }
  void take_joint_states(long long now_ns);
  void write_world();
  void connect();
  // The cycle's work; returns the executions that ended, to be told with no lock held.
  std::vector<std::shared_ptr<ExecutionState>> on_cycle(double t, long long now_ns);
  void send(std::vector<Run*>& unsent, double t, long long now_ns);
  void send_stop(const Run& run);
  void take_grip_results(std::vector<std::shared_ptr<ExecutionState>>& ended, double t);
  void judge(Run& run, double t, long long now_ns, std::vector<std::shared_ptr<ExecutionState>>& ended);
  void beat();  // the heartbeat thread
  void finish(Run& run, ExecutionStatus status, std::string reason, double t,
              std::vector<std::shared_ptr<ExecutionState>>& ended);
  Run* find(const Execution& e);
};

}  // namespace centric::dds
