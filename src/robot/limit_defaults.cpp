#include "centric/robot/limit_defaults.hpp"

#include "centric/robot/robot_errors.hpp"
#include "internal/concat.hpp"

#include <cmath>
#include <sstream>

namespace centric {
namespace {

using internal::cat;

std::string number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string unit(const JointModel& j, int derivative) {
  std::string u = j.type == JointType::Prismatic ? "m" : "rad";
  if (derivative == 1) u += "/s";
  if (derivative > 1) u += "/s^" + std::to_string(derivative);
  return u;
}

// The value for joint i of a list that gives one for all or one per joint.
double pick(const std::vector<double>& values, std::size_t i) { return values.size() == 1 ? values[0] : values[i]; }

void check_list(const RobotModel& model, const std::vector<double>& values, const char* kind) {
  if (values.empty()) return;
  if (values.size() != 1 && values.size() != model.joints.size())
    throw ModelError(cat("limits.", kind, " gives ", std::to_string(values.size()), " values for the ",
                         std::to_string(model.joints.size()), " joints of '", model.name,
                         "' (give one value for all joints or one per joint)"));
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(std::isfinite(values[i]) && values[i] > 0.0))
      throw ModelError(cat("limits.", kind, " of joint '", model.joints[values.size() == 1 ? 0 : i].name,
                           "' must be finite and > 0, got ", number(values[i])));
}

}  // namespace

void apply_limit_overrides(RobotModel& model, const LimitOverrides& overrides) {
  check_list(model, overrides.velocity, "velocity");
  check_list(model, overrides.acceleration, "acceleration");
  check_list(model, overrides.jerk, "jerk");
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    JointModel& j = model.joints[i];
    if (!overrides.velocity.empty()) {
      const double v = pick(overrides.velocity, i);
      if (j.limits.velocity > 0.0 && v > j.limits.velocity)
        throw ModelError(cat("limits.velocity ", number(v), " ", unit(j, 1), " of joint '", j.name,
                             "' is above the model's own velocity limit ", number(j.limits.velocity), " ", unit(j, 1)));
      j.limits.velocity = v;
    }
    if (!overrides.acceleration.empty()) j.limits.acceleration = pick(overrides.acceleration, i);
    if (!overrides.jerk.empty()) j.limits.jerk = pick(overrides.jerk, i);
  }
}

std::vector<std::string> fill_missing_limits(RobotModel& model) {
  std::vector<std::string> filled;
  for (JointModel& j : model.joints) {
    JointLimits& l = j.limits;
    if (l.acceleration > 0.0 && l.jerk > 0.0) continue;
    if (!(l.velocity > 0.0))
      throw ModelError(cat("joint '", j.name, "' of '", model.name,
                           "' has no velocity limit, so no acceleration or jerk limit can be derived; give limits.velocity"));
    std::string line = cat("joint '", j.name, "':");
    if (!(l.acceleration > 0.0)) {
      l.acceleration = kDefaultAccelerationPerVelocity * l.velocity;
      line += cat(" acceleration ", number(l.acceleration), " ", unit(j, 2), " (2 x velocity)");
    }
    if (!(l.jerk > 0.0)) {
      l.jerk = kDefaultJerkPerAcceleration * l.acceleration;
      line += cat(line.back() == ':' ? "" : ",", " jerk ", number(l.jerk), " ", unit(j, 3), " (10 x acceleration)");
    }
    filled.push_back(std::move(line));
  }
  return filled;
}

}  // namespace centric
