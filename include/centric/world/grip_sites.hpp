// Grip sites derived from a workpiece's shape: the frames where a tool can take a solid piece
// of that shape, and which tools each accepts (the conventions are in workpiece.hpp). One
// function per shape, dispatched on the Shape, so a new workpiece shape adds its own case.
#pragma once

#include "centric/world/object_description.hpp"

#include <vector>

namespace centric {

/// Side grip frames of a cylinder, evenly spaced around its axis (every 30 degrees).
inline constexpr int kCylinderSideGrips = 12;

/// The grip frames (placed in the base frame, the shape centred there) and their sites.
struct ShapeGrips {
  std::vector<NamedFrame> frames;
  std::vector<GripSite> sites;
};

/// The grip frame at `origin` whose z (the approach, into the piece) and x axes are the given
/// orthogonal unit vectors of the base frame; y = z x x is where parallel jaws close.
Pose grip_frame_from_axes(const Eigen::Vector3d& origin, const Eigen::Vector3d& z, const Eigen::Vector3d& x);

/// Throws InvalidArgument for shapes without derived grips (spheres, capsules); a mesh's are
/// mesh_grips of its file's solid (MeshFileError when the file cannot be used).
ShapeGrips derive_grips(const Shape& shape);

/// Whether the site is one of a cylinder's side grips ("grip_side_<deg>"): one grip at several
/// angles around the axis, of which any will do (selection orders them, task/grip_order.hpp).
bool is_side_grip(const GripSite& site);

/// Half the extent of an upright box or cylinder along its z axis [m] (where top and bottom
/// lie); throws InvalidArgument for other shapes (a mesh's top and bottom follow its bounds).
double half_height(const Shape& shape);

}  // namespace centric
