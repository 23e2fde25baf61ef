// Robots and grippers placed in a world: link frames driven by joint values, a gripper on the
// flange, gripping and releasing a box, limits refused rather than clamped.
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/robot/robot_errors.hpp"
#include "centric/world/workpiece.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace centric {
namespace {

using namespace test_support;

constexpr double kTol = 1e-12;
const double kPi = std::numbers::pi;

TEST(Robot, EveryBuiltinModelLoads) {
  const std::vector<std::string> names = RobotModel::builtin_names();
  for (const char* expected : {"ur5e", "ur10e", "iiwa14", "panda"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  EXPECT_GE(names.size(), 5u);
  for (const std::string& n : names) {
    const RobotModel m = RobotModel::builtin(n);
    EXPECT_EQ(m.name, n);
    EXPECT_GE(m.dof(), 6) << n;
    EXPECT_GT(m.payload, 0.0) << n;
    EXPECT_GT(m.reach, 0.0) << n;
    for (const JointModel& j : m.joints) {
      EXPECT_LT(j.limits.lower, j.limits.upper) << n << " " << j.name;
      EXPECT_GT(j.limits.velocity, 0.0) << n << " " << j.name;
      EXPECT_GT(j.limits.acceleration, 0.0) << n << " " << j.name;
      EXPECT_GT(j.limits.jerk, 0.0) << n << " " << j.name;
    }
  }
  EXPECT_TRUE(RobotModel::builtin("ur5e").ur.has_value());
  EXPECT_EQ(RobotModel::builtin("iiwa14").dof(), 7);
  EXPECT_EQ(RobotModel::builtin("panda").dof(), 7);
  EXPECT_TRUE(throws<ModelError>([] { (void)RobotModel::builtin("ur6"); }, {"ur6", "ur5e"}));
}

// Sanity of the published numbers against the chain: the flange never gets farther from the
// base than the sum of the link offsets, it does get close to it, and the published reach (for
// most makers the shoulder-to-wrist or shoulder-to-flange distance) is a sizeable part of it.
// A unit slip (mm for m) or a wrong row in a DH table fails here.
TEST(Robot, PublishedReachMatchesTheChain) {
  std::mt19937 rng(7);
  for (const std::string& name : RobotModel::builtin_names()) {
    const Kinematics k(RobotModel::builtin(name));
    double chain_length = k.model().X_LF.translation().norm();
    for (const JointModel& j : k.model().joints) chain_length += j.X_PJ.translation().norm();
    double farthest = 0.0;
    for (int n = 0; n < 5000; ++n) farthest = std::max(farthest, k.flange_pose(random_within_limits(k, rng)).translation().norm());
    EXPECT_LE(farthest, chain_length + 1e-12) << name;
    EXPECT_GT(farthest, 0.8 * chain_length) << name;
    EXPECT_GT(k.model().reach, 0.5 * chain_length) << name;
    EXPECT_LT(k.model().reach, chain_length + 1e-9) << name;
  }
}

TEST(Robot, LinkFramesFollowJointValues) {
  World world;
  const Pose X_WB = Pose::from_xyz_rpy(0.5, -0.2, 0.8, 0, 0, kPi / 3);
  Robot robot(world, "ur", RobotModel::builtin("ur5e"), X_WB);
  EXPECT_EQ(world.frames().name(robot.flange()), "ur/flange");
  EXPECT_EQ(world.frames().name(robot.link(3)), "ur/link3");
  EXPECT_EQ(world.owner(robot.flange()), &robot.object());
  EXPECT_EQ(robot.object().kind(), ObjectKind::Robot);
  EXPECT_TRUE(robot.joint_positions().isZero());

  std::mt19937 rng(3);
  std::vector<Pose> poses(static_cast<std::size_t>(robot.dof()) + 2);
  std::vector<Eigen::Isometry3d> transforms(poses.size());
  for (int n = 0; n < 200; ++n) {
    const JointVector q = random_within_limits(robot.kinematics(), rng);
    robot.set_joint_positions(q);
    EXPECT_EQ(robot.joint_positions(), q);
    robot.kinematics().forward(q, poses);
    for (int i = 1; i <= robot.dof(); ++i)
      ASSERT_TRUE(world.frames().world_pose(robot.link(i)).is_approx(X_WB * poses[static_cast<std::size_t>(i)], 1e-12));
    // The transforms' overload: the same frames as rotation matrices.
    robot.kinematics().forward(q, transforms);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      ASSERT_LT((transforms[i].linear() - poses[i].rotation_matrix()).norm(), 1e-12);
      ASSERT_LT((transforms[i].translation() - poses[i].translation()).norm(), 1e-12);
    }
    ASSERT_TRUE(robot.flange_pose().is_approx(X_WB * robot.kinematics().flange_pose(q), 1e-12));
  }
}

TEST(Robot, OutOfRangeJointValuesAreRefusedNotClamped) {
  World world;
  Robot robot(world, "iiwa", RobotModel::builtin("iiwa14"), Pose::identity());
  JointVector q = JointVector::Zero(7);
  q[1] = 0.3;
  robot.set_joint_positions(q);
  JointVector bad = q;
  bad[3] = 3.0;  // A4 ranges to about 2.09 rad
  EXPECT_TRUE(throws<InvalidArgument>([&] { robot.set_joint_positions(bad); }, {"iiwa", "3", "outside its range"}));
  EXPECT_EQ(robot.joint_positions(), q);  // unchanged
  EXPECT_TRUE(throws<InvalidArgument>([&] { robot.set_joint_positions(JointVector::Zero(6)); }, {"6 joint values", "7 joints"}));
  bad = q;
  bad[0] = std::nan("");
  EXPECT_THROW(robot.set_joint_positions(bad), InvalidArgument);
}

GripperSpec vacuum_spec() {
  GripperSpec s;
  s.name = "suction";
  s.kind = GripperKind::Vacuum;
  s.X_BT = Pose::from_translation(0, 0, 0.12);
  s.mass = MassProperties::solid_cylinder(0.8, 0.04, 0.12);
  s.max_payload = 6.0;
  s.grip_force = 150.0;
  return s;
}

//   world
//   ├── ur (robot)  ...  ur/flange
//   │                    └── suction (tool), tcp 0.12 along flange z
//   └── box1 (2 kg), placed so that its grip_top coincides with the TCP
TEST(Gripper, GripMakesTheBoxFollowTheRobotAndReleaseLeavesItThere) {
  World world;
  Robot robot(world, "ur", RobotModel::builtin("ur5e"), Pose::identity());
  JointVector q(6);
  q << 0.3, -1.2, 1.5, -1.9, -1.57, 0.2;
  robot.set_joint_positions(q);
  Gripper gripper(world, vacuum_spec(), robot.flange());
  EXPECT_EQ(world.parent_object(gripper.object()), &robot.object());

  const ObjectDescription box_d = Workpiece::box("box1", {0.3, 0.2, 0.2}, 2.0);
  const PhysicalObject& box = world.add_object(box_d, Pose::identity());
  // Place the box so that box1/grip_top == TCP.
  const Pose X_WT = world.frames().world_pose(gripper.tcp());
  const Pose X_BoxGrip = world.frames().lookup(box.base(), box.frame("grip_top"));
  world.place(box, world.frames().world(), X_WT * X_BoxGrip.inverse());

  gripper.grip(box, "grip_top");
  EXPECT_TRUE(gripper.holding());
  EXPECT_EQ(world.parent_object(box), &gripper.object());
  // Gripping again is a state error, not a bad argument, and changes nothing.
  EXPECT_TRUE(test_support::throws<InvalidState>([&] { gripper.grip(box, "grip_top"); }, {"already holds", "box1"}));
  EXPECT_EQ(world.parent_object(box), &gripper.object());
  const Pose X_TBox = world.frames().lookup(gripper.tcp(), box.base());

  q[0] += 0.5;
  q[2] -= 0.3;
  robot.set_joint_positions(q);
  EXPECT_TRUE(world.frames().lookup(gripper.tcp(), box.base()).is_approx(X_TBox, kTol));
  EXPECT_TRUE(world.frames().lookup(gripper.tcp(), box.frame("grip_top")).is_approx(Pose::identity(), 1e-12));

  const Pose released_at = world.pose(box);
  gripper.release();
  EXPECT_FALSE(gripper.holding());
  EXPECT_EQ(world.parent_object(box), nullptr);
  q[0] -= 0.5;
  robot.set_joint_positions(q);
  EXPECT_TRUE(world.pose(box).is_approx(released_at, kTol));
  EXPECT_THROW(gripper.release(), InvalidState);
}

TEST(Gripper, RefusesWhatItCannotHold) {
  World world;
  const FrameId mount = world.frames().add_frame("mount", world.frames().world(), Pose::from_translation(0, 0, 1));
  Gripper gripper(world, vacuum_spec(), mount);
  // TCP at (0, 0, 1.12), z up; grip_top of a box placed below points down: flip the box.
  const PhysicalObject& light = world.add_object(Workpiece::box("light", {0.2, 0.2, 0.2}, 1.0), Pose::identity());
  const PhysicalObject& heavy = world.add_object(Workpiece::box("heavy", {0.2, 0.2, 0.2}, 9.0), Pose::identity());
  EXPECT_TRUE(throws<InvalidArgument>([&] { gripper.grip(light, "grip_top"); }, {"TCP is", "light/grip_top"}));
  // Too heavy to carry alone (6 kg at most), not too heavy to carry as one of two: gripping
  // takes the site, the load is checked where the piece is carried.
  std::string heavy_why;
  EXPECT_FALSE(gripper.fits(heavy, heavy.grip_sites()[0], &heavy_why));
  EXPECT_NE(heavy_why.find("'heavy' weighs 9 kg, 'suction' holds at most 6 kg"), std::string::npos) << heavy_why;
  EXPECT_FALSE(gripper.fits(heavy, heavy.grip_sites()[0], &heavy_why, 1));
  EXPECT_TRUE(gripper.fits(heavy, heavy.grip_sites()[0], &heavy_why, 2));
  EXPECT_TRUE(gripper.takes(heavy, heavy.grip_sites()[0]));
  EXPECT_TRUE(throws<InvalidArgument>([&] { gripper.grip(light, "handle"); }, {"light", "handle"}));

  GripperSpec jaws = vacuum_spec();
  jaws.name = "jaws";
  jaws.kind = GripperKind::ParallelJaw;
  jaws.stroke = 0.1;
  Gripper parallel(world, jaws, mount);
  std::string why;
  EXPECT_FALSE(parallel.fits(light, light.grip_sites()[0], &why));  // 0.2 m wide, jaws open 0.1 m
  EXPECT_NE(why.find("0.2 m wide"), std::string::npos) << why;
  EXPECT_FALSE(parallel.fits(light, light.grip_sites()[1], &why));  // a side: vacuum only
  EXPECT_NE(why.find("does not accept"), std::string::npos) << why;
  jaws.stroke = 0.0;
  jaws.name = "broken";
  EXPECT_THROW(Gripper(world, jaws, mount), InvalidArgument);
}

}  // namespace
}  // namespace centric
