#include "drive_limits.hpp"

#include "centric/control/drive_model.hpp"
#include "centric/motion/time_shift.hpp"
#include "centric/motion/torque_scaling.hpp"
#include "internal/concat.hpp"

#include <cstdio>
#include <memory>

namespace centric {
namespace {

bool at_rest(const Trajectory& trajectory, double t) {
  JointVector q, qd, qdd;
  trajectory.sample(t, q, qd, qdd);
  return qd.isZero(1e-12) && qdd.isZero(1e-12);
}

}  // namespace

std::string DriveSlowing::note() const {
  if (speed_fraction >= 1.0) return {};
  char percent[16];
  std::snprintf(percent, sizeof percent, "%.0f", 100.0 * speed_fraction);
  return internal::cat(" (slowed to ", percent, " % of its planned speed for ", bound_by, ")");
}

DriveSlowing keep_within_drives(const RobotControl& control, std::span<const Robot* const> robots,
                                std::vector<Trajectory>& trajectories, const std::string& what, bool may_slow) {
  DriveSlowing out;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const std::shared_ptr<const DriveModel> drives = control.drives(*robots[r]);
    const Trajectory& trajectory = trajectories[r];
    // A motion that starts moving continues one the control runs: slowing it would jump its speed.
    if (!drives || (may_slow && (!at_rest(trajectory, 0.0) || !at_rest(trajectory, trajectory.duration())))) continue;
    const TorqueScaling scaling = torque_scaling(drives->dynamics, trajectory, {drives->gravity_B, control.cycle(), drives->margin});
    if (scaling.overload)
      throw ControlError(internal::cat(what, ": ", scaling.overload->message(robots[r]->name(), drives->margin)));
    if (scaling.speed_fraction < out.speed_fraction) {
      char at[32];
      std::snprintf(at, sizeof at, "%.3f", scaling.time);
      out.speed_fraction = scaling.speed_fraction;
      out.bound_by = internal::cat(robots[r]->name(), " joint '", robots[r]->model().joints[static_cast<std::size_t>(scaling.joint)].name,
                                   "' at ", at, " s");
    }
  }
  if (out.speed_fraction < 1.0 && !may_slow)
    throw ControlError(internal::cat(what, ": the drives cannot follow it at its speed", out.note()));
  if (out.speed_fraction < 1.0)
    for (Trajectory& trajectory : trajectories) trajectory = slowed(trajectory, out.speed_fraction, control.cycle());
  return out;
}

}  // namespace centric
