// Whether a frame can be a grip frame of a workpiece (a grip site declared by hand, say): the
// conventions of workpiece.hpp ask that it sit on the surface with its z pointing into the piece.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/world/geometry.hpp"

#include <string>

namespace centric {

/// [m] how far a grip frame's origin may lie from the surface (either side of it).
inline constexpr double kGripSurfaceTolerance = 1e-3;

/// Why a frame at X_B_grip (in the base frame of a workpiece of `shape`, centred there) is no
/// grip frame: its origin lies farther than kGripSurfaceTolerance from the surface, or its z
/// axis does not point into the piece (it must have a component against the outward normal of
/// every face the origin lies on). Empty if it is one. Shapes whose surface it does not know
/// (meshes, spheres, capsules): empty, not checked.
std::string grip_frame_problem(const Shape& shape, const Pose& X_B_grip);

}  // namespace centric
