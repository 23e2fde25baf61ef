// Command: one task step as an object (the paper's Command pattern). The issuer calls execute()
// once; the command then runs asynchronously and its status moves from created to running to
// one final state: succeeded, failed (with a typed error and its reason) or cancelled. wait()
// blocks until it is final, get() also rethrows the error. Observers hear of every status change
// and of progress; they run on the thread that caused the change (for motions, the control's
// thread between two cycles, so a command started from an observer starts at the next cycle).
//
// Subclasses implement start() (and, if they can, cancel_running(), clone() for redo and
// make_undo()); they report back with set_running(), succeed(), fail() and cancelled().
#pragma once

#include "centric/command/command_errors.hpp"
#include "centric/command/delegation_trace.hpp"

#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace centric {

class Cell;
class PlanningTally;

enum class CommandStatus { created, running, succeeded, failed, cancelled };
const char* to_string(CommandStatus status);
inline bool is_final(CommandStatus s) {
  return s == CommandStatus::succeeded || s == CommandStatus::failed || s == CommandStatus::cancelled;
}

class Command : public std::enable_shared_from_this<Command> {
 public:
  using Observer = std::function<void(const Command&)>;

  virtual ~Command() = default;
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  /// Starts the command. A command runs once: a second call throws CommandStateError.
  /// Whatever goes wrong while it is processed (no handler, unreachable target) ends it as
  /// failed rather than being thrown here; get() rethrows it.
  Command& execute();
  /// Cancels: a running motion is stopped within limits, what has not started never starts.
  /// No effect on a final command.
  void cancel();

  CommandStatus status() const;
  bool done() const { return is_final(status()); }
  /// Why it failed or was cancelled ("" otherwise).
  std::string reason() const;
  /// The typed error of a failed or cancelled command (null otherwise).
  std::exception_ptr error() const;
  /// 0..1; motions report the elapsed fraction of their trajectory, macros their children.
  double progress() const;

  /// Blocks until the command is final and its observers have been told.
  CommandStatus wait() const;
  /// Blocks up to `seconds` of wall time; true if final.
  bool wait_for(double seconds) const;
  /// wait(), then rethrows the error unless the command succeeded.
  void get() const;

  /// Called on every status change and progress report from now on; at once (on the calling
  /// thread) if the command is final already. Observers must not wait for the command they
  /// observe (it is settled only after they return). An observer that throws when told of a
  /// change before the end fails the command with what it threw (abort()); told of the end, it
  /// must not throw.
  void observe(Observer observer);
  /// Fails the command from outside (an observer that found it wrong, a check made every
  /// control cycle): what runs is stopped as cancel() stops it, and the command ends as failed
  /// with `error` whatever it would have ended as. The first call counts; no effect on a final
  /// command. From any thread, also from an observer.
  void abort(std::exception_ptr error);
  /// Whether execute() (or a cancel before it) has been called.
  bool started() const;
  /// Wall time [s] spent processing this command (strategies, selection, IK, trajectory
  /// planning) in execute() and in later retries (a pick that waited for a manipulator), without
  /// the commands it executed meanwhile (each counts its own). The cell adds it up
  /// (Cell::planning()).
  double planning_wall_s() const;

  /// The cell the command acts in (null for a macro of no commands).
  virtual Cell* cell() const { return nullptr; }

  /// One line saying what the command does ("lin box1/bottom -> box2/top").
  virtual std::string text() const = 0;
  /// A fresh, not yet executed copy (what redo executes).
  virtual std::shared_ptr<Command> clone() const = 0;
  /// The command that undoes this one after it succeeded, or null with the reason in *why.
  virtual std::shared_ptr<Command> make_undo(std::string* why) const;

  /// How the command travelled along the chain of responsibility (shared with the commands it
  /// was transformed into).
  const DelegationTrace& trace() const { return *trace_; }
  const std::shared_ptr<DelegationTrace>& shared_trace() const { return trace_; }

  /// Ties a command produced from this one (a transformed or expanded command) to this one:
  /// they share the trace, this one ends as `child` ends (same status and error), progress is
  /// forwarded, and cancelling this one cancels the child.
  void follow(const std::shared_ptr<Command>& child);

 protected:
  Command();

  virtual void start() = 0;
  /// Stops what is running (called by cancel() on a running command). The default marks the
  /// command cancelled at once.
  virtual void cancel_running();
  /// Called by cancel() once a command that never started is cancelled. A macro cancels its
  /// children that have not started either: they never will, and would otherwise stay created
  /// (and their waiters wait) for ever.
  virtual void cancelled_unstarted() {}

  /// For subclasses: report the lifecycle. Only the first final report counts.
  void set_running();
  void succeed();
  void fail(std::exception_ptr error);
  void cancelled(const std::string& why);
  void report_progress(double fraction);
  /// A source polled by progress() while running (e.g. the control's execution).
  void set_progress_source(std::function<double()> source);
  /// Running commands set this when they have something cancel() should stop; if cancel()
  /// came first, the canceller runs at once.
  void set_canceller(std::function<void()> canceller);
  bool cancel_requested() const;

 private:
  friend struct CommandReporter;  // lets strategies report on the commands they execute
  bool finish(CommandStatus status, std::exception_ptr error, std::string reason);
  /// Runs `work`; its wall time less that of the execute() calls inside it [s].
  static double own_wall_s(const std::function<void()>& work);
  void add_planning(double wall_s, PlanningTally* tally);
  void notify();

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  CommandStatus status_ = CommandStatus::created;
  std::exception_ptr error_;
  std::string reason_;
  double progress_ = 0.0;
  bool started_ = false;
  bool settled_ = false;  // final, and the observers have run
  bool cancel_requested_ = false;
  std::exception_ptr abort_error_;  // set by abort(): the end it comes to is a failure with it
  double planning_wall_s_ = 0.0;
  std::function<double()> progress_source_;
  std::function<void()> canceller_;
  std::vector<Observer> observers_;
  std::shared_ptr<DelegationTrace> trace_;
};

using CommandPtr = std::shared_ptr<Command>;

}  // namespace centric
