#include "centric/dds/controller_host.hpp"

#include "dds/controller_host_impl.hpp"
#include "dds/reader.hpp"

#include "centric_msgs.h"

#include <cmath>
#include <memory>
#include <iostream>

namespace centric::dds {

void ControllerHost::Impl::log(const std::string& text) const {
  if (options.log) options.log(text);
  else std::cerr << "centric serve: " << text << '\n';
}

namespace {

// Heartbeats are taken on Cyclone's thread as they arrive: a reception thread busy with a long
// trajectory does not make a live commander look silent.
void on_heartbeat(dds_entity_t reader, void* arg) {
  auto& last = *static_cast<std::atomic<long long>*>(arg);
  if (take_all<centric_msgs_msg_dds__Heartbeat_>(reader, [](const auto&) {}) > 0) last.store(steady_ns());
}

}  // namespace

void ControllerHost::Impl::receive() {
  while (!quit.load()) {
    dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(50));
    for (std::size_t r = 0; r < robots.size(); ++r)
      take_all<trajectory_msgs_msg_dds__JointTrajectory_>(robots[r].trajectories.get(), [&](const auto& msg) {
        try {
          Arrived a{r, read(msg, robots[r].joints)};
          const std::lock_guard lock(mutex);
          arrived.push_back(std::move(a));
        } catch (const ControlError& e) {
          log("'" + robots[r].robot->name() + "': " + e.what() + ": refused");
        }
      });
    for (std::size_t g = 0; g < grippers.size(); ++g)
      take_all<centric_msgs_msg_dds__GripperCommand_>(grippers[g].commands.get(), [&](const auto& msg) {
        const std::lock_guard lock(mutex);
        grip_requests.push_back({g, msg.id, msg.action == 0 ? GripperAction::grip : GripperAction::release, msg.object,
                                 msg.site, msg.onto});
      });
  }
}

ControllerHost::ControllerHost(World& world, SimControl& control, std::vector<const Robot*> robots,
                               std::vector<Gripper*> grippers, HostOptions options)
    : ControllerHost(world, control, control, std::move(robots), std::move(grippers), std::move(options)) {}

ControllerHost::ControllerHost(World& world, SimControl& clock, RobotControl& control, std::vector<const Robot*> robots,
                               std::vector<Gripper*> grippers, HostOptions options)
    : impl_(std::make_unique<Impl>(world, clock, control, std::move(options))) {
  Impl& im = *impl_;
  const Participant& p = im.participant;
  if (!(im.options.joint_state_rate > 0))
    throw ControlError("joint state rate must be > 0 Hz, got " + std::to_string(im.options.joint_state_rate));
  im.publish_every = std::max(1, static_cast<int>(std::lround(1.0 / (im.options.joint_state_rate * clock.cycle()))));
  im.joint_states = p.writer("rt/joint_states", sensor_msgs_msg_dds__JointState__desc, QosProfile::reliable);
  {
    using ListenerPtr = std::unique_ptr<dds_listener_t, decltype(&dds_delete_listener)>;
    const ListenerPtr listener(dds_create_listener(&im.last_heartbeat_ns), &dds_delete_listener);
    dds_lset_data_available(listener.get(), &on_heartbeat);
    im.heartbeats = p.reader("rt/centric/commander", centric_msgs_msg_dds__Heartbeat__desc, QosProfile::reliable,
                             listener.get());
  }
  im.waitset = Entity(check(dds_create_waitset(p.get()), "waitset"));
  const auto attach = [&](dds_entity_t reader) {
    check(dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS), "status mask");
    check(dds_waitset_attach(im.waitset.get(), reader, reader), "waitset attach");
  };
  for (const Robot* r : robots) {
    const std::string prefix = "rt/" + r->name();
    im.robots.push_back({r, wire_joint_names(*r, im.options.joint_names),
                         p.reader(prefix + "/joint_trajectory", trajectory_msgs_msg_dds__JointTrajectory__desc, QosProfile::reliable),
                         p.writer(prefix + "/controller_state", control_msgs_msg_dds__JointTrajectoryControllerState__desc,
                                  QosProfile::reliable),
                         {}});
    attach(im.robots.back().trajectories.get());
  }
  for (Gripper* g : grippers) {
    const std::string prefix = "rt/" + g->name();
    im.grippers.push_back({g, p.reader(prefix + "/command", centric_msgs_msg_dds__GripperCommand__desc, QosProfile::reliable),
                           p.writer(prefix + "/result", centric_msgs_msg_dds__GripperResult__desc, QosProfile::reliable)});
    attach(im.grippers.back().commands.get());
  }
  im.receiver = std::thread([&im] { im.receive(); });
  im.observer = clock.on_cycle([&im](double t) { im.on_cycle(t); });
  // A controller publishes its state all the time; SimControl cycles only while it has work.
  im.keep_alive = clock.wait(kForever);
}

ControllerHost::~ControllerHost() {
  impl_->heartbeats = Entity();  // no heartbeat callback after this
  impl_->clock.remove_cycle_observer(impl_->observer);
  impl_->clock.cancel(impl_->keep_alive);
  impl_->quit.store(true);
  dds_waitset_set_trigger(impl_->waitset.get(), true);
  impl_->receiver.join();
}

}  // namespace centric::dds
