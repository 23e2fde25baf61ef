// Trajectories moved in time: what is left of a running motion from some time on (to check it
// against a world that changed while it runs), and a motion that waits at its start before it
// runs (a robot letting another one pass). Knots every control cycle, so a controller sampling
// them sees the original's states; the last knot is the first at or after the original's end.
#pragma once

#include "centric/motion/trajectory.hpp"

namespace centric {

/// The motion from `from` [s] on: knot k is the state at from + k * cycle. InvalidArgument for
/// a cycle that is not > 0 or a `from` that is not finite.
SampledTrajectory remaining(const Trajectory& trajectory, double from, double cycle);

/// At rest at its start for `delay` [s] (rounded to whole cycles), then `trajectory`.
/// InvalidArgument for a cycle that is not > 0 or a delay that is negative or not finite.
SampledTrajectory delayed(const Trajectory& trajectory, double delay, double cycle);

/// `trajectory` at a fraction s in (0, 1] of its speed: the state at t is the original's at s t,
/// with velocities times s and accelerations times s^2 (every limit the original keeps, this one
/// keeps too). For a motion from rest to rest; InvalidArgument for a cycle that is not > 0 or an
/// s outside (0, 1].
SampledTrajectory slowed(const Trajectory& trajectory, double speed_fraction, double cycle);

}  // namespace centric
