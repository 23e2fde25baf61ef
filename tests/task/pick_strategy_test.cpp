// PickStrategy end to end in SimControl: a resting box that is told to move is picked by the
// manipulator the service directory selects, carried and put down where the command said;
// selection failures (payload, hint, reach) fail the command before anything moves.
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"

#include "support/test_support.hpp"
#include "task/pick_cell.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace centric {
namespace {

using test_support::OneRobotPickCell;
using test_support::PickCell;
using test_support::poses_near;
using test_support::throws;

constexpr double kTol = 1e-6;

// The first step of `object` by `strategy` in the command's trace (a copy).
std::optional<DelegationStep> find_step(const Command& c, const std::string& object, const std::string& strategy) {
  for (const DelegationStep& s : c.trace().steps())
    if (s.object == object && s.strategy == strategy) return s;
  return std::nullopt;
}

// The grip site named by the Pick step: "selected ur10e+gripper at grip_top: ...".
std::string picked_site(const Command& c, const std::string& piece) {
  const std::optional<DelegationStep> s = find_step(c, piece, "Pick");
  if (!s) return "";
  const auto at = s->action.find(" at ");
  const auto colon = s->action.find(':', at);
  if (at == std::string::npos || colon == std::string::npos) return "";
  return s->action.substr(at + 4, colon - at - 4);
}

// The two-robot cell: a UR5e with a 3 kg cup facing the UR10e, both reaching the boxes.
struct TwoRobotPickCell : PickCell {
  const PhysicalObject* box;   // 6 kg unless told
  const PhysicalObject* box2;
  explicit TwoRobotPickCell(double box_kg = 6.0) {
    add_manipulator("ur10e", Pose::identity(), test_support::stacking_vacuum());
    add_manipulator("ur5e", Pose::from_xyz_rpy(1.0, 0.3, 0, 0, 0, std::numbers::pi), test_support::small_cup());
    box = &add_box("box1", {0.3, 0.3, 0.2}, box_kg, 0.55, 0.45);
    box2 = &add_box("box2", {0.3, 0.3, 0.3}, 4.0, 0.6, 0.0);
    start();
  }
};

TEST(PickStrategy, PicksARestingBoxAndPutsItOnAnother) {
  OneRobotPickCell c;
  c.start();
  const FrameGraph& frames = c.world.frames();
  auto box1 = c.cell->object("box1");
  auto cmd = box1.frame("bottom").move(lin(c.cell->object("box2").frame("top")));
  ASSERT_EQ(cmd->status(), CommandStatus::succeeded) << cmd->reason();
  EXPECT_TRUE(poses_near(frames.lookup(c.box2->frame("top"), c.box1->frame("bottom")), Pose::identity(), kTol));
  EXPECT_EQ(c.world.parent_object(*c.box1), c.box2);
  EXPECT_FALSE(c.gripper->holding());
  // Retreated along the grip frame's -z.
  const std::string site = picked_site(*cmd, "box1");
  ASSERT_TRUE(c.box1->find_frame(site)) << cmd->trace().to_text();
  EXPECT_TRUE(poses_near(frames.lookup(c.box1->frame(site), c.gripper->tcp()), Pose::from_translation(0, 0, -0.1), kTol));
  // The trace names the robot that did it.
  const std::optional<DelegationStep> chosen = find_step(*cmd, "ur10e", "Selection");
  ASSERT_TRUE(chosen.has_value()) << cmd->trace().to_text();
  EXPECT_NE(chosen->action.find("chosen for box1 (est. "), std::string::npos) << chosen->action;
  EXPECT_EQ(c.directory->reserved_by(*c.box1), "");
  // Resting again: the same strategy picks it a second time, back onto the floor.
  auto back = box1.move(lin(c.cell->frame("world"), Pose::from_xyz_rpy(0.6, 0.35, 0.1, 0, 0, 0.2)));
  ASSERT_EQ(back->status(), CommandStatus::succeeded) << back->reason();
  EXPECT_TRUE(poses_near(c.world.pose(*c.box1), Pose::from_xyz_rpy(0.6, 0.35, 0.1, 0, 0, 0.2), kTol));
  EXPECT_EQ(c.world.parent_object(*c.box1), nullptr);
}

TEST(PickStrategy, HonoursTheOptionsApproachAndTheTargetOffset) {
  OneRobotPickCell c;
  PickOptions options;
  options.approach = 0.05;
  options.lift = 0.2;
  c.start(options);
  const Pose offset = Pose::from_xyz_rpy(0.02, -0.03, 0, 0, 0, 0.3);
  auto cmd = c.cell->object("box1").frame("bottom").move(ptp(c.cell->object("box2").frame("top"), offset).with_speed(0.5));
  ASSERT_EQ(cmd->status(), CommandStatus::succeeded) << cmd->reason();
  const FrameGraph& frames = c.world.frames();
  EXPECT_TRUE(poses_near(frames.lookup(c.box2->frame("top"), c.box1->frame("bottom")), offset, kTol));
  const std::string site = picked_site(*cmd, "box1");
  ASSERT_TRUE(c.box1->find_frame(site)) << cmd->trace().to_text();
  EXPECT_TRUE(poses_near(frames.lookup(c.box1->frame(site), c.gripper->tcp()), Pose::from_translation(0, 0, -0.05), kTol));
}

TEST(PickStrategy, ChoosesTheManipulatorThatCanCarryTheBox) {
  TwoRobotPickCell c;
  const JointVector q5 = c.robots[1]->joint_positions();
  auto cmd = c.cell->object("box1").frame("bottom").move(lin(c.cell->object("box2").frame("top")));
  ASSERT_EQ(cmd->status(), CommandStatus::succeeded) << cmd->reason();
  EXPECT_TRUE(poses_near(c.world.frames().lookup(c.box2->frame("top"), c.box->frame("bottom")), Pose::identity(), kTol));
  EXPECT_TRUE(find_step(*cmd, "ur10e", "Selection").has_value()) << cmd->trace().to_text();
  EXPECT_FALSE(find_step(*cmd, "ur5e", "Selection").has_value()) << cmd->trace().to_text();
  const std::optional<DelegationStep> pick = find_step(*cmd, "box1", "Pick");
  ASSERT_TRUE(pick.has_value()) << cmd->trace().to_text();
  EXPECT_NE(pick->action.find("selected ur10e+gripper"), std::string::npos) << pick->action;
  EXPECT_NE(pick->action.find("ur5e+cup: payload"), std::string::npos) << pick->action;
  EXPECT_EQ(c.robots[1]->joint_positions(), q5);  // the UR5e did not move
}

TEST(PickStrategy, LightBoxGoesToTheFasterOfTwoCapableManipulators) {
  TwoRobotPickCell c(1.0);
  auto cmd = c.cell->object("box1").frame("bottom").move(lin(c.cell->object("box2").frame("top")));
  ASSERT_EQ(cmd->status(), CommandStatus::succeeded) << cmd->reason();
  const std::optional<DelegationStep> pick = find_step(*cmd, "box1", "Pick");
  ASSERT_TRUE(pick.has_value());
  // Both can: the ranking is in the describe(), the chosen one is first and has the Selection step.
  EXPECT_NE(pick->action.find("also"), std::string::npos) << pick->action;
  const bool ur10e = find_step(*cmd, "ur10e", "Selection").has_value();
  const bool ur5e = find_step(*cmd, "ur5e", "Selection").has_value();
  EXPECT_NE(ur10e, ur5e) << cmd->trace().to_text();
  EXPECT_NE(pick->action.find(ur10e ? "selected ur10e+gripper" : "selected ur5e+cup"), std::string::npos);
}

TEST(PickStrategy, AHintForARobotThatCannotCarryItFailsNamingTheHint) {
  TwoRobotPickCell c;
  const Pose before = c.world.pose(*c.box);
  const double t0 = c.control->now();
  EXPECT_TRUE(throws<NoHandlerError>(
      [&] { c.cell->object("box1").frame("bottom").move(lin(c.cell->object("box2").frame("top")).with_robot("ur5e")); },
      {"no manipulator can carry box1 (asked for ur5e)", "ur5e+cup: payload", "ur10e+gripper: not the robot asked for"}));
  EXPECT_EQ(c.control->now(), t0);
  EXPECT_TRUE(poses_near(c.world.pose(*c.box), before, 1e-12));
  EXPECT_EQ(c.directory->reserved_by(*c.box), "");
}

TEST(PickStrategy, AHintForARobotThatCanIsFollowed) {
  TwoRobotPickCell c(1.0);
  auto cmd = c.cell->object("box1").frame("bottom").move(lin(c.cell->object("box2").frame("top")).with_robot("ur5e"));
  ASSERT_EQ(cmd->status(), CommandStatus::succeeded) << cmd->reason();
  EXPECT_TRUE(find_step(*cmd, "ur5e", "Selection").has_value()) << cmd->trace().to_text();
  EXPECT_TRUE(poses_near(c.world.frames().lookup(c.box2->frame("top"), c.box->frame("bottom")), Pose::identity(), kTol));
}

TEST(PickStrategy, ABoxTooHeavyForEveryoneFailsBeforeAnyMotion) {
  TwoRobotPickCell c(20.0);
  const Pose before = c.world.pose(*c.box);
  const double t0 = c.control->now();
  const JointVector q10 = c.robots[0]->joint_positions(), q5 = c.robots[1]->joint_positions();
  auto cmd = MotionCommand::make(c.cell->object("box1").frame("bottom"), lin(c.cell->object("box2").frame("top")));
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::failed);
  EXPECT_TRUE(throws<NoHandlerError>([&] { cmd->get(); },
                                     {"no manipulator can carry box1", "ur10e+gripper: payload 8 kg < 20 kg",
                                      "ur5e+cup: payload 3 kg < 20 kg"}));
  EXPECT_EQ(c.control->now(), t0);
  EXPECT_TRUE(poses_near(c.world.pose(*c.box), before, 1e-12));
  EXPECT_EQ(c.robots[0]->joint_positions(), q10);
  EXPECT_EQ(c.robots[1]->joint_positions(), q5);
  EXPECT_EQ(c.directory->reserved_by(*c.box), "");
  // The refusal is in the trace, by the Pick strategy of box1.
  const std::optional<DelegationStep> refused = find_step(*cmd, "box1", "Pick");
  ASSERT_TRUE(refused.has_value()) << cmd->trace().to_text();
  EXPECT_EQ(refused->action.rfind("refused: ", 0), 0u) << refused->action;
}

