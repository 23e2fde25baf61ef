// The command architecture end to end in SimControl: the delegation chain box -> gripper ->
// robot puts box1/bottom on box2/top; the box's path is the line the command asked for;
// strategies swap at run time; refusals list the chain; sequences and parallels are atomic;
// undo/redo restore poses; cancel stops within limits; the world is unchanged after errors.
#include "centric/command/command_history.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/command/resting_strategy.hpp"
#include "centric/motion/cartesian_error.hpp"
#include "centric/world/frame_errors.hpp"

#include "command/stacking_cell.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <vector>

namespace centric {
namespace {

using test_support::poses_near;
using test_support::StackingCell;
using test_support::throws;

constexpr double kTol = 1e-6;

Pose above(double dz) { return Pose::from_translation(0, 0, dz); }

TEST(CommandChain, StacksBox1OnBox2ThroughGripperAndRobot) {
  StackingCell c;
  auto box1 = c.cell->object("box1");
  auto box2 = c.cell->object("box2");
  auto cmd = box1.frame("bottom").move(lin(box2.frame("top")));
  EXPECT_EQ(cmd->status(), CommandStatus::succeeded);
  const Pose error = c.world.frames().lookup(c.box2->frame("top"), c.box1->frame("bottom"));
  EXPECT_TRUE(poses_near(error, Pose::identity(), kTol));
  // The chain of Fig. 4: the frame, its box, the gripper, the robot.
  const auto steps = cmd->trace().steps();
  ASSERT_EQ(steps.size(), 4u) << cmd->trace().to_text();
  EXPECT_EQ(steps[0].object, "box1/bottom");
  EXPECT_EQ(steps[1].object, "box1");
  EXPECT_EQ(steps[1].strategy, "Delegation");
  EXPECT_NE(steps[1].action.find("delegated to gripper via GeometricTransformation"), std::string::npos);
  EXPECT_EQ(steps[2].object, "gripper");
  EXPECT_NE(steps[2].action.find("delegated to ur10e"), std::string::npos);
  EXPECT_EQ(steps[3].object, "ur10e");
  EXPECT_EQ(steps[3].strategy, "RobotMotion");
  EXPECT_NE(steps[3].action.find("executes lin"), std::string::npos);
  // The rewritten commands move the parents' frames so that the same point follows the line.
  EXPECT_NE(steps[2].command.find("lin gripper/tcp (point box1/bottom)"), std::string::npos) << steps[2].command;
  EXPECT_NE(steps[3].command.find("lin ur10e/flange (point box1/bottom)"), std::string::npos) << steps[3].command;
  // Still held: the box moved with the robot, it was not teleported.
  EXPECT_EQ(c.gripper.held(), c.box1);
}

// A cell made without collision settings has a guard too: one that checks nothing, counts
// nothing and plans nothing, so every strategy takes the same path through it.
TEST(CommandChain, ACellsOwnGuardChecksNothingAndCannotBeRemoved) {
  StackingCell c;
  MotionGuard& guard = c.cell->motion_guard();
  EXPECT_FALSE(guard.checks());
  auto cmd = c.cell->object("box1").frame("bottom").move(lin(c.cell->object("box2").frame("top")));
  EXPECT_EQ(cmd->status(), CommandStatus::succeeded);
  const GuardTotals totals = guard.totals();
  EXPECT_EQ(totals.checked, 0);
  EXPECT_EQ(totals.refused, 0);
  EXPECT_EQ(totals.wall_s, 0.0);
  const JointVector q = c.robot.joint_positions();
  EXPECT_TRUE(throws<InvalidState>([&] { guard.path(c.robot, q, q, {}, "ptp home"); }, {"ptp home", "policy is off"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { c.cell->set_motion_guard(nullptr); }, {"no guard"}));
  EXPECT_EQ(&c.cell->motion_guard(), &guard);
}

TEST(CommandChain, TheBoxFollowsTheLineAtEveryCycle) {
  StackingCell c;
  FrameGraph& frames = c.world.frames();
  const FrameId bottom = c.box1->frame("bottom");
  const Pose start = frames.world_pose(bottom);
  const Pose goal = frames.world_pose(c.box2->frame("top")) * above(0.05);
  std::mutex m;
  std::vector<Pose> seen;
  c.control->on_cycle([&](double) {
    std::lock_guard lock(m);
    seen.push_back(frames.world_pose(bottom));
  });
  c.cell->object("box1").frame("bottom").move(lin(c.cell->object("box2").frame("top"), above(0.05)));
  c.control->wait_idle();
  std::lock_guard lock(m);
  ASSERT_GT(seen.size(), 100u);
  const Eigen::Vector3d a = start.translation(), d = (goal.translation() - a).normalized();
  double worst = 0.0;
  for (const Pose& X : seen) {
    const Eigen::Vector3d r = X.translation() - a;
    worst = std::max(worst, (r - r.dot(d) * d).norm());
  }
  EXPECT_LE(worst, kTol);
  EXPECT_TRUE(poses_near(frames.world_pose(bottom), goal, kTol));
}

// A strategy that takes every command itself and records it.
class Counting final : public ProcessingStrategy {
 public:
  std::string name() const override { return "Counting"; }
  std::string accepts() const override { return "anything"; }
  void process(const CommandableObject& object, Command& command) override {
    ++count;
    refuse(object, *this, command, "counted, not moved");
  }
  std::atomic<int> count{0};
};

TEST(CommandChain, SwappingAStrategyChangesHowTheSameCommandIsHandled) {
  StackingCell c;
  auto box1 = c.cell->object("box1");
  auto target = c.cell->object("box2").frame("top");
  auto counting = std::make_shared<Counting>();
  box1.set_strategy(counting);
  const Pose before = box1.pose();
  EXPECT_TRUE(throws<NoHandlerError>([&] { box1.frame("bottom").move(lin(target, above(0.1))); },
                                     {"box1 (Counting): refused: counted, not moved"}));
  EXPECT_EQ(counting->count.load(), 1);
  EXPECT_TRUE(poses_near(box1.pose(), before, 0.0));
  c.cell->clear_strategy(box1);  // back to the context's strategy: delegation to the gripper
  box1.frame("bottom").move(lin(target, above(0.1)));
  EXPECT_EQ(counting->count.load(), 1);
  EXPECT_TRUE(poses_near(c.world.frames().lookup(c.box2->frame("top"), c.box1->frame("bottom")), above(0.1), kTol));
}

TEST(CommandChain, ARestingBoxRefusesNamingTheChainAndNothingMoves) {
  StackingCell c;
  const JointVector q = c.robot.joint_positions();
  const Pose box2 = c.world.pose(*c.box2);
  auto cmd = MotionCommand::make(c.cell->object("box2").frame("bottom"), lin(c.cell->frame("world"), above(1.0)));
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::failed);
  EXPECT_TRUE(throws<NoHandlerError>([&] { cmd->get(); },
                                     {"box2/bottom (Delegation): delegated to box2", "box2 (Resting): refused: resting, no manipulator holds it"}));
  EXPECT_EQ(c.robot.joint_positions(), q);
  EXPECT_TRUE(poses_near(c.world.pose(*c.box2), box2, 0.0));
}

TEST(CommandChain, UnknownFramesAndUnreachableTargetsAreTypedErrors) {
  StackingCell c;
  EXPECT_TRUE(throws<UnknownFrame>([&] { (void)c.cell->object("box1").frame("bottm"); }, {"box1", "bottm", "bottom"}));
  const JointVector q = c.robot.joint_positions();
  const Pose X_box1 = c.world.pose(*c.box1);
  EXPECT_TRUE(throws<MotionError>([&] { c.cell->object("box1").frame("bottom").move(ptp(c.cell->frame("world"), above(5.0))); },
                                  {"ur10e", "box1/bottom"}));
  EXPECT_TRUE(throws<MotionError>([&] { c.cell->object("box1").frame("bottom").move(lin(c.cell->frame("world"), above(5.0))); },
                                  {"ur10e"}));
  EXPECT_EQ(c.robot.joint_positions(), q);
  EXPECT_TRUE(poses_near(c.world.pose(*c.box1), X_box1, 0.0));
  auto once = MotionCommand::make(c.cell->object("box1").frame("bottom"), lin(c.cell->frame("world"), above(5.0)));
  once->execute();
  once->wait();
  EXPECT_THROW(once->execute(), CommandStateError);
}

// A motion slower than a day (a speed fraction of 1e-6: the PTP alone 2e6 s) is refused before
// it is sampled or checked, fast, and nothing moves.
TEST(CommandChain, AMotionLongerThanADayIsRefusedBeforeItIsPlannedFurther) {
  StackingCell c;
  const JointVector q = c.robot.joint_positions();
  const Pose up = above(0.1) * c.world.frames().world_pose(c.box1->frame("bottom"));  // 0.1 m higher
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(throws<MotionError>(
      [&] { c.cell->object("box1").frame("bottom").move(ptp(c.cell->frame("world"), up).with_speed(1e-6)); },
      {"PTP: it would take", "at speed 1e-06, more than the longest motion planned (86400 s, a day)"}));
  EXPECT_TRUE(throws<MotionError>(
      [&] { c.cell->object("box1").frame("bottom").move(lin(c.cell->frame("world"), up).with_speed(1e-6)); },
      {"LIN: it would take", "s at its speed, more than the longest motion planned (86400 s, a day)"}));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(c.robot.joint_positions(), q);
}

// A motion asked of another robot (a scene's `with:`) is refused, not made by the robot that holds
// the piece (before: it was, and the run reported success).
TEST(CommandChain, AMotionAskedOfAnotherRobotIsNotMadeByTheOneThatHoldsThePiece) {
  StackingCell c;
  const JointVector q = c.robot.joint_positions();
  const Pose up = above(0.1) * c.world.frames().world_pose(c.box1->frame("bottom"));
  EXPECT_TRUE(throws<NoHandlerError>(
      [&] { c.cell->object("box1").frame("bottom").move(lin(c.cell->frame("world"), up).with_robot("r2")); },
      {"asked of robot 'r2' (with:), but box1/bottom is on ur10e's flange: only ur10e can move it"}));
  EXPECT_EQ(c.robot.joint_positions(), q);
  c.cell->object("box1").frame("bottom").move(lin(c.cell->frame("world"), up).with_robot("ur10e"));
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), up, 1e-6));
}

