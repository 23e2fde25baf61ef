// Geometry: the shapes of a physical object, each placed in the object's base frame B.
// Used for collision checking, visualisation and mass properties.
#pragma once

#include "centric/math/pose.hpp"

#include <string>
#include <variant>
#include <vector>

namespace centric {

/// Axis-aligned cuboid centred at its frame; size = full edge lengths along x, y, z [m].
struct Box {
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
};

/// Cylinder centred at its frame, axis along z [m].
struct Cylinder {
  double radius = 0.5;
  double length = 1.0;
};

struct Sphere {
  double radius = 0.5;  // [m]
};

/// Cylinder of `length` with hemispherical caps of its radius, centred at its frame, axis along
/// z (the total extent along z is length + 2 radius) [m]. Robot links are covered by these.
struct Capsule {
  double radius = 0.05;
  double length = 0.1;
};

/// A triangle mesh loaded from a file (STL, OBJ, DAE), scaled per axis.
struct Mesh {
  std::string path;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

using Shape = std::variant<Box, Cylinder, Sphere, Mesh, Capsule>;

/// A shape placed in the object's base frame: X_BG.
struct Geometry {
  Shape shape;
  Pose X_BG;
};

/// Throws InvalidArgument unless every dimension is finite and > 0 and a mesh has a path.
/// `what` names the owner in the message ("object 'box1' geometry 0").
void validate(const Shape& shape, const std::string& what);

/// Volume [m^3]; a mesh's is what its file's closed surface encloses (load_mesh, enclosed_volume:
/// MeshFileError for a file that cannot be used, InvalidArgument for an open surface).
double volume(const Shape& shape);

/// "box 0.4 x 0.3 x 0.2", "cylinder r 0.1 l 0.5", ...
std::string describe(const Shape& shape);

}  // namespace centric