// What rests on a piece is lifted with it: a 4 kg box under a 6 kg one weighs 10 kg to the
// selection (the cup takes 8 kg). Before, the 6 kg (or 5 t) on top were carried unweighed.
TEST(PickStrategy, APieceIsWeighedWithWhatRestsOnIt) {
  OneRobotPickCell c;
  const PhysicalObject& top = c.world.add_object(Workpiece::box("top", {0.2, 0.2, 0.1}, 6.0), Pose::identity());
  c.world.place(top, c.box2->frame("top"), Pose::from_translation(0, 0, 0.05));
  EXPECT_DOUBLE_EQ(c.world.carried_mass(*c.box2), 10.0);
  c.start();
  const double t0 = c.control->now();
  auto cmd = MotionCommand::make(c.cell->object("box2").frame("bottom"), lin(c.cell->frame("world"),
                                                                              Pose::from_translation(0.6, 0.0, 0.0)));
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::failed);
  EXPECT_TRUE(throws<NoHandlerError>([&] { cmd->get(); },
                                     {"no manipulator can carry box2", "payload 8 kg < 10 kg (box2 with what rests on it)"}));
  EXPECT_EQ(c.control->now(), t0);
}

// A target that moves with the piece (its own frame, or a piece resting on it) is refused before
// any motion: the piece would have been put down in the air (before: "succeeded").
TEST(PickStrategy, ATargetThatMovesWithThePieceIsRefused) {
  OneRobotPickCell c;
  c.start();
  const double t0 = c.control->now();
  auto box1 = c.cell->object("box1");
  auto self = MotionCommand::make(box1.frame("bottom"), lin(box1.frame("top")));
  self->execute();
  EXPECT_EQ(self->wait(), CommandStatus::failed);
  EXPECT_NE(self->reason().find("its target box1/top moves with box1 (it is on box1 or rests on it)"), std::string::npos)
      << self->reason();
  EXPECT_EQ(c.control->now(), t0);
  // box1 onto box2, then box2 onto box1's top: box1 rests on box2 by then.
  auto box2 = c.cell->object("box2");
  auto seq = Sequence::make({MotionCommand::make(box1.frame("bottom"), lin(box2.frame("top"))),
                             MotionCommand::make(box2.frame("bottom"), lin(box1.frame("top")))});
  seq->execute();
  EXPECT_EQ(seq->wait(), CommandStatus::failed);
  EXPECT_NE(seq->reason().find("its target box1/top moves with box2"), std::string::npos) << seq->reason();
  EXPECT_EQ(c.world.parent_object(*c.box1), c.box2);
  EXPECT_EQ(c.world.parent_object(*c.box2), nullptr);
}

