// DdsControl against ControllerHost in one process: a motion and a grip done remotely and
// mirrored in the commander's world model, a killed controller, a controller that is not there.
#include "dds_cell.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace centric {
namespace {

using namespace test_support;
using std::chrono::steady_clock;

// Each test its own domain: ctest runs them in parallel.
constexpr int kMotionDomain = 61, kKilledDomain = 62, kAbsentDomain = 63, kStopDomain = 64, kReleaseDomain = 69;

TEST(DdsControl, RunsAMotionRemotelyAndTheWorldModelFollowsIt) {
  Controller controller(kMotionDomain);
  Commander commander(kMotionDomain);
  const Robot& robot = commander.robot();
  const JointVector q0 = commander.control().state(robot).q;
  const JointTrajectory move = turn_first_axis(robot, q0, 0.4);
  const Execution e = commander.control().execute(robot, move);
  ASSERT_EQ(e.wait(), ExecutionStatus::succeeded) << e.reason();
  // The controller's robot, the commander's state and its world model: all at the goal.
  const JointVector goal = move.goal();
  EXPECT_LE((controller.cell.control().state(controller.robot()).q - goal).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((commander.control().state(robot).q - goal).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((robot.joint_positions() - goal).cwiseAbs().maxCoeff(), 1e-12);
  // Wall-paced on both sides: it took its planned duration and some cycles of transport.
  EXPECT_NEAR(e.end_time() - e.start_time(), move.duration(), 0.1);
  EXPECT_EQ(e.progress(), 1.0);
}

TEST(DdsControl, ReleasesRemotelyAndTheLocalGripperLetsGoToo) {
  Controller controller(kReleaseDomain);
  Commander commander(kReleaseDomain);
  Gripper& gripper = *commander.cell.grippers().front();
  ASSERT_TRUE(gripper.holding());
  const Execution e = commander.control().actuate(gripper, GripperAction::release);
  ASSERT_EQ(e.wait(), ExecutionStatus::succeeded) << e.reason();
  EXPECT_FALSE(gripper.holding());
  EXPECT_FALSE(controller.cell.grippers().front()->holding());
  // A grip of what is not there is refused by the controller's gripper, with its reason.
  const Execution again = commander.control().actuate(gripper, GripperAction::release);
  EXPECT_EQ(again.wait(), ExecutionStatus::failed);
  EXPECT_NE(again.reason().find("nothing"), std::string::npos) << again.reason();
}

TEST(DdsControl, AKilledControllerFailsTheMotionAfter100MsNamingTheRobot) {
  auto controller = std::make_unique<Controller>(kKilledDomain);
  Commander commander(kKilledDomain, 0.1);
  const Robot& robot = commander.robot();
  const JointTrajectory move = turn_first_axis(robot, commander.control().state(robot).q, 1.5);
  ASSERT_GT(move.duration(), 1.0);
  const Execution e = commander.control().execute(robot, move);
  // Until the robot is on its way (a loaded machine may take a while to start it).
  const auto sent = steady_clock::now();
  while (commander.control().state(robot).q[0] < move.start()[0] + 0.05 && seconds_since(sent) < 3.0)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(e.status(), ExecutionStatus::running);
  const auto killed = steady_clock::now();
  controller->host.reset();  // its joint states stop, as when its process dies
  ASSERT_TRUE(e.wait_for(1.0));
  const double detected = seconds_since(killed);
  EXPECT_EQ(e.status(), ExecutionStatus::failed);
  EXPECT_EQ(e.reason(), "no joint state from 'ur10e' for 100 ms");
  // 100 ms without a joint state, then the next cycle; a loaded machine (sanitizers, parallel
  // tests on 2 cores) may add some scheduling delay (bench/dds measures it unloaded).
  EXPECT_GE(detected, 0.09);
  EXPECT_LE(detected, 0.25);
  // The world model stays where the last joint state put the robot, between start and goal.
  const RobotState s = commander.control().state(robot);
  EXPECT_LE((robot.joint_positions() - s.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(s.q[0], move.start()[0] + 0.01);
  EXPECT_LT(s.q[0], move.goal()[0] - 0.01);
  EXPECT_NE(s.fault.find("no joint state from 'ur10e'"), std::string::npos) << s.fault;
}

TEST(DdsControl, StopBringsTheRemoteRobotToRestBeforeItsGoal) {
  Controller controller(kStopDomain);
  Commander commander(kStopDomain);
  const Robot& robot = commander.robot();
  const JointTrajectory move = turn_first_axis(robot, commander.control().state(robot).q, 3.0);
  const Execution e = commander.control().execute(robot, move);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  commander.control().stop(e);
  ASSERT_EQ(e.wait(), ExecutionStatus::stopped) << e.reason();
  const RobotState there = controller.cell.control().state(controller.robot());
  EXPECT_FALSE(there.moving);
  EXPECT_LT(there.q[0], move.goal()[0] - 0.01);
  EXPECT_LE((commander.control().state(robot).q - there.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(e.end_time() - e.start_time(), move.duration());
}

TEST(DdsControl, NoControllerOnTheDomainIsAClearError) {
  EXPECT_TRUE(throws<ControlError>([] { Commander commander(kAbsentDomain, 0.5, 0.3); },
                                   {"no joint state from 'ur10e' within 0.3 s on DDS domain 63"}));
}

}  // namespace
}  // namespace centric
