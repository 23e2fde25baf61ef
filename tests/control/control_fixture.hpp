// Shared set-up of the control tests: a world with robots, their limits, PTP and synchronized
// trajectories, and a recorder of every cycle's commanded state.
#pragma once

#include "centric/control/sim_control.hpp"
#include "centric/motion/axis_profile.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/robot/robot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <vector>

namespace centric::control_test {

// Whether the program is built with a sanitizer (timing goals are not checked then).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

inline std::vector<JointLimits> limits_of(const Robot& r) { return joint_limits(r.model()); }

inline JointTrajectory ptp(const Robot& r, const JointVector& from, const JointVector& to) {
  return plan_ptp(from, to, limits_of(r));
}

/// from + delta on every axis.
inline JointVector shifted(const JointVector& from, double delta) {
  JointVector q = from;
  q.array() += delta;
  return q;
}

/// Rest-to-rest from -> to taking exactly T (>= every axis' optimum).
inline JointTrajectory with_duration(const Robot& r, const JointVector& from, const JointVector& to, double T) {
  const auto lim = limits_of(r);
  std::vector<AxisProfile> axes;
  for (int i = 0; i < r.dof(); ++i)
    axes.push_back(rest_to_rest_with_duration(from[i], to[i], lim[static_cast<std::size_t>(i)], T));
  return JointTrajectory(axes, T);
}

/// The largest single-axis optimum of from -> to.
inline double optimal_duration(const Robot& r, const JointVector& from, const JointVector& to) {
  const auto lim = limits_of(r);
  double T = 0.0;
  for (int i = 0; i < r.dof(); ++i)
    T = std::max(T, time_optimal_duration(from[i], to[i], lim[static_cast<std::size_t>(i)]));
  return T;
}

/// Two UR10e side by side and a UR5e, all in their home configuration (every joint at 0).
struct Cell {
  World world;
  Robot a{world, "ur10e", RobotModel::builtin("ur10e"), Pose::from_translation(0, 0, 0)};
  Robot b{world, "ur10e_b", RobotModel::builtin("ur10e"), Pose::from_translation(2.0, 0, 0)};
  Robot c{world, "ur5e", RobotModel::builtin("ur5e"), Pose::from_translation(0, 2.0, 0)};
};

/// The commanded state of some robots at every cycle, recorded from a cycle observer.
struct Recorder {
  struct Sample {
    double t;
    std::vector<RobotState> states;
  };
  std::mutex mutex;
  std::vector<Sample> samples;

  Recorder() = default;
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  ~Recorder() {
    if (control_) control_->remove_cycle_observer(id_);
  }

  void attach(SimControl& control, std::vector<const Robot*> robots) {
    control_ = &control;
    id_ = control.on_cycle([this, &control, robots](double t) {
      Sample s{t, {}};
      for (const Robot* r : robots) s.states.push_back(control.state(*r));
      std::lock_guard lock(mutex);
      samples.push_back(std::move(s));
    });
  }

 private:
  SimControl* control_ = nullptr;
  int id_ = -1;
};

}  // namespace centric::control_test
