// Volume, centre of mass and inertia of a closed triangle mesh taken as a uniform solid, by the
// divergence theorem: the signed tetrahedra each triangle spans with the origin add up to the
// solid. For workpieces whose shape is a mesh file.
#pragma once

#include "centric/world/mass_properties.hpp"
#include "centric/world/triangle_mesh.hpp"

#include <string>

namespace centric {

/// Throws InvalidArgument naming `what` unless every edge of the mesh is shared by exactly two
/// triangles running it in opposite directions (a closed, consistently oriented surface).
void require_closed(const TriangleMesh& mesh, const std::string& what);

/// The enclosed volume [m^3] (require_closed first; inward-facing triangles count the same).
double enclosed_volume(const TriangleMesh& mesh, const std::string& what);

/// The solid's mass properties at `density` [kg/m^3], in the mesh's frame: mass = density x
/// volume, p_BCom its centroid, I_Com about it. Throws InvalidArgument for an open mesh, a
/// density not finite and > 0, or a mesh enclosing no volume.
MassProperties solid_mesh(const TriangleMesh& mesh, double density, const std::string& what);

}  // namespace centric
