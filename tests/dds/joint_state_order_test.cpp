// Joint states as a network delivers them: duplicated, reordered, and from a controller that
// started again with its clock from zero; and under a driver's joint names. A stand-in controller on the domain publishes exactly
// the samples each test needs (no ControllerHost publishing in between), so what the commander
// keeps is determined by the samples alone.
#include "dds_cell.hpp"
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/wire.hpp"

#include "centric_msgs.h"

#include <gtest/gtest.h>

#include <thread>

namespace centric {
namespace {

using namespace test_support;

constexpr int kOrderDomain = 67, kComebackDomain = 68, kDriverNamesDomain = 78;

// stacking.yaml's robot: its wire names and its joints as the scene declares them.
std::vector<std::string> stacking_joint_names() {
  const scene::SceneCell cell(scene::load_scene(stacking_scene()));
  return dds::wire_joint_names(*cell.robots().front());
}

// What the commander needs to connect: readers of the robot's trajectories and the gripper's
// commands (so its writers match), and a writer of joint states that sends what it is told.
struct StandInController {
  dds::Participant participant;
  dds::Entity trajectories, gripper_commands, joint_states;
  std::vector<std::string> names = stacking_joint_names();

  explicit StandInController(int domain)
      : participant(domain),
        trajectories(participant.reader("rt/ur10e/joint_trajectory", trajectory_msgs_msg_dds__JointTrajectory__desc,
                                        dds::QosProfile::reliable)),
        gripper_commands(participant.reader("rt/gripper/command", centric_msgs_msg_dds__GripperCommand__desc,
                                            dds::QosProfile::reliable)),
        joint_states(participant.writer("rt/joint_states", sensor_msgs_msg_dds__JointState__desc,
                                        dds::QosProfile::reliable)) {}

  void send(double stamp, double first_joint) {
    std::vector<double> q = {first_joint, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0};
    std::vector<double> qd(q.size(), 0.0), none;
    dds::NameView view(names);
    sensor_msgs_msg_dds__JointState_ js{};
    js.header.stamp = dds::to_time(stamp);
    js.header.frame_id = const_cast<char*>("");
    js.name = view.get();
    js.position = dds::view(q);
    js.velocity = dds::view(qd);
    js.effort = dds::view(none);
    dds::check(dds_write(joint_states.get(), &js), "a stand-in joint state");
  }
  // Sends every 10 ms until the commander is constructed on another thread (it waits for one).
  template <class Make>
  auto connect(Make make) {
    std::atomic<bool> done = false;
    std::thread beat([&] {
      for (int k = 0; !done && k < 1000; ++k) {
        send(0.01 * k, 0.0);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    auto made = make();
    done = true;
    beat.join();
    return made;
  }
};

// The first joint as the commander has it, once `want` is seen or after `seconds`.
double first_joint_after(Commander& c, double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  return c.control().state(c.robot()).q[0];
}

bool wait_for_first_joint(Commander& c, double want, double seconds) {
  const auto start = std::chrono::steady_clock::now();
  while (seconds_since(start) < seconds) {
    if (std::abs(c.control().state(c.robot()).q[0] - want) < 1e-12) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(JointStateOrder, AnOlderSampleIsDroppedAndADuplicateChangesNothing) {
  StandInController controller(kOrderDomain);
  auto commander = controller.connect([] { return std::make_unique<Commander>(kOrderDomain); });
  controller.send(20.0, 0.3);
  ASSERT_TRUE(wait_for_first_joint(*commander, 0.3, 2.0));
  // Reordered on the way: stamped before what is known. 50 ms is 50 of the commander's cycles,
  // well inside its 0.5 s state timeout.
  controller.send(19.5, 0.9);
  EXPECT_DOUBLE_EQ(first_joint_after(*commander, 0.05), 0.3);
  // The same sample twice, then a newer one: each taken in its order.
  controller.send(20.0, 0.3);
  controller.send(20.0, 0.3);
  EXPECT_DOUBLE_EQ(first_joint_after(*commander, 0.05), 0.3);
  controller.send(20.1, 0.4);
  EXPECT_TRUE(wait_for_first_joint(*commander, 0.4, 2.0));
  EXPECT_EQ(commander->control().state(commander->robot()).fault, "");
  // The world model follows the state it kept.
  EXPECT_DOUBLE_EQ(commander->robot().joint_positions()[0], 0.4);
}

TEST(JointStateOrder, AControllerThatStartsAgainIsHeardWithItsClockFromZero) {
  StandInController controller(kComebackDomain);
  auto commander = controller.connect([] { return std::make_unique<Commander>(kComebackDomain); });
  controller.send(50.0, 0.2);
  ASSERT_TRUE(wait_for_first_joint(*commander, 0.2, 2.0));
  // Silent beyond the state timeout (0.5 s): the robot is faulted...
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  const RobotState silent = commander->control().state(commander->robot());
  EXPECT_EQ(silent.fault.rfind("no joint state from 'ur10e' for ", 0), 0u) << silent.fault;
  // ...and a controller started again counts from zero: its samples are taken, the fault clears.
  controller.send(0.01, 0.6);
  ASSERT_TRUE(wait_for_first_joint(*commander, 0.6, 2.0));
  EXPECT_EQ(commander->control().state(commander->robot()).fault, "");
  // From then on its own order holds again: an older sample of the new clock is dropped.
  controller.send(0.02, 0.7);
  ASSERT_TRUE(wait_for_first_joint(*commander, 0.7, 2.0));
  controller.send(0.015, 1.1);
  EXPECT_DOUBLE_EQ(first_joint_after(*commander, 0.05), 0.7);
}

// A driver's joint names (the scene's `joint_names`) are the names on the wire both ways: the
// joint states carry them, and a trajectory in them moves the robot.
TEST(JointNames, ADriversNamesAreTheNamesOnTheWire) {
  const std::string scene = std::string(CENTRIC_SOURCE_DIR) + "/tests/dds/scenes/ur_driver_names.yaml";
  Controller controller(kDriverNamesDomain, 0.25, scene);
  Commander commander(kDriverNamesDomain, 0.5, 5.0, scene);
  const std::vector<std::string> expected = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                             "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  EXPECT_EQ(dds::wire_joint_names(commander.robot(), {{"ur10e", commander.cell.joint_names(commander.robot())}}),
            expected);
  const dds::Participant listener(kDriverNamesDomain);
  const dds::Entity states =
      listener.reader("rt/joint_states", sensor_msgs_msg_dds__JointState__desc, dds::QosProfile::reliable);
  std::vector<std::string> heard;
  const auto start = std::chrono::steady_clock::now();
  while (heard.empty() && seconds_since(start) < 5.0) {
    dds::take_all<sensor_msgs_msg_dds__JointState_>(states.get(), [&](const sensor_msgs_msg_dds__JointState_& m) {
      heard = dds::read(m).names;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(heard, expected);
  const Robot& robot = commander.robot();
  const JointTrajectory move = turn_first_axis(robot, commander.control().state(robot).q, 0.2);
  const Execution e = commander.control().execute(robot, move);
  ASSERT_EQ(e.wait(), ExecutionStatus::succeeded) << e.reason();
  EXPECT_LE((controller.cell.control().state(controller.robot()).q - move.goal()).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace centric