TEST(Macros, SequenceRunsInOrderAndEndsAtTheLastTarget) {
  StackingCell c;
  auto bottom = c.cell->object("box1").frame("bottom");
  auto top = c.cell->object("box2").frame("top");
  auto a = MotionCommand::make(bottom, ptp(top, above(0.2)));
  auto w = WaitCommand::make(*c.cell, 0.25);
  auto b = MotionCommand::make(bottom, lin(top));
  auto seq = Sequence::make({a, w, b});
  std::vector<double> progress;
  seq->observe([&](const Command& s) { progress.push_back(s.progress()); });
  seq->execute();
  ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  EXPECT_EQ(a->status(), CommandStatus::succeeded);
  EXPECT_EQ(w->status(), CommandStatus::succeeded);
  EXPECT_EQ(b->status(), CommandStatus::succeeded);
  EXPECT_DOUBLE_EQ(seq->progress(), 1.0);
  EXPECT_TRUE(poses_near(c.world.frames().lookup(c.box2->frame("top"), c.box1->frame("bottom")), Pose::identity(), kTol));
}

TEST(Macros, AFailingChildCancelsTheRestAndIsNamed) {
  StackingCell c;
  auto bottom = c.cell->object("box1").frame("bottom");
  auto top = c.cell->object("box2").frame("top");
  auto a = MotionCommand::make(bottom, ptp(top, above(0.2)));
  auto bad = MotionCommand::make(bottom, lin(c.cell->frame("world"), above(5.0)));
  auto never = MotionCommand::make(bottom, lin(top));
  auto seq = Sequence::make({a, bad, never});
  seq->execute();
  EXPECT_EQ(seq->wait(), CommandStatus::failed);
  EXPECT_EQ(a->status(), CommandStatus::succeeded);
  EXPECT_EQ(bad->status(), CommandStatus::failed);
  EXPECT_EQ(never->status(), CommandStatus::cancelled);
  EXPECT_TRUE(throws<CommandFailed>([&] { seq->get(); }, {"child 2 of 3", "ur10e"}));
  // The world is where the first child left it.
  EXPECT_TRUE(poses_near(c.world.frames().lookup(c.box2->frame("top"), c.box1->frame("bottom")), above(0.2), kTol));
  EXPECT_FALSE(c.control->state(c.robot).moving);
}

