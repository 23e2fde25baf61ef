// ProcessingStrategy: how a commandable object interprets commands in its current context (the
// paper's Strategy pattern): a box resting on a table, a box held by a gripper, a gripper, a
// robot. A cell holds one per object and swaps it when the context changes (a grip, a release)
// or when a program says so; the swap is thread-safe and a command already being processed
// keeps the strategy it started with.
#pragma once

#include <string>

namespace centric {

class Command;
class CommandableObject;

class ProcessingStrategy {
 public:
  virtual ~ProcessingStrategy() = default;
  /// For traces and messages ("Delegation", "RobotMotion", "Resting").
  virtual std::string name() const = 0;
  /// The command types it handles, for messages ("Lin, Ptp, Circ").
  virtual std::string accepts() const = 0;
  /// Handles `command`, which is addressed to `object`: executes it, or delegates it (a new
  /// command that `command` follows), or refuses by throwing NoHandlerError (use refuse()).
  /// Called from Command::execute(); what it throws fails the command.
  virtual void process(const CommandableObject& object, Command& command) = 0;
  /// Whether a motion a Sequence started early (a hand-over, hand_over.hpp) may reach it while
  /// the motion before still runs: one that only passes motions on, or a robot's, which takes
  /// its robot over. Any other (a pick, load sharing, a program's own) gets it once the motion
  /// before has ended, as without a blend.
  virtual bool takes_early_motions() const { return false; }
};

/// Records "refused: why" for `object` in the command's trace and throws NoHandlerError listing
/// every object the command went through and why the last one refused.
[[noreturn]] void refuse(const CommandableObject& object, const ProcessingStrategy& strategy, Command& command,
                         const std::string& why);

}  // namespace centric
