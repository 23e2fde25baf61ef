// ControllerHost as a ROS 2 node sees it, through the raw topics: an empty trajectory stops the
// robot; a commander that sent heartbeats and went silent gets its robots stopped; one that never
// sent any (a plain ROS 2 node) does not. Also the trajectory messages themselves.
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/wire.hpp"
#include "dds_cell.hpp"
#include "support/test_support.hpp"

#include "centric_msgs.h"

#include <gtest/gtest.h>

#include <thread>

namespace centric {
namespace {

using namespace test_support;
using std::chrono::milliseconds;

constexpr int kEmptyDomain = 65, kSilentDomain = 66;

// A raw ROS 2-like node: the robot's trajectory topic and the heartbeat topic.
struct Node {
  dds::Participant participant;
  dds::Entity trajectories, heartbeats, states;
  explicit Node(int domain) : participant(domain) {
    states = participant.reader("rt/ur10e/controller_state", control_msgs_msg_dds__JointTrajectoryControllerState__desc,
                                dds::QosProfile::reliable);
    trajectories = participant.writer("rt/ur10e/joint_trajectory", trajectory_msgs_msg_dds__JointTrajectory__desc,
                                      dds::QosProfile::reliable);
    heartbeats = participant.writer("rt/centric/commander", centric_msgs_msg_dds__Heartbeat__desc, dds::QosProfile::reliable);
    for (int i = 0; i < 500 && !matched(); ++i) std::this_thread::sleep_for(milliseconds(10));
    // A volatile reader may miss what a writer sends just after matching (docs/ros2.md).
    std::this_thread::sleep_for(milliseconds(100));
  }
  bool matched() const {
    dds_publication_matched_status_t a{}, b{};
    dds_get_publication_matched_status(trajectories.get(), &a);
    dds_get_publication_matched_status(heartbeats.get(), &b);
    return a.current_count > 0 && b.current_count > 0;
  }
  void send(const Robot& robot, const Trajectory* tr) {
    const dds::TrajectoryMessage msg(dds::wire_joint_names(robot), tr, 1e-3, 0.0);
    ASSERT_GE(dds_write(trajectories.get(), &msg.get()), 0);
  }
  void heartbeat() {
    centric_msgs_msg_dds__Heartbeat_ h{};
    h.header.frame_id = const_cast<char*>("test");
    dds_write(heartbeats.get(), &h);
  }
};

// Waits up to `seconds` for the robot to rest; returns the seconds it took (or more).
double wait_for_rest(SimControl& control, const Robot& robot, double seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  while (control.state(robot).moving && seconds_since(t0) < seconds) std::this_thread::sleep_for(milliseconds(1));
  return seconds_since(t0);
}

TEST(ControllerHost, AnEmptyTrajectoryStopsTheRobotWithinItsLimits) {
  Controller controller(kEmptyDomain);
  Node node(kEmptyDomain);
  const Robot& robot = controller.robot();
  const Trajectory move = turn_first_axis(robot, controller.cell.control().state(robot).q, 3.0);
  const double sent = controller.cell.control().now();
  node.send(robot, &move);
  std::this_thread::sleep_for(milliseconds(400));
  // No heartbeat was ever sent: the controller keeps moving for a plain ROS 2 node.
  ASSERT_TRUE(controller.cell.control().state(robot).moving)
      << controller.cell.control().state(robot).q.transpose() << " log: " << ::testing::PrintToString(controller.logged());
  node.send(robot, nullptr);
  wait_for_rest(controller.cell.control(), robot, 3.0);
  // At rest before the planned end on the control's clock (a loaded machine's late cycles do not
  // advance it), short of the goal.
  EXPECT_LT(controller.cell.control().now() - sent, move.duration() - 0.05);
  const RobotState s = controller.cell.control().state(robot);
  EXPECT_LT(s.q[0], move.goal()[0] - 0.01);
  EXPECT_LE(s.qd.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(controller.logged().empty());
  // The controller state (control_msgs 5.x) says where the robot is, by the wire's joint names
  // (the reader keeps the last 10, all sent well after the robot came to rest).
  std::this_thread::sleep_for(milliseconds(100));
  int states = 0;
  dds::take_all<control_msgs_msg_dds__JointTrajectoryControllerState_>(node.states.get(), [&](const auto& m) {
    ++states;
    ASSERT_EQ(m.joint_names._length, 6u);
    EXPECT_STREQ(m.joint_names._buffer[0], "ur10e_shoulder_pan");
    ASSERT_EQ(m.feedback.positions._length, 6u);
    EXPECT_EQ(m.feedback.positions._buffer[0], s.q[0]);
    EXPECT_EQ(m.reference.positions._buffer[0], s.q[0]);
    EXPECT_EQ(m.error.positions._buffer[0], 0.0);
    EXPECT_EQ(m.speed_scaling_factor, 1.0);
  });
  EXPECT_EQ(states, 10);
}

TEST(ControllerHost, ASilentCommanderGetsItsRobotsStopped) {
  Controller controller(kSilentDomain);
  Node node(kSilentDomain);
  const Robot& robot = controller.robot();
  const Trajectory move = turn_first_axis(robot, controller.cell.control().state(robot).q, 3.0);
  node.heartbeat();
  const double sent = controller.cell.control().now();
  node.send(robot, &move);
  for (int i = 0; i < 20; ++i) {  // 400 ms of a live commander
    node.heartbeat();
    std::this_thread::sleep_for(milliseconds(20));
  }
  ASSERT_TRUE(controller.cell.control().state(robot).moving);
  const auto silent = std::chrono::steady_clock::now();
  // Its stop begins after 250 ms of silence: at rest before the planned end, short of the goal.
  wait_for_rest(controller.cell.control(), robot, 3.0);
  EXPECT_GT(seconds_since(silent), 0.25);
  // On the control's clock, which a loaded machine's late cycles do not advance: short of the end.
  EXPECT_LT(controller.cell.control().now() - sent, move.duration() - 0.05);
  EXPECT_LT(controller.cell.control().state(robot).q[0], move.goal()[0] - 0.01);
  const std::vector<std::string> log = controller.logged();
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0], "no heartbeat from the commander for 250 ms: stopping 'ur10e'");
}

TEST(TrajectoryMessage, CarriesEveryCycleOfTheTrajectoryAndItsEnd) {
  const scene::SceneCell cell(scene::load_scene(stacking_scene()));
  const Robot& robot = *cell.robots().front();
  const Trajectory move = turn_first_axis(robot, robot.joint_positions(), 0.3);
  const std::vector<std::string> names = dds::wire_joint_names(robot);
  EXPECT_EQ(names.front(), "ur10e_shoulder_pan");
  const dds::TrajectoryMessage msg(names, &move, 1e-3, 2.5);
  const auto& m = msg.get();
  EXPECT_EQ(m.points._length, static_cast<uint32_t>(std::ceil(move.duration() / 1e-3 - 1e-9)) + 1);
  EXPECT_DOUBLE_EQ(dds::from_time(m.header.stamp), 2.5);
  // Read back with the joints in another order: the same state at every cycle.
  std::vector<std::string> reversed(names.rbegin(), names.rend());
  const dds::ReceivedTrajectory back = dds::read(m, reversed);
  EXPECT_FALSE(back.stop);
  JointVector q, qd, qdd, q2, qd2, qdd2;
  double worst = 0;
  for (double t = 0; t <= move.duration() + 1e-3; t += 1e-3) {
    move.sample(t, q, qd, qdd);
    back.trajectory.sample(t, q2, qd2, qdd2);
    for (int i = 0; i < robot.dof(); ++i) worst = std::max(worst, std::abs(q[i] - q2[robot.dof() - 1 - i]));
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_TRUE(throws<ControlError>([&] { dds::read(m, {"ur10e_shoulder_pan", "other"}); }, {"without joint 'other'"}));
}

}  // namespace
}  // namespace centric
