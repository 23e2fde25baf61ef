#include "command/release_contact.hpp"

#include "centric/planning/collision_world.hpp"
#include "centric/world/world.hpp"
#include "internal/concat.hpp"
#include "planning/collision_shape.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

namespace centric {
namespace {

std::vector<collision_detail::ShapeEntry> shapes_of(const PhysicalObject& o) {
  std::vector<collision_detail::ShapeEntry> out;
  for (const Geometry& g : o.geometry()) out.push_back(collision_detail::make_shape(g.shape, g.X_BG, 0.0, 0.0));
  return out;
}

// The distance between the two objects' shapes as they stand [m] (0 where they touch).
double gap_between(const World& world, const PhysicalObject& a, const PhysicalObject& b) {
  const auto sa = shapes_of(a);
  const auto sb = shapes_of(b);
  const Pose X_WA = world.pose(a), X_WB = world.pose(b);
  double d = std::numeric_limits<double>::infinity();
  for (const auto& x : sa)
    for (const auto& y : sb) d = std::min(d, collision_detail::distance(place(x, X_WA), place(y, X_WB)));
  return d;
}

std::string metres(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g m", d);
  return buf;
}

}  // namespace

std::optional<std::string> release_contact_problem(const World& world, const PhysicalObject& piece, FrameId onto) {
  if (!onto.valid()) return std::nullopt;
  const PhysicalObject* support = world.owner(onto);
  if (!support) return std::nullopt;
  // What moves with a robot would carry the piece along unheld (the world model's claim, not
  // what a let-go piece does), and a piece cannot rest on itself.
  if (support == &piece)
    return internal::cat(piece.name(), " is released onto ", world.frames().name(onto),
                         ", a frame of its own: release it onto what it stands on, or without 'onto'");
  if (support->kind() == ObjectKind::Robot || support->kind() == ObjectKind::Tool)
    return internal::cat(piece.name(), " is released onto ", world.frames().name(onto), ", which belongs to ",
                         to_string(support->kind()), " ", support->name(),
                         ": a let-go piece does not ride along; release it onto a workpiece, a fixture or a frame of "
                         "the cell, or without 'onto'");
  if (support->geometry().empty() || piece.geometry().empty()) return std::nullopt;
  const double tolerance = CollisionOptions{}.contact_tolerance;
  const double d = gap_between(world, piece, *support);
  if (d <= tolerance) return std::nullopt;
  return internal::cat(piece.name(), " does not touch ", support->name(), ", onto which it is released: they are ",
                       metres(d), " apart (touching: within ", metres(tolerance),
                       "); move it onto ", support->name(), " first, or release it without 'onto'");
}

}  // namespace centric