TEST(PickStrategy, APlacePoseOutOfReachFailsBeforeAnyMotion) {
  OneRobotPickCell c(2.5, 2.5);  // box2 2.5 m out, the UR10e reaches 1.3 m
  c.start();
  const Pose before = c.world.pose(*c.box1);
  const double t0 = c.control->now();
  const JointVector q = c.ur10e->joint_positions();
  EXPECT_TRUE(throws<NoHandlerError>(
      [&] { c.cell->object("box1").frame("bottom").move(lin(c.cell->object("box2").frame("top"))); },
      {"no manipulator can carry box1", "ur10e+gripper: cannot reach box1 at grip_top at the place pose"}));
  EXPECT_EQ(c.control->now(), t0);
  EXPECT_TRUE(poses_near(c.world.pose(*c.box1), before, 1e-12));
  EXPECT_EQ(c.ur10e->joint_positions(), q);
  EXPECT_EQ(c.directory->reserved_by(*c.box1), "");
}

TEST(PickStrategy, ASequenceOfTwoPicksStacksThreeBoxes) {
  OneRobotPickCell c;
  const PhysicalObject& box3 = c.add_box("box3", {0.2, 0.2, 0.15}, 1.5, 0.45, 0.65, -0.3);
  c.start();
  auto box1 = c.cell->object("box1");
  auto seq = Sequence::make({MotionCommand::make(box1.frame("bottom"), lin(c.cell->object("box2").frame("top"))),
                             MotionCommand::make(c.cell->object("box3").frame("bottom"), lin(box1.frame("top")))});
  seq->execute();
  ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  const FrameGraph& frames = c.world.frames();
  EXPECT_TRUE(poses_near(frames.lookup(c.box2->frame("top"), c.box1->frame("bottom")), Pose::identity(), kTol));
  EXPECT_TRUE(poses_near(frames.lookup(c.box1->frame("top"), box3.frame("bottom")), Pose::identity(), kTol));
  EXPECT_EQ(c.world.parent_object(*c.box1), c.box2);
  EXPECT_EQ(c.world.parent_object(box3), c.box1);
  EXPECT_FALSE(c.gripper->holding());
  EXPECT_EQ(c.directory->reserved_by(*c.box1), "");
  EXPECT_EQ(c.directory->reserved_by(box3), "");
  for (const auto& child : seq->children()) EXPECT_TRUE(find_step(*child, "ur10e", "Selection").has_value());
}

