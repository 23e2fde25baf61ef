// The ROS 2 messages centric sends and receives, between their generated C structs and centric's
// values: times, joint states, trajectories (a Trajectory sampled at the control cycle and
// back), controller states. The *Message classes own what a generated struct points to while it
// is written.
#pragma once

#include "centric/motion/trajectory.hpp"

#include "builtin_interfaces.h"
#include "control_msgs.h"
#include "sensor_msgs.h"
#include "trajectory_msgs.h"

#include <chrono>
#include <string>
#include <vector>

namespace centric::dds {

/// [s] a wait that keeps a control cycling: about 31 years.
inline constexpr double kForever = 1e9;

/// The steady clock [ns], for the timeouts on messages.
inline long long steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

builtin_interfaces_msg_dds__Time_ to_time(double seconds);
double from_time(const builtin_interfaces_msg_dds__Time_& t);
builtin_interfaces_msg_dds__Duration_ to_duration(double seconds);
double from_duration(const builtin_interfaces_msg_dds__Duration_& d);

/// A sequence pointing into `v` (not released by Cyclone).
dds_sequence_double view(std::vector<double>& v);
std::vector<double> copy(const dds_sequence_double& s);
std::vector<std::string> copy(const dds_sequence_string& s);

/// Names as a string sequence; the names must outlive the view.
class NameView {
 public:
  NameView() = default;
  explicit NameView(const std::vector<std::string>& names) { point_at(names); }
  /// Points at `names` instead (keeps its storage: no allocation for as many names as before).
  void point_at(const std::vector<std::string>& names);
  dds_sequence_string get();

 private:
  std::vector<char*> pointers_;
};

/// One robot's joint state as received.
struct JointStateData {
  double stamp = 0;  // the controller's control time [s]
  std::vector<std::string> names;
  std::vector<double> q, qd;
};
JointStateData read(const sensor_msgs_msg_dds__JointState_& msg);

/// A JointTrajectory of a Trajectory sampled every `cycle` [s] from 0 to the first cycle at or
/// after its end (the samples a controller at that cycle executes), with q, qd and qdd; no
/// points at all is the stop request.
class TrajectoryMessage {
 public:
  TrajectoryMessage(const std::vector<std::string>& joint_names, const Trajectory* trajectory, double cycle,
                    double start_stamp);
  TrajectoryMessage(const TrajectoryMessage&) = delete;  // msg_ points into the members
  TrajectoryMessage& operator=(const TrajectoryMessage&) = delete;
  const trajectory_msgs_msg_dds__JointTrajectory_& get() const { return msg_; }

 private:
  std::vector<std::string> joint_names_;
  NameView names_;
  std::vector<double> values_;  // per point: q, qd, qdd
  std::vector<trajectory_msgs_msg_dds__JointTrajectoryPoint_> points_;
  trajectory_msgs_msg_dds__JointTrajectory_ msg_{};
};

/// The trajectory a JointTrajectory describes for a robot whose joints are `joint_names` (the
/// message may order them differently): points evenly spaced in time from 0, each with q, qd
/// and qdd of every joint. Throws ControlError saying what is missing or uneven. An empty
/// trajectory gives an empty optional-like result: `stop` set.
struct ReceivedTrajectory {
  bool stop = false;
  double start_stamp = 0;  // header.stamp: 0 for "at once", else the control time to start at
  Trajectory trajectory;
};
ReceivedTrajectory read(const trajectory_msgs_msg_dds__JointTrajectory_& msg,
                        const std::vector<std::string>& joint_names);

}  // namespace centric::dds
