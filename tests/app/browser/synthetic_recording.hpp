// A small made-up run for the replay.html tests: a 3-joint arm (plus a wrist that keeps the
// tool pointing down) picks box1 from a table and stacks it on box2, next to a pillar (the
// obstacle), 2.5 s at 100 samples/s, in two commands. Every shape type appears (table top: box, legs: cylinders,
// pillar cap: sphere), so the page has each kind of body and shape to draw.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "centric/recording.hpp"

namespace centric::app::testing {

inline constexpr int kSyntheticBodies = 10;  // arm: base, link1..3, flange; gripper; 2 boxes; table; pillar

inline PoseSample to_sample(const Eigen::Isometry3d& x) {
  const Eigen::Quaterniond q(x.rotation());
  return {x.translation().x(), x.translation().y(), x.translation().z(), q.w(), q.x(), q.y(), q.z()};
}

inline Eigen::Isometry3d rot_z(double a) { return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())); }
inline Eigen::Isometry3d rot_y(double a) { return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY())); }
inline Eigen::Isometry3d shift(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

/// Arm frames base, link1, link2, link3, flange, gripper for joints q (yaw, shoulder, elbow).
/// The wrist pitches so the flange's x axis (the tool axis) points straight down.
inline std::array<Eigen::Isometry3d, 6> synthetic_arm(const std::array<double, 3>& q) {
  std::array<Eigen::Isometry3d, 6> f;
  f[0] = Eigen::Isometry3d::Identity();
  f[1] = f[0] * rot_z(q[0]) * shift(0, 0, 0.35);
  f[2] = f[1] * rot_y(q[1]) * shift(0.45, 0, 0);
  f[3] = f[2] * rot_y(q[2]) * shift(0.40, 0, 0);
  f[4] = f[3] * rot_y(std::numbers::pi / 2 - q[1] - q[2]) * shift(0.08, 0, 0);
  f[5] = f[4] * shift(0.06, 0, 0);
  return f;
}

/// Joints that put the wrist (link3's origin) at `reach` from the base axis and `height` above the
/// floor, turned by `yaw`: the two-link solution with the elbow up.
inline std::array<double, 3> synthetic_arm_ik(double yaw, double reach, double height) {
  const double l1 = 0.45, l2 = 0.40, dz = height - 0.35;
  const double elbow = std::acos((reach * reach + dz * dz - l1 * l1 - l2 * l2) / (2 * l1 * l2));
  const double lift = std::atan2(dz, reach) + std::atan2(l2 * std::sin(elbow), l1 + l2 * std::cos(elbow));
  return {yaw, -lift, elbow};  // a positive pitch turns the arm down
}

inline ShapeSample shape(ShapeSample::Type type, std::array<double, 3> size, PoseSample pose = {0, 0, 0, 1, 0, 0, 0}) {
  ShapeSample s;
  s.type = type;
  s.size = size;
  s.pose = pose;
  return s;
}

inline Recording synthetic_recording() {
  using Type = ShapeSample::Type;
  Recording r;
  r.scene = "synthetic pick and stack";
  r.cycle = 1e-3;
  r.decimation = 10;
  r.commands = {"pick box1 from the table", "stack box1 on box2"};

  // Joint waypoints from wrist positions (yaw, reach, height): home, at box1 on the table, and
  // above box2, where box1 ends up stacked; smoothstep between them.
  const auto home = synthetic_arm_ik(-0.9, 0.45, 0.80), pick = synthetic_arm_ik(0.0, 0.62, 0.65),
             carry = synthetic_arm_ik(0.55, 0.62, 0.73);
  const double t_pick = 1.2, t_end = 2.5;
  const int n = static_cast<int>(std::lround(t_end * 100)) + 1;

  RobotTrack robot;
  robot.name = "arm";
  robot.model = "synthetic-3dof";
  const char* joint_names[] = {"arm/yaw", "arm/shoulder", "arm/elbow"};
  for (const char* name : joint_names) {
    JointTrack j;
    j.name = name;
    j.lower = -std::numbers::pi;
    j.upper = std::numbers::pi;
    j.max_velocity = 2.0;
    robot.joints.push_back(j);
  }
  robot.joints[0].upper = std::numeric_limits<double>::infinity();  // an unbounded limit
  robot.chain = {0, 1, 2, 3, 4};

  auto body = [&](const char* name, const char* kind, bool fixed) {
    BodyTrack b;
    b.name = name;
    b.kind = kind;
    b.fixed = fixed;
    r.bodies.push_back(b);
    return static_cast<int>(r.bodies.size()) - 1;
  };
  const int base = body("arm/base", "link", true);
  body("arm/link1", "link", false);
  body("arm/link2", "link", false);
  body("arm/link3", "link", false);
  body("arm/flange", "link", false);
  const int gripper = body("gripper", "gripper", false);
  const int box1 = body("box1", "workpiece", false);
  const int box2 = body("box2", "workpiece", true);
  const int table = body("table", "fixture", true);
  const int pillar = body("pillar", "obstacle", true);

  r.bodies[gripper].shapes = {shape(Type::box, {0.05, 0.07, 0.07}, {-0.01, 0, 0, 1, 0, 0, 0}),
                              shape(Type::box, {0.05, 0.012, 0.02}, {0.035, 0.03, 0, 1, 0, 0, 0}),
                              shape(Type::box, {0.05, 0.012, 0.02}, {0.035, -0.03, 0, 1, 0, 0, 0})};
  r.bodies[box1].shapes = {shape(Type::box, {0.06, 0.06, 0.06})};
  r.bodies[box2].shapes = {shape(Type::box, {0.08, 0.08, 0.08})};

  // box1 waits where the gripper's fingertips are at t_pick; the table top is just below it.
  const Eigen::Isometry3d grasp = synthetic_arm(pick)[5] * shift(0.06, 0, 0);
  const Eigen::Vector3d at = grasp.translation();
  const double top = at.z() - 0.03;
  r.bodies[table].shapes = {shape(Type::box, {0.7, 1.1, 0.04}, {0, 0, -0.02, 1, 0, 0, 0})};
  for (const double sx : {-0.3, 0.3}) {
    for (const double sy : {-0.5, 0.5}) {
      r.bodies[table].shapes.push_back(shape(Type::cylinder, {0.025, 0.025, top - 0.04}, {sx, sy, -0.02 - top / 2, 1, 0, 0, 0}));
    }
  }
  r.bodies[table].poses = {to_sample(shift(at.x() + 0.08, 0.12, top))};
  // box2 stands where box1 is carried to, so the run ends with box1 stacked on it.
  const Eigen::Vector3d stack = (synthetic_arm(carry)[5] * shift(0.06, 0, 0)).translation();
  r.bodies[box2].poses = {to_sample(shift(stack.x(), stack.y(), top + 0.04))};
  r.bodies[pillar].shapes = {shape(Type::box, {0.16, 0.16, 0.9}, {0, 0, 0.45, 1, 0, 0, 0}),
                             shape(Type::sphere, {0.1, 0.1, 0.1}, {0, 0, 0.9, 1, 0, 0, 0})};
  r.bodies[pillar].poses = {to_sample(shift(-0.2, 0.75, 0))};
  r.bodies[base].poses = {to_sample(Eigen::Isometry3d::Identity())};

  auto smooth = [](double s) { s = std::clamp(s, 0.0, 1.0); return s * s * (3 - 2 * s); };
  auto smooth_rate = [](double s) { s = std::clamp(s, 0.0, 1.0); return 6 * s * (1 - s); };
  for (int k = 0; k < n; ++k) {
    const double t = k * 0.01;
    r.t.push_back(t);
    const bool carrying = t >= t_pick;
    const double span = carrying ? t_end - t_pick : t_pick;
    const double u = carrying ? (t - t_pick) / span : t / span;
    const double s = smooth(u), rate = smooth_rate(u) / span;
    const auto& from = carrying ? pick : home;
    const auto& to = carrying ? carry : pick;
    std::array<double, 3> q{};
    for (int j = 0; j < 3; ++j) {
      q[j] = from[j] + s * (to[j] - from[j]);
      robot.joints[j].q.push_back(q[j]);
      robot.joints[j].qd.push_back(rate * (to[j] - from[j]));
      robot.joints[j].qdd.push_back((6 - 12 * std::clamp(u, 0.0, 1.0)) / (span * span) * (to[j] - from[j]));
    }
    const auto frames = synthetic_arm(q);
    for (int b = 1; b <= 5; ++b) r.bodies[b].poses.push_back(to_sample(frames[b]));
    // Before the grasp box1 stays put; after it, it rides in the fingers.
    r.bodies[box1].poses.push_back(to_sample(carrying ? frames[5] * shift(0.06, 0, 0) : grasp));
    r.command_at.push_back(carrying ? 1 : 0);
  }
  // As a run records it: box1's poses only where it moved (the page holds it while it rests).
  BodyTrack& b1 = r.bodies[box1];
  std::vector<PoseSample> moved;
  for (std::size_t i = 0; i < b1.poses.size(); ++i) {
    if (i > 0 && b1.poses[i] == moved.back()) continue;
    if (i > 0 && b1.at.back() + 1 < i) {
      b1.at.push_back(static_cast<std::uint32_t>(i - 1));
      moved.push_back(moved.back());
    }
    b1.at.push_back(static_cast<std::uint32_t>(i));
    moved.push_back(b1.poses[i]);
  }
  b1.poses = std::move(moved);
  r.robots.push_back(robot);
  return r;
}

}  // namespace centric::app::testing
