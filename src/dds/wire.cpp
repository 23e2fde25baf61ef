#include "dds/wire.hpp"

#include "centric/control/robot_control.hpp"

#include <cmath>
#include <limits>

namespace centric::dds {

builtin_interfaces_msg_dds__Time_ to_time(double seconds) {
  const auto ns = static_cast<long long>(std::llround(seconds * 1e9));
  return {static_cast<int32_t>(ns / 1000000000), static_cast<uint32_t>(ns % 1000000000)};
}

double from_time(const builtin_interfaces_msg_dds__Time_& t) { return t.sec + 1e-9 * t.nanosec; }

builtin_interfaces_msg_dds__Duration_ to_duration(double seconds) {
  const builtin_interfaces_msg_dds__Time_ t = to_time(seconds);
  return {t.sec, t.nanosec};
}

double from_duration(const builtin_interfaces_msg_dds__Duration_& d) { return d.sec + 1e-9 * d.nanosec; }

dds_sequence_double view(std::vector<double>& v) {
  return {static_cast<uint32_t>(v.size()), static_cast<uint32_t>(v.size()), v.data(), false};
}

std::vector<double> copy(const dds_sequence_double& s) { return {s._buffer, s._buffer + s._length}; }

std::vector<std::string> copy(const dds_sequence_string& s) {
  std::vector<std::string> out;
  out.reserve(s._length);
  for (uint32_t i = 0; i < s._length; ++i) out.emplace_back(s._buffer[i] ? s._buffer[i] : "");
  return out;
}

void NameView::point_at(const std::vector<std::string>& names) {
  // Cyclone's generated types hold char*; it only reads them when writing.
  pointers_.clear();
  for (const std::string& n : names) pointers_.push_back(const_cast<char*>(n.c_str()));
}

dds_sequence_string NameView::get() {
  return {static_cast<uint32_t>(pointers_.size()), static_cast<uint32_t>(pointers_.size()), pointers_.data(), false};
}

JointStateData read(const sensor_msgs_msg_dds__JointState_& msg) {
  return {from_time(msg.header.stamp), copy(msg.name), copy(msg.position), copy(msg.velocity)};
}

TrajectoryMessage::TrajectoryMessage(const std::vector<std::string>& joint_names, const Trajectory* trajectory,
                                     double cycle, double start_stamp)
    : joint_names_(joint_names), names_(joint_names_) {
  const std::size_t dof = joint_names.size();
  const long n = trajectory ? static_cast<long>(std::ceil(trajectory->duration() / cycle - 1e-9)) + 1 : 0;
  values_.resize(static_cast<std::size_t>(n) * 3 * dof);
  points_.resize(static_cast<std::size_t>(n));
  JointVector q, qd, qdd;
  for (long k = 0; k < n; ++k) {
    trajectory->sample(static_cast<double>(k) * cycle, q, qd, qdd);
    double* p = values_.data() + static_cast<std::size_t>(k) * 3 * dof;
    for (std::size_t i = 0; i < dof; ++i) {
      const auto a = static_cast<Eigen::Index>(i);
      p[i] = q[a], p[dof + i] = qd[a], p[2 * dof + i] = qdd[a];
    }
    const auto d = static_cast<uint32_t>(dof);
    points_[static_cast<std::size_t>(k)] = {{d, d, p, false}, {d, d, p + dof, false}, {d, d, p + 2 * dof, false},
                                            {0, 0, nullptr, false}, to_duration(static_cast<double>(k) * cycle)};
  }
  msg_.header.stamp = to_time(start_stamp);
  msg_.header.frame_id = const_cast<char*>("");
  msg_.joint_names = names_.get();
  msg_.points = {static_cast<uint32_t>(n), static_cast<uint32_t>(n), points_.data(), false};
}

namespace {

// Where each of the robot's joints is in the message's joint_names.
std::vector<uint32_t> joint_order(const dds_sequence_string& names, const std::vector<std::string>& joints) {
  std::vector<uint32_t> order;
  for (const std::string& j : joints) {
    uint32_t i = 0;
    while (i < names._length && j != names._buffer[i]) ++i;
    if (i == names._length) throw ControlError("trajectory without joint '" + j + "'");
    order.push_back(i);
  }
  if (names._length != joints.size())
    throw ControlError("trajectory names " + std::to_string(names._length) + " joints, the robot has " +
                       std::to_string(joints.size()));
  return order;
}

}  // namespace

ReceivedTrajectory read(const trajectory_msgs_msg_dds__JointTrajectory_& msg, const std::vector<std::string>& joints) {
  ReceivedTrajectory out;
  out.start_stamp = from_time(msg.header.stamp);
  const uint32_t n = msg.points._length;
  if (n == 0) {
    out.stop = true;
    return out;
  }
  const std::vector<uint32_t> order = joint_order(msg.joint_names, joints);
  const double h = n > 1 ? from_duration(msg.points._buffer[n - 1].time_from_start) / (n - 1) : 1.0;
  if (!(h > 0)) throw ControlError("trajectory points are not spaced in time");
  const auto dof = static_cast<int>(joints.size());
  SampledTrajectory knots(dof, h);
  JointVector q(dof), qd(dof), qdd(dof);
  for (uint32_t k = 0; k < n; ++k) {
    const trajectory_msgs_msg_dds__JointTrajectoryPoint_& p = msg.points._buffer[k];
    if (std::abs(from_duration(p.time_from_start) - k * h) > 1e-9)
      throw ControlError("trajectory point " + std::to_string(k) + " is not evenly spaced in time (spacing " +
                         std::to_string(h) + " s)");
    const uint32_t m = msg.joint_names._length;
    if (p.positions._length != m || p.velocities._length != m || p.accelerations._length != m)
      throw ControlError("trajectory point " + std::to_string(k) + " lacks positions, velocities or accelerations");
    for (int i = 0; i < dof; ++i) {
      const uint32_t j = order[static_cast<std::size_t>(i)];
      q[i] = p.positions._buffer[j], qd[i] = p.velocities._buffer[j], qdd[i] = p.accelerations._buffer[j];
    }
    knots.append(q, qd, qdd);
  }
  out.trajectory = Trajectory(std::move(knots));
  return out;
}

}  // namespace centric::dds
