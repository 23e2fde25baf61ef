// SimControl: the embedded, kinematic RobotControl. A fixed control cycle (1 kHz by default) on
// its own thread, either as fast as possible on the world's SimulatedClock or paced to wall time.
//
// Each cycle, at control time t = t0 + k * cycle (t0: the world clock at construction):
//   1. executions submitted since the last cycle start (their first cycle is this one, where
//      they sample their trajectories at 0); stop/cancel requests are applied; injected faults
//      whose time has come fail the executions they hit;
//   2. every running trajectory is sampled at its own time (t - start), the joint states of all
//      robots that changed go into the frame graph in one atomic batch (a reader never sees two
//      robots from different cycles) and the world's SimulatedClock is set to t;
//   3. gripper actions and waits whose time is up complete (grip/release run here, on the
//      control thread); executions that ended get their final status;
//   4. then, with no lock held: the cycle observers (on_cycle), then the on_done observers of
//      the executions that ended. Both run on the control thread before the next cycle, so a
//      submission made from an observer starts exactly at the next cycle.
//
// As fast as possible, control time advances only while there is work (running or submitted
// executions); an idle control blocks and burns neither time nor CPU. Runs are deterministic as
// long as submissions happen while the control is idle or from observers (a submission from
// another thread while it runs starts at whichever cycle comes next). Paced, cycle k wakes at an
// absolute deadline; a cycle that ends after the next deadline is an overrun (counted), and the
// next cycle then runs at once: each cycle always advances exactly one cycle of motion, so
// control time never skips or doubles, it falls behind wall time instead.
//
// While a robot is registered the control is the writer of its joints: its state at add() is
// where its first trajectory must start. A fault (injected for tests) holds every robot of the
// failed executions where the last cycle left it, at rest; executions on a faulted robot are
// refused until reset_faults(). Destroying the control cancels what still runs (robots stay
// where they are) and tells the observers on the destroying thread.
//
// Observers must not throw, nor wait for executions or for idle (they run on the control
// thread). A Gripper's state changes on the control thread: read it after the actuation ended.
#pragma once

#include "centric/control/cycle_statistics.hpp"
#include "centric/control/robot_control.hpp"

#include <functional>
#include <memory>

namespace centric {

enum class Pacing { as_fast_as_possible, wall_time };

struct SimControlOptions {
  double cycle = 1e-3;  // [s]
  Pacing pacing = Pacing::as_fast_as_possible;
  /// Largest deviation [rad or m] of an axis from its commanded position; chosen: 0.01, about
  /// 1 mm at a 0.1 m lever, where industrial drives typically trip.
  double following_error_limit = 0.01;
  /// Wall-time pacing: > 0 asks for SCHED_FIFO at this priority; silently normal otherwise.
  int realtime_priority = 0;
};

class SimControl final : public RobotControl {
 public:
  using CycleObserver = std::function<void(double t)>;

  /// Paced runs need no SimulatedClock (one is kept at control time if the world has one); as
  /// fast as possible needs it (ControlError otherwise, also for a cycle that is not finite > 0).
  explicit SimControl(World& world, SimControlOptions options = {});
  ~SimControl() override;
  SimControl(const SimControl&) = delete;
  SimControl& operator=(const SimControl&) = delete;

  /// Registers a robot of this world (ControlError if already known). Its current joint values
  /// become its commanded state, at rest.
  void add(const Robot& robot);
  /// Registers a gripper (ControlError if known or if its actuation time is not finite).
  void add(Gripper& gripper);

  using RobotControl::execute;
  Execution execute(std::span<const RobotMotion> motions) override;
  Execution continue_with(const Execution& running, double at, std::span<const RobotMotion> motions) override;
  Execution actuate(Gripper& gripper, GripperAction action, const PhysicalObject* object = nullptr,
                    const std::string& site = {}, FrameId onto = {}) override;
  Execution wait(double seconds) override;
  ControlHold hold() override;
  /// stop/cancel: pending executions end at the next cycle without moving; a wait ends at the
  /// next cycle; a gripper action ends there without acting. ControlError for a handle of
  /// another control.
  void stop(const Execution& execution) override;
  void cancel(const Execution& execution) override;

  RobotState state(const Robot& robot) const override;
  double now() const override;
  double cycle() const override;

  /// Calls observer(t) after every cycle's frame-graph update (see above), from the next cycle
  /// on; returns an id for remove_cycle_observer. From any thread, also from an observer.
  int on_cycle(CycleObserver observer);
  /// Once this returns (on a thread other than the control's) the observer is not running and
  /// is not called again.
  void remove_cycle_observer(int id);
  /// Blocks until no execution is pending or running and the last cycle's observers ran.
  /// ControlError on the control thread.
  void wait_idle() const;
  bool idle() const;

  // --- fault injection (tests) ---------------------------------------------------------------
  /// At the first cycle at or after control time t [s]: a drive fault of the robot (of one
  /// axis, or of the drive as a whole if axis < 0).
  void inject_drive_fault(const Robot& robot, double t, int axis = -1);
  /// Emergency stop: every robot faulted, every running execution failed.
  void inject_emergency_stop(double t);
  /// From t on the actual position of the axis deviates from the commanded one by `error`
  /// [rad or m] (the frame graph shows the actual one); beyond options.following_error_limit
  /// the robot faults.
  void inject_following_error(const Robot& robot, int axis, double error, double t);
  /// Clears active faults, deviations and injections not yet due; the frame graph shows the
  /// commanded positions again.
  void reset_faults();
  /// A fault found outside the control (a physics plant: tracking error, torque saturation, a
  /// dropped piece): at the next cycle the robot faults as by a drive fault and its execution
  /// fails with `reason`. From any thread, also from an observer.
  void report_fault(const Robot& robot, std::string reason);

  // --- timing ---------------------------------------------------------------------------------
  CycleStatistics statistics() const;
  void reset_statistics();
  /// Whether the control thread runs under SCHED_FIFO.
  bool realtime_scheduling() const;

  struct Impl;  // defined in the library's sources

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace centric
