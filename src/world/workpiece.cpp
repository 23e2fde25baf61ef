#include "centric/world/workpiece.hpp"

#include "centric/error.hpp"
#include "centric/world/grip_sites.hpp"

namespace centric {
namespace {

MassProperties solid_mass(const Shape& shape, double mass) {
  if (const auto* b = std::get_if<Box>(&shape)) return MassProperties::solid_box(mass, b->size);
  if (const auto* c = std::get_if<Cylinder>(&shape)) return MassProperties::solid_cylinder(mass, c->radius, c->length);
  throw InvalidArgument("a workpiece is a box or a cylinder, not a " + describe(shape));
}

}  // namespace

ObjectDescription Workpiece::solid(const std::string& name, const Shape& shape, double mass) {
  const double h = half_height(shape);
  ShapeGrips grips = derive_grips(shape);
  ObjectDescription d;
  d.name = name;
  d.kind = ObjectKind::Workpiece;
  d.frames = {
      {"center", Pose::identity()},
      {"top", Pose::from_translation(0, 0, h)},
      {"bottom", Pose::from_translation(0, 0, -h)},
  };
  for (NamedFrame& f : grips.frames) d.frames.push_back(std::move(f));
  d.geometry = {Geometry{shape, Pose::identity()}};
  d.mass = solid_mass(shape, mass);
  d.grip_sites = std::move(grips.sites);
  return d;
}

ObjectDescription Workpiece::box(const std::string& name, const Eigen::Vector3d& size, double mass) {
  return solid(name, Box{size}, mass);
}

ObjectDescription Workpiece::cylinder(const std::string& name, double radius, double height, double mass) {
  return solid(name, Cylinder{radius, height}, mass);
}

}  // namespace centric
