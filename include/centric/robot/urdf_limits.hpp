// The documented bounds on the numbers a URDF may give (docs/scene-format.md, "robots[]"): the
// same ranges a scene file has (scene_limits.hpp), so that a robot read from a URDF is as
// plausible as one written in a scene. import_urdf refuses a value outside them, or one that is
// not a number (nan, inf), naming the URDF's line, the element and the link or joint; it never
// clamps.
#pragma once

namespace centric {

/// Every coordinate of an `<origin xyz>` is within +-kMaxUrdfCoordinate m.
inline constexpr double kMaxUrdfCoordinate = 1000.0;
/// Every angle of an `<origin rpy>` is within +-kMaxUrdfAngle rad (two turns either way).
inline constexpr double kMaxUrdfAngle = 4.0 * 3.14159265358979323846;
/// Box sizes, cylinder radii and lengths, sphere radii: > 0 and at most kMaxUrdfLength m.
inline constexpr double kMaxUrdfLength = 1000.0;
/// A `<mesh scale>`, per axis: > 0 and at most kMaxUrdfScale.
inline constexpr double kMaxUrdfScale = 1000.0;
/// A link's `<mass value>`: 0 (a frame, weighing nothing) to kMaxUrdfMass kg.
inline constexpr double kMaxUrdfMass = 1e5;
/// Every `<inertia>` entry is within +-kMaxUrdfInertia kg m^2 (kMaxUrdfMass at 1000 m).
inline constexpr double kMaxUrdfInertia = 1e11;
/// Every component of a joint's `<axis xyz>` is within +-kMaxUrdfAxis (a direction, normalised).
inline constexpr double kMaxUrdfAxis = 1000.0;
/// A joint's `<limit lower upper>` is within +-kMaxUrdfJointPosition rad or m, lower <= upper.
inline constexpr double kMaxUrdfJointPosition = 1000.0;
/// A joint's `<limit velocity>`: 0 (not given: the scene's `limits: velocity` must give it, as
/// for an absent attribute, which urdfdom reads as 0), or from kMinUrdfJointVelocity to
/// kMaxUrdfJointVelocity rad/s or m/s, the scene's bounds on a joint velocity. Below the
/// minimum a joint is all but still (1e-9 rad/s turns a degree in half a year): its motions
/// cannot be planned within a day.
inline constexpr double kMinUrdfJointVelocity = 1e-3;
inline constexpr double kMaxUrdfJointVelocity = 1e3;
/// A joint's `<limit effort>`: 0 (not given: its torque is not checked), or from kMinUrdfEffort
/// to kMaxUrdfEffort N m or N. A drive of less than a milli-newton-metre holds nothing.
inline constexpr double kMinUrdfEffort = 1e-3;
inline constexpr double kMaxUrdfEffort = 1e6;
/// Elements nested deeper than this are refused before urdfdom's recursive parser reads them
/// (tinyxml2's own limit; a URDF is rarely deeper than 6).
inline constexpr int kMaxUrdfElementDepth = 100;

}  // namespace centric