// Rest episodes of a robot: runs of cycles with every joint's speed under 1e-9 rad/s after it
// has moved.
int rest_episodes(const std::vector<double>& speeds) {
  int episodes = 0;
  bool moved = false, resting = false;
  for (double v : speeds) {
    const bool rest = v < 1e-9;
    if (!rest) moved = true;
    if (rest && !resting && moved) ++episodes;
    resting = rest;
  }
  return episodes;
}

// Two picks of one robot in a Sequence, the first with a blend: the second pick, started while the
// first one's retreat runs, continues the robot from there. The retreat blends into the next
// approach, so the robot stops only where it grips and releases (and at the end), and the
// reservation passes from piece to piece.
TEST(PickStrategy, TwoPicksOfOneRobotFlowFromTheRetreatIntoTheNextApproach) {
  for (const double blend : {0.0, 0.05}) {
    SCOPED_TRACE(blend);
    OneRobotPickCell c;
    const PhysicalObject& box3 = c.add_box("box3", {0.2, 0.2, 0.15}, 1.5, 0.45, 0.65, -0.3);
    PickOptions options;
    options.blend = blend;  // the pick's own corners: above the grip, the top of the lift, above the place
    c.start(options);
    std::vector<double> speeds;
    c.control->on_cycle([&](double) { speeds.push_back(c.control->state(*c.ur10e).qd.cwiseAbs().maxCoeff()); });
    auto box1 = c.cell->object("box1");
    auto first = MotionCommand::make(box1.frame("bottom"), lin(c.cell->object("box2").frame("top")).with_blend(blend));
    auto second = MotionCommand::make(c.cell->object("box3").frame("bottom"), lin(box1.frame("top")));
    auto seq = Sequence::make({first, second});
    seq->execute();
    ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
    const FrameGraph& frames = c.world.frames();
    EXPECT_TRUE(poses_near(frames.lookup(c.box2->frame("top"), c.box1->frame("bottom")), Pose::identity(), kTol));
    EXPECT_TRUE(poses_near(frames.lookup(c.box1->frame("top"), box3.frame("bottom")), Pose::identity(), kTol));
    EXPECT_EQ(c.directory->reserved_by(*c.box1), "");
    EXPECT_EQ(c.directory->reserved_by(box3), "");
    const std::string trace = second->trace().to_text();
    if (blend == 0.0) {
      // Stop and go: at rest after each of the 2 x 6 motions.
      EXPECT_EQ(rest_episodes(speeds), 12);
      EXPECT_EQ(trace.find("continuing its motion before"), std::string::npos) << trace;
      continue;
    }
    // Grip, release, grip, release, the end: no stop between the first retreat and the next grip.
    EXPECT_EQ(rest_episodes(speeds), 5);
    EXPECT_NE(trace.find("selected ur10e+gripper at grip_top (continuing its motion before)"), std::string::npos) << trace;
    EXPECT_EQ(c.cell->blends().exact_stops, 0u);
    EXPECT_EQ(c.cell->blends().blended, 7u);  // three corners a pick, and the one between them
  }
}

