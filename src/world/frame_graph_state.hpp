// Private state of a FrameGraph, shared by its translation units.
#pragma once

#include "centric/world/frame_graph.hpp"

#include "pose_samples.hpp"
#include "rw_lock.hpp"

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace centric {

struct FrameGraph::State {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  struct Node {
    // Hot: read by every lookup.
    std::uint32_t generation = 0;
    bool alive = false;
    bool invariant_chain = true;  // only fixed and joint relations from here to the root
    RelationKind kind = RelationKind::Fixed;
    std::uint32_t parent = kNone;
    std::uint32_t root = kNone;
    std::uint32_t depth = 0;
    Pose X_RF;  // pose in the root; valid when invariant_chain
    Pose X_PF;  // current relation pose, for fixed and joint relations
    // Cold: the relation's data and the tree structure.
    std::uint32_t refresh_pass = 0;
    JointRelation joint;
    std::unique_ptr<internal::PoseSamples> samples;
    std::function<Pose(double)> time_function;
    std::vector<std::uint32_t> children;
    std::string name;
  };

  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const noexcept { return std::hash<std::string_view>{}(s); }
  };

  /// Why a lookup failed, with the frames that caused it (for the error message).
  struct Failure {
    LookupStatus status = LookupStatus::Ok;
    std::uint32_t frame = kNone;
    std::uint32_t other = kNone;
    double t = 0.0;
    std::string detail;
  };

  mutable internal::RwLock lock;
  std::vector<Node> nodes;
  std::vector<std::uint32_t> free_slots;
  std::unordered_map<std::string, std::uint32_t, NameHash, std::equal_to<>> by_name;
  std::size_t count = 0;
  std::uint32_t world = kNone;
  // Counts every edit but joint values (see FrameGraph::structure_revision).
  std::uint64_t structure = 0;
  // Writer-only scratch (the writer holds the lock exclusively).
  std::vector<std::uint32_t> stack;
  std::vector<std::uint32_t> changed;
  std::uint32_t pass = 0;

  bool valid(FrameId id) const {
    return id.index < nodes.size() && nodes[id.index].alive && nodes[id.index].generation == id.generation;
  }
  FrameId id_of(std::uint32_t i) const { return FrameId{i, nodes[i].generation}; }

  // All below expect the lock to be held (shared for const, exclusive otherwise).
  std::uint32_t index(FrameId id) const;                 // throws UnknownFrame
  std::uint32_t index(std::string_view name) const;      // throws UnknownFrame
  std::string describe(FrameId id) const;                // "'name'" or "id 7/2 (removed)"
  LookupStatus compute(std::uint32_t a, std::uint32_t b, double t, Pose& X_AB, Failure* why) const;
  Pose lookup_or_throw(std::uint32_t a, std::uint32_t b, double t) const;  // typed errors
  [[noreturn]] void throw_failure(const Failure& f, std::uint32_t a, std::uint32_t b) const;
  LookupStatus relation_at(const Node& n, double t, Pose& X_PF, Failure* why, std::uint32_t i) const;
  std::vector<std::uint32_t> preorder() const;
};

}  // namespace centric
