// SimControl's state, shared by its API (sim_control.cpp) and its control thread
// (sim_control_cycle.cpp). One mutex guards everything below it; the control thread holds it
// through a cycle's work and releases it while it sleeps and while observers run.
#pragma once

#include "centric/control/execution_state.hpp"
#include "centric/control/sim_control.hpp"

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace centric {
namespace control_detail {

struct Job;

struct RobotEntry {
  const Robot* robot = nullptr;
  std::vector<FrameId> links;       // link1 .. linkN
  std::vector<JointLimits> limits;  // from the model, fixed after add()
  JointVector q, qd, qdd;           // commanded at the last cycle
  JointVector deviation;            // injected following error (actual - commanded)
  bool deviates = false;
  Job* job = nullptr;  // the pending or running execution it belongs to (busy)
  bool moving = false;
  bool dirty = false;  // to be written into the frame graph this cycle
  std::string fault;   // non-empty while faulted
};

struct GripperEntry {
  Gripper* gripper = nullptr;
  double actuation = 0.0;  // [s]
  Job* job = nullptr;
};

struct Job {
  enum class Kind { motion, device, wait };
  enum class Request { none, stop, cancel };
  struct Part {
    RobotEntry* robot = nullptr;
    Trajectory trajectory;
    long long cycles = 0;  // cycles after the job's start at which it reaches its end
  };

  Kind kind = Kind::wait;
  std::shared_ptr<ExecutionState> state;
  long long start = -1;  // cycle index of the first cycle (after a stop: of the stop's first)
  long long cycles = 0;  // cycles after `start` at which the job ends
  double planned = 0.0;  // [s] planned duration, for progress and reasons
  Request request = Request::none;
  bool done = false;
  std::vector<Part> parts;
  // Once a stop is planned: path time at each cycle after `start`, and whether the end comes
  // before rest.
  bool stopping = false;
  bool stop_reaches_end = false;
  std::vector<double> path;
  // A hand-over (continue_with): this job starts at cycle `splice_cycle` from where `continues`
  // is then, which ends there as succeeded; until then its robots stay `continues`'s.
  Job* continues = nullptr;
  Job* continued_by = nullptr;
  long long splice_cycle = -1;
  // Gripper action.
  GripperEntry* gripper = nullptr;
  GripperAction action = GripperAction::grip;
  const PhysicalObject* object = nullptr;
  std::string site;
  FrameId onto;
};

struct ScheduledFault {
  enum class Kind { drive, emergency_stop, following_error, reported };
  Kind kind = Kind::drive;
  double time = 0.0;
  RobotEntry* robot = nullptr;
  int axis = -1;
  double error = 0.0;
  std::string reason;  // reported
};

/// First cycle n >= 0 with n * dt >= T: the cycle that sees the end state, as validate() does.
long long cycles_for(double T, double dt);

}  // namespace control_detail

struct SimControl::Impl {
  using RobotEntry = control_detail::RobotEntry;
  using GripperEntry = control_detail::GripperEntry;
  using Job = control_detail::Job;
  using Observers = std::vector<std::pair<int, CycleObserver>>;

  Impl(World& w, SimControlOptions o);

  // --- set at construction ---
  World& world;
  const SimControlOptions options;
  const double dt;
  SimulatedClock* clock;
  const double t0;

  // --- guarded by mutex ---
  mutable std::mutex mutex;
  std::condition_variable work;             // work arrived or shutdown
  mutable std::condition_variable idle_cv;  // became idle
  std::vector<std::unique_ptr<RobotEntry>> robots;
  std::vector<std::unique_ptr<GripperEntry>> grippers;
  std::vector<std::unique_ptr<Job>> inbox, active;
  std::vector<control_detail::ScheduledFault> faults;  // by time
  std::shared_ptr<const Observers> cycle_observers = std::make_shared<const Observers>();
  int next_observer = 0;
  std::vector<std::shared_ptr<ExecutionState>> ended;  // final this cycle, to notify
  std::vector<FrameId> batch_frames;                   // one slot per joint of all robots
  std::vector<double> batch_values;
  long long cycle_index = 0;
  bool shutdown = false;
  int holds = 0;  // live ControlHolds: submissions wait; on simulated time no cycle runs
  bool in_cycle = false;  // from a cycle's start until its observers returned
  CycleStatistics stats;

  // --- lock-free ---
  std::atomic<double> now_t;
  std::atomic<bool> fifo{false};
  std::atomic<std::thread::id> control_thread{};
  std::thread thread;

  // --- API helpers (mutex held) ---
  RobotEntry* find(const Robot* robot) const;
  RobotEntry& entry(const Robot& robot, const char* what) const;
  bool has_work() const { return !inbox.empty() || !active.empty(); }
  /// Whether the loop may run a cycle now (on simulated time a hold stops it).
  bool may_cycle() const { return has_work() && (holds == 0 || options.pacing == Pacing::wall_time); }
  double time_of(long long k) const { return t0 + static_cast<double>(k) * dt; }
  Execution submit(std::unique_ptr<Job> job);
  /// A motion job of `motions` (checked: robots known and distinct, axes, limits), its robots'
  /// entries in `entries`; validation runs without the lock.
  std::unique_ptr<Job> motion_job(std::span<const RobotMotion> motions, std::vector<RobotEntry*>& entries,
                                  const char* what);
  /// The execution given out after shutdown: already cancelled.
  static Execution refused_at_shutdown();
  Job* find_job(const ExecutionState* state) const;
  void request(const Execution& execution, Job::Request r, const char* what);

  // --- control thread (sim_control_cycle.cpp) ---
  void run();
  void run_cycle(long long k);
  void accept(long long k, double t);
  /// Starts the hand-overs due at cycle k (sim_control_splice.cpp); a splice keeps its cycle
  /// under a hold too.
  void accept_splices(long long k, double t);
  void trigger_faults(double t);
  void apply_requests(long long k, double t);
  void advance_motions(long long k, double t);
  void write_frames(double t);
  void advance_devices(long long k, double t);
  /// Ends a job: releases its robots and gripper, sets the final status, queues the notify.
  void finish(Job& job, ExecutionStatus status, std::string reason, double t);
  /// A fault: the job fails; its robots keep their last positions, at rest.
  void fail(Job& job, const std::string& reason, double t);
  void fail_all(const std::string& reason, double t);
  void remove_done();
};

}  // namespace centric
