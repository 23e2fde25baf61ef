#include "centric/robot/payload_estimate.hpp"

#include "centric/robot/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace centric {
namespace {

constexpr int kSamples = 512;
constexpr double kPeakToRated = 0.5;
const Eigen::Vector3d kGravity(0, 0, -9.80665);

JointVector sample(const RobotModel& model, std::mt19937& rng) {
  JointVector q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const JointLimits& l = model.joints[static_cast<std::size_t>(i)].limits;
    const double lo = std::isfinite(l.lower) ? l.lower : -std::numbers::pi;
    const double hi = std::isfinite(l.upper) ? l.upper : std::numbers::pi;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

// The load at the flange [kg] every joint holds at q, or +inf if no joint bears it.
double capacity_at(const Kinematics& kin, const JointVector& q) {
  const RobotModel& model = kin.model();
  const int n = model.dof();
  std::vector<Pose> links(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) links[static_cast<std::size_t>(i)] = kin.link_pose(q, i);
  const Eigen::Vector3d p_flange = kin.flange_pose(q).translation();
  double capacity = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    if (!(j.limits.effort > 0.0)) continue;
    const Pose X_BJ = links[static_cast<std::size_t>(i)] * j.X_PJ;
    const Eigen::Vector3d axis = X_BJ.rotation() * j.axis;
    const Eigen::Vector3d origin = X_BJ.translation();
    // Generalised force of a weight w at point p on joint i.
    const auto load = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& w) {
      return j.type == JointType::Prismatic ? axis.dot(w) : axis.dot((p - origin).cross(w));
    };
    double own = 0.0;
    for (int k = i + 1; k <= n; ++k)
      if (const auto& m = model.links[static_cast<std::size_t>(k)].mass)
        own += load(links[static_cast<std::size_t>(k)] * m->p_BCom, m->mass * kGravity);
    const double per_kg = std::abs(load(p_flange, kGravity));
    if (per_kg < 1e-9) continue;
    capacity = std::min(capacity, std::max(0.0, j.limits.effort - std::abs(own)) / per_kg);
  }
  return capacity;
}

}  // namespace

std::optional<double> estimate_payload(const RobotModel& model) {
  if (std::none_of(model.joints.begin(), model.joints.end(), [](const JointModel& j) { return j.limits.effort > 0.0; }))
    return std::nullopt;
  const Kinematics kin(model);
  std::mt19937 rng(20261220);
  double worst = capacity_at(kin, JointVector::Zero(model.dof()));
  for (int s = 0; s < kSamples; ++s) worst = std::min(worst, capacity_at(kin, sample(model, rng)));
  if (!std::isfinite(worst)) return std::nullopt;
  return kPeakToRated * worst;
}

}  // namespace centric
