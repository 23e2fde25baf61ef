// Two DDS implementations agree on centric's wire: a Fast DDS participant, with types fastddsgen
// made from centric's IDL, decodes the joint states of `centric serve`'s host (Cyclone DDS) by
// their ROS 2 type name, and sends it a JointTrajectory that the host executes to its end.
#include "dds_cell.hpp"
#include "fastdds_peer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#if defined(__SANITIZE_ADDRESS__)
// Fast DDS 2.9 deletes its readers through a base of another size (libfastrtps'
// RTPSReader::~RTPSReader, found by AddressSanitizer in its own code): that check is off here.
extern "C" const char* __asan_default_options();
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
#endif

namespace centric {
namespace {

using namespace test_support;
using std::chrono::milliseconds;

constexpr int kDomain = 75;

std::vector<PeerPoint> points_every_cycle(const Trajectory& move, double cycle) {
  std::vector<PeerPoint> points;
  const long n = static_cast<long>(std::ceil(move.duration() / cycle - 1e-9)) + 1;
  JointVector q, qd, qdd;
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * cycle;
    move.sample(t, q, qd, qdd);
    points.push_back({{q.data(), q.data() + q.size()}, {qd.data(), qd.data() + qd.size()},
                      {qdd.data(), qdd.data() + qdd.size()}, t});
  }
  return points;
}

TEST(FastDdsInterop, DecodesJointStatesAndSendsATrajectoryTheHostExecutes) {
  Controller controller(kDomain);
  FastDdsPeer peer(kDomain, "ur10e");
  ASSERT_TRUE(peer.wait_matched(5.0));
  // A volatile Cyclone reader drops what a foreign writer sends before its first heartbeat.
  std::this_thread::sleep_for(milliseconds(300));
  peer.take();
  std::this_thread::sleep_for(milliseconds(200));
  const std::vector<PeerJointState> states = peer.take();
  // 500 Hz for 200 ms; fewer on a loaded machine (the rate is bench/dds's to measure).
  ASSERT_GE(states.size(), 10u);
  const Robot& robot = controller.robot();
  const std::vector<std::string> names = dds::wire_joint_names(robot);
  const JointVector q0 = controller.cell.control().state(robot).q;
  for (const PeerJointState& s : states) {
    ASSERT_EQ(s.names, names);
    ASSERT_EQ(s.position.size(), 6u);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(s.position[static_cast<std::size_t>(i)], q0[i]);
  }
  EXPECT_NEAR(states[1].stamp - states[0].stamp, 0.002, 1e-9);

  const Trajectory move = turn_first_axis(robot, q0, 0.3);
  peer.send(names, points_every_cycle(move, controller.cell.control().cycle()));
  const auto sent = std::chrono::steady_clock::now();
  const double sent_control = controller.cell.control().now();
  const JointVector goal = move.goal();
  while ((controller.cell.control().state(robot).q - goal).cwiseAbs().maxCoeff() > 1e-12 &&
         seconds_since(sent) < move.duration() + 2.0)
    std::this_thread::sleep_for(milliseconds(5));
  EXPECT_LE((controller.cell.control().state(robot).q - goal).cwiseAbs().maxCoeff(), 1e-12);
  // On the control's clock (late cycles of a loaded machine do not advance it): the motion took
  // its duration, after the trajectory's way to the controller.
  EXPECT_NEAR(controller.cell.control().now() - sent_control, move.duration(), 0.5);
  // And Fast DDS saw the motion on the way.
  int between = 0;
  for (const PeerJointState& s : peer.take()) between += s.position[0] > q0[0] + 1e-3 && s.position[0] < goal[0] - 1e-3;
  EXPECT_GT(between, 10);
}

}  // namespace
}  // namespace centric
