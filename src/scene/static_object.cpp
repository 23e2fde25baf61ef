#include "scene/static_object.hpp"

#include "internal/concat.hpp"
#include "scene/mesh_shape_check.hpp"

namespace centric::scene::detail {

namespace {

Shape shape_of(const ShapeDescription& s) {
  switch (s.type) {
    case ShapeDescription::Type::box: return Box{s.size};
    case ShapeDescription::Type::cylinder: return Cylinder{s.radius, s.length};
    case ShapeDescription::Type::sphere: return Sphere{s.radius};
    case ShapeDescription::Type::mesh: return Mesh{s.mesh.resolved, s.mesh.scale};
  }
  return Box{s.size};
}

}  // namespace

ObjectDescription static_object(const FixtureDescription& f) {
  ObjectDescription d;
  d.name = f.name;
  d.kind = ObjectKind::Fixture;
  for (const auto& s : f.shapes) d.geometry.push_back({shape_of(s), s.pose});
  for (const auto& fr : f.frames) d.frames.emplace_back(fr.name, fr.pose, fr.parent == "base" ? std::string() : fr.parent);
  return d;
}

bool check_meshes(const FixtureDescription& f, Problems& problems) {
  bool ok = true;
  const std::string owner = internal::cat(f.obstacle ? "obstacle '" : "fixture '", f.name, "'");
  for (const ShapeDescription& s : f.shapes) {
    if (s.type != ShapeDescription::Type::mesh) continue;
    if (auto why = mesh_shape_problem(s.mesh, owner)) {
      problems.add(s.mesh.where, *why);
      ok = false;
    }
  }
  return ok;
}

}  // namespace centric::scene::detail
