// A command a Sequence started early (hand_over.hpp) that cannot take the robot over waits for
// the motion before it to end, as it would have without a blend.
#pragma once

#include "centric/command/command.hpp"
#include "centric/command/hand_over.hpp"

#include <functional>

namespace centric {

/// `command` runs on once the command before has ended: `work` then runs as the command's
/// processing (timed; what it throws fails the command). If that one did not succeed, or
/// `command` is cancelled meanwhile, `command` ends cancelled and `work` never runs.
void wait_for_motion_before(Command& command, HandOver& before, std::function<void()> work);

}  // namespace centric
