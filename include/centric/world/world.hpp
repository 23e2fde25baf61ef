// World: one robot cell. It owns the clock, the frame graph and the physical objects; there is
// no global state, so several worlds can live side by side (a plan and the real cell, tests).
//
// Thread safety: frame lookups and frame edits may run concurrently (see FrameGraph); adding,
// moving and removing objects is done by one thread at a time, while no other thread uses the
// object registry (object(), objects(), owner()).
#pragma once

#include "centric/world/clock.hpp"
#include "centric/world/frame_graph.hpp"
#include "centric/world/physical_object.hpp"

#include <map>
#include <memory>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace centric {

class World {
 public:
  /// A world with a SimulatedClock starting at 0.
  World();
  explicit World(std::shared_ptr<Clock> clock);
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

  FrameGraph& frames() { return frames_; }
  const FrameGraph& frames() const { return frames_; }
  const Clock& clock() const { return *clock_; }
  /// The clock if it is a SimulatedClock (the default), else null.
  SimulatedClock* simulated_clock() { return dynamic_cast<SimulatedClock*>(clock_.get()); }

  /// Places a new object: its base frame hangs from `parent` at X_PB, its named frames from the
  /// base. Throws InvalidObject (bad description, name taken) or UnknownFrame (parent).
  PhysicalObject& add_object(ObjectDescription description, FrameId parent, const Pose& X_PB);
  PhysicalObject& add_object(ObjectDescription description, const Pose& X_WB) {
    return add_object(std::move(description), frames_.world(), X_WB);
  }

  /// Throws UnknownObject (with the closest name) if there is none.
  PhysicalObject& object(std::string_view name);
  const PhysicalObject& object(std::string_view name) const;
  PhysicalObject* find_object(std::string_view name);
  const PhysicalObject* find_object(std::string_view name) const;
  /// All objects in the order they were added.
  std::vector<const PhysicalObject*> objects() const;

  /// The object one of whose frames f is; null for frames of no object (world, free frames).
  const PhysicalObject* owner(FrameId f) const;
  /// The object the given one hangs from (nearest owning ancestor of its base); null if none.
  const PhysicalObject* parent_object(const PhysicalObject& object) const;
  /// Objects hanging directly from this one (their parent_object is it).
  std::vector<const PhysicalObject*> child_objects(const PhysicalObject& object) const;
  /// [kg] the object's mass and that of everything hanging from it (pieces resting on it, and
  /// theirs): what lifting it lifts.
  double carried_mass(const PhysicalObject& object) const;

  /// Hangs the object from `frame` keeping its world pose (a gripper grasps it; a release
  /// hangs it from the world or the surface it now rests on).
  void attach(const PhysicalObject& object, FrameId frame);
  /// Hangs the object from `frame` at X_FB (its pose changes).
  void place(const PhysicalObject& object, FrameId frame, const Pose& X_FB);
  /// Pose of the object's base in the world now.
  Pose pose(const PhysicalObject& object) const { return frames_.world_pose(object.base()); }

  /// A measurement of a box workpiece (one made by Workpiece::box), as a sensor would give it:
  /// its edge lengths become `size` and its shape, inertia, derived grip sites and box frames
  /// (top, bottom, grip_*) follow; its other frames, declared grip frames among them, keep their
  /// relation to their parents (one on `top` stays on the top), its declared sites stay. Its frame
  /// `keep` keeps its place in the world (the default, "bottom": it stands where it stood), so
  /// its base moves. Refused with InvalidArgument, changing nothing, for an object that is no
  /// such box (a cylinder is refused naming its shape), a size that is not positive, an unknown
  /// `keep`; with InvalidState while objects hang from it.
  /// Not while commands run on it (selection reads its description unlocked).
  void resize_box(const PhysicalObject& object, const Eigen::Vector3d& size, std::string_view keep = "bottom");

  /// Removes the object and its frames. Refused (InvalidState) while other objects or frames
  /// hang from it: move or remove them first.
  void remove_object(std::string_view name);

 private:
  std::shared_ptr<Clock> clock_;
  FrameGraph frames_;
  std::vector<std::unique_ptr<PhysicalObject>> objects_;
  std::map<std::string, PhysicalObject*, std::less<>> by_name_;  // a cell of thousands finds one at once
  std::unordered_map<FrameId, const PhysicalObject*> owners_;
};

}  // namespace centric
