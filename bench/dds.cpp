// The control over the network on loopback, in one process: a controller (ControllerHost on a
// SimControl paced at wall time, scenes/stacking.yaml's UR10e) and a commander (DdsControl),
// Cyclone DDS between them on a domain of the bench's own (90).
//
//   trajectory_to_motion_ms   execute() to the first joint state that shows the robot moving,
//                             median of 10 moves of 0.2 rad
//   joint_state_hz            joint states a plain reader receives per second (3 s)
//   state_latency_p50/p99_us  one way: the controller's cycle starting to publish to the
//                             sample's arrival at the reader, over those 3 s
//   loss_detected_ms          the controller's host destroyed mid-motion: from its last joint
//                             state (as a plain reader hears it) to the motion failing, the worst
//                             of 3; loss_detected_from_kill_ms from the destruction's start
//   remote_vs_local_duration  the stacking task's control time with --control dds over a local
//                             run's
//
// Usage: dds [--summary]
#include "centric/run_scene.hpp"
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/wire.hpp"
#include "dds/dds_cell.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <atomic>
#include <thread>
#include <unordered_map>

namespace {

using namespace centric;
using test_support::Commander;
using test_support::seconds_since;
using Steady = std::chrono::steady_clock;

constexpr int kDomain = 90;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// The controller side, with the wall time at which each cycle began to publish.
struct Host {
  scene::SceneCell cell{scene::load_scene(test_support::stacking_scene()), Pacing::wall_time};
  std::mutex mutex;
  std::unordered_map<long long, long long> cycle_ns;  // cycle index -> steady ns
  std::unique_ptr<dds::ControllerHost> host;
  Host() {
    const double dt = cell.control().cycle();
    // Registered before the host's: it runs first in every cycle.
    cell.control().on_cycle([this, dt](double t) {
      const std::lock_guard lock(mutex);
      cycle_ns[std::llround(t / dt)] = dds::steady_ns();
    });
    host = std::make_unique<dds::ControllerHost>(cell.world(), cell.control(),
                                                 std::vector<const Robot*>{cell.robots().front().get()},
                                                 std::vector<Gripper*>{cell.grippers().front().get()},
                                                 dds::HostOptions{.domain = kDomain});
  }
};

double trajectory_to_motion_ms(Commander& commander) {
  const Robot& robot = commander.robot();
  std::vector<double> ms;
  for (int i = 0; i < 10; ++i) {
    const JointVector q0 = commander.control().state(robot).q;
    const Execution e = commander.control().execute(robot, test_support::turn_first_axis(robot, q0, i % 2 ? -0.2 : 0.2));
    const auto t0 = Steady::now();
    while (commander.control().state(robot).q[0] == q0[0] && seconds_since(t0) < 1.0)
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    ms.push_back(1e3 * seconds_since(t0));
    e.wait();
  }
  return percentile(ms, 0.5);
}

struct StateFigures {
  double hz = 0, p50_us = 0, p99_us = 0;
};

StateFigures joint_states(Host& host, double seconds) {
  const dds::Participant p(kDomain);
  const dds::Entity reader = p.reader("rt/joint_states", sensor_msgs_msg_dds__JointState__desc, dds::QosProfile::reliable);
  const dds::Entity waitset(dds::check(dds_create_waitset(p.get()), "waitset"));
  dds_set_status_mask(reader.get(), DDS_DATA_AVAILABLE_STATUS);
  dds_waitset_attach(waitset.get(), reader.get(), reader.get());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // discovery
  dds::take_all<sensor_msgs_msg_dds__JointState_>(reader.get(), [](const auto&) {});
  const double dt = host.cell.control().cycle();
  std::vector<std::pair<long long, long long>> arrivals;  // cycle, steady ns
  const auto t0 = Steady::now();
  while (seconds_since(t0) < seconds) {
    dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(10));
    dds::take_all<sensor_msgs_msg_dds__JointState_>(reader.get(), [&](const auto& m) {
      arrivals.emplace_back(std::llround(dds::from_time(m.header.stamp) / dt), dds::steady_ns());
    });
  }
  StateFigures f;
  f.hz = static_cast<double>(arrivals.size()) / seconds;
  std::vector<double> us;
  const std::lock_guard lock(host.mutex);
  for (const auto& [k, at] : arrivals)
    if (const auto it = host.cycle_ns.find(k); it != host.cycle_ns.end()) us.push_back(1e-3 * static_cast<double>(at - it->second));
  f.p50_us = percentile(us, 0.5);
  f.p99_us = percentile(us, 0.99);
  return f;
}

