// The service directory: what each manipulator can carry, which of them can take a piece from
// where it is to where it should go (payload, tool, reach at both ends and their approaches),
// ranked by estimated time, with the reason for every rejection; reservations keep two robots
// off one piece and one robot on one piece at a time.
#include "centric/task/service_directory.hpp"

#include "centric/control/sim_control.hpp"
#include "centric/error.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

namespace centric {
namespace {

using ::testing::HasSubstr;

GripperSpec vacuum(const std::string& name, double max_payload) {
  GripperSpec s;
  s.name = name;
  s.kind = GripperKind::Vacuum;
  s.X_BT = Pose::from_translation(0, 0, 0.12);
  s.mass = MassProperties::solid_box(0.8, {0.1, 0.1, 0.12});
  s.max_payload = max_payload;
  s.grip_force = 300;
  return s;
}

JointVector tool_down(double q1) {
  JointVector q(6);
  q << q1, -1.9, 1.9, -1.57, -std::numbers::pi / 2, 0.0;
  return q;
}

// Two UR10e 2 m apart along x, each with a vacuum gripper; box1 near robot a, box2 between.
struct TwoRobotCell {
  World world;
  Robot a{world, "a", RobotModel::builtin("ur10e"), Pose::identity()};
  Robot b{world, "b", RobotModel::builtin("ur10e"), Pose::from_xyz_rpy(2.0, 0, 0, 0, 0, std::numbers::pi)};
  Gripper ga{world, vacuum("ga", 20), a.flange()};
  Gripper gb{world, vacuum("gb", 8), b.flange()};
  const PhysicalObject& box1 =
      world.add_object(Workpiece::box("box1", {0.3, 0.3, 0.2}, 2.5), Pose::from_xyz_rpy(0.6, -0.3, 0.1, 0, 0, 0.2));
  const PhysicalObject& heavy =
      world.add_object(Workpiece::box("heavy", {0.4, 0.4, 0.3}, 20.0), Pose::from_xyz_rpy(0.7, 0.4, 0.15, 0, 0, 0));
  std::unique_ptr<SimControl> control;
  std::unique_ptr<ServiceDirectory> directory;

  TwoRobotCell() {
    a.set_joint_positions(tool_down(0.3));
    b.set_joint_positions(tool_down(0.3));
    control = std::make_unique<SimControl>(world);
    control->add(a);
    control->add(b);
    directory = std::make_unique<ServiceDirectory>(world, *control);
    directory->add(a, ga);
    directory->add(b, gb);
  }

