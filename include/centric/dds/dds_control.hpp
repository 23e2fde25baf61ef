// DdsControl: a RobotControl whose robots and grippers are hosted by a controller on a DDS domain
// (`centric serve`, ControllerHost, or a ROS 2 joint_trajectory_controller: docs/ros2.md).
//
// The clock is the local SimControl `clock`, paced at wall time (the remote controller runs at
// wall time too): now() and cycle() are its, waits run on it, and DdsControl does all its work in
// its cycle observer, so observers of executions are told on that control's thread between two
// cycles, as with SimControl. At every cycle it takes the joint states that arrived, writes them
// into the world's frame graph (the world model follows the remote robots), sends what was
// submitted and judges the running executions:
//   - a motion is sent whole, as one JointTrajectory per robot sampled at the cycle; a single
//     robot's starts at once, several submitted together (one execute(), or while a hold lives)
//     get one start stamp a little ahead of the controller's clock, so they start at one cycle;
//   - it succeeds once its planned duration has passed on the controller's clock (the joint
//     states' stamps) since it was sent and every robot's joint state is at the trajectory's
//     end, at rest; it fails when a robot's joint state
//     stays away for state_timeout ("no joint state from 'left' for 100 ms") or when the end is
//     not reached within end_allowance of the plan on the controller's clock (the controller
//     refused it); then
//     it also sends the empty trajectory, for a controller that still hears this side;
//   - stop()/cancel() send the empty trajectory (the controller stops within limits); the
//     execution ends once the robots' joint states show them at rest;
//   - a gripper action is sent on rt/<gripper>/command; when the controller reports success the
//     local Gripper grips or releases too, so the world model holds what the remote one holds.
// The world model's frames go out on /tf and /tf_static (tf2_msgs/TFMessage: docs/ros2.md).
// A thread of its own sends a heartbeat every 20 ms while the control lives, by which the
// controller stops its robots when this side goes silent (killed, or the network gone).
// state() is the last joint state (qdd 0: joint states carry none); a robot whose joint state is
// overdue shows the reason in RobotState::fault.
#pragma once

#include "centric/control/sim_control.hpp"
#include "centric/dds/joint_names.hpp"

#include <memory>
#include <string>
#include <vector>

namespace centric::dds {

struct DdsControlOptions {
  int domain = 0;
  double state_timeout = 0.1;    // [s] without a robot's joint state before its command fails
  double connect_timeout = 5.0;  // [s] the constructor waits for every robot's first joint state
  double start_delay = 0.02;     // [s] ahead of the controller's clock for a common start
  double end_allowance = 1.0;    // [s] after the planned end before a motion fails
  std::string name = "centric";  // the commander's name in its heartbeats
  /// [1/s of wall time] the cell's moving frames on /tf (its fixed ones on /tf_static, sent
  /// again when they change); 0: neither.
  double tf_rate = 50.0;
  /// A driver's joint names per robot (the scene's `joint_names`); others "<robot>_<joint>".
  JointNameMap joint_names;
};

class DdsControl final : public RobotControl {
 public:
  /// ControlError if DDS refuses the domain, or if a robot's joint state does not arrive within
  /// connect_timeout (naming the robot and the domain).
  DdsControl(World& world, SimControl& clock, std::vector<const Robot*> robots, std::vector<Gripper*> grippers,
             DdsControlOptions options);
  /// Stops what still moves (the empty trajectory) and cancels what runs.
  ~DdsControl() override;
  DdsControl(const DdsControl&) = delete;
  DdsControl& operator=(const DdsControl&) = delete;

  using RobotControl::execute;
  Execution execute(std::span<const RobotMotion> motions) override;
  Execution actuate(Gripper& gripper, GripperAction action, const PhysicalObject* object = nullptr,
                    const std::string& site = {}, FrameId onto = {}) override;
  Execution wait(double seconds) override;
  ControlHold hold() override;
  void stop(const Execution& execution) override;
  void cancel(const Execution& execution) override;

  RobotState state(const Robot& robot) const override;
  double now() const override;
  double cycle() const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace centric::dds
