// The commands a pick expands into (see pick_strategy.hpp): approach, onto, grip, lift, move,
// place, release, retreat, as one Sequence for the chosen manipulator.
#pragma once

#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/task/manipulator.hpp"
#include "centric/task/pick_strategy.hpp"
#include "centric/task/selection.hpp"

#include <memory>
#include <string>

namespace centric {

/// `motion` is the command as it reached `piece` (moving the piece's base or one of its
/// frames); `chosen` the manipulator, the grip frame it takes it at, the arm configuration the
/// selection checked at the approach (the approach goes there, not to another solution) and the
/// approach and lift lengths it was judged with; `blend` the radius of its corners
/// (PickOptions::blend). The retreat hands the robot over as `motion` would (its hands_over_to:
/// the issuer's next motion), blending within `motion`'s radius and half the approach;
/// `continues`: the approach takes the robot over from the motion before (`motion`'s
/// takes_over_from), which the pick was started early to continue.
std::shared_ptr<Sequence> make_pick_steps(Cell& cell, const MotionCommand& motion, const PhysicalObject& piece,
                                          const Candidate& chosen, double blend, bool continues);

/// The same for a team sharing the load: approaches and grips by every member, then the piece's
/// own lines (lift, transfer, place) that its load-sharing strategy plans for all robots at
/// once, the release by all holders, and the retreats.
std::shared_ptr<Sequence> make_team_pick_steps(Cell& cell, const MotionCommand& motion, const PhysicalObject& piece,
                                               const Team& team, const PickOptions& options);

}  // namespace centric