  PickRequest request(const PhysicalObject& piece, const Pose& X_W_place, std::string hint = {}) const {
    PickRequest r;
    r.object = &piece;
    r.X_W_place = X_W_place;
    r.hint = std::move(hint);
    return r;
  }
};

TEST(Manipulator, PayloadIsTheRatedOneLessTheToolAndNoMoreThanTheToolHolds) {
  TwoRobotCell c;
  ASSERT_EQ(c.directory->manipulators().size(), 2u);
  EXPECT_NEAR(c.directory->manipulators()[0].payload(), 12.5 - 0.8, 1e-12);  // ur10e, 20 kg cup
  EXPECT_NEAR(c.directory->manipulators()[1].payload(), 8.0, 1e-12);         // the cup holds 8 kg
  EXPECT_EQ(c.directory->manipulators()[0].name(), "a+ga");
  EXPECT_TRUE(c.directory->manipulators()[0].X_FT.is_approx(Pose::from_translation(0, 0, 0.12), 1e-12, 1e-12));
}

TEST(ServiceDirectory, RanksWhoCanDoItAndItsJointsPutTheTcpOnTheGripFrame) {
  TwoRobotCell c;
  const Pose place = Pose::from_xyz_rpy(1.0, -0.5, 0.1, 0, 0, 0);
  const Selection s = c.directory->select(c.request(c.box1, place));
  ASSERT_TRUE(s.ok()) << s.describe();
  ASSERT_EQ(s.ranked.size(), 2u) << s.describe();
  EXPECT_LE(s.ranked[0].estimated_s, s.ranked[1].estimated_s);  // best first
  for (const Candidate& c1 : s.ranked) {
    EXPECT_GT(c1.estimated_s, 0.1);
    // The joints it was judged by put the TCP on the grip frame, where box1 is and at the place.
    const Robot& robot = *c1.manipulator.robot;
    const Pose X_WB = c.world.frames().world_pose(robot.base());
    const Pose tcp_pick = X_WB * robot.kinematics().flange_pose(c1.q_pick) * c1.manipulator.X_FT;
    EXPECT_TRUE(tcp_pick.is_approx(c.world.frames().world_pose(c.box1.frame(c1.site)), 1e-6, 1e-6)) << c1.site;
    const Pose tcp_place = X_WB * robot.kinematics().flange_pose(c1.q_place) * c1.manipulator.X_FT;
    const Pose X_base_grip = c.world.frames().lookup(c.box1.base(), c.box1.frame(c1.site));
    EXPECT_TRUE(tcp_place.is_approx(place * X_base_grip, 1e-6, 1e-6)) << c1.site;
  }
  // a stands next to box1 and takes it from the top; b, 1.4 m away, reaches only its near side.
  EXPECT_THAT(s.describe(), HasSubstr("a+ga at grip_top"));
  EXPECT_THAT(s.describe(), HasSubstr("b+gb at grip_px"));
  EXPECT_TRUE(s.rejected.empty());
}

TEST(ServiceDirectory, SaysWhyEachOneCannot) {
  TwoRobotCell c;
  // 20 kg: a carries 11.7 kg, b's cup 8 kg.
  const Selection s = c.directory->select(c.request(c.heavy, Pose::from_translation(1.0, 0.4, 0.15)));
  EXPECT_FALSE(s.ok());
  ASSERT_EQ(s.rejected.size(), 2u);
  EXPECT_EQ(s.rejected[0].manipulator, "a+ga");
  EXPECT_EQ(s.rejected[0].reason, "payload 11.7 kg < 20 kg");
  EXPECT_EQ(s.rejected[1].reason, "payload 8 kg < 20 kg");
  EXPECT_THAT(s.describe(), HasSubstr("rejected: a+ga: payload 11.7 kg < 20 kg; b+gb: payload 8 kg < 20 kg"));
}

TEST(ServiceDirectory, APlacePoseOutOfReachRejectsNamingThePose) {
  TwoRobotCell c;
  const Selection s = c.directory->select(c.request(c.box1, Pose::from_translation(6.0, 0, 0.1)));
  EXPECT_FALSE(s.ok());
  ASSERT_EQ(s.rejected.size(), 2u);
  EXPECT_THAT(s.rejected[0].reason, HasSubstr("cannot reach box1 at grip_top at the place pose"));
}

TEST(ServiceDirectory, AHintKeepsOnlyThatRobot) {
  TwoRobotCell c;
  const Selection s = c.directory->select(c.request(c.box1, Pose::from_translation(1.0, -0.5, 0.1), "b"));
  ASSERT_EQ(s.ranked.size(), 1u) << s.describe();
  EXPECT_EQ(s.ranked[0].manipulator.robot, &c.b);
  ASSERT_EQ(s.rejected.size(), 1u);
  EXPECT_EQ(s.rejected[0].reason, "not the robot asked for (with: b)");
}

TEST(ServiceDirectory, AFaultedRobotIsOutOfServiceUntilTheFaultClears) {
  TwoRobotCell c;
  const PickRequest request = c.request(c.box1, Pose::from_translation(1.0, -0.5, 0.1));
  c.control->inject_drive_fault(c.a, 0.0);
  ASSERT_EQ(c.control->wait(0.01).wait(), ExecutionStatus::succeeded);
  const std::string fault = c.control->state(c.a).fault;
  ASSERT_FALSE(fault.empty());
  const Selection faulted = c.directory->select(request);
  ASSERT_EQ(faulted.ranked.size(), 1u) << faulted.describe();
  EXPECT_EQ(faulted.ranked[0].manipulator.robot, &c.b);
  ASSERT_EQ(faulted.rejected.size(), 1u);
  EXPECT_EQ(faulted.rejected[0].manipulator, "a+ga");
  EXPECT_EQ(faulted.rejected[0].reason, "out of service: " + fault);
  EXPECT_FALSE(faulted.rejected[0].busy);  // not worth waiting for: nobody knows when it clears
  // Cleared, it is offered as before.
  c.control->reset_faults();
  const Selection cleared = c.directory->select(request);
  EXPECT_EQ(cleared.ranked.size(), 2u) << cleared.describe();
  EXPECT_TRUE(cleared.rejected.empty());
}

TEST(ServiceDirectory, ReservationsKeepOneRobotPerPieceAndOnePiecePerRobot) {
  TwoRobotCell c;
  const auto& [ma, mb] = std::pair(c.directory->manipulators()[0], c.directory->manipulators()[1]);
  EXPECT_TRUE(c.directory->reserve(ma, c.box1));
  EXPECT_FALSE(c.directory->reserve(mb, c.box1));   // box1 is a's
  EXPECT_FALSE(c.directory->reserve(ma, c.heavy));  // a is busy
  EXPECT_EQ(c.directory->reserved_by(c.box1), "a+ga");
  const Selection s = c.directory->select(c.request(c.box1, Pose::from_translation(1.0, -0.5, 0.1)));
  ASSERT_EQ(s.ranked.size(), 1u);
  EXPECT_EQ(s.ranked[0].manipulator.robot, &c.b);
  EXPECT_EQ(s.rejected[0].reason, "busy with box1");
  c.directory->release(ma);
  EXPECT_EQ(c.directory->reserved_by(c.box1), "");
  EXPECT_TRUE(c.directory->reserve(mb, c.box1));
}

// A pick that continues a robot's last motion takes its reservation over: the robot is never
// free in between (no waiter is woken), and the pick that ends frees nothing that is not its own.
// Judged as continuing, the busy robot is a candidate from where its motion ends.
TEST(ServiceDirectory, AReservationPassesOnFromPieceToPieceWithoutARelease) {
  TwoRobotCell c;
  const auto& [ma, mb] = std::pair(c.directory->manipulators()[0], c.directory->manipulators()[1]);
  ASSERT_TRUE(c.directory->reserve(ma, c.heavy));
  int woken = 0;
  ASSERT_GE(c.directory->when_released(c.directory->releases(), [&] { ++woken; }), 0);
  EXPECT_FALSE(c.directory->pass_on(mb, c.box1, std::nullopt));  // b holds no reservation
  PickRequest continuing = c.request(c.box1, Pose::from_translation(1.0, -0.5, 0.1));
  continuing.hint = "a";
  EXPECT_FALSE(c.directory->select(continuing).ok());  // a is busy with the heavy box
  continuing.continues = &c.a;
  continuing.q_continued = c.control->state(c.a).q;
  const Selection s = c.directory->select(continuing);
  ASSERT_TRUE(s.ok()) << s.describe();
  EXPECT_EQ(s.ranked[0].manipulator.robot, &c.a);
  EXPECT_TRUE(c.directory->pass_on(ma, c.box1, std::nullopt));
  EXPECT_EQ(c.directory->reserved_by(c.box1), "a+ga");
  EXPECT_EQ(c.directory->reserved_by(c.heavy), "");
  EXPECT_FALSE(c.directory->release_if_for(ma, c.heavy));  // the heavy box's pick ends: not its to free
  EXPECT_EQ(c.directory->reserved_by(c.box1), "a+ga");
  EXPECT_EQ(woken, 0);
  EXPECT_FALSE(c.directory->pass_on(mb, c.box1, std::nullopt));  // box1 is a's
  EXPECT_TRUE(c.directory->release_if_for(ma, c.box1));
  EXPECT_EQ(c.directory->reserved_by(c.box1), "");
  EXPECT_EQ(woken, 1);
}

TEST(ServiceDirectory, APieceTooHeavyForOneIsSharedByTwoRobotsAtSitesOfTheirOwn) {
  scene::SceneCell cell(scene::load_scene(std::string(CENTRIC_SOURCE_DIR) + "/scenes/load_sharing.yaml"));
  const PhysicalObject& box1 = cell.world().object("box1");
  PickRequest r;
  r.object = &box1;
  r.X_W_place = cell.world().pose(box1) * Pose::from_translation(0, 0.3, 0.1);
  const Selection alone = cell.directory().select(r);
  EXPECT_FALSE(alone.ok());
  EXPECT_THAT(alone.describe(), HasSubstr("left+left_cup: payload 11.7 kg < 20 kg"));
  const TeamSelection teams = cell.directory().select_team(r);
  ASSERT_TRUE(teams.ok()) << teams.describe();
  const Team& best = teams.ranked[0];
  ASSERT_EQ(best.members.size(), 2u);
  EXPECT_NE(best.members[0].manipulator.robot, best.members[1].manipulator.robot);
  EXPECT_NE(best.members[0].site, best.members[1].site);
  EXPECT_EQ(best.estimated_s, std::max(best.members[0].estimated_s, best.members[1].estimated_s));
  // Reserved together or not at all.
  std::vector<Manipulator> team{best.members[0].manipulator, best.members[1].manipulator};
  EXPECT_TRUE(cell.directory().reserve_team(team, box1));
  EXPECT_FALSE(cell.directory().reserve_team(team, cell.world().object("box2")));
  for (const Manipulator& m : team) cell.directory().release(m);
  EXPECT_EQ(cell.directory().reserved_by(box1), "");
}

TEST(ServiceDirectory, RefusesAGripperThatIsNotOnTheRobot) {
  TwoRobotCell c;
  EXPECT_THROW(c.directory->add(c.a, c.gb), InvalidArgument);
}

}  // namespace
}  // namespace centric
