#include "grip_order.hpp"

#include "centric/world/grip_sites.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace centric::task_detail {
namespace {

// The horizontal angle [rad] between the TCP's approach (the site's z) and the direction from
// the robot's base to the site; 0 where either has no horizontal part.
double off_head_on(const Pose& X_W_site, const Eigen::Vector3d& p_W_robot) {
  Eigen::Vector3d approach = X_W_site.rotation() * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d toward = X_W_site.translation() - p_W_robot;
  approach.z() = 0.0;
  toward.z() = 0.0;
  if (approach.norm() < 1e-9 || toward.norm() < 1e-9) return 0.0;
  return std::acos(std::clamp(approach.normalized().dot(toward.normalized()), -1.0, 1.0));
}

}  // namespace

std::vector<const GripSite*> grip_order(const PhysicalObject& piece, const FrameGraph& frames, const Pose& X_W_place,
                                        const Eigen::Vector3d& p_W_robot) {
  std::vector<const GripSite*> order;
  std::vector<std::size_t> slots;                        // where the side grips are in `order`
  std::vector<std::pair<double, const GripSite*>> sides;  // and how far off head-on they are
  for (const GripSite& s : piece.grip_sites()) {
    if (is_side_grip(s)) {
      const FrameId f = piece.frame(s.frame);
      const double off = off_head_on(frames.world_pose(f), p_W_robot) +
                         off_head_on(X_W_place * frames.lookup(piece.base(), f), p_W_robot);
      slots.push_back(order.size());
      sides.emplace_back(off, &s);
    }
    order.push_back(&s);
  }
  std::stable_sort(sides.begin(), sides.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t k = 0; k < slots.size(); ++k) order[slots[k]] = sides[k].second;
  return order;
}

}  // namespace centric::task_detail