TEST(Macros, ParallelFailureStopsTheRunningSiblingWithinLimits) {
  StackingCell c;
  auto bottom = c.cell->object("box1").frame("bottom");
  auto far = MotionCommand::make(bottom, ptp(c.cell->object("box2").frame("top"), above(0.3)));
  // The wait fails nothing; the grip of an object nobody can reach fails at once.
  auto refused = MotionCommand::make(c.cell->object("box2").frame("bottom"), lin(c.cell->frame("world"), above(1.0)));
  auto par = Parallel::make({Sequence::make({WaitCommand::make(*c.cell, 0.0), far}), Sequence::make({WaitCommand::make(*c.cell, 0.05), refused})});
  par->execute();
  EXPECT_EQ(par->wait(), CommandStatus::failed);
  EXPECT_EQ(far->status(), CommandStatus::cancelled);
  EXPECT_TRUE(throws<CommandFailed>([&] { par->get(); }, {"child 2 of 2", "resting"}));
  c.control->wait_idle();
  const RobotState s = c.control->state(c.robot);
  EXPECT_FALSE(s.moving);
  EXPECT_LT(s.qd.cwiseAbs().maxCoeff(), 1e-9);
}

// A block cancelled before it started left its children created for ever: a waiter on one
// waited for ever, and summaries listed them as never decided. They are cancelled with it,
// nested blocks too.
TEST(Macros, ABlockCancelledBeforeItStartedCancelsItsChildren) {
  StackingCell c;
  auto wait = WaitCommand::make(*c.cell, 1.0);
  auto inner = WaitCommand::make(*c.cell, 2.0);
  auto nested = Parallel::make({inner});
  auto seq = Sequence::make({wait, nested});
  seq->cancel();
  EXPECT_EQ(seq->status(), CommandStatus::cancelled);
  for (const CommandPtr& child : {CommandPtr(wait), CommandPtr(nested), CommandPtr(inner)}) {
    ASSERT_TRUE(child->wait_for(1.0)) << child->text();
    EXPECT_EQ(child->status(), CommandStatus::cancelled) << child->text();
    EXPECT_EQ(child->reason(), "cancelled before it started");
  }
}

