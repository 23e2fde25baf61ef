#include "command_reporter.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/command_errors.hpp"
#include "internal/concat.hpp"

namespace centric {

void CommandReporter::bind(Command& command, RobotControl& control, const Execution& execution,
                           std::function<void()> on_success, std::function<bool(const Execution&)> on_stopped) {
  command.set_running();
  command.set_progress_source([execution] { return execution.progress(); });
  RobotControl* ctl = &control;
  command.set_canceller([ctl, execution] { ctl->cancel(execution); });
  auto self = command.shared_from_this();
  execution.on_done([self, on_success = std::move(on_success), on_stopped = std::move(on_stopped)](const Execution& e) {
    switch (e.status()) {
      case ExecutionStatus::succeeded:
        try {
          if (on_success) on_success();
          self->succeed();
        } catch (...) {
          self->fail(std::current_exception());
        }
        return;
      case ExecutionStatus::cancelled: self->cancelled(internal::cat("cancelled (", e.reason(), ")")); return;
      case ExecutionStatus::stopped:
        if (on_stopped) {
          try {
            if (on_stopped(e)) return;
          } catch (...) {
            self->fail(std::current_exception());
            return;
          }
        }
        [[fallthrough]];
      default: {
        std::string msg = "'";
        msg += self->text();
        msg += "' ";
        msg += to_string(e.status());
        msg += ": ";
        msg += e.reason();
        self->fail(std::make_exception_ptr(ExecutionFailed(msg)));
      }
    }
  });
}

void CommandReporter::process_timed(Command& command, const std::function<void()>& work) {
  const Cell* cell = command.cell();
  const std::shared_ptr<PlanningTally> tally = cell ? cell->planning_tally() : nullptr;  // see Command::execute
  command.add_planning(Command::own_wall_s(work), tally.get());
}

}  // namespace centric