TEST(PickStrategy, ABusyManipulatorMakesThePickWaitUntilItIsFree) {
  OneRobotPickCell c;
  c.start();
  const Manipulator& m = c.directory->manipulators()[0];
  ASSERT_TRUE(c.directory->reserve(m, *c.box2));  // busy with another piece
  const double t0 = c.control->now();
  const Pose target = Pose::from_translation(0.6, 0.0, 0.1);
  auto cmd = MotionCommand::make(c.cell->object("box1").frame("bottom"), lin(c.cell->frame("world"), target));
  cmd->execute();
  // It waits, running, and nothing moves meanwhile.
  EXPECT_FALSE(cmd->wait_for(0.2));
  EXPECT_EQ(cmd->status(), CommandStatus::running);
  EXPECT_EQ(c.control->now(), t0);
  EXPECT_NE(cmd->trace().to_text().find("waiting for a manipulator: rejected: ur10e+gripper: busy with box2"),
            std::string::npos)
      << cmd->trace().to_text();
  // Free again: the pick goes on by itself.
  c.directory->release(m);
  ASSERT_EQ(cmd->wait(), CommandStatus::succeeded) << cmd->reason();
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), target, 1e-6));
  EXPECT_EQ(c.directory->reserved_by(*c.box1), "");
}

