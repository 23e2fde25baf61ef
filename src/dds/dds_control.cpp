#include "centric/dds/dds_control.hpp"

#include "centric/dds/controller_host.hpp"
#include "control/control_messages.hpp"
#include "dds/dds_control_impl.hpp"
#include "dds/reader.hpp"

#include "centric_msgs.h"

#include <cmath>
#include <thread>

namespace centric::dds {

using control_detail::cat;

DdsControl::DdsControl(World& world, SimControl& clock, std::vector<const Robot*> robots, std::vector<Gripper*> grippers,
                       DdsControlOptions options)
    : impl_(std::make_unique<Impl>(world, clock, std::move(options))) {
  Impl& im = *impl_;
  const Participant& p = im.participant;
  im.joint_states = p.reader("rt/joint_states", sensor_msgs_msg_dds__JointState__desc, QosProfile::reliable);
  im.heartbeats = p.writer("rt/centric/commander", centric_msgs_msg_dds__Heartbeat__desc, QosProfile::reliable);
  for (const Robot* r : robots) {
    RemoteRobot rr{r, wire_joint_names(*r, im.options.joint_names), joint_limits(r->model()),
                   p.writer("rt/" + r->name() + "/joint_trajectory", trajectory_msgs_msg_dds__JointTrajectory__desc,
                            QosProfile::reliable)};
    rr.q = r->joint_positions();
    rr.qd = JointVector::Zero(r->dof());
    for (int i = 0; i < r->dof(); ++i) im.joint_index[rr.joints[static_cast<std::size_t>(i)]] = {im.robots.size(), i};
    im.robots.push_back(std::move(rr));
  }
  for (Gripper* g : grippers)
    im.grippers.push_back({g, p.writer("rt/" + g->name() + "/command", centric_msgs_msg_dds__GripperCommand__desc, QosProfile::reliable),
                           p.reader("rt/" + g->name() + "/result", centric_msgs_msg_dds__GripperResult__desc, QosProfile::reliable)});
  im.connect();
  im.observer = clock.on_cycle([&im](double t) {
    std::vector<std::shared_ptr<ExecutionState>> ended;
    {
      const std::lock_guard lock(im.mutex);
      ended = im.on_cycle(t, steady_ns());
    }
    for (const auto& s : ended) ExecutionState::notify(s);
  });
  im.beats = std::thread([&im] { im.beat(); });
  if (im.options.tf_rate > 0)
    im.transforms = std::make_unique<TransformPublisher>(p, world, [&im] { return im.clock.now(); }, im.options.tf_rate);
}

// Waits for every robot's first joint state (discovery takes a few hundred ms on loopback) and
// for the writers to be matched, so that the first command is not lost.
void DdsControl::Impl::connect() {
  const long long deadline = steady_ns() + static_cast<long long>(options.connect_timeout * 1e9);
  for (;;) {
    const std::lock_guard lock(mutex);
    take_joint_states(steady_ns());
    const auto missing = std::find_if(robots.begin(), robots.end(), [](const RemoteRobot& r) { return !r.heard; });
    bool matched = true;
    for (const RemoteRobot& r : robots) {
      dds_publication_matched_status_t s{};
      dds_get_publication_matched_status(r.trajectories.get(), &s);
      matched = matched && s.current_count > 0;
    }
    for (const RemoteGripper& g : grippers) {
      dds_publication_matched_status_t s{};
      dds_get_publication_matched_status(g.commands.get(), &s);
      matched = matched && s.current_count > 0;
    }
    if (missing == robots.end() && matched) break;
    if (steady_ns() > deadline) {
      const std::string who = missing != robots.end() ? cat("no joint state from '", missing->robot->name(), "'")
                                                      : std::string("no controller subscribes the commands");
      throw ControlError(who + " within " + control_detail::number(options.connect_timeout) + " s on DDS domain " +
                         std::to_string(options.domain) + " (is `centric serve` running there?)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  write_world();
}

DdsControl::~DdsControl() {
  Impl& im = *impl_;
  im.transforms.reset();  // its thread reads the world
  {
    const std::lock_guard lock(im.beat_mutex);
    im.beat_stop = true;
  }
  im.beat_wake.notify_all();
  im.beats.join();
  im.clock.remove_cycle_observer(im.observer);
  if (im.keep_alive.valid()) im.clock.cancel(im.keep_alive);
  std::vector<std::shared_ptr<ExecutionState>> ended;
  {
    const std::lock_guard lock(im.mutex);
    for (Run& r : im.runs) {
      if (r.motion && r.sent_ns != 0) im.send_stop(r);
      r.state->finish(ExecutionStatus::cancelled, "the control was destroyed", im.clock.now());
      ended.push_back(r.state);
    }
    im.runs.clear();
  }
  for (const auto& s : ended) ExecutionState::notify(s);
}

std::size_t DdsControl::Impl::robot_index(const Robot& robot) const {
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (robots[i].robot == &robot) return i;
  throw ControlError(cat("robot '", robot.name(), "' is not a robot of this control"));
}

}  // namespace centric::dds
