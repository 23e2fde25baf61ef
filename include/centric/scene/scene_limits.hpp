// The documented bounds on what a scene file may say (docs/scene-format.md, "Limits"). Values
// outside them are refused with file:line:col and the range, never clamped: a cell kilometres
// wide, a wait of 1e300 s or a control cycle of a nanosecond is a mistake in the file, and would
// otherwise overflow the simulation's cycle counters or run for ever.
#pragma once

#include "centric/robot/urdf_import.hpp"
#include "centric/robot/urdf_limits.hpp"
#include "centric/world/triangle_mesh.hpp"

#include <cstdint>

namespace centric::scene {

// The bounds a robot description has too are the URDF's (urdf_limits.hpp): one value each.

/// Every coordinate of a position (`xyz` of a pose or an offset) is within +-kMaxCoordinate m.
inline constexpr double kMaxCoordinate = centric::kMaxUrdfCoordinate;
/// Every length (box sizes, radii, cylinder lengths) is > 0 and at most kMaxLength m.
inline constexpr double kMaxLength = centric::kMaxUrdfLength;
/// Waits, timeline times and actuation times: 0 to kMaxTime s (a day of control time).
inline constexpr double kMaxTime = 86400.0;
/// Masses (workpieces, tools) are > 0 and at most kMaxMass kg, payloads 0 to kMaxMass kg.
inline constexpr double kMaxMass = centric::kMaxUrdfMass;
/// `collisions`: `max_move` from kMinMaxMove to kMaxMaxMove m (a smaller step would check a
/// path for ever), `planning_time` > 0 and at most kMaxPlanningTime s of wall time per search.
inline constexpr double kMinMaxMove = 1e-4;
inline constexpr double kMaxMaxMove = 1.0;
inline constexpr double kMaxPlanningTime = 600.0;
/// Angles (`rpy`, `rpy_deg`) within +-kMaxAngle rad (+-kMaxAngleDeg deg): two turns either way.
inline constexpr double kMaxAngle = centric::kMaxUrdfAngle;
inline constexpr double kMaxAngleDeg = 720.0;
/// A mesh's `scale` (per axis) is > 0 and at most kMaxScale (a part drawn in km, say).
inline constexpr double kMaxScale = centric::kMaxUrdfScale;
/// `following_error_limit` is > 0 and at most kMaxFollowingError rad or m (half a turn).
inline constexpr double kMaxFollowingError = 3.14159265358979323846;
/// A gripper's `io` channels (digital outputs and inputs) are whole numbers 0 to kMaxIoChannel;
/// each controller's own range is checked when its program is written.
inline constexpr double kMaxIoChannel = 65535;
/// A gripper's `grip_force` is 0 to kMaxForce N.
inline constexpr double kMaxForce = 1e5;
/// A robot's `limits:` per joint: velocity, acceleration and jerk > 0 and at most these (rad or m
/// per s, s^2, s^3): far beyond any drive, so that only a mistake in the file is refused.
inline constexpr double kMinJointVelocity = centric::kMinUrdfJointVelocity;  // slower: no motion within a day
inline constexpr double kMaxJointVelocity = centric::kMaxUrdfJointVelocity;
inline constexpr double kMaxJointAcceleration = 1e5;
inline constexpr double kMaxJointJerk = 1e8;
/// A motion's speed fraction is at least kMinSpeed: at 0.1 % a one-metre line takes about an hour.
inline constexpr double kMinSpeed = 1e-3;
/// The control cycle: from kMinCycle (10 kHz) to kMaxCycle (10 Hz) seconds.
inline constexpr double kMinCycle = 1e-4;
inline constexpr double kMaxCycle = 0.1;

/// Files a scene names are read only when they are regular files of at most these sizes.
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{16} << 20;  // scene and task files
inline constexpr std::uintmax_t kMaxUrdfFileBytes = centric::kMaxUrdfFileBytes;  // import_urdf_file's
inline constexpr std::uintmax_t kMaxMeshFileBytes = centric::kMaxMeshFileBytes;  // read_mesh_file's
/// A task file may name another task file; the chain below the scene is at most this long.
inline constexpr int kMaxTaskFileDepth = 8;

}  // namespace centric::scene
