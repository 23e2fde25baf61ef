#include "centric/robot/gripper.hpp"

#include "centric/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace centric {

const char* to_string(GripperKind kind) {
  switch (kind) {
    case GripperKind::Vacuum: return "vacuum";
    case GripperKind::ParallelJaw: return "parallel jaw";
  }
  return "?";
}

namespace {
ToolKinds tool_kind(GripperKind kind) {
  return kind == GripperKind::Vacuum ? ToolKinds::Vacuum : ToolKinds::ParallelJaw;
}

void require(bool ok, const std::string& what, double value, const char* unit) {
  if (!ok) {
    std::ostringstream os;
    os << what << " is " << value << ' ' << unit;
    throw InvalidArgument(os.str());
  }
}
}  // namespace

Gripper::Gripper(World& world, GripperSpec spec, FrameId mount, const Pose& X_MB) : world_(&world), spec_(std::move(spec)) {
  const std::string who = "gripper '" + spec_.name + "'";
  require(std::isfinite(spec_.max_payload) && spec_.max_payload >= 0, who + ": max_payload must be >= 0 but", spec_.max_payload, "kg");
  require(std::isfinite(spec_.grip_force) && spec_.grip_force >= 0, who + ": grip_force must be >= 0 but", spec_.grip_force, "N");
  require(std::isfinite(spec_.stroke) && spec_.stroke >= 0 && (spec_.kind != GripperKind::ParallelJaw || spec_.stroke > 0),
          who + ": stroke must be > 0 for parallel jaws and >= 0 otherwise, but", spec_.stroke, "m");
  ObjectDescription d;
  d.name = spec_.name;
  d.kind = ObjectKind::Tool;
  d.frames = {{"tcp", spec_.X_BT}};
  d.geometry = spec_.geometry;
  d.mass = spec_.mass;
  object_ = &world.add_object(std::move(d), mount, X_MB);
  tcp_ = object_->frame("tcp");
}

bool Gripper::takes(const PhysicalObject& object, const GripSite& site, std::string* why) const {
  std::ostringstream reason;
  if (!accepts(site.tools, tool_kind(spec_.kind))) {
    reason << "grip site '" << object.name() << "/" << site.frame << "' does not accept a " << to_string(spec_.kind)
           << " gripper";
  } else if (spec_.kind == GripperKind::ParallelJaw && site.jaw_width > spec_.stroke) {
    reason << "grip site '" << object.name() << "/" << site.frame << "' is " << site.jaw_width << " m wide, the jaws of '"
           << name() << "' open " << spec_.stroke << " m";
  } else {
    return true;
  }
  if (why) *why = reason.str();
  return false;
}

bool Gripper::fits(const PhysicalObject& object, const GripSite& site, std::string* why, int share) const {
  if (!takes(object, site, why)) return false;
  const double load = object.mass().mass / std::max(share, 1);
  if (load <= spec_.max_payload) return true;
  if (why) {
    std::ostringstream reason;
    reason << "'" << object.name() << "' weighs " << object.mass().mass << " kg";
    if (share > 1) reason << " (" << load << " kg for each of " << share << ")";
    reason << ", '" << name() << "' holds at most " << spec_.max_payload << " kg";
    *why = reason.str();
  }
  return false;
}

void Gripper::grip(const PhysicalObject& object, const std::string& site) {
  if (const PhysicalObject* h = held()) throw InvalidState("gripper '" + name() + "' already holds '" + h->name() + "'");
  const GripSite* found = nullptr;
  for (const GripSite& g : object.grip_sites())
    if (g.frame == site) found = &g;
  if (!found) throw InvalidArgument("'" + object.name() + "' has no grip site '" + site + "'");
  std::string why;
  if (!takes(object, *found, &why)) throw InvalidArgument("gripper '" + name() + "' cannot grip: " + why);
  const Pose X_TG = world_->frames().lookup(tcp_, object.frame(site));
  const double dp = X_TG.translation().norm();
  const double dr = angular_distance(X_TG, Pose::identity());
  if (dp > spec_.position_tolerance || dr > spec_.orientation_tolerance) {
    std::ostringstream os;
    os << "gripper '" << name() << "': TCP is " << dp << " m and " << dr << " rad away from '" << object.name() << "/"
       << site << "' (tolerance " << spec_.position_tolerance << " m, " << spec_.orientation_tolerance << " rad)";
    throw InvalidArgument(os.str());
  }
  // Held by another manipulator already: re-hanging it here would tear it from that one, so
  // this grip closes the chain instead (the grasp below is the constraint).
  const PhysicalObject* parent = world_->parent_object(object);
  const bool shared =
      parent && parent != object_ && (parent->kind() == ObjectKind::Tool || parent->kind() == ObjectKind::Robot);
  if (!shared) world_->attach(object, tcp_);
  held_site_ = site;
  held_.store(&object, std::memory_order_release);
  grasp_ = world_->frames().lookup(tcp_, object.base());
}

void Gripper::release(FrameId frame) {
  const PhysicalObject* held_object = held();
  if (!held_object) throw InvalidState("gripper '" + name() + "' holds nothing to release");
  if (!constrained()) world_->attach(*held_object, frame.valid() ? frame : world_->frames().world());
  held_.store(nullptr, std::memory_order_release);
  held_site_.clear();
  grasp_ = Pose::identity();
}

bool Gripper::constrained() const {
  const PhysicalObject* h = held();
  return h && world_->frames().parent(h->base()) != tcp_;
}

}  // namespace centric
