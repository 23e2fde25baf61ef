// ControllerHost: puts robots and grippers of a SimControl on a DDS domain as a ROS 2
// joint_trajectory_controller would (docs/ros2.md): per robot it takes trajectories on
// rt/<robot>/joint_trajectory and publishes rt/<robot>/controller_state; rt/joint_states
// carries every hosted robot's joints ("<robot>_<joint>"); per gripper rt/<gripper>/command
// and rt/<gripper>/result (centric's own messages).
//
// A trajectory starts at the cycle at or after its header.stamp in the control's time (0: at
// the next cycle); trajectories with one stamp start at one cycle. An empty trajectory stops the
// robot within its limits, as does a commander that sent heartbeats and then went silent for
// commander_timeout. The control should be paced at wall time: it is a controller.
// Everything runs on the control's thread (a cycle observer) but the reception of messages,
// which has a thread of its own.
#pragma once

#include "centric/control/sim_control.hpp"
#include "centric/dds/joint_names.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace centric::dds {

struct HostOptions {
  int domain = 0;
  double joint_state_rate = 500.0;  // [Hz] rt/joint_states and the controller states
  /// [s] without a commander's heartbeat after which moving robots are stopped. chosen: 0.25,
  /// a dozen heartbeats (20 ms apart): a commander on a loaded machine is not taken for dead.
  double commander_timeout = 0.25;
  /// Told what the host refused or did on its own (a bad trajectory, a stop); any thread.
  std::function<void(const std::string&)> log;
  /// A driver's joint names per robot (the scene's `joint_names`); others "<robot>_<joint>".
  JointNameMap joint_names;
};

class ControllerHost {
 public:
  /// The robots and grippers must be registered in `control`; they stay where the control has
  /// them until a trajectory arrives. ControlError if DDS refuses the domain.
  ControllerHost(World& world, SimControl& control, std::vector<const Robot*> robots, std::vector<Gripper*> grippers,
                 HostOptions options);
  /// The same with the motions, stops, grippers and states of `control`, a backend built around
  /// `clock` (PhysicsControl: the robots driven in MuJoCo), whose cycles the host works in.
  ControllerHost(World& world, SimControl& clock, RobotControl& control, std::vector<const Robot*> robots,
                 std::vector<Gripper*> grippers, HostOptions options);
  ~ControllerHost();
  ControllerHost(const ControllerHost&) = delete;
  ControllerHost& operator=(const ControllerHost&) = delete;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace centric::dds
