// MotionError: a Cartesian motion, blend or synchronized motion that cannot be planned within the
// robot's limits (a target out of reach, a singularity on the path, a joint that would have to
// move faster than it may). The message names the robot, where on the path, the joint and the
// value; failure() carries the same facts for programs.
#pragma once

#include "centric/error.hpp"

#include <string>

namespace centric {

struct MotionFailure {
  enum class Reason {
    unreachable,   // the target (or a pose on the path) has no joint configuration
    singular,      // the Jacobian is singular on the path
    ik_failed,     // the joint path cannot be continued (IK does not converge near the seed)
    position,      // a joint would leave its range
    velocity,      // a joint would need more than its velocity limit, even slowed down
    acceleration,  // ... acceleration limit
    jerk,          // ... jerk limit
    degenerate,    // the path is not defined (CIRC through collinear points, ...)
    inconsistent,  // inputs that contradict each other (robots holding one object differently)
    too_long,      // the motion would take longer than kLongestMotion (its speed or limits too low)
  };
  Reason reason = Reason::ik_failed;
  std::string robot;            // the model name ("ur10e"), "" when no robot is concerned
  double path_fraction = -1.0;  // in [0, 1] where on the path, -1 if not on the path
  int joint = -1;               // 0-based index of the joint at fault, -1 if none
  double value = 0.0;           // the offending value (rad/s, rad/s^2, ..., or m)
  double limit = 0.0;           // the bound it breaks
};
const char* to_string(MotionFailure::Reason reason);

/// The longest motion planned [s]: a day, as the scene's longest wait. A slower one (a speed
/// fraction of 1e-6, joint limits of a micro-radian a second) is refused before it is sampled
/// or checked, which would take memory and time without bound.
inline constexpr double kLongestMotion = 86400.0;

class MotionError : public Error {
 public:
  MotionError(const std::string& message, MotionFailure failure) : Error(message), failure_(std::move(failure)) {}
  const MotionFailure& failure() const { return failure_; }

 private:
  MotionFailure failure_;
};

}  // namespace centric
