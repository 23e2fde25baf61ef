// AssumedState: what a collision check takes in place of what the world model says of some
// pieces and robots, so a motion that comes later can be checked now. A pick is planned whole
// before its first motion: its transfer and place are checked with the piece in the gripper,
// its retreat with the piece set down on its place, and the stops a robot makes after the
// others have moved on without those others.
#pragma once

#include "centric/math/pose.hpp"

#include <vector>

namespace centric {

class PhysicalObject;
class Robot;

/// `piece` held by `tool`, its base at X_TP in the tool's base frame: it moves with the robot
/// that carries the tool and may touch the tool.
struct AssumedHold {
  const PhysicalObject* piece = nullptr;
  const PhysicalObject* tool = nullptr;
  Pose X_TP;
};

/// `piece` at rest with its base at X_WP in the world, held by nothing.
struct AssumedPlace {
  const PhysicalObject* piece = nullptr;
  Pose X_WP;
};

struct AssumedState {
  std::vector<AssumedHold> held;
  std::vector<AssumedPlace> placed;
  std::vector<const Robot*> absent_robots;            // left out, with what they carry
  std::vector<const PhysicalObject*> absent_objects;  // left out (pieces that will be elsewhere)

  bool empty() const { return held.empty() && placed.empty() && absent_robots.empty() && absent_objects.empty(); }
  /// This state with `piece` held by `tool` too, or placed too.
  AssumedState holding(const PhysicalObject& piece, const PhysicalObject& tool, const Pose& X_TP) const {
    AssumedState s = *this;
    s.held.push_back({&piece, &tool, X_TP});
    return s;
  }
  AssumedState placing(const PhysicalObject& piece, const Pose& X_WP) const {
    AssumedState s = *this;
    s.placed.push_back({&piece, X_WP});
    return s;
  }
};

}  // namespace centric
