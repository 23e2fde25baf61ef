#include "centric/world/world.hpp"

#include "centric/error.hpp"
#include "centric/world/frame_errors.hpp"
#include "centric/world/object_errors.hpp"
#include "centric/world/workpiece.hpp"
#include "closest_name.hpp"

#include <algorithm>
#include <string>
#include <variant>

namespace centric {
namespace {

// A resized box's grip sites: those not derived from its shape (declared for the piece) stay, in
// their order; the derived ones follow the new size, if it had them.
std::vector<GripSite> resized_grip_sites(const ObjectDescription& old, const ObjectDescription& fresh) {
  std::vector<GripSite> sites;
  bool had_derived = false;
  for (const GripSite& s : old.grip_sites) {
    const bool derived = std::any_of(fresh.grip_sites.begin(), fresh.grip_sites.end(),
                                     [&](const GripSite& d) { return d.frame == s.frame; });
    had_derived = had_derived || derived;
    if (!derived) sites.push_back(s);
  }
  if (had_derived) sites.insert(sites.end(), fresh.grip_sites.begin(), fresh.grip_sites.end());
  return sites;
}

}  // namespace

World::World() : World(std::make_shared<SimulatedClock>()) {}

World::World(std::shared_ptr<Clock> clock) : clock_(std::move(clock)), frames_(clock_) {
  if (!clock_) throw InvalidArgument("World: clock must not be null");
}

World::~World() = default;

PhysicalObject& World::add_object(ObjectDescription description, FrameId parent, const Pose& X_PB) {
  description.validate();
  if (find_object(description.name))
    throw InvalidObject("an object named '" + description.name + "' exists already");
  const FrameId base = frames_.add_frame(description.name, parent, X_PB);
  std::vector<FrameId> frames;
  try {
    for (const NamedFrame& f : description.frames) {
      FrameId parent_frame = base;
      if (!f.parent.empty()) {
        const auto earlier = std::find_if(description.frames.begin(), description.frames.end(),
                                          [&](const NamedFrame& g) { return g.name == f.parent; });
        parent_frame = frames[static_cast<std::size_t>(earlier - description.frames.begin())];
      }
      frames.push_back(frames_.add_frame(description.name + "/" + f.name, parent_frame, f.relation));
    }
  } catch (...) {
    frames_.remove(base, RemoveMode::WithSubtree);  // leave the graph as it was
    throw;
  }
  objects_.push_back(std::unique_ptr<PhysicalObject>(new PhysicalObject(std::move(description), base, frames)));
  PhysicalObject& object = *objects_.back();
  by_name_.emplace(object.name(), &object);
  owners_[base] = &object;
  for (FrameId f : frames) owners_[f] = &object;
  return object;
}

PhysicalObject* World::find_object(std::string_view name) {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : it->second;
}

const PhysicalObject* World::find_object(std::string_view name) const {
  return const_cast<World*>(this)->find_object(name);
}

PhysicalObject& World::object(std::string_view name) {
  if (PhysicalObject* o = find_object(name)) return *o;
  std::vector<std::string_view> names;
  for (const auto& o : objects_) names.push_back(o->name());
  throw UnknownObject("unknown object '" + std::string(name) + "'" + internal::did_you_mean(name, names));
}

const PhysicalObject& World::object(std::string_view name) const { return const_cast<World*>(this)->object(name); }

std::vector<const PhysicalObject*> World::objects() const {
  std::vector<const PhysicalObject*> out;
  for (const auto& o : objects_) out.push_back(o.get());
  return out;
}

const PhysicalObject* World::owner(FrameId f) const {
  auto it = owners_.find(f);
  return it == owners_.end() ? nullptr : it->second;
}

const PhysicalObject* World::parent_object(const PhysicalObject& object) const {
  for (FrameId f = frames_.parent(object.base()); f.valid(); f = frames_.parent(f))
    if (const PhysicalObject* o = owner(f)) return o;
  return nullptr;
}

std::vector<const PhysicalObject*> World::child_objects(const PhysicalObject& object) const {
  std::vector<const PhysicalObject*> out;
  for (const auto& o : objects_)
    if (parent_object(*o) == &object) out.push_back(o.get());
  return out;
}

double World::carried_mass(const PhysicalObject& object) const {
  double mass = object.mass().mass;
  for (const PhysicalObject* on : child_objects(object)) mass += carried_mass(*on);
  return mass;
}

void World::attach(const PhysicalObject& object, FrameId frame) { frames_.reparent(object.base(), frame); }

void World::place(const PhysicalObject& object, FrameId frame, const Pose& X_FB) {
  frames_.reparent(object.base(), frame, FixedRelation{X_FB});
}

void World::remove_object(std::string_view name) {
  const PhysicalObject& victim = object(name);
  std::string hanging;
  auto check = [&](FrameId f) {
    for (FrameId c : frames_.children(f))
      if (!victim.owns(c)) hanging += (hanging.empty() ? "'" : ", '") + frames_.name(c) + "'";
  };
  check(victim.base());
  for (const std::string& f : victim.frame_names()) check(victim.frame(f));
  if (!hanging.empty())
    throw InvalidState("cannot remove object '" + victim.name() + "': " + hanging +
                        " hang from it; move or remove them first");
  owners_.erase(victim.base());
  for (const std::string& f : victim.frame_names()) owners_.erase(victim.frame(f));
  frames_.remove(victim.base(), RemoveMode::WithSubtree);
  by_name_.erase(by_name_.find(victim.name()));
  objects_.erase(std::find_if(objects_.begin(), objects_.end(), [&](const auto& o) { return o.get() == &victim; }));
}

void World::resize_box(const PhysicalObject& object, const Eigen::Vector3d& size, std::string_view keep) {
  const std::string who = "resize_box: '" + object.name() + "'";
  const ObjectDescription& old = object.description();
  const bool one_box = old.geometry.size() == 1 && std::holds_alternative<Box>(old.geometry.front().shape) &&
                       old.geometry.front().X_BG.is_approx(Pose::identity(), 0.0, 0.0);
  if (old.kind == ObjectKind::Workpiece && !one_box && old.geometry.size() == 1)
    throw InvalidArgument(who + " is a workpiece of shape " + describe(old.geometry.front().shape) +
                          "; resize_box measures box workpieces only");
  if (old.kind != ObjectKind::Workpiece || !one_box) throw InvalidArgument(who + " is no box workpiece");
  if (!(size.minCoeff() > 0.0) || !size.allFinite())
    throw InvalidArgument(who + ": edge lengths must be positive, got [" + std::to_string(size.x()) + ", " +
                          std::to_string(size.y()) + ", " + std::to_string(size.z()) + "]");
  const std::optional<FrameId> kept = object.find_frame(keep);
  if (!kept) throw InvalidArgument(who + " has no frame '" + std::string(keep) + "'");
  if (const auto hanging = child_objects(object); !hanging.empty())
    throw InvalidState(who + ": '" + hanging.front()->name() + "' hangs from it; move it first");

  const ObjectDescription fresh = Workpiece::box(old.name, size, old.mass.mass);
  ObjectDescription next = old;
  next.geometry = fresh.geometry;
  next.mass = fresh.mass;
  next.grip_sites = resized_grip_sites(old, fresh);
  for (const NamedFrame& f : fresh.frames)
    for (NamedFrame& n : next.frames)
      if (n.name == f.name && n.parent.empty()) n.relation = f.relation;
  next.validate();

  // X_P,base' = X_P,base X_base,keep X_keep',base': the kept frame stays in the world.
  const auto X_of = [](const ObjectDescription& d, std::string_view name) {
    for (const NamedFrame& f : d.frames)
      if (f.name == name) return std::get<FixedRelation>(f.relation).X_PF;
    return Pose::identity();  // the base
  };
  const bool is_base = *kept == object.base();
  const Pose X_BK_old = is_base ? Pose::identity() : frames_.lookup(object.base(), *kept);
  const Pose X_BK_new = is_base ? Pose::identity() : X_of(next, keep);
  const Relation base_relation = frames_.relation(object.base());
  if (!std::holds_alternative<FixedRelation>(base_relation))
    throw InvalidArgument(who + " is not fixed in its parent frame");
  const Pose X_PB = std::get<FixedRelation>(base_relation).X_PF;
  PhysicalObject& target = const_cast<PhysicalObject&>(object);  // this world's own object
  for (std::size_t i = 0; i < next.frames.size(); ++i)
    if (next.frames[i].parent.empty()) frames_.set_relation(target.frames_[i], next.frames[i].relation);
  frames_.set_fixed_pose(object.base(), X_PB * X_BK_old * X_BK_new.inverse());
  target.description_ = std::move(next);
}

}  // namespace centric
