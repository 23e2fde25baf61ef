// FrameGraph: the frames of a world and their relations, the paper's F_x = (F_ref, A_x^ref).
//
// Every frame but a root has one reference frame (its parent) and a Relation that gives X_PF.
// The graph starts with the root "world"; further roots ("detached" trees, e.g. a fixture being
// assembled) may be added, and frames in different trees are not connected.
//
//        world
//        ├── table            fixed
//        │   └── box2         fixed
//        └── robot/base       fixed
//            └── robot/link1  joint (revolute z)
//                └── ...
//
// Lookups (X_AB for any A, B, at the current time or a given one) go through the lowest common
// ancestor. Poses of frames whose chain to the root holds no time-dependent relation (fixed and
// joint relations only) are cached and refreshed when an edit touches their chain, so repeated
// lookups of unchanged frames cost two cached reads and one composition.
//
// Thread safety: any number of threads may look up while one or more threads edit; every edit
// (a batch of joint values, a reparent) is atomic: a lookup sees all of it or none of it.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/world/clock.hpp"
#include "centric/world/frame_id.hpp"
#include "centric/world/relation.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace centric {

/// Outcome of a non-throwing lookup (for control loops).
enum class LookupStatus : std::uint8_t {
  Ok,
  UnknownFrame,
  NotConnected,
  Extrapolation,   // a sampled relation on the chain has no data at that time
  RelationFailed,  // a time-function relation threw
};
const char* to_string(LookupStatus status);

enum class RemoveMode { FrameOnly, WithSubtree };

class FrameGraph {
 public:
  static constexpr std::string_view kWorldName = "world";

  /// A graph whose "current time" is the given clock's; a SimulatedClock at 0 if none.
  explicit FrameGraph(std::shared_ptr<const Clock> clock = nullptr);
  ~FrameGraph();
  FrameGraph(const FrameGraph&) = delete;
  FrameGraph& operator=(const FrameGraph&) = delete;

  FrameId world() const;
  const Clock& clock() const { return *clock_; }

  // --- building ------------------------------------------------------------------------------
  /// Adds frame `name` placed in `parent` by `relation`. Names are unique, non-empty, without
  /// whitespace; '/' separates an object's name from its frame's ("box1/bottom").
  /// Throws UnknownFrame (parent), InvalidFrameOperation (name taken or malformed, bad relation).
  FrameId add_frame(std::string_view name, FrameId parent, Relation relation);
  FrameId add_frame(std::string_view name, FrameId parent, const Pose& X_PF) {
    return add_frame(name, parent, FixedRelation{X_PF});
  }
  /// Adds the root of a new tree, not connected to the world.
  FrameId add_root(std::string_view name);

  // --- editing (each call is atomic for concurrent readers) -----------------------------------
  /// Replaces the relation of f to its parent.
  void set_relation(FrameId f, Relation relation);
  /// Sets X_PF of a frame with a fixed relation.
  void set_fixed_pose(FrameId f, const Pose& X_PF);
  /// Sets the value [rad or m] of a frame with a joint relation.
  void set_joint_value(FrameId f, double value);
  /// Sets several joint values as one edit (a robot's state in one control cycle).
  void set_joint_values(std::span<const FrameId> frames, std::span<const double> values);
  /// Adds a timestamped sample to a frame with a sampled relation.
  void add_sample(FrameId f, double t, const Pose& X_PF);
  /// Moves f (with its subtree) under new_parent keeping its pose at the current time: f gets
  /// the fixed relation X_(new_parent)f. Throws CycleError if new_parent is f or below it,
  /// NotConnected if the two are in different trees.
  void reparent(FrameId f, FrameId new_parent);
  /// Moves f under new_parent with an explicit new relation (its pose may change).
  void reparent(FrameId f, FrameId new_parent, Relation relation);
  /// Removes f. FrameOnly refuses a frame with children; WithSubtree removes them too.
  /// The world cannot be removed. Ids of removed frames become unknown.
  void remove(FrameId f, RemoveMode mode = RemoveMode::FrameOnly);

  // --- queries -------------------------------------------------------------------------------
  bool contains(FrameId f) const;
  std::optional<FrameId> find(std::string_view name) const;
  /// Throws UnknownFrame naming the frame (and the closest known names).
  FrameId id(std::string_view name) const;
  std::string name(FrameId f) const;
  /// Parent of f; an invalid id for a root.
  FrameId parent(FrameId f) const;
  std::vector<FrameId> children(FrameId f) const;
  /// The root of f's tree (world for frames connected to the world).
  FrameId root(FrameId f) const;
  RelationKind relation_kind(FrameId f) const;
  /// A copy of f's relation (for a joint, with its current value).
  Relation relation(FrameId f) const;
  /// Current values of joint frames, read as one consistent state (out.size() == frames.size()).
  void joint_values(std::span<const FrameId> frames, std::span<double> out) const;
  /// Number of frames, roots included.
  std::size_t size() const;
  /// Goes up with every edit of the tree but joint values: frames added, removed or reparented,
  /// relations or fixed poses set, samples added. While it stays, a frame whose chain to its
  /// root is fixed relations only stays where it is (a piece resting in the world, say).
  std::uint64_t structure_revision() const;
  /// All frames, parents before children.
  std::vector<FrameId> frames() const;

  // --- lookups -------------------------------------------------------------------------------
  /// X_AB at the clock's current time. Throws UnknownFrame, NotConnected, ExtrapolationError.
  Pose lookup(FrameId A, FrameId B) const;
  /// X_AB at time t [s].
  Pose lookup(FrameId A, FrameId B, double t) const;
  Pose lookup(std::string_view A, std::string_view B) const;
  Pose lookup(std::string_view A, std::string_view B, double t) const;
  /// X_WF: the pose of f in the world (or its tree's root) now.
  Pose world_pose(FrameId f) const;
  /// X_AB at the latest time for which every sampled relation on the chain has data (the clock's
  /// time if none has). Returns the time used in *t_used if given.
  Pose lookup_latest(FrameId A, FrameId B, double* t_used = nullptr) const;
  /// Non-throwing lookup for hot loops: X_AB on Ok, untouched otherwise. Never allocates.
  LookupStatus try_lookup(FrameId A, FrameId B, double t, Pose& X_AB) const noexcept;
  /// Whether lookup(A, B, t) would succeed; the reason it would not in *why.
  bool can_lookup(FrameId A, FrameId B, double t, std::string* why = nullptr) const;

  // --- dumps ---------------------------------------------------------------------------------
  /// Indented tree, one frame a line, with relation kind and pose in the parent now.
  std::string to_text() const;
  /// The frames as a YAML list (name, parent, relation, xyz, rpy; joint type/axis/value;
  /// sample span), parents before children.
  std::string to_yaml() const;
  /// Graphviz DOT: one node a frame, one edge a relation, labelled with its kind.
  std::string to_dot() const;

  /// Implementation detail, defined in the library's sources.
  struct State;

 private:
  std::shared_ptr<const Clock> clock_;
  std::unique_ptr<State> state_;
};

}  // namespace centric
