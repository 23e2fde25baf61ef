#include "wait_for_motion_before.hpp"

#include "command_reporter.hpp"

#include <memory>

namespace centric {

void wait_for_motion_before(Command& command, HandOver& before, std::function<void()> work) {
  CommandReporter::running(command);
  std::weak_ptr<Command> weak = command.shared_from_this();
  CommandReporter::set_canceller(command, [weak] {
    if (auto self = weak.lock()) CommandReporter::cancelled(*self, "cancelled while waiting for the motion before it");
  });
  before.after_first([self = command.shared_from_this(), work = std::move(work)](bool ok) {
    if (is_final(self->status())) return;  // cancelled meanwhile
    if (!ok) {
      CommandReporter::cancelled(*self, "the motion before it did not end at its goal");
      return;
    }
    CommandReporter::process_timed(*self, [&] {
      try {
        work();
      } catch (...) {
        CommandReporter::fail(*self, std::current_exception());
      }
    });
  });
}

}  // namespace centric
