// JointTrajectory: a synchronized multi-axis motion, one AxisProfile per joint, all starting at
// t = 0 and ending together at duration(). A plain value (fixed-size storage, no heap) that can
// cross the RobotControl interface as is.
//
// plan_ptp plans the point-to-point (PTP) rest-to-rest move: every axis' time-optimal
// jerk-limited profile, then every axis stretched to the slowest one's duration, so all joints
// start and stop together (synchronized, not path-coordinated). The moving-start plan_ptp does the
// same from a running state (q, qd, qdd), so a motion can be replaced; plan_stop brings a running
// motion to rest (see moving_profile.hpp for the single-axis profiles). validate() checks a
// trajectory against joint limits by sampling.
// Units: [rad] or [m], [s], derivatives per second.
#pragma once

#include "centric/motion/axis_names.hpp"
#include "centric/motion/axis_profile.hpp"
#include "centric/motion/moving_profile.hpp"
#include "centric/robot/joint_limits.hpp"
#include "centric/robot/kinematics.hpp"

#include <array>
#include <span>

namespace centric {

class JointTrajectory {
 public:
  JointTrajectory() = default;
  /// From per-axis profiles (at most kMaxDof; InvalidArgument otherwise) and the common
  /// duration [s] (>= every profile's duration up to rounding; axes rest at their end after it).
  JointTrajectory(std::span<const AxisProfile> axes, double duration);

  int dof() const { return dof_; }
  double duration() const { return duration_; }
  const AxisProfile& axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }
  JointVector start() const;
  JointVector goal() const;

  /// Positions, velocities, accelerations at t [s] (resized to dof(); before 0 the start, after
  /// duration() the goal at rest).
  void sample(double t, JointVector& q, JointVector& qd, JointVector& qdd) const;

 private:
  std::array<AxisProfile, kMaxDof> axes_{};
  int dof_ = 0;
  double duration_ = 0.0;
};

/// The synchronized time-optimal rest-to-rest PTP move from start to goal: duration = the
/// largest single-axis time-optimal duration; each axis reaches its goal exactly then.
/// InvalidArgument (naming the axis index, and the joint where `names` has it) for size
/// mismatches, more than kMaxDof axes, non-finite positions and velocity/acceleration/jerk
/// limits that are not finite and > 0.
/// Position limits are not checked (validate() does). Allocation-free.
JointTrajectory plan_ptp(const JointVector& start, const JointVector& goal, std::span<const JointLimits> limits,
                         AxisNames names = {});

/// The synchronized PTP move from the moving state (q0, qd0, qdd0) to goal at rest: the smallest
/// duration T that every axis can take (>= each axis' minimum and outside each axis' blocked
/// intervals, see moving_profile.hpp), then every axis' to-rest profile of exactly T. States
/// outside the limits are braked into them first (per axis). InvalidArgument (naming the axis and
/// the value) for size mismatches, non-finite values and bad limits. Allocation-free.
JointTrajectory plan_ptp(const JointVector& q0, const JointVector& qd0, const JointVector& qdd0, const JointVector& goal,
                         std::span<const JointLimits> limits, AxisNames names = {});

/// How the axes of plan_stop come to rest.
enum class StopTiming {
  synchronized,       // all together, at the slowest axis' time-optimal stop: the faster axes
                      // decelerate less, so the joint velocities keep roughly their ratios and a
                      // PTP motion stops near its path
  each_axis_fastest,  // every axis as fast as it can (shortest per axis; leaves the path)
};

/// Brings the moving state (q, qd, qdd) to rest (category-2 style: controlled, jerk-limited,
/// wherever that ends). duration() = the slowest axis' stop. Same checks as plan_ptp.
JointTrajectory plan_stop(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                          std::span<const JointLimits> limits, StopTiming timing = StopTiming::synchronized);
/// The same from the state of `running` at time t.
JointTrajectory plan_stop(const JointTrajectory& running, double t, std::span<const JointLimits> limits,
                          StopTiming timing = StopTiming::synchronized);

/// The first limit violation found by validate(), or none (ok()).
struct TrajectoryViolation {
  enum class Kind { none, position, velocity, acceleration, jerk };
  Kind kind = Kind::none;
  int axis = -1;
  double time = 0.0;   // [s]
  double value = 0.0;  // the offending position, |velocity|, |acceleration| or |jerk|
  double limit = 0.0;  // the bound it exceeds
  bool ok() const { return kind == Kind::none; }
};
const char* to_string(TrajectoryViolation::Kind kind);

/// Samples t = 0, dt, 2dt, ... and duration() and reports the earliest violation of the
/// position range [lower, upper], |velocity| <= velocity, |acceleration| <= acceleration; the
/// jerk is checked on the phase jerks (reported at the phase's start time). Each bound is
/// relaxed by the relative tolerance rel_tol (positions by rel_tol * max(1, |bound|)); a limit
/// of 0 ("not given") is not checked. InvalidArgument if limits.size() != dof() or dt <= 0.
TrajectoryViolation validate(const JointTrajectory& trajectory, std::span<const JointLimits> limits,
                             double dt = 1e-3, double rel_tol = 1e-12);

}  // namespace centric
