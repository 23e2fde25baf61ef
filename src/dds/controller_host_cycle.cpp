// ControllerHost's work at every control cycle, on the control's thread: start what arrived,
// stop what is told or left by its commander, report gripper results, publish the states.
#include "dds/controller_host_impl.hpp"

#include "centric_msgs.h"

#include <algorithm>

namespace centric::dds {

void ControllerHost::Impl::on_cycle(double t) {
  std::vector<Arrived> now;
  {
    const std::lock_guard lock(mutex);
    now.swap(arrived);
  }
  for (Arrived& a : now) {
    RobotSlot& r = robots[a.robot];
    if (!a.trajectory.stop) {
      pending.push_back(std::move(a));
      continue;
    }
    // A stop also drops what waits for its start.
    std::erase_if(pending, [&](const Arrived& p) { return p.robot == a.robot; });
    if (r.running.valid() && !r.running.done()) control.stop(r.running);
  }
  start_due(t);
  start_grips();
  finish_grips();
  watch_commander();
  if (cycles++ % publish_every == 0) publish(t);
}

// Every trajectory whose stamp has come starts now, each in an execution of its own: started
// from one observer call they all begin at the next cycle, and one robot's end or fault does not
// hold another (a commander that moves robots together stops them together). A trajectory for a
// robot whose execution has not ended waits for that end, and the others of its stamp with it:
// the commander may send the next trajectory on a joint state at the goal, a cycle before the
// execution here has ended.
void ControllerHost::Impl::start_due(double t) {
  const auto busy = [&](std::size_t r) { return robots[r].running.valid() && !robots[r].running.done(); };
  const auto startable = [&](const Arrived& a) {
    if (a.trajectory.start_stamp > t + 0.5 * clock.cycle()) return false;
    if (a.trajectory.start_stamp == 0) return !busy(a.robot);  // alone, at once
    return std::none_of(pending.begin(), pending.end(), [&](const Arrived& other) {
      return other.trajectory.start_stamp == a.trajectory.start_stamp && busy(other.robot);
    });
  };
  std::vector<Arrived> due;
  for (auto it = pending.begin(); it != pending.end();)
    if (startable(*it)) {
      due.push_back(std::move(*it));
      it = pending.erase(it);
    } else {
      ++it;
    }
  for (Arrived& a : due) {
    RobotSlot& r = robots[a.robot];
    try {
      r.running = control.execute(*r.robot, std::move(a.trajectory.trajectory));
    } catch (const ControlError& e) {
      log(std::string("trajectory refused: ") + e.what());
    }
  }
}

void ControllerHost::Impl::start_grips() {
  std::vector<GripRequest> requests;
  {
    const std::lock_guard lock(mutex);
    requests.swap(grip_requests);
  }
  for (GripRequest& q : requests) {
    Gripper& g = *grippers[q.gripper].gripper;
    const PhysicalObject* object = q.object.empty() ? nullptr : world.find_object(q.object);
    const std::optional<FrameId> onto = q.onto.empty() ? std::optional<FrameId>(FrameId{}) : world.frames().find(q.onto);
    try {
      if (!q.object.empty() && !object) throw ControlError("no object '" + q.object + "'");
      if (!onto) throw ControlError("no frame '" + q.onto + "'");
      grips.push_back({q.gripper, q.id, control.actuate(g, q.action, object, q.site, *onto)});
    } catch (const Error& e) {
      centric_msgs_msg_dds__GripperResult_ r{};
      r.header.frame_id = const_cast<char*>("");
      r.id = q.id;
      r.succeeded = false;
      r.reason = const_cast<char*>(e.what());
      dds_write(grippers[q.gripper].results.get(), &r);
    }
  }
}

void ControllerHost::Impl::finish_grips() {
  for (auto it = grips.begin(); it != grips.end();) {
    if (!it->execution.done()) {
      ++it;
      continue;
    }
    const std::string reason = it->execution.reason();
    centric_msgs_msg_dds__GripperResult_ r{};
    r.header.stamp = to_time(it->execution.end_time());
    r.header.frame_id = const_cast<char*>("");
    r.id = it->id;
    r.succeeded = it->execution.status() == ExecutionStatus::succeeded;
    r.reason = const_cast<char*>(reason.c_str());
    dds_write(grippers[it->gripper].results.get(), &r);
    it = grips.erase(it);
  }
}

// A commander heard once and then silent for commander_timeout: every moving robot stops.
void ControllerHost::Impl::watch_commander() {
  const long long last = last_heartbeat_ns.load();
  if (last == 0 || static_cast<double>(steady_ns() - last) * 1e-9 < options.commander_timeout) return;
  last_heartbeat_ns.store(0);
  pending.clear();
  for (RobotSlot& r : robots)
    if (r.running.valid() && !r.running.done()) {
      control.stop(r.running);
      log("no heartbeat from the commander for " + std::to_string(std::lround(options.commander_timeout * 1e3)) +
          " ms: stopping '" + r.robot->name() + "'");
    }
}

void ControllerHost::Impl::publish(double t) {
  for (RobotSlot& r : robots) {
    const RobotState s = control.state(*r.robot);
    std::vector<double>& q = r.q;
    std::vector<double>& qd = r.qd;
    std::vector<double>& qdd = r.qdd;
    std::vector<double>& zero = r.zero;
    std::vector<double> none;
    q.assign(s.q.data(), s.q.data() + s.q.size());
    qd.assign(s.qd.data(), s.qd.data() + s.qd.size());
    qdd.assign(s.qdd.data(), s.qdd.data() + s.qdd.size());
    zero.assign(q.size(), 0.0);
    r.names.point_at(r.joints);  // again each time: the slots may have moved since
    sensor_msgs_msg_dds__JointState_ js{};
    js.header.stamp = to_time(t);
    js.header.frame_id = const_cast<char*>("");
    js.name = r.names.get();
    js.position = view(q);
    js.velocity = view(qd);
    js.effort = view(none);
    dds_write(joint_states.get(), &js);

    const double since = r.running.valid() && !r.running.done() ? t - r.running.start_time() : 0.0;
    const auto point = [&](std::vector<double>& a, std::vector<double>& b, std::vector<double>& c) {
      return trajectory_msgs_msg_dds__JointTrajectoryPoint_{view(a), view(b), view(c), view(none), to_duration(since)};
    };
    control_msgs_msg_dds__JointTrajectoryControllerState_ cs{};
    cs.header = js.header;
    cs.joint_names = js.name;
    cs.reference = point(q, qd, qdd);
    cs.feedback = point(q, qd, qdd);  // kinematic: the robot is where it is commanded
    cs.error = point(zero, zero, zero);
    cs.output = point(q, qd, qdd);
    cs.speed_scaling_factor = 1.0;
    dds_write(r.states.get(), &cs);
  }
}

}  // namespace centric::dds
