#include "scene/static_object.hpp"

namespace centric::scene::detail {

namespace {

Shape shape_of(const ShapeDescription& s) {
  switch (s.type) {
    case ShapeDescription::Type::box: return Box{s.size};
    case ShapeDescription::Type::cylinder: return Cylinder{s.radius, s.length};
    case ShapeDescription::Type::sphere: return Sphere{s.radius};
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

}  // namespace centric::scene::detail
