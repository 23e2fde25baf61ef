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

  /// Ties `command` to `execution` of `control`; `on_success` runs (on the control's thread)
  /// before the command is marked succeeded, and what it throws fails the command instead.
  static void bind(Command& command, RobotControl& control, const Execution& execution,
                   std::function<void()> on_success = {});

  /// Runs `work` (processing of `command` outside its execute(), e.g. a retry once a waited-for
  /// manipulator is free) and adds its wall time to the command's and the cell's planning time,
  /// less the commands it executes (they count their own).
  static void process_timed(Command& command, const std::function<void()>& work);
};

}  // namespace centric
