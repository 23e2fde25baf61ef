// Macro commands: Sequence (children one after the other) and Parallel (all at once), each
// executed as one atomic step. A child that fails cancels what has not finished (running
// motions stop within limits, the rest never starts) and the macro fails with CommandFailed
// naming that child and its reason (the child's own error is its cause()). Macros nest; their
// progress is the share of finished children. In a Sequence a motion with a blend followed by
// a motion starts that one early, when it enters its radius (hand_over.hpp); the outcomes are
// still judged in order. A Parallel holds its cell's control while it
// starts its children, so on simulated time they all start at the same control cycle.
#pragma once

#include "centric/command/command.hpp"

#include <memory>
#include <vector>

namespace centric {

class HandOver;

class MacroCommand : public Command {
 public:
  const std::vector<CommandPtr>& children() const { return children_; }
  /// The first child's cell.
  Cell* cell() const override;

 protected:
  explicit MacroCommand(std::vector<CommandPtr> children);
  void cancelled_unstarted() override;
  /// Fails this macro naming child i, unless it is final already.
  void fail_with_child(std::size_t i, const Command& child);
  /// False (and this macro failed, naming the child) if a child was started before or appears
  /// twice.
  bool children_ready();
  std::vector<CommandPtr> children_;
};

class Sequence : public MacroCommand {
 public:
  static std::shared_ptr<Sequence> make(std::vector<CommandPtr> children);
  std::string text() const override;
  std::shared_ptr<Command> clone() const override;
  /// The children's undos in reverse order (null if any child cannot be undone).
  std::shared_ptr<Command> make_undo(std::string* why) const override;

 protected:
  using MacroCommand::MacroCommand;
  void start() override;
  void cancel_running() override;

 private:
  void run(std::size_t i);
  void start_child(std::size_t i);
  void link_hand_over(std::size_t i);
  void child_done(std::size_t i);
  void judge_child(std::size_t i);
  std::vector<std::shared_ptr<HandOver>> hand_overs_;  // [i]: child i's to child i + 1
};

class Parallel : public MacroCommand {
 public:
  static std::shared_ptr<Parallel> make(std::vector<CommandPtr> children);
  std::string text() const override;
  std::shared_ptr<Command> clone() const override;
  /// The children's undos, in parallel.
  std::shared_ptr<Command> make_undo(std::string* why) const override;

 protected:
  using MacroCommand::MacroCommand;
  void start() override;
  void cancel_running() override;

 private:
  void child_done(std::size_t i);
  std::mutex mutex_;
  std::size_t finished_ = 0;
  std::size_t first_failed_ = 0;
  bool failed_ = false;
};

}  // namespace centric