TEST(Macros, ReusedOrRepeatedChildrenFailAtOnceNamingThem) {
  StackingCell c;
  auto w = WaitCommand::make(*c.cell, 0.01);
  w->execute();
  w->wait();
  auto par = Parallel::make({WaitCommand::make(*c.cell, 0.01), w});
  par->execute();
  EXPECT_EQ(par->wait(), CommandStatus::failed);
  EXPECT_TRUE(throws<CommandStateError>([&] { par->get(); }, {"child 2", "was started before"}));
  auto again = WaitCommand::make(*c.cell, 0.01);
  auto seq = Sequence::make({again, again});
  seq->execute();
  EXPECT_EQ(seq->wait(), CommandStatus::failed);
  EXPECT_TRUE(throws<CommandStateError>([&] { seq->get(); }, {"child 2", "is also child 1"}));
  EXPECT_FALSE(again->started());  // nothing ran
}

TEST(History, UndoAndRedoRestorePoses) {
  StackingCell c;
  auto bottom = c.cell->object("box1").frame("bottom");
  const Pose start = bottom.pose();
  CommandHistory h;
  h.execute(MotionCommand::make(bottom, lin(c.cell->object("box2").frame("top"), above(0.1))));
  const Pose placed = bottom.pose();
  h.undo();
  EXPECT_TRUE(poses_near(bottom.pose(), start, kTol));
  EXPECT_TRUE(h.can_redo());
  h.redo();
  EXPECT_TRUE(poses_near(bottom.pose(), placed, kTol));
  // Release, undo (grips again), redo (releases again).
  h.execute(ReleaseCommand::make(c.cell->object("box1")));
  EXPECT_FALSE(c.gripper.holding());
  EXPECT_EQ(c.cell->object("box1").strategy()->name(), "Resting");
  h.undo();
  EXPECT_EQ(c.gripper.held(), c.box1);
  EXPECT_EQ(c.cell->object("box1").strategy()->name(), "Delegation");
  h.redo();
  EXPECT_FALSE(c.gripper.holding());
  EXPECT_TRUE(poses_near(bottom.pose(), placed, kTol));
}

