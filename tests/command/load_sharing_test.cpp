// Load sharing end to end in SimControl: two UR10e facing each other hold one 20 kg box (too
// heavy for either alone) at its two ends. The second grip closes the chain (a constraint, not
// a second parent); a lin of box/bottom runs both robots as one execution, and at every control
// cycle the grippers keep their relative pose and the box its pose in both TCPs; releases hand
// the piece over or let it rest; errors fail before motion naming the robot.
#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/command/shared_hold.hpp"
#include "centric/control/sim_control.hpp"
#include "centric/motion/cartesian_error.hpp"
#include "centric/robot/analytic_ik.hpp"
#include "centric/world/workpiece.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <mutex>
#include <numbers>
#include <vector>

namespace centric {
namespace {

using test_support::poses_near;
using test_support::throws;

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-6;

GripperSpec cup(const std::string& name) {
  GripperSpec s;
  s.name = name;
  s.kind = GripperKind::Vacuum;
  s.X_BT = Pose::from_translation(0, 0, 0.1);
  s.mass = MassProperties::solid_box(1.0, {0.1, 0.1, 0.1});
  s.grip_force = 500.0;
  s.max_payload = 25.0;  // the cups could; the arms (12.5 kg rated, less the cup) cannot
  s.actuation_time = 0.1;
  return s;
}

// Bases 2 m apart, facing each other; the box between them, its -x end towards `left`. Both
// TCPs are put on the grip frames by IK (elbow up), nothing is gripped yet.
struct SharingCell {
  World world;
  Robot left{world, "left", RobotModel::builtin("ur10e"), Pose::identity()};
  Robot right{world, "right", RobotModel::builtin("ur10e"), Pose::from_xyz_rpy(2.0, 0, 0, 0, 0, kPi)};
  Gripper left_cup{world, cup("left_cup"), left.flange()};
  Gripper right_cup{world, cup("right_cup"), right.flange()};
  const PhysicalObject* box = nullptr;
  std::unique_ptr<SimControl> control;
  std::unique_ptr<Cell> cell;

  explicit SharingCell(double mass = 20.0) {
    box = &world.add_object(Workpiece::box("box", {0.8, 0.3, 0.3}, mass), Pose::from_translation(1.0, 0, 0.4));
    put_tcp_on(left, left_cup, "grip_nx");
    put_tcp_on(right, right_cup, "grip_px");
    control = std::make_unique<SimControl>(world);
    cell = std::make_unique<Cell>(world, *control);
    for (Robot* r : {&left, &right}) {
      control->add(*r);
      cell->add(*r);
    }
    for (Gripper* g : {&left_cup, &right_cup}) {
      control->add(*g);
      cell->add(*g);
    }
  }
  ~SharingCell() {
    cell.reset();
    control.reset();
  }

  void put_tcp_on(Robot& robot, const Gripper& g, const char* site) {
    JointVector seed(6);
    seed << 0.0, -1.2, 1.5, -1.8, -1.57, 0.0;
    const Pose X_BS = world.frames().lookup(robot.base(), box->frame(site));
    const IkResult r = AnalyticIk(robot.kinematics()).nearest(X_BS, seed, g.spec().X_BT);
    ASSERT_TRUE(r.ok()) << robot.name();
    robot.set_joint_positions(r.q);
  }

