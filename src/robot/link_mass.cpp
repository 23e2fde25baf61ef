#include "centric/robot/link_mass.hpp"

#include "centric/error.hpp"
#include "centric/math/pose.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace centric {
namespace {

// MuJoCo 2.2's capsule (axis z, `length` between the hemispheres' centres): the cylinder, and
// the hemispheres' mass with their own inertia plus an approximate offset term.
MassProperties capsule(double density, const Capsule& c) {
  const double r = c.radius, h = c.length;
  MassProperties m;
  m.mass = density * std::numbers::pi * r * r * (h + 4.0 * r / 3.0);
  const double sphere = m.mass * 4.0 * r / (4.0 * r + 3.0 * h), cylinder = m.mass - sphere;
  const double across = cylinder * (3.0 * r * r + h * h) / 12.0 + 2.0 * sphere * r * r / 5.0 +
                        sphere * h * (3.0 * r + 2.0 * h) / 8.0;
  const double along = cylinder * r * r / 2.0 + 2.0 * sphere * r * r / 5.0;
  m.I_Com = Eigen::Vector3d(across, across, along).asDiagonal();
  return m;
}

MassProperties solid(const Shape& shape, double density) {
  if (const auto* b = std::get_if<Box>(&shape)) return MassProperties::solid_box(density * b->size.prod(), b->size);
  if (const auto* c = std::get_if<Cylinder>(&shape))
    return MassProperties::solid_cylinder(density * std::numbers::pi * c->radius * c->radius * c->length, c->radius, c->length);
  if (const auto* s = std::get_if<Sphere>(&shape))
    return MassProperties::solid_sphere(density * 4.0 / 3.0 * std::numbers::pi * std::pow(s->radius, 3), s->radius);
  if (const auto* k = std::get_if<Capsule>(&shape)) return capsule(density, *k);
  return {};
}

}  // namespace

MassProperties mass_from_collision(const LinkModel& link, double density) {
  return mass_from_geometry(link.collision, density, "link '" + link.name + "'");
}

MassProperties mass_from_geometry(std::span<const Geometry> geometry, double density, const std::string& what) {
  if (!(std::isfinite(density) && density >= 0.0))
    throw InvalidArgument(what + ": density must be finite and >= 0, is " + std::to_string(density));
  MassProperties out;
  for (const Geometry& g : geometry) {
    const MassProperties part = solid(g.shape, density);
    if (part.mass > 0.0) out = merged(out, part, g.X_BG);
  }
  return out;
}

RobotModel with_collision_masses(RobotModel model, double density) {
  for (LinkModel& l : model.links)
    if (!l.mass) l.mass = mass_from_collision(l, density);
  return model;
}

}  // namespace centric