TEST(History, GripCommandFindsTheGripperAtTheGripFrame) {
  StackingCell c;
  auto box1 = c.cell->object("box1");
  box1.release();
  EXPECT_FALSE(c.gripper.holding());
  EXPECT_TRUE(throws<NoHandlerError>([&] { box1.frame("bottom").move(lin(c.cell->frame("world"))); }, {"resting"}));
  auto grip = box1.grip();
  EXPECT_EQ(c.gripper.held(), c.box1);
  const auto steps = grip->trace().steps();
  ASSERT_GE(steps.size(), 2u);
  EXPECT_NE(steps[0].action.find("grip handed to gripper at grip_top"), std::string::npos) << grip->trace().to_text();
}

TEST(History, ABoxReleasedOntoAnotherRestsThereAndIsGrippedItself) {
  StackingCell c;
  auto box1 = c.cell->object("box1");
  box1.frame("bottom").move(lin(c.cell->object("box2").frame("top")));
  ReleaseCommand::make(box1, c.box2->frame("top"))->execute().get();
  EXPECT_EQ(c.world.parent_object(*c.box1), c.box2);
  EXPECT_EQ(box1.strategy()->name(), "Resting");  // on box2, not held: it does not delegate
  EXPECT_TRUE(throws<NoHandlerError>([&] { box1.frame("bottom").move(lin(c.cell->frame("world"))); },
                                     {"box1 (Resting)", "resting"}));
  box1.grip();
  EXPECT_EQ(c.gripper.held(), c.box1);
  EXPECT_EQ(c.gripper.held_site(), "grip_top");
}

TEST(Cancel, AMotionCancelledHalfwayStopsWithinLimits) {
  StackingCell c;
  auto cmd = MotionCommand::make(c.cell->object("box1").frame("bottom"), ptp(c.cell->object("box2").frame("top"), above(0.2)));
  std::atomic<bool> cancelled{false};
  std::vector<RobotState> states;  // written on the control thread, read after wait_idle
  const int id = c.control->on_cycle([&](double) {
    states.push_back(c.control->state(c.robot));
    if (!cancelled && cmd->progress() > 0.3) {
      cancelled = true;
      cmd->cancel();
    }
  });
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::cancelled);
  c.control->wait_idle();
  c.control->remove_cycle_observer(id);
  const RobotState s = c.control->state(c.robot);
  EXPECT_LT(s.qd.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(throws<CommandCancelled>([&] { cmd->get(); }));
  // Within the limits at every cycle, the stop included.
  ASSERT_GT(states.size(), 10u);
  for (std::size_t k = 1; k < states.size(); ++k) {
    for (int j = 0; j < c.robot.dof(); ++j) {
      const JointLimits& l = c.robot.model().joints[static_cast<std::size_t>(j)].limits;
      ASSERT_LE(std::abs(states[k].qd[j]), l.velocity * (1 + 1e-9)) << "cycle " << k << " joint " << j;
      ASSERT_LE(std::abs(states[k].qdd[j]), l.acceleration * (1 + 1e-9)) << "cycle " << k << " joint " << j;
      ASSERT_LE(std::abs(states[k].qdd[j] - states[k - 1].qdd[j]) / c.control->cycle(), l.jerk * (1 + 1e-9))
          << "cycle " << k << " joint " << j;
    }
  }
  // Short of the goal: it stopped, it did not finish.
  EXPECT_GT(translation_distance(c.world.frames().lookup(c.box2->frame("top"), c.box1->frame("bottom")), above(0.2)), 1e-3);
}

}  // namespace
}  // namespace centric