  void grip_both() {
    cell->object("left_cup").grip();
    cell->object("right_cup").grip();
  }
  FrameId bottom() const { return box->frame("bottom"); }
};

// What every control cycle showed.
struct Sample {
  Pose X_tcps;         // X_leftTCP,rightTCP
  Pose X_left_box;     // X_leftTCP,box
  Pose X_right_box;    // X_rightTCP,box (the constraint)
  JointVector q_left, q_right;
};

struct Recorder {
  SharingCell& c;
  std::mutex m;
  std::vector<Sample> samples;
  int id = -1;
  explicit Recorder(SharingCell& cell) : c(cell) {
    id = c.control->on_cycle([this](double) {
      const FrameGraph& f = c.world.frames();
      Sample s{f.lookup(c.left_cup.tcp(), c.right_cup.tcp()), f.lookup(c.left_cup.tcp(), c.box->base()),
               f.lookup(c.right_cup.tcp(), c.box->base()), c.left.joint_positions(), c.right.joint_positions()};
      std::lock_guard lock(m);
      samples.push_back(std::move(s));
    });
  }
  ~Recorder() { c.control->remove_cycle_observer(id); }
};

double pose_gap(const Pose& a, const Pose& b) { return std::max(translation_distance(a, b), angular_distance(a, b)); }

// First and last cycle at which q differs from the one before.
std::pair<int, int> moving_cycles(const std::vector<Sample>& s, JointVector Sample::*q) {
  int first = -1, last = -1;
  for (std::size_t k = 1; k < s.size(); ++k) {
    if ((s[k].*q - s[k - 1].*q).cwiseAbs().maxCoeff() > 0.0) {
      if (first < 0) first = static_cast<int>(k);
      last = static_cast<int>(k);
    }
  }
  return {first, last};
}

TEST(LoadSharing, TheSecondGripHoldsThePieceAsAConstraint) {
  SharingCell c;
  const Pose before = c.world.pose(*c.box);
  c.cell->object("left_cup").grip();
  auto second = GripCommand::make(c.cell->object("right_cup"), "box", "grip_px");
  second->execute().get();
  // One parent for the pose, a constraint for the other; both report the piece.
  EXPECT_EQ(c.world.frames().parent(c.box->base()), c.left_cup.tcp());
  EXPECT_EQ(c.left_cup.held(), c.box);
  EXPECT_EQ(c.right_cup.held(), c.box);
  EXPECT_EQ(c.right_cup.held_site(), "grip_px");
  EXPECT_FALSE(c.left_cup.constrained());
  EXPECT_TRUE(c.right_cup.constrained());
  EXPECT_TRUE(poses_near(c.right_cup.grasp(), c.world.frames().lookup(c.right_cup.tcp(), c.box->base()), 1e-12));
  EXPECT_TRUE(poses_near(c.world.pose(*c.box), before, 1e-12));
  EXPECT_NE(second->trace().to_text().find("sharing it with left_cup"), std::string::npos) << second->trace().to_text();
  // The context gives the piece and both robots the load-sharing strategy.
  const SharedHold hold = shared_hold(*c.cell, *c.box);
  ASSERT_EQ(hold.holders.size(), 2u);
  EXPECT_EQ(hold.holders[0], &c.left_cup);
  EXPECT_EQ(c.cell->holder(*c.box), &c.left_cup);
  EXPECT_EQ(c.cell->object("box").strategy()->name(), "LoadSharing");
  EXPECT_EQ(c.cell->object("left").strategy()->name(), "LoadSharing");
  EXPECT_EQ(c.cell->object("right").strategy()->name(), "LoadSharing");
  EXPECT_EQ(c.cell->object("left_cup").strategy()->name(), "Gripper");
}

TEST(LoadSharing, BoxBottomMovesAsOneSynchronizedMotionAndRestsAfterBothRelease) {
  SharingCell c;
  c.grip_both();
  FrameGraph& frames = c.world.frames();
  const Pose X_tcps0 = frames.lookup(c.left_cup.tcp(), c.right_cup.tcp());
  const Pose X_left_box0 = frames.lookup(c.left_cup.tcp(), c.box->base());
  const Pose grasp = c.right_cup.grasp();
  const Pose goal = frames.world_pose(c.bottom()) * Pose::from_translation(0, 0.18, 0.24);  // 0.3 m away
  std::shared_ptr<Command> cmd;
  {
    Recorder rec(c);
    cmd = c.cell->object("box").frame("bottom").move(lin(c.cell->frame("world"), goal));
    c.control->wait_idle();
    std::lock_guard lock(rec.m);
    ASSERT_GT(rec.samples.size(), 500u);
    double tcps = 0, left_box = 0, right_box = 0;
    for (const Sample& s : rec.samples) {
      tcps = std::max(tcps, pose_gap(s.X_tcps, X_tcps0));
      left_box = std::max(left_box, pose_gap(s.X_left_box, X_left_box0));
      right_box = std::max(right_box, pose_gap(s.X_right_box, grasp));
    }
    std::printf("%zu cycles: relative TCP pose off by %.3g, box in left TCP %.3g, in right TCP %.3g\n",
                rec.samples.size(), tcps, left_box, right_box);
    EXPECT_LE(tcps, kTol);
    EXPECT_LE(left_box, kTol);
    EXPECT_LE(right_box, kTol);
    // One execution: both start at the same cycle and stop at the same cycle.
    const auto l = moving_cycles(rec.samples, &Sample::q_left), r = moving_cycles(rec.samples, &Sample::q_right);
    EXPECT_GE(l.first, 0);
    EXPECT_EQ(l.first, r.first);
    EXPECT_EQ(l.second, r.second);
  }
  EXPECT_EQ(cmd->status(), CommandStatus::succeeded);
  EXPECT_TRUE(poses_near(frames.world_pose(c.bottom()), goal, kTol));
  EXPECT_NE(cmd->trace().to_text().find("executes lin with left and right as one execution"), std::string::npos)
      << cmd->trace().to_text();
  // Release both: each robot is free again, the box rests where it was put.
  c.cell->object("right_cup").release();
  EXPECT_EQ(frames.parent(c.box->base()), c.left_cup.tcp());
  EXPECT_EQ(c.cell->object("box").strategy()->name(), "Delegation");
  c.cell->object("left_cup").release();
  EXPECT_FALSE(c.left_cup.holding());
  EXPECT_FALSE(c.right_cup.holding());
  EXPECT_EQ(c.world.parent_object(*c.box), nullptr);
  EXPECT_EQ(frames.parent(c.box->base()), frames.world());
  EXPECT_TRUE(poses_near(frames.world_pose(c.bottom()), goal, kTol));
  EXPECT_EQ(c.cell->object("box").strategy()->name(), "Resting");
  EXPECT_EQ(c.cell->object("left").strategy()->name(), "RobotMotion");
  c.cell->object("left_cup").move(lin(c.cell->object("left_cup").frame("tcp"), Pose::from_translation(0, 0, -0.1)));
  EXPECT_TRUE(poses_near(frames.world_pose(c.bottom()), goal, kTol));  // it stayed
}

TEST(LoadSharing, ReleasingThePoseParentFirstHandsThePieceOver) {
  SharingCell c;
  c.grip_both();
  FrameGraph& frames = c.world.frames();
  const Pose before = c.world.pose(*c.box);
  c.cell->object("left_cup").release();
  EXPECT_FALSE(c.left_cup.holding());
  EXPECT_EQ(c.right_cup.held(), c.box);
  EXPECT_FALSE(c.right_cup.constrained());
  EXPECT_EQ(frames.parent(c.box->base()), c.right_cup.tcp());
  EXPECT_TRUE(poses_near(c.world.pose(*c.box), before, 1e-12));
  EXPECT_EQ(c.cell->object("box").strategy()->name(), "Delegation");
  c.cell->object("right_cup").release();
  EXPECT_FALSE(c.right_cup.holding());
  EXPECT_EQ(frames.parent(c.box->base()), frames.world());
  EXPECT_TRUE(poses_near(c.world.pose(*c.box), before, 1e-12));
}

TEST(LoadSharing, ParallelReleasesAndAReleaseOfThePieceLetItRest) {
  for (const bool to_piece : {false, true}) {
    SharingCell c;
    c.grip_both();
    const Pose before = c.world.pose(*c.box);
    if (to_piece) {
      auto cmd = c.cell->object("box").release();
      const std::string trace = cmd->trace().to_text();
      EXPECT_NE(trace.find("released by all holders in parallel: left_cup, right_cup"), std::string::npos) << trace;
    } else {
      auto both = Parallel::make({ReleaseCommand::make(c.cell->object("left_cup")),
                                  ReleaseCommand::make(c.cell->object("right_cup"))});
      both->execute().get();
    }
    EXPECT_FALSE(c.left_cup.holding()) << to_piece;
    EXPECT_FALSE(c.right_cup.holding()) << to_piece;
    EXPECT_EQ(c.world.frames().parent(c.box->base()), c.world.frames().world()) << to_piece;
    EXPECT_TRUE(poses_near(c.world.pose(*c.box), before, 1e-12));
  }
}

TEST(LoadSharing, AParallelOfGripsAddressedToThePieceSharesIt) {
  SharingCell c;
  auto box = c.cell->object("box");
  Parallel::make({GripCommand::make(box, "", "grip_nx"), GripCommand::make(box, "", "grip_px")})->execute().get();
  EXPECT_EQ(c.left_cup.held(), c.box);
  EXPECT_EQ(c.right_cup.held(), c.box);
  EXPECT_NE(c.left_cup.constrained(), c.right_cup.constrained());  // one pose parent, one constraint
  EXPECT_EQ(box.strategy()->name(), "LoadSharing");
}

TEST(LoadSharing, ATargetOutOfReachForOneRobotFailsBeforeMotionNamingIt) {
  SharingCell c;
  c.grip_both();
  FrameGraph& frames = c.world.frames();
  const JointVector ql = c.left.joint_positions(), qr = c.right.joint_positions();
  const Pose box = c.world.pose(*c.box);
  const double t0 = c.control->now();
  // The box turns a quarter turn about the right cup's TCP: the right TCP only turns in place,
  // the left one would have to go 1.6 m from its base.
  const Pose X_W_px = frames.world_pose(c.box->frame("grip_px"));
  const Pose turned = X_W_px * Pose::from_xyz_rpy(0, 0, 0, kPi / 2, 0, 0);  // grip_px's x is up
  auto cmd = MotionCommand::make(c.cell->object("box").frame("grip_px"), lin(c.cell->frame("world"), turned));
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::failed);
  EXPECT_TRUE(throws<MotionError>([&] { cmd->get(); }, {"for left", "out of reach"})) << cmd->reason();
  EXPECT_EQ(cmd->reason().find("for right"), std::string::npos) << cmd->reason();
  c.control->wait_idle();
  EXPECT_EQ(c.control->now(), t0);  // not a cycle of motion
  EXPECT_EQ((c.left.joint_positions() - ql).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((c.right.joint_positions() - qr).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(poses_near(c.world.pose(*c.box), box, 1e-12));
}

TEST(LoadSharing, PtpAndTheRobotsOwnMotionsAreRefusedWhileShared) {
  SharingCell c;
  c.grip_both();
  const Pose box = c.world.pose(*c.box);
  const auto world = c.cell->frame("world");
  const Pose up = c.world.frames().world_pose(c.bottom()) * Pose::from_translation(0, 0, 0.1);
  EXPECT_TRUE(throws<NoHandlerError>([&] { c.cell->object("box").frame("bottom").move(ptp(world, up)); },
                                     {"box (LoadSharing): refused: held by left_cup, right_cup", "use lin"}));
  // A motion of one cup goes to its robot, which would tear the chain.
  const auto right_tcp = c.cell->object("right_cup").frame("tcp");
  EXPECT_TRUE(throws<NoHandlerError>(
      [&] { c.cell->object("right_cup").move(lin(right_tcp, Pose::from_translation(0, 0, -0.1))); },
      {"right (LoadSharing): refused: right_cup holds box together with left_cup; move box"}));
  EXPECT_TRUE(throws<NoHandlerError>([&] { c.cell->object("box").grip(); }, {"address a further grip to the gripper"}));
  EXPECT_TRUE(poses_near(c.world.pose(*c.box), box, 1e-12));
  EXPECT_EQ(c.right_cup.held(), c.box);
}

TEST(LoadSharing, AShareHeavierThanAnArmCarriesIsRefused) {
  SharingCell c(24.0);  // 12 kg each; a UR10e (12.5 kg) with its 1 kg cup carries 11.5 kg
  c.grip_both();
  const Pose up = c.world.frames().world_pose(c.bottom()) * Pose::from_translation(0, 0, 0.1);
  EXPECT_TRUE(throws<NoHandlerError>(
      [&] { c.cell->object("box").frame("bottom").move(lin(c.cell->frame("world"), up)); },
      {"left_cup on left would carry 12 kg of box's 24 kg but can carry 11.5 kg"}));
}

TEST(LoadSharing, ACupGripsAPieceHeavierThanItCarriesButMovesItOnlyShared) {
  SharingCell c(40.0);  // more than a cup's 25 kg, 20 kg each when shared (too much for the arms)
  c.cell->object("left_cup").grip();  // gripping is not carrying: the piece still rests
  ASSERT_EQ(c.left_cup.held(), c.box);
  const Pose before = c.world.pose(*c.box);
  const Pose up = c.world.frames().world_pose(c.bottom()) * Pose::from_translation(0, 0, 0.1);
  EXPECT_TRUE(throws<NoHandlerError>(
      [&] { c.cell->object("box").frame("bottom").move(lin(c.cell->frame("world"), up)); },
      {"box weighs 40 kg; left_cup on left can carry 11.5 kg"}));
  EXPECT_TRUE(poses_near(c.world.pose(*c.box), before, 0.0));  // nothing moved
  std::string why;
  EXPECT_FALSE(c.left_cup.fits(*c.box, c.box->grip_sites().front(), &why));
  EXPECT_NE(why.find("weighs 40 kg, 'left_cup' holds at most 25 kg"), std::string::npos) << why;
  EXPECT_TRUE(c.left_cup.fits(*c.box, c.box->grip_sites().front(), &why, 2));  // 20 kg each
}

TEST(LoadSharing, CancelStopsBothRobotsTogether) {
  SharingCell c;
  c.grip_both();
  FrameGraph& frames = c.world.frames();
  const Pose X_tcps0 = frames.lookup(c.left_cup.tcp(), c.right_cup.tcp());
  const Pose start = frames.world_pose(c.bottom());
  const Pose goal = start * Pose::from_translation(0, 0.18, 0.24);
  Recorder rec(c);
  auto cmd = MotionCommand::make(c.cell->object("box").frame("bottom"), lin(c.cell->frame("world"), goal));
  int cycles = 0;  // on the control thread only
  const int id = c.control->on_cycle([&](double) {
    if (++cycles == 600) cmd->cancel();  // 0.6 s into a motion of about 2 s
  });
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::cancelled) << cmd->reason();
  c.control->wait_idle();
  c.control->remove_cycle_observer(id);
  std::lock_guard lock(rec.m);
  double tcps = 0;
  for (const Sample& s : rec.samples) tcps = std::max(tcps, pose_gap(s.X_tcps, X_tcps0));
  EXPECT_LE(tcps, kTol);
  const auto l = moving_cycles(rec.samples, &Sample::q_left), r = moving_cycles(rec.samples, &Sample::q_right);
  EXPECT_EQ(l, r);
  // Stopped on the way, still shared.
  const double moved = translation_distance(frames.world_pose(c.bottom()), start);
  EXPECT_GT(moved, 0.05);
  EXPECT_LT(moved, 0.29);
  EXPECT_EQ(c.cell->object("box").strategy()->name(), "LoadSharing");
}

}  // namespace
}  // namespace centric
