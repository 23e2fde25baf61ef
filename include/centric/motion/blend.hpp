// Blending (approximate positioning): two consecutive motions of one robot, the first ending at
// rest where the second starts at rest (the via point), joined into one that does not stop
// there. The blend leaves the first motion where its remaining distance to the via point falls
// below the radius (the first cycle from which on it stays inside), and joins the second where
// that one leaves the radius; in between, a quintic in time per joint matches position, velocity
// and acceleration at both ends (so the motion is twice continuously differentiable), as KUKA's
// approximate positioning by distance (C_DIS) replaces the corner by a transition.
// Why not superimpose the tail of the first and the head of the second (q1(t) + q2(t - t0) -
// q_via)? Their jerk-limited profiles end and start with a jerk phase of the same sign on every
// joint that keeps its direction, so the sum reaches twice the jerk limit for any overlap.
// The transition's duration is the shortest of durations from 0.5 to 1 times what stop-and-go
// spends between the two points (a whole number of cycles) that keeps every joint limit
// (validate() at the cycle); if none does, the points move closer to the via point (where the
// motions are slower and below their acceleration limits), and if still none does, it is
// stop-and-go: a blend never exceeds the limits.
// Distances: joint space (the Euclidean norm of q - q_via over all axes [rad]) or Cartesian (the
// distance of a frame on the flange from its position at the via point [m]).
#pragma once

#include "centric/motion/axis_names.hpp"
#include "centric/motion/trajectory.hpp"
#include "centric/robot/kinematics.hpp"

#include <span>

namespace centric {

struct BlendOptions {
  double cycle = 1e-3;  // [s] knot spacing and validate()'s control cycle
  AxisNames names;      // the joints' names for messages (must outlive the call); empty: axis
                        // indices (the Cartesian overload takes the model's)
  double earliest_leave = 0.0;  // [s] leave the first motion no earlier (a running motion is
                                // handed over at a cycle still to come); rounded up to a cycle
};

struct BlendedMotion {
  Trajectory trajectory;    // SampledTrajectory, a knot every cycle; ends at the second's goal at
                            // rest (held for the rest of the last cycle)
  double leave_time = 0.0;  // [s] when it leaves the first motion
  double transition = 0.0;  // [s] duration of the transition; 0: stop and go
  double saved = 0.0;       // [s] stop-and-go's duration minus this one's (>= 0 up to a cycle)
  int tries = 0;            // transitions tried before one kept the limits
};

/// When the frame X_FT on the flange enters the ball of `radius` [m] around where it is at the
/// end of `trajectory`, for good: the first control cycle from which on it stays inside
/// (0 if it starts inside, the duration if it never enters before the end).
double radius_entry_time(const Trajectory& trajectory, const Kinematics& kinematics, const Pose& X_FT, double radius,
                         double cycle);

/// Blend by joint-space distance `radius` [rad] (> 0). InvalidArgument: axis counts or limits
/// that differ, a second motion that does not start where the first ends (within 1e-9) or
/// motions not at rest there. MotionError if even stop-and-go exceeds the limits (the inputs do).
BlendedMotion blend(const Trajectory& first, const Trajectory& second, double radius,
                    std::span<const JointLimits> limits, const BlendOptions& options = {});

/// Blend by the Cartesian distance `radius` [m] of the frame X_FT on the flange; limits are the
/// model's joint limits. The frame stays within the radius of the via point throughout the
/// transition (a transition that would leave the ball is not taken).
BlendedMotion blend(const Trajectory& first, const Trajectory& second, const Kinematics& kinematics, const Pose& X_FT,
                    double radius, const BlendOptions& options = {});

/// Blending into a PTP: the second motion a joint move to `goal`, whose path a PTP does not
/// prescribe. Where the first motion enters the radius (joint distance [rad] from its goal, the
/// via point), the PTP to `goal` is planned from the moving state there (plan_ptp's moving
/// start: every joint's jerk-limited to-rest profile, synchronized), so two time-optimal PTPs,
/// each at its limits to the end, blend without a polynomial transition that would exceed
/// them. Still outside the limits from there (a position limit on the way), the leave point
/// moves closer to the via point, and last it is stop-and-go (first, then the PTP from rest).
/// `transition` is the new PTP's duration. Errors as blend().
BlendedMotion blend_into_ptp(const Trajectory& first, const JointVector& goal, double radius,
                             std::span<const JointLimits> limits, const BlendOptions& options = {});

/// The same with the radius the Cartesian distance [m] of the frame X_FT on the flange from its
/// position at the via point; limits are the model's joint limits.
BlendedMotion blend_into_ptp(const Trajectory& first, const JointVector& goal, const Kinematics& kinematics,
                             const Pose& X_FT, double radius, const BlendOptions& options = {});

}  // namespace centric
