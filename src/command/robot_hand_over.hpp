// The robot's side of a hand-over between two motion commands (hand_over.hpp): the first
// offers its running motion and says when its point is within the blend radius; the next plans
// its motion from the corner, blends it into the running one from a cycle still to come and
// checks the blended path like any other (limits at the control cycle, collisions).
#pragma once

#include "centric/command/cell.hpp"
#include "centric/command/hand_over.hpp"
#include "centric/command/motion_command.hpp"
#include "robot_motion_plan.hpp"

#include <optional>
#include <span>
#include <string>

namespace centric {

/// Under the hold `execution` starts in: offers it (trajectory as it runs) on the command's
/// hand-over to the next motion and starts a wait that ends when the point X_FP on the flange
/// is within the blend radius of its goal. Nothing without a hand-over or a blend.
void offer_running_motion(Cell& cell, const MotionCommand& motion, const Robot& robot, const Pose& X_FP,
                          const Execution& execution, const Trajectory& trajectory);

/// The motion of a command that takes over `offer`, to the goal X_BG of its point X_FP.
struct BlendedStart {
  PlannedMotion planned;  // the blended motion from `at` on (time 0 there), how it came about
  double at = 0.0;        // [s] control time of the hand-over
  JointVector corner;     // the joints at the corner (the offer's goal)
  double saved = 0.0;     // [s] against stopping at the corner, as planned
  double deviation_share = 0.0;  // BlendTotals::max_deviation_share of this blend
};

/// The motion planned from rest at the corner, blended into the offer's from the next control
/// cycle on and checked against the world; none, with `why`, where it cannot be (a blend that
/// exceeds a limit or collides, a goal that cannot be reached: the caller then starts from rest
/// once the first motion has ended).
std::optional<BlendedStart> blend_from_offer(const Cell& cell, const Robot& robot, const MotionCommand& motion,
                                             const HandOver::Offer& offer, const Pose& X_FP, const Pose& X_BG,
                                             std::span<const JointLimits> limits, std::string& why);

}  // namespace centric
