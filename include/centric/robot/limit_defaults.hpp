// Limits a robot description does not carry. URDF gives position, velocity and effort limits but
// no acceleration or jerk limits, and no rated payload; a jerk-limited planner needs all three
// derivatives. What is not given is filled with documented defaults (the rule the built-in
// models use where their makers publish nothing, models/README.md):
//   acceleration = 2 x velocity     (full speed reached in 0.5 s)
//   jerk         = 10 x acceleration (full acceleration reached in 0.1 s)
// and each filled value is reported, so that `centric check` can say what a cell relies on.
#pragma once

#include "centric/robot/robot_model.hpp"

#include <string>
#include <vector>

namespace centric {

inline constexpr double kDefaultAccelerationPerVelocity = 2.0;   // [1/s]
inline constexpr double kDefaultJerkPerAcceleration = 10.0;      // [1/s]

/// Limits to put over a model's own: per kind, no value (keep the model's), one value (every
/// joint) or one per joint. Velocity may only lower the model's limit (it is the drive's); the
/// acceleration and jerk a model has are often chosen, not published, and may be replaced.
struct LimitOverrides {
  std::vector<double> velocity, acceleration, jerk;  // [rad/s^k] or [m/s^k]
  bool empty() const { return velocity.empty() && acceleration.empty() && jerk.empty(); }
};

/// Applies `overrides` to `model`'s joints. ModelError naming the kind, the joint and the value
/// for a list of the wrong length, a value that is not finite and > 0, or a velocity above the
/// model's own.
void apply_limit_overrides(RobotModel& model, const LimitOverrides& overrides);

/// Fills the acceleration and jerk limits `model` leaves "not given" (0) by the rule above and
/// returns one line per joint it filled ("joint 'j1': acceleration 4.35 rad/s^2, jerk 43.5 rad/s^3
/// (defaults)"). ModelError naming the joint when its velocity is not given either (nothing to
/// derive from).
std::vector<std::string> fill_missing_limits(RobotModel& model);

}  // namespace centric
