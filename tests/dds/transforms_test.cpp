// The commander's world model on /tf and /tf_static, read back by a plain tf2-style reader:
// fixed frames once (and late joiners get them), moving frames as the world model has them.
#include "dds_cell.hpp"
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/wire.hpp"

#include "tf2_msgs.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <thread>

namespace centric {
namespace {

using namespace test_support;

constexpr int kTransformsDomain = 70;

struct Received {
  std::string parent;
  Pose X;
  double stamp = 0;
};

// child frame -> its last transform, from every message taken within `seconds` (or until
// `enough` says so).
template <class Enough>
std::map<std::string, Received> take_transforms(const dds::Entity& reader, double seconds, Enough enough) {
  std::map<std::string, Received> got;
  const auto start = std::chrono::steady_clock::now();
  while (seconds_since(start) < seconds && !enough(got)) {
    dds::take_all<tf2_msgs_msg_dds__TFMessage_>(reader.get(), [&](const tf2_msgs_msg_dds__TFMessage_& m) {
      for (uint32_t i = 0; i < m.transforms._length; ++i) {
        const auto& t = m.transforms._buffer[i];
        const auto& r = t.transform.rotation;
        const auto& p = t.transform.translation;
        got[t.child_frame_id] = {t.header.frame_id,
                                 Pose::unchecked(Eigen::Quaterniond(r.w, r.x, r.y, r.z), Eigen::Vector3d(p.x, p.y, p.z)),
                                 dds::from_time(t.header.stamp)};
      }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return got;
}

void expect_as_in_world(const std::map<std::string, Received>& got, const FrameGraph& frames, const std::string& child) {
  const auto it = got.find(child);
  ASSERT_NE(it, got.end()) << child;
  const FrameId c = frames.id(child);
  EXPECT_EQ(it->second.parent, frames.name(frames.parent(c))) << child;
  EXPECT_TRUE(it->second.X.is_approx(frames.lookup(frames.parent(c), c), 1e-12, 1e-12)) << child;
}

TEST(Transforms, TheCellsFramesGoOutOnTfAndTfStaticUnderRos2Names) {
  EXPECT_STREQ(tf2_msgs_msg_dds__TFMessage__desc.m_typename, "tf2_msgs::msg::dds_::TFMessage_");
  Controller controller(kTransformsDomain);
  Commander commander(kTransformsDomain);
  const FrameGraph& frames = commander.cell.world().frames();
  // Joining after the commander published: /tf_static is transient local, so it arrives.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const dds::Participant listener(kTransformsDomain);
  const dds::Entity statics =
      listener.reader("rt/tf_static", tf2_msgs_msg_dds__TFMessage__desc, dds::QosProfile::static_transforms);
  const dds::Entity moving = listener.reader("rt/tf", tf2_msgs_msg_dds__TFMessage__desc, dds::QosProfile::transforms);
  const auto fixed = take_transforms(statics, 5.0, [](const auto& got) { return got.count("box2/top") > 0; });
  // A piece's own frames, the tool on the flange: fixed in their parents.
  expect_as_in_world(fixed, frames, "box2/top");
  expect_as_in_world(fixed, frames, "box1/grip_top");
  expect_as_in_world(fixed, frames, "gripper");
  EXPECT_EQ(fixed.count("ur10e/link3"), 0u);  // a joint: on /tf
  // A motion, then the links as the world model has them at its end.
  const Robot& robot = commander.robot();
  const JointTrajectory move = turn_first_axis(robot, commander.control().state(robot).q, 0.3);
  const Execution e = commander.control().execute(robot, move);
  ASSERT_EQ(e.wait(), ExecutionStatus::succeeded) << e.reason();
  const double ended = commander.control().now();
  const auto after = take_transforms(moving, 5.0, [&](const auto& got) {
    const auto it = got.find("ur10e/link1");
    return it != got.end() && it->second.stamp >= ended;
  });
  for (int link = 1; link <= robot.dof(); ++link) expect_as_in_world(after, frames, frames.name(robot.link(link)));
  expect_as_in_world(after, frames, "box1");  // a workpiece's base: it may be picked up
  EXPECT_EQ(after.count("box2/top"), 0u);
}

}  // namespace
}  // namespace centric
