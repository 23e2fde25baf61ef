#include "centric/world/workpiece.hpp"

#include "centric/error.hpp"
#include "centric/world/grip_sites.hpp"
#include "centric/world/mesh_grips.hpp"
#include "centric/world/mesh_mass.hpp"

namespace centric {
namespace {

// What a workpiece's frames and sites follow from: its mass properties, its bounding box in the
// base frame and its grips.
struct SolidParts {
  MassProperties mass;
  std::array<Eigen::Vector3d, 2> bounds;
  ShapeGrips grips;
};

SolidParts primitive(const Shape& shape, double mass) {
  SolidParts s;
  if (const auto* b = std::get_if<Box>(&shape)) {
    s.mass = MassProperties::solid_box(mass, b->size);
  } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
    s.mass = MassProperties::solid_cylinder(mass, c->radius, c->length);
  } else {
    throw InvalidArgument("a workpiece is a box, a cylinder or a mesh, not a " + describe(shape));
  }
  const double h = half_height(shape);
  s.bounds = {Eigen::Vector3d(0, 0, -h), Eigen::Vector3d(0, 0, h)};
  s.grips = derive_grips(shape);
  return s;
}

// The uniform solid the mesh encloses, of the given mass: its inertia is the unit-density
// solid's scaled by mass / volume.
SolidParts mesh_solid(const std::string& name, const Mesh& shape, double mass) {
  const TriangleMesh mesh = load_mesh(shape);
  const MassProperties unit = solid_mesh(mesh, 1.0, "workpiece '" + name + "' mesh '" + shape.path + "'");
  SolidParts s;
  s.mass.mass = mass;
  s.mass.p_BCom = unit.p_BCom;
  s.mass.I_Com = unit.I_Com * (mass / unit.mass);
  s.bounds = mesh.bounds();
  s.grips = mesh_grips(mesh, unit.p_BCom);
  return s;
}

}  // namespace

ObjectDescription Workpiece::solid(const std::string& name, const Shape& shape, double mass) {
  const auto* mesh = std::get_if<Mesh>(&shape);
  if (mesh) validate(shape, "workpiece '" + name + "'");
  SolidParts s = mesh ? mesh_solid(name, *mesh, mass) : primitive(shape, mass);
  const Eigen::Vector3d c = 0.5 * (s.bounds[0] + s.bounds[1]);
  ObjectDescription d;
  d.name = name;
  d.kind = ObjectKind::Workpiece;
  d.frames = {
      {"center", Pose::from_translation(c)},
      {"top", Pose::from_translation(c.x(), c.y(), s.bounds[1].z())},
      {"bottom", Pose::from_translation(c.x(), c.y(), s.bounds[0].z())},
  };
  for (NamedFrame& f : s.grips.frames) d.frames.push_back(std::move(f));
  d.geometry = {Geometry{shape, Pose::identity()}};
  d.mass = s.mass;
  d.grip_sites = std::move(s.grips.sites);
  return d;
}

ObjectDescription Workpiece::box(const std::string& name, const Eigen::Vector3d& size, double mass) {
  return solid(name, Box{size}, mass);
}

ObjectDescription Workpiece::cylinder(const std::string& name, double radius, double height, double mass) {
  return solid(name, Cylinder{radius, height}, mass);
}

ObjectDescription Workpiece::mesh(const std::string& name, const Mesh& mesh, double mass) {
  return solid(name, mesh, mass);
}

}  // namespace centric
