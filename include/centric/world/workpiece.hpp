// Workpiece: the things a task moves. A workpiece knows its frames and how it may be gripped.
//
// Every workpiece has a base frame at its centre and three frames parallel to it, z up:
//
//             top  (0, 0, +h/2)       putting box1/bottom onto box2/top makes the two frames
//          +--------+                 coincide: box1 then stands upright on box2, same yaw,
//          | center |  (0, 0, 0)      bottom face on top face.
//          +--------+
//            bottom (0, 0, -h/2)
//
// Its grip frames (grip_*) are derived from its shape (grip_sites.hpp): each sits on the
// surface with z pointing into the piece (a TCP's approach direction); parallel jaws close along
// its y axis.
//
// Box (edge lengths sx, sy, sz): grip_top at the top face's centre, x along the box's x (vacuum,
// or parallel jaws closing across the box's y extent, sy); grip_px, grip_nx, grip_py, grip_ny
// at the centres of the +x, -x, +y, -y faces, x axis up (vacuum), so two robots can share a
// load from opposite sides.
//
// Cylinder (radius r, height h along z): kCylinderSideGrips side frames for parallel jaws,
// grip_side_<deg> for deg = 0, 30, ..., 330: on the side surface at half height where the
// azimuth from the base's x axis is deg, z horizontal toward the axis, x up, y tangential, so
// the jaws (reaching r beyond the TCP) close across the diameter 2r. The side grip is the same
// all round: selection tries those first that meet the arm head-on (task/grip_order.hpp), and
// the sides before the top, so jaws take a cylinder from the side. Then grip_top at the top
// face's centre, x along the base's x (vacuum, or parallel jaws closing across the diameter).
//
//     top view (base x to the right)      grip_side_90 at (0, r, 0): z = -y, y = -x
//                          grip_side_90
//     grip_side_180  --(   axis   )--  grip_side_0 at (r, 0, 0): z = -x, y = +y, x = up
//                          grip_side_270
//
// Mesh (a closed surface in a file, Mesh's scale applied): the base frame is the file's origin,
// its axes the file's (z up), and the mesh stays where the file puts it. It is a uniform solid of
// the given mass: its centre of mass and inertia are the enclosed solid's (mesh_mass.hpp), the
// inertia scaled to the mass. center, top and bottom are those of the mesh's axis-aligned
// bounding box [lo, hi]: center at its middle c, top at (c.x, c.y, hi.z), bottom at
// (c.x, c.y, lo.z), so bottom onto a place stands the mesh's lowest points on it. Grips
// (mesh_grips.hpp), in line with the centre of mass (com), as a box's where the mesh is a box:
// grip_top at (com.x, com.y, hi.z), x along the base's x, always for parallel jaws closing across
// the bounding box's y extent, and for vacuum too when the mesh's outermost surface on that line
// lies on the box's top face and is flat there (its normal within kMeshFlatAngle of z);
// grip_px, grip_nx, grip_py, grip_ny at (hi.x, com.y, com.z) and the like, x axis up, vacuum
// only, each only where the mesh is flat on that face of its box.
#pragma once

#include "centric/world/object_description.hpp"

namespace centric {

struct Workpiece {
  /// A solid box of full edge lengths `size` [m] and `mass` [kg], base frame at its centre.
  static ObjectDescription box(const std::string& name, const Eigen::Vector3d& size, double mass);
  /// A solid upright cylinder of `radius` and `height` [m] (axis along z) and `mass` [kg], base
  /// frame at its centre.
  static ObjectDescription cylinder(const std::string& name, double radius, double height, double mass);
  /// A solid uniform piece of the closed mesh in `mesh`'s file, scaled, of `mass` [kg]; base
  /// frame at the file's origin. Reads the file (load_mesh): MeshFileError when it cannot be
  /// used, InvalidArgument naming the workpiece for an open surface or a bad scale.
  static ObjectDescription mesh(const std::string& name, const Mesh& mesh, double mass);
  /// A solid uniform workpiece of `shape` (a Box or a Cylinder, centred at the base, axis z; or
  /// a Mesh as Workpiece::mesh): mass properties, frames and grip sites follow from the shape.
  /// Throws InvalidArgument for other shapes; bad dimensions and masses are refused where it is
  /// added (World::add_object).
  static ObjectDescription solid(const std::string& name, const Shape& shape, double mass);
};

}  // namespace centric