TEST(PickStrategy, CancellingAWaitingPickEndsItAndNothingMoves) {
  OneRobotPickCell c;
  c.start();
  const Manipulator& m = c.directory->manipulators()[0];
  ASSERT_TRUE(c.directory->reserve(m, *c.box2));
  const Pose before = c.world.pose(*c.box1);
  auto cmd = MotionCommand::make(c.cell->object("box1").frame("bottom"),
                                 lin(c.cell->frame("world"), Pose::from_translation(0.6, 0.0, 0.1)));
  cmd->execute();
  cmd->cancel();
  EXPECT_EQ(cmd->wait(), CommandStatus::cancelled);
  EXPECT_NE(cmd->reason().find("cancelled while waiting for a manipulator"), std::string::npos) << cmd->reason();
  c.directory->release(m);  // the forgotten waiter does not start it again
  c.control->wait_idle();
  EXPECT_EQ(c.control->now(), 0.0);
  EXPECT_TRUE(poses_near(c.world.pose(*c.box1), before, 1e-12));
  EXPECT_EQ(c.directory->reserved_by(*c.box1), "");
}

TEST(PickStrategy, AGripIsHandledAsARestingPieceHandlesIt) {
  OneRobotPickCell c;
  c.start();
  // The TCP is not at any grip frame of box1: refused as RestingStrategy refuses.
  EXPECT_TRUE(throws<NoHandlerError>([&] { c.cell->object("box1").grip(); },
                                     {"box1 (Resting): refused: no gripper can take it here", "gripper TCP is"}));
  // Put the TCP on grip_top: the grip is handed to the gripper.
  MotionCommand::make(c.cell->frame("gripper/tcp"), ptp(c.cell->object("box1").frame("grip_top")))->execute().get();
  auto grip = c.cell->object("box1").grip();
  EXPECT_EQ(c.gripper->held(), c.box1);
  EXPECT_NE(grip->trace().to_text().find("grip handed to gripper at grip_top"), std::string::npos) << grip->trace().to_text();
}

TEST(PickStrategy, OtherCommandsAreRefusedNamingWhatItAccepts) {
  OneRobotPickCell c;
  c.start();
  EXPECT_TRUE(throws<NoHandlerError>([&] { c.cell->object("box1").release(); },
                                     {"box1 (Pick): refused: resting; it accepts Lin, Ptp, Circ (picks the piece first), Grip"}));
}

TEST(PickStrategy, ACancelledPickStopsAndFreesTheManipulator) {
  OneRobotPickCell c;
  c.start();
  auto cmd = MotionCommand::make(c.cell->object("box1").frame("bottom"), lin(c.cell->object("box2").frame("top")));
  std::atomic<bool> cancelled{false};
  // Progress is the share of finished steps: past 3 of 8 the piece is gripped.
  const int id = c.control->on_cycle([&](double) {
    if (cmd->progress() > 0.3 && !cancelled.exchange(true)) cmd->cancel();
  });
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::cancelled) << cmd->reason();
  c.control->wait_idle();
  c.control->remove_cycle_observer(id);
  EXPECT_TRUE(cancelled.load());
  EXPECT_EQ(c.directory->reserved_by(*c.box1), "");
  // Stopped holding it: the piece is not dropped, it moves with the gripper from now on.
  EXPECT_EQ(c.gripper->held(), c.box1);
  EXPECT_GT(translation_distance(c.world.frames().lookup(c.box2->frame("top"), c.box1->frame("bottom")), Pose::identity()), 0.05);
}

TEST(PickStrategy, RejectsANullDirectoryAndNegativeDistances) {
  EXPECT_TRUE(throws<InvalidArgument>([] { PickStrategy s(nullptr); }, {"null service directory"}));
  OneRobotPickCell c;
  c.start();
  PickOptions bad;
  bad.lift = -0.1;
  EXPECT_TRUE(throws<InvalidArgument>([&] { PickStrategy s(c.directory, bad); }, {"approach, lift, clearance and blend"}));
  PickOptions no_clearance;
  no_clearance.clearance = -0.01;
  EXPECT_TRUE(throws<InvalidArgument>([&] { PickStrategy s(c.directory, no_clearance); }, {"clearance", ">= 0 m"}));
}

}  // namespace
}  // namespace centric
