#include "centric/world/geometry.hpp"

#include "centric/error.hpp"
#include "centric/world/mesh_mass.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace centric {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// clang before 17 deduces no aggregate's template arguments (the fuzzer is built with clang 14).
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void require_positive(double v, const std::string& what, const char* dimension) {
  if (!(std::isfinite(v) && v > 0.0)) {
    std::ostringstream os;
    os << what << ": " << dimension << " must be finite and > 0, is " << v;
    throw InvalidArgument(os.str());
  }
}

}  // namespace

void validate(const Shape& shape, const std::string& what) {
  std::visit(Overloaded{
                 [&](const Box& b) {
                   require_positive(b.size.x(), what, "box size x");
                   require_positive(b.size.y(), what, "box size y");
                   require_positive(b.size.z(), what, "box size z");
                 },
                 [&](const Cylinder& c) {
                   require_positive(c.radius, what, "cylinder radius");
                   require_positive(c.length, what, "cylinder length");
                 },
                 [&](const Sphere& s) { require_positive(s.radius, what, "sphere radius"); },
                 [&](const Capsule& c) {
                   require_positive(c.radius, what, "capsule radius");
                   if (!(c.length >= 0.0) || !std::isfinite(c.length))
                     throw InvalidArgument(what + ": capsule length must be >= 0, got " + std::to_string(c.length));
                 },
                 [&](const Mesh& m) {
                   if (m.path.empty()) throw InvalidArgument(what + ": mesh has no file path");
                   require_positive(m.scale.x(), what, "mesh scale x");
                   require_positive(m.scale.y(), what, "mesh scale y");
                   require_positive(m.scale.z(), what, "mesh scale z");
                 },
             },
             shape);
}

double volume(const Shape& shape) {
  return std::visit(Overloaded{
                        [](const Box& b) { return b.size.prod(); },
                        [](const Cylinder& c) { return std::numbers::pi * c.radius * c.radius * c.length; },
                        [](const Sphere& s) { return 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius, 3); },
                        [](const Capsule& c) {
                          return std::numbers::pi * c.radius * c.radius * (c.length + 4.0 / 3.0 * c.radius);
                        },
                        [](const Mesh& m) { return enclosed_volume(load_mesh(m), "mesh '" + m.path + "'"); },
                    },
                    shape);
}

std::string describe(const Shape& shape) {
  std::ostringstream os;
  std::visit(Overloaded{
                 [&](const Box& b) { os << "box " << b.size.x() << " x " << b.size.y() << " x " << b.size.z(); },
                 [&](const Cylinder& c) { os << "cylinder r " << c.radius << " l " << c.length; },
                 [&](const Sphere& s) { os << "sphere r " << s.radius; },
                 [&](const Capsule& c) { os << "capsule r " << c.radius << " l " << c.length; },
                 [&](const Mesh& m) { os << "mesh " << m.path; },
             },
             shape);
  return os.str();
}

}  // namespace centric
