#include "motion_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace centric::collision_detail {

namespace {

// The points of a shape's core whose motion bounds every point's: a segment's ends, a mesh hull's
// corners, a box's corners (else its bounding box's).
std::vector<Eigen::Vector3d> key_points(const ShapeEntry& s) {
  if (s.kind == ShapeEntry::Kind::segment) return {Eigen::Vector3d(0, 0, -s.half_length), Eigen::Vector3d(0, 0, s.half_length)};
  if (s.corners) return *s.corners;
  std::vector<Eigen::Vector3d> out;
  for (int c = 0; c < 8; ++c)
    out.push_back(s.centre_G + Eigen::Vector3d(c & 1 ? s.half_G.x() : -s.half_G.x(), c & 2 ? s.half_G.y() : -s.half_G.y(),
                                               c & 4 ? s.half_G.z() : -s.half_G.z()));
  return out;
}

// Joint j's axis: through link j + 1's origin, along the joint's axis in that frame.
struct Axis {
  Eigen::Vector3d point, direction;
  double distance(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d v = p - point;
    return (v - v.dot(direction) * direction).norm();
  }
};
Axis axis_of(const Robot& robot, const std::vector<Pose>& X, int j) {
  const Pose& F = X[static_cast<std::size_t>(j + 1)];
  return {F.translation(), F.rotation() * robot.model().joints[static_cast<std::size_t>(j)].axis.normalized()};
}

}  // namespace

std::vector<std::vector<double>> shape_joint_radii(const Robot& robot, int carrier_link, const Pose& X_LB,
                                                   const std::vector<ShapeEntry>& shapes) {
  const int dof = robot.dof();
  const auto& joints = robot.model().joints;
  std::vector<std::vector<double>> out(shapes.size(), std::vector<double>(static_cast<std::size_t>(dof), 0.0));
  if (carrier_link < 1) return out;  // the base does not move
  std::vector<Pose> X(static_cast<std::size_t>(dof + 2));
  robot.kinematics().forward(robot.kinematics().middle(), X);
  const auto prismatic = [&](int j) { return joints[static_cast<std::size_t>(j)].type == JointType::Prismatic; };
  // along[i]: the longest way from joint i's axis point to joint dof-1's, over all configurations.
  std::vector<double> along(static_cast<std::size_t>(dof), 0.0);
  for (int i = dof - 2; i >= 0; --i) {
    double segment = (axis_of(robot, X, i + 1).point - axis_of(robot, X, i).point).norm();
    if (prismatic(i + 1)) {
      const JointLimits& l = joints[static_cast<std::size_t>(i + 1)].limits;
      segment += std::abs(l.upper - l.lower);
    }
    along[static_cast<std::size_t>(i)] = along[static_cast<std::size_t>(i + 1)] + segment;
  }
  const int last = std::min(carrier_link, dof) - 1;
  const Axis turn = axis_of(robot, X, last);
  const Pose X_BB = X[static_cast<std::size_t>(carrier_link)] * X_LB;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    double from_point = 0.0, from_axis = 0.0;
    for (const Eigen::Vector3d& g : key_points(shapes[k])) {
      const Eigen::Vector3d p = X_BB * (shapes[k].X_BG * g);
      from_point = std::max(from_point, (p - turn.point).norm());
      from_axis = std::max(from_axis, turn.distance(p));
    }
    for (int i = 0; i <= last; ++i) {
      const auto u = static_cast<std::size_t>(i);
      out[k][u] = prismatic(i) ? 1.0 : i == last ? from_axis : along[u] - along[static_cast<std::size_t>(last)] + from_point;
    }
  }
  return out;
}

bool never_meet(const Robot& robot, int c, const std::vector<ShapeEntry>& a, const std::vector<ShapeEntry>& b) {
  const auto& joints = robot.model().joints;
  if (c < 2 || c > robot.dof() || a.empty() || b.empty()) return false;
  if (joints[static_cast<std::size_t>(c - 2)].type != JointType::Revolute ||
      joints[static_cast<std::size_t>(c - 1)].type != JointType::Revolute)
    return false;
  std::vector<Pose> X(static_cast<std::size_t>(robot.dof() + 2));
  JointVector q = robot.kinematics().middle();
  robot.kinematics().forward(q, X);
  const Axis own = axis_of(robot, X, c - 1), sweep = axis_of(robot, X, c - 2);
  double reach = 0.0;  // how far b's segments are from the swept joint's axis
  for (const ShapeEntry& s : b) {
    if (s.kind != ShapeEntry::Kind::segment) return false;
    for (const double end : {-s.half_length, s.half_length}) {
      const Eigen::Vector3d p = X[static_cast<std::size_t>(c)] * (s.X_BG * Eigen::Vector3d(0, 0, end));
      if (own.distance(p) > 1e-9) return false;
      reach = std::max(reach, sweep.distance(p));
    }
  }
  if (!(reach > 0.0)) return false;
  // A revolute joint repeats every turn: one without limits is swept over one.
  const JointLimits& l = joints[static_cast<std::size_t>(c - 2)].limits;
  const bool bounded = std::isfinite(l.lower) && std::isfinite(l.upper);
  const double lower = bounded ? l.lower : -std::numbers::pi, upper = bounded ? l.upper : std::numbers::pi;
  int steps = 0;
  for (double t = lower;; ++steps) {
    q[c - 2] = std::min(t, upper);
    robot.kinematics().forward(q, X);
    double g = std::numeric_limits<double>::infinity();
    for (const ShapeEntry& sa : a)
      for (const ShapeEntry& sb : b)
        g = std::min(g, gap(place(sa, X[static_cast<std::size_t>(c - 2)]), place(sb, X[static_cast<std::size_t>(c)])));
    if (!(g > 1e-5) || steps >= 100000) return false;
    if (t >= upper) return true;
    t += g / reach;  // b's points move at most reach per radian relative to a
  }
}

}  // namespace centric::collision_detail
