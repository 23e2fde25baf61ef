// JointLimits: what one joint may do. Positions in [rad] (revolute) or [m] (prismatic), their
// derivatives per second. A derivative limit of 0 means "not given" (e.g. a URDF has no
// acceleration or jerk limits): the motion layer refuses to plan with it rather than guess.
#pragma once

#include <limits>

namespace centric {

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = 0.0;      // [rad/s] or [m/s]
  double acceleration = 0.0;  // [rad/s^2] or [m/s^2]
  double jerk = 0.0;          // [rad/s^3] or [m/s^3]
  double effort = 0.0;        // [Nm] or [N]

  bool contains(double q, double tolerance = 0.0) const { return q >= lower - tolerance && q <= upper + tolerance; }
  /// The middle of the range; for a joint without limits (URDF "continuous") 0, for a range
  /// open on one side its finite end: a position the joint can take, never NaN.
  double middle() const {
    const bool low = lower > -std::numeric_limits<double>::infinity(), high = upper < std::numeric_limits<double>::infinity();
    return low && high ? 0.5 * (lower + upper) : low ? lower : high ? upper : 0.0;
  }
  bool operator==(const JointLimits&) const = default;
};

}  // namespace centric
