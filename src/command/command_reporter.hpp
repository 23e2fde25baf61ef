// CommandReporter: how the strategies that execute a command report on it (Command's protected
// lifecycle calls), and the binding of a command to a RobotControl execution: running when it
// starts, progress from it, cancel() cancels it, and the command ends as it ends.
#pragma once

#include "centric/command/command.hpp"
#include "centric/control/robot_control.hpp"

#include <functional>

namespace centric {

struct CommandReporter {
  static void running(Command& c) { c.set_running(); }
  static void succeed(Command& c) { c.succeed(); }
  static void fail(Command& c, std::exception_ptr e) { c.fail(std::move(e)); }
  static void cancelled(Command& c, const std::string& why) { c.cancelled(why); }
  static void set_canceller(Command& c, std::function<void()> canceller) { c.set_canceller(std::move(canceller)); }
  static bool cancel_requested(const Command& c) { return c.cancel_requested(); }

  /// Ties `command` to `execution` of `control`; `on_success` runs (on the control's thread)
  /// before the command is marked succeeded, and what it throws fails the command instead.
  /// `on_stopped` (on the control's thread) may take over an execution that ended stopped (a
  /// motion the motion guard stopped plans again): true, and the command goes on running;
  /// false, and it fails; what it throws fails the command with that error.
  static void bind(Command& command, RobotControl& control, const Execution& execution,
                   std::function<void()> on_success = {}, std::function<bool(const Execution&)> on_stopped = {});

  /// Runs `work` (processing of `command` outside its execute(), e.g. a retry once a waited-for
  /// manipulator is free) and adds its wall time to the command's and the cell's planning time,
  /// less the commands it executes (they count their own).
  static void process_timed(Command& command, const std::function<void()>& work);
};

}  // namespace centric
