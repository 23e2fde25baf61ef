// A workpiece's mesh in the physics model. MuJoCo 2.2.2 collides a mesh through its convex hull
// and one general convex contact point, so a part standing on a table would rock on it (as a
// cylinder does, physics_model.cpp). The piece therefore gets its mesh as an asset of the hull's
// corners, drawn by a geom without contacts (its mass and inertia are the piece's own), and a
// small sphere in each corner of the hull that touches: pushed in by its radius along every axis
// toward the hull's middle, so that the spheres at the corners of a flat bottom rest on the plane
// it rests on, and none reaches beyond the mesh's bounding box. Between the corners the spheres
// leave the hull's faces and edges without contacts: a part rests on its corners, and is not
// meant to be pushed along something by its faces. Internal to src/control/physics.
#pragma once

#include "centric/world/geometry.hpp"

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace centric::physics_detail {

/// The mesh assets of a model, each file at each scale once.
class MeshAssets {
 public:
  struct Asset {
    std::string name;
    std::vector<Eigen::Vector3d> corners;  // of the hull, in the mesh's frame [m]
  };
  /// The asset of this mesh, made on first use (throws MeshFileError, InvalidArgument as
  /// load_mesh and the hull do).
  const Asset& of(const Mesh& mesh);
  /// `<asset>` with every mesh, or nothing when there is none.
  std::string xml() const;

 private:
  std::map<std::pair<std::string, std::vector<double>>, Asset> assets_;
  std::vector<const Asset*> order_;
};

/// The sphere radius [m] of a mesh whose hull's bounding box is `size`. chosen: a tenth of its
/// smallest extent (4 mm for a part 40 mm high).
double corner_sphere_radius(const Eigen::Vector3d& size);

/// The geoms of a workpiece's mesh geometry `g` (its spheres named "<name>_<k>"); adds the
/// touching ones to `touching`. The mesh geom weighs `density` [kg/m^3] where that is >= 0 (a
/// piece without mass properties of its own), the spheres nothing.
std::string resting_mesh(const Geometry& g, double density, MeshAssets& assets, const std::string& name,
                         std::size_t& touching);

/// A fixture's mesh geometry `g` (placed in the world) as one mesh geom that touches, named
/// `name`: MuJoCo collides it through its convex hull, the shape the collision world checks.
/// `lowest` becomes the least of itself and the hull's lowest point [m].
std::string static_mesh(const Geometry& g, MeshAssets& assets, const std::string& name, double& lowest);

}  // namespace centric::physics_detail
