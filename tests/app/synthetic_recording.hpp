// A made-up Recording for the output writers' tests: two robots ("left": 2 joints, "right":
// 3 joints), two moving bodies and two fixed ones, n samples 2 ms apart. Values are smooth
// and irrational so that a written number's digits matter.
#pragma once

#include "centric/recording.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace centric::test_support {

inline app::JointTrack synthetic_joint(std::string name, std::size_t n, double phase) {
  app::JointTrack joint{.name = std::move(name), .lower = -3.0, .upper = 3.0, .max_velocity = 2.0,
                        .max_acceleration = 8.0};
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.002 * static_cast<double>(i);
    joint.q.push_back(std::sin(t + phase) / 3.0);
    joint.qd.push_back(std::cos(t + phase) / 3.0);
    joint.qdd.push_back(-std::sin(t + phase) / 3.0);
  }
  return joint;
}

inline app::BodyTrack synthetic_body(std::string name, bool fixed, std::size_t n) {
  app::BodyTrack body{.name = std::move(name), .kind = fixed ? "fixture" : "workpiece", .fixed = fixed};
  const std::size_t poses = fixed ? 1 : n;
  for (std::size_t i = 0; i < poses; ++i) {
    const double a = 0.001 * static_cast<double>(i) + std::sqrt(2.0);
    body.poses.push_back({a, -a / 7.0, 0.75, std::cos(a / 2), 0, 0, std::sin(a / 2)});
  }
  if (fixed) body.poses.front() = {0, 0, 0.75, 1, 0, 0, 0};
  return body;
}

inline app::Recording synthetic_recording(std::size_t n) {
  app::Recording recording{.scene = "demo", .cycle = 1e-3, .decimation = 2};
  for (std::size_t i = 0; i < n; ++i) recording.t.push_back(0.002 * static_cast<double>(i));
  app::RobotTrack left{.name = "left", .model = "ur5e"};
  left.joints.push_back(synthetic_joint("shoulder", n, 0.1));
  left.joints.push_back(synthetic_joint("elbow", n, 0.7));
  app::RobotTrack right{.name = "right", .model = "panda"};
  right.joints.push_back(synthetic_joint("j1", n, 1.1));
  right.joints.push_back(synthetic_joint("j2", n, 1.9));
  right.joints.push_back(synthetic_joint("j3", n, 2.3));
  recording.robots = {left, right};
  recording.bodies.push_back(synthetic_body("left/base", true, n));
  recording.bodies.push_back(synthetic_body("box1", false, n));
  recording.bodies.push_back(synthetic_body("table", true, n));
  recording.bodies.push_back(synthetic_body("right/link1", false, n));
  return recording;
}

}  // namespace centric::test_support