struct LossFigures {
  double from_last_state_ms = 0, from_kill_ms = 0;  // the worst of the trials
};

// A controller destroyed mid-motion, three times: from its last joint state (as a plain reader
// on the commander's machine hears it) and from the kill to the motion failing. Destroying the
// host takes a while (its readers, its thread), during which it may still publish.
LossFigures loss_detected() {
  LossFigures worst;
  for (int trial = 0; trial < 3; ++trial) {
    auto host = std::make_unique<Host>();
    Commander commander(kDomain, 0.1);
    const dds::Participant p(kDomain);
    const dds::Entity reader = p.reader("rt/joint_states", sensor_msgs_msg_dds__JointState__desc, dds::QosProfile::reliable);
    std::atomic<long long> last_ns{0};
    std::atomic<bool> done{false};
    std::thread listen([&] {
      while (!done) {
        if (dds::take_all<sensor_msgs_msg_dds__JointState_>(reader.get(), [](const auto&) {}) > 0)
          last_ns = dds::steady_ns();
        std::this_thread::sleep_for(std::chrono::microseconds(50));
      }
    });
    const Robot& robot = commander.robot();
    const Execution e =
        commander.control().execute(robot, test_support::turn_first_axis(robot, commander.control().state(robot).q, 1.5));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const long long killed = dds::steady_ns();
    host->host.reset();
    e.wait_for(2.0);
    const long long detected = dds::steady_ns();
    done = true;
    listen.join();
    worst.from_last_state_ms = std::max(worst.from_last_state_ms, 1e-6 * static_cast<double>(detected - last_ns.load()));
    worst.from_kill_ms = std::max(worst.from_kill_ms, 1e-6 * static_cast<double>(detected - killed));
  }
  return worst;
}

double stacking_control_time(bool remote) {
  std::unique_ptr<Host> host;
  app::RunOptions o;
  o.scene = test_support::stacking_scene();
  o.out = (std::filesystem::temp_directory_path() / ("centric-bench-dds-" + std::to_string(::getpid()))).string();
  o.quiet = true;
  if (remote) {
    host = std::make_unique<Host>();
    o.control_factory = dds::dds_factory({.domain = kDomain});
  }
  std::ostringstream out, err;
  app::RunReport report;
  if (app::run_scene(o, out, err, &report) != app::exit_ok) {
    std::fprintf(stderr, "dds: the %s run failed: %s", remote ? "remote" : "local", err.str().c_str());
    std::exit(1);
  }
  std::error_code ec;
  std::filesystem::remove_all(o.out, ec);
  return report.sim_duration_s;
}

}  // namespace

int main(int argc, char** argv) {
  const bool summary = argc == 2 && std::strcmp(argv[1], "--summary") == 0;
  if (argc > 2 || (argc == 2 && !summary)) {
    std::fprintf(stderr, "usage: %s [--summary]\n", argv[0]);
    return 2;
  }
  double to_motion = 0;
  StateFigures states;
  {
    Host host;
    Commander commander(kDomain);
    to_motion = trajectory_to_motion_ms(commander);
    states = joint_states(host, 3.0);
  }
  const LossFigures loss = loss_detected();
  const double local = stacking_control_time(false), remote = stacking_control_time(true);
  if (summary) {
    std::printf("{\"trajectory_to_motion_ms\": %.2f, \"joint_state_hz\": %.1f, \"state_latency_p50_us\": %.1f, "
                "\"state_latency_p99_us\": %.1f, \"loss_detected_ms\": %.1f, \"loss_detected_from_kill_ms\": %.1f, "
                "\"remote_vs_local_duration\": %.4f}\n",
                to_motion, states.hz, states.p50_us, states.p99_us, loss.from_last_state_ms, loss.from_kill_ms,
                remote / local);
  } else {
    std::printf("trajectory to motion: %.2f ms (median of 10)\n", to_motion);
    std::printf("joint states: %.1f per second; latency p50 %.1f us, p99 %.1f us\n", states.hz, states.p50_us, states.p99_us);
    std::printf("a killed controller detected %.1f ms after its last joint state, %.1f ms after the kill (worst of 3)\n",
                loss.from_last_state_ms, loss.from_kill_ms);
    std::printf("stacking: %.3f s of control time remote, %.3f s local (x %.4f)\n", remote, local, remote / local);
  }
  return 0;
}
