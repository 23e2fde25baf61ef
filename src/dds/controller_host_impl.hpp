// What ControllerHost keeps: the robots' and grippers' topics, the queues the reception thread
// fills and the control thread empties, the trajectories waiting for their start.
#pragma once

#include "centric/dds/controller_host.hpp"

#include "dds/participant.hpp"
#include "dds/wire.hpp"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace centric::dds {


struct RobotSlot {
  const Robot* robot;
  std::vector<std::string> joints;
  Entity trajectories, states;
  Execution running;
  // What publish() points the messages at, kept from cycle to cycle (no allocation once warm).
  std::vector<double> q, qd, qdd, zero;
  NameView names;
};

struct GripperSlot {
  Gripper* gripper;
  Entity commands, results;
};

struct GripRequest {
  std::size_t gripper;
  uint32_t id;
  GripperAction action;
  std::string object, site, onto;
};

struct GripRunning {
  std::size_t gripper;
  uint32_t id;
  Execution execution;
};

struct Arrived {
  std::size_t robot;
  ReceivedTrajectory trajectory;
};

struct ControllerHost::Impl {
  World& world;
  SimControl& clock;     // cycles, observers, the keep-alive wait
  RobotControl& control; // motions, stops, grippers, states: clock or a backend around it
  HostOptions options;
  Participant participant;
  std::vector<RobotSlot> robots;
  std::vector<GripperSlot> grippers;
  Entity joint_states, heartbeats;
  int publish_every = 2;
  long cycles = 0;

  std::mutex mutex;  // the queues below, filled by the reception thread
  std::vector<Arrived> arrived;
  std::vector<GripRequest> grip_requests;
  std::atomic<long long> last_heartbeat_ns{0};  // 0: no commander heard since the last stop

  std::vector<Arrived> pending;  // control thread only: waiting for their start stamp
  std::vector<GripRunning> grips;
  int observer = -1;
  Execution keep_alive;  // a wait that keeps the control cycling while no robot moves
  std::atomic<bool> quit{false};
  Entity waitset;
  std::thread receiver;

  Impl(World& w, SimControl& k, RobotControl& c, HostOptions o)
      : world(w), clock(k), control(c), options(std::move(o)), participant(options.domain) {}
  void log(const std::string& text) const;
  void receive();
  void on_cycle(double t);
  void start_due(double t);
  void start_grips();
  void finish_grips();
  void watch_commander();
  void publish(double t);
};

}  // namespace centric::dds
