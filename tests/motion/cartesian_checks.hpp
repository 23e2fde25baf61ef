// Checks shared by the Cartesian motion tests: how far a planned motion strays from its path,
// evaluated by FK of the sampled trajectory at every cycle and half-way between cycles.
#pragma once

#include "centric/motion/cartesian_motion.hpp"
#include "centric/robot/kinematics.hpp"
#include "centric/robot/model_limits.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace centric::test_support {

struct PathDeviation {
  double position = 0.0;  // [m] largest distance from path.at(s(t))
  double rotation = 0.0;  // [rad]
  double line = 0.0;      // [m] largest distance from the straight line through start and end
};

// At t = k dt / 2 for every k up to the duration (cycles and between them).
inline PathDeviation deviation(const Kinematics& kin, const Pose& X_FT, const Trajectory& trajectory,
                               const AxisProfile& profile, const CartesianPath& path, double dt = 1e-3) {
  PathDeviation d;
  JointVector q, qd, qdd;
  const Eigen::Vector3d a = path.start().translation(), b = path.end().translation();
  const double T = trajectory.duration();
  for (int k = 0;; ++k) {
    const double t = std::min(T, 0.5 * k * dt);
    trajectory.sample(t, q, qd, qdd);
    double s = 0, sd = 0, sdd = 0;
    profile.at(t, s, sd, sdd);
    const Pose X = kin.flange_pose(q) * X_FT;
    const Pose ideal = path.at(t >= T ? 1.0 : s);
    d.position = std::max(d.position, translation_distance(X, ideal));
    d.rotation = std::max(d.rotation, angular_distance(X, ideal));
    if ((b - a).norm() > 0.0) {
      const Eigen::Vector3d u = (b - a).normalized(), r = X.translation() - a;
      d.line = std::max(d.line, (r - r.dot(u) * u).norm());
    }
    if (t >= T) break;
  }
  return d;
}

inline std::vector<JointLimits> model_limits(const Kinematics& kin) { return joint_limits(kin.model()); }

}  // namespace centric::test_support
