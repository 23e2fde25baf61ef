// Failing a command from outside (Command::abort, and an observer that throws): the command
// stops as a cancel stops it and ends failed with the observer's error, whatever it would have
// ended as; the world stays where the stop left it.
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"

#include "command/stacking_cell.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

namespace centric {
namespace {

using test_support::StackingCell;
using test_support::throws;

Pose above(double dz) { return Pose::from_translation(0, 0, dz); }

double distance_to_goal(const StackingCell& c) {
  return c.world.frames().lookup(c.box2->frame("top"), c.box1->frame("bottom")).translation().norm();
}

TEST(Abort, AnObserverThatThrowsWhenTheMotionStartsFailsItBeforeItMoves) {
  StackingCell c;
  const double before = distance_to_goal(c);
  auto cmd = MotionCommand::make(c.cell->object("box1").frame("bottom"), lin(c.cell->object("box2").frame("top")));
  int told = 0;
  cmd->observe([&](const Command& s) {
    ++told;
    if (s.status() == CommandStatus::running) throw InvalidState("observer: the table is not clear");
  });
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::failed);
  EXPECT_EQ(cmd->reason(), "observer: the table is not clear");
  EXPECT_TRUE(throws<InvalidState>([&] { cmd->get(); }, {"observer: the table is not clear"}));
  EXPECT_EQ(told, 2);  // running, then the end
  c.control->wait_idle();
  EXPECT_FALSE(c.control->state(c.robot).moving);
  EXPECT_NEAR(distance_to_goal(c), before, 1e-9);  // cancelled before its first cycle
}

TEST(Abort, AbortFromACycleObserverStopsTheMotionHalfwayAndFailsIt) {
  StackingCell c;
  auto cmd = MotionCommand::make(c.cell->object("box1").frame("bottom"), ptp(c.cell->object("box2").frame("top"), above(0.2)));
  std::atomic<bool> aborted{false};
  const int id = c.control->on_cycle([&](double) {
    if (!aborted && cmd->progress() > 0.3) {
      aborted = true;
      cmd->abort(std::make_exception_ptr(std::runtime_error("force limit exceeded at the wrist")));
    }
  });
  cmd->execute();
  EXPECT_EQ(cmd->wait(), CommandStatus::failed);
  c.control->wait_idle();
  c.control->remove_cycle_observer(id);
  EXPECT_EQ(cmd->reason(), "force limit exceeded at the wrist");
  EXPECT_TRUE(throws<std::runtime_error>([&] { cmd->get(); }, {"force limit exceeded at the wrist"}));
  EXPECT_LT(c.control->state(c.robot).qd.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(translation_distance(c.world.frames().lookup(c.box2->frame("top"), c.box1->frame("bottom")), above(0.2)), 1e-3);
}

TEST(Abort, AnAbortedSequenceCancelsItsRunningChildAndStartsNoMore) {
  StackingCell c;
  auto first = WaitCommand::make(*c.cell, 0.5);
  auto never = WaitCommand::make(*c.cell, 0.1);
  auto seq = Sequence::make({first, never});
  {
    ControlHold hold = c.control->hold();  // the wait has not begun when the abort comes
    seq->execute();
    seq->abort(std::make_exception_ptr(InvalidState("operator pressed stop")));
  }
  EXPECT_EQ(seq->wait(), CommandStatus::failed);
  EXPECT_EQ(seq->reason(), "operator pressed stop");
  EXPECT_EQ(first->status(), CommandStatus::cancelled);
  EXPECT_EQ(never->status(), CommandStatus::cancelled);
  c.control->wait_idle();
  EXPECT_LT(c.control->now(), 0.01);
}

TEST(Abort, OnlyTheFirstAbortCountsAndAFinalCommandStaysAsItEnded) {
  StackingCell c;
  auto w = WaitCommand::make(*c.cell, 0.0);
  w->execute().get();
  w->abort(std::make_exception_ptr(InvalidState("too late")));
  EXPECT_EQ(w->status(), CommandStatus::succeeded);
  EXPECT_EQ(w->reason(), "");

  auto never_run = WaitCommand::make(*c.cell, 0.1);
  never_run->abort(std::make_exception_ptr(InvalidState("first")));
  never_run->abort(std::make_exception_ptr(InvalidState("second")));
  EXPECT_EQ(never_run->wait(), CommandStatus::failed);
  EXPECT_EQ(never_run->reason(), "first");
  EXPECT_THROW(never_run->execute(), CommandStateError);

  auto no_error = WaitCommand::make(*c.cell, 0.1);
  no_error->abort(nullptr);
  EXPECT_EQ(no_error->wait(), CommandStatus::failed);
  EXPECT_TRUE(throws<ExecutionFailed>([&] { no_error->get(); }, {"' aborted"}));
}

}  // namespace
}  // namespace centric
