#include "centric/world/frame_graph.hpp"

#include "centric/world/frame_errors.hpp"
#include "closest_name.hpp"
#include "frame_graph_state.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <shared_mutex>
#include <sstream>

namespace centric {
namespace {

using State = FrameGraph::State;
constexpr std::uint32_t kNone = State::kNone;

bool is_invariant(RelationKind kind) { return kind == RelationKind::Fixed || kind == RelationKind::Joint; }

std::string quoted(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

std::string format_time(double t) {
  std::ostringstream os;
  os.precision(12);
  os << t;
  return os.str();
}

void validate_name(std::string_view name) {
  if (name.empty()) throw InvalidFrameOperation("frame name must not be empty");
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= ' ' || c == '"' || c == '\'' || c == '\\' || u == 0x7f)
      throw InvalidFrameOperation("frame name " + quoted(name) +
                                  " has a space, quote, backslash or control character");
  }
  if (name.front() == '/' || name.back() == '/' || name.find("//") != std::string_view::npos)
    throw InvalidFrameOperation("frame name " + quoted(name) + " has an empty part between '/'");
}

void validate_relation(std::string_view name, const Relation& relation) {
  if (const auto* joint = std::get_if<JointRelation>(&relation)) {
    if (!joint->axis.allFinite() || std::abs(joint->axis.norm() - 1.0) > 1e-6)
      throw InvalidFrameOperation("joint frame " + quoted(name) + ": axis must be a unit vector, norm is " +
                                  std::to_string(joint->axis.norm()));
    if (!std::isfinite(joint->value))
      throw InvalidFrameOperation("joint frame " + quoted(name) + ": value is not finite");
  } else if (const auto* sampled = std::get_if<SampledRelation>(&relation)) {
    if (!(sampled->history > 0.0))
      throw InvalidFrameOperation("sampled frame " + quoted(name) + ": history must be > 0 s, is " +
                                  std::to_string(sampled->history));
    for (const PoseSample& s : sampled->samples)
      if (!std::isfinite(s.t)) throw InvalidFrameOperation("sampled frame " + quoted(name) + ": sample time is not finite");
  } else if (const auto* fn = std::get_if<TimeFunctionRelation>(&relation)) {
    if (!fn->X_PF) throw InvalidFrameOperation("time-function frame " + quoted(name) + ": function is empty");
  }
}

// Stores the relation's data in the node (kind, current X_PF, joint, samples, function).
void store_relation(State::Node& n, Relation relation) {
  n.kind = kind_of(relation);
  n.samples.reset();
  n.time_function = nullptr;
  switch (n.kind) {
    case RelationKind::Fixed:
      n.X_PF = std::get<FixedRelation>(relation).X_PF;
      break;
    case RelationKind::Joint:
      n.joint = std::get<JointRelation>(relation);
      // Accepted within 1e-6 of unit length; exactly unit so that pose_at's quaternion is unit.
      n.joint.axis.normalize();
      n.X_PF = n.joint.pose();
      break;
    case RelationKind::Sampled: {
      auto& sampled = std::get<SampledRelation>(relation);
      n.samples = std::make_unique<internal::PoseSamples>(sampled.history);
      for (const PoseSample& s : sampled.samples) n.samples->insert(s.t, s.X_PF);
      break;
    }
    case RelationKind::TimeFunction:
      n.time_function = std::move(std::get<TimeFunctionRelation>(relation).X_PF);
      break;
  }
}

}  // namespace

const char* to_string(LookupStatus status) {
  switch (status) {
    case LookupStatus::Ok: return "ok";
    case LookupStatus::UnknownFrame: return "unknown frame";
    case LookupStatus::NotConnected: return "not connected";
    case LookupStatus::Extrapolation: return "extrapolation";
    case LookupStatus::RelationFailed: return "relation failed";
  }
  return "?";
}

const char* to_string(RelationKind kind) {
  switch (kind) {
    case RelationKind::Fixed: return "fixed";
    case RelationKind::Joint: return "joint";
    case RelationKind::Sampled: return "sampled";
    case RelationKind::TimeFunction: return "time function";
  }
  return "?";
}

Pose JointRelation::pose_at(double q) const {
  if (type == JointType::Revolute) {
    const double half = 0.5 * q;
    const Eigen::Quaterniond motion(std::cos(half), std::sin(half) * axis.x(), std::sin(half) * axis.y(),
                                    std::sin(half) * axis.z());
    return X_PJ * Pose::unchecked(motion, Eigen::Vector3d::Zero());
  }
  return X_PJ * Pose::unchecked(Eigen::Quaterniond::Identity(), q * axis);
}

Relation revolute(const Eigen::Vector3d& axis, const Pose& X_PJ, double value) {
  return JointRelation{JointType::Revolute, X_PJ, axis, value};
}

Relation prismatic(const Eigen::Vector3d& axis, const Pose& X_PJ, double value) {
  return JointRelation{JointType::Prismatic, X_PJ, axis, value};
}

// ----------------------------------------------------------------------------------------------
// State helpers (lock held by the caller)

std::uint32_t State::index(FrameId id) const {
  if (!valid(id)) throw UnknownFrame("unknown frame: " + describe(id));
  return id.index;
}

std::uint32_t State::index(std::string_view name) const {
  if (auto it = by_name.find(name); it != by_name.end()) return it->second;
  std::vector<std::string_view> known;
  known.reserve(by_name.size());
  for (const auto& entry : by_name) known.push_back(entry.first);
  throw UnknownFrame("unknown frame " + quoted(name) + internal::did_you_mean(name, known));
}

std::string State::describe(FrameId id) const {
  if (valid(id)) return quoted(nodes[id.index].name);
  if (!id.valid()) return "invalid id";
  return "id " + std::to_string(id.index) + "/" + std::to_string(id.generation) + " (removed or never added)";
}

LookupStatus State::relation_at(const Node& n, double t, Pose& X_PF, Failure* why, std::uint32_t i) const {
  switch (n.kind) {
    case RelationKind::Fixed:
    case RelationKind::Joint:
      X_PF = n.X_PF;
      return LookupStatus::Ok;
    case RelationKind::Sampled:
      if (n.samples->at(t, X_PF)) return LookupStatus::Ok;
      if (why) *why = Failure{LookupStatus::Extrapolation, i, kNone, t, {}};
      return LookupStatus::Extrapolation;
    case RelationKind::TimeFunction:
      // A user function may throw; a lookup reports it instead of letting it escape noexcept.
      try {
        X_PF = n.time_function(t);
        return LookupStatus::Ok;
      } catch (const std::exception& e) {
        if (why) *why = Failure{LookupStatus::RelationFailed, i, kNone, t, e.what()};
      } catch (...) {
        if (why) *why = Failure{LookupStatus::RelationFailed, i, kNone, t, "unknown exception"};
      }
      return LookupStatus::RelationFailed;
  }
  return LookupStatus::RelationFailed;
}

LookupStatus State::compute(std::uint32_t a, std::uint32_t b, double t, Pose& X_AB, Failure* why) const {
  const Node& na = nodes[a];
  const Node& nb = nodes[b];
  if (na.root != nb.root) {
    if (why) *why = Failure{LookupStatus::NotConnected, a, b, t, {}};
    return LookupStatus::NotConnected;
  }
  if (na.invariant_chain && nb.invariant_chain) {
    X_AB = na.X_RF.inverse_times(nb.X_RF);
    return LookupStatus::Ok;
  }
  // Lowest common ancestor by depth.
  std::uint32_t x = a;
  std::uint32_t y = b;
  while (nodes[x].depth > nodes[y].depth) x = nodes[x].parent;
  while (nodes[y].depth > nodes[x].depth) y = nodes[y].parent;
  while (x != y) {
    x = nodes[x].parent;
    y = nodes[y].parent;
  }
  const std::uint32_t lca = x;
  // Pose of `from` in the lca, or in the root as soon as the chain above is invariant (then the
  // lca is invariant too, and the root is a common frame for both sides).
  auto side = [&](std::uint32_t from, Pose& X) -> LookupStatus {
    X = Pose::identity();
    std::uint32_t cur = from;
    while (cur != lca) {
      const Node& c = nodes[cur];
      if (c.invariant_chain) {
        X = c.X_RF * X;
        return LookupStatus::Ok;
      }
      Pose X_PC;
      if (const LookupStatus st = relation_at(c, t, X_PC, why, cur); st != LookupStatus::Ok) return st;
      X = X_PC * X;
      cur = c.parent;
    }
    if (nodes[lca].invariant_chain) X = nodes[lca].X_RF * X;
    return LookupStatus::Ok;
  };
  Pose X_CA;
  Pose X_CB;
  if (const LookupStatus st = side(a, X_CA); st != LookupStatus::Ok) return st;
  if (const LookupStatus st = side(b, X_CB); st != LookupStatus::Ok) return st;
  X_AB = X_CA.inverse_times(X_CB);
  return LookupStatus::Ok;
}

Pose State::lookup_or_throw(std::uint32_t a, std::uint32_t b, double t) const {
  Pose X_AB;
  Failure why;
  if (compute(a, b, t, X_AB, &why) != LookupStatus::Ok) throw_failure(why, a, b);
  return X_AB;
}

void State::throw_failure(const Failure& f, std::uint32_t a, std::uint32_t b) const {
  const std::string what = "lookup of " + quoted(nodes[b].name) + " in " + quoted(nodes[a].name);
  switch (f.status) {
    case LookupStatus::NotConnected:
      throw NotConnected(what + ": not connected, " + quoted(nodes[a].name) + " is in the tree of " +
                         quoted(nodes[nodes[a].root].name) + ", " + quoted(nodes[b].name) + " in the tree of " +
                         quoted(nodes[nodes[b].root].name));
    case LookupStatus::Extrapolation: {
      const Node& n = nodes[f.frame];
      std::string span = n.samples->empty() ? "it has no samples"
                                            : "its samples cover [" + format_time(n.samples->first_time()) + ", " +
                                                  format_time(n.samples->last_time()) + "] s";
      throw ExtrapolationError(what + " at t = " + format_time(f.t) + " s: frame " + quoted(n.name) +
                               " is sampled and " + span);
    }
    case LookupStatus::RelationFailed:
      throw FrameError(what + " at t = " + format_time(f.t) + " s: the time function of frame " +
                       quoted(nodes[f.frame].name) + " failed: " + f.detail);
    default:
      throw FrameError(what + ": " + to_string(f.status));
  }
}

std::vector<std::uint32_t> State::preorder() const {
  std::vector<std::uint32_t> order;
  order.reserve(count);
  // Roots in slot order (world first), children in insertion order.
  std::vector<std::uint32_t> todo;
  for (std::uint32_t r = 0; r < nodes.size(); ++r) {
    if (!nodes[r].alive || nodes[r].parent != kNone) continue;
    todo.assign(1, r);
    while (!todo.empty()) {
      const std::uint32_t i = todo.back();
      todo.pop_back();
      order.push_back(i);
      const auto& ch = nodes[i].children;
      for (auto it = ch.rbegin(); it != ch.rend(); ++it) todo.push_back(*it);
    }
  }
  return order;
}

// ----------------------------------------------------------------------------------------------
// Writer-side helpers

namespace {

// Recomputes root, depth, invariance and cached root pose of `top` and everything below it.
void refresh_subtree(State& s, std::uint32_t top) {
  s.stack.assign(1, top);
  while (!s.stack.empty()) {
    const std::uint32_t i = s.stack.back();
    s.stack.pop_back();
    State::Node& n = s.nodes[i];
    n.refresh_pass = s.pass;
    if (n.parent == kNone) {
      n.root = i;
      n.depth = 0;
      n.invariant_chain = true;
      n.X_RF = Pose::identity();
    } else {
      const State::Node& p = s.nodes[n.parent];
      n.root = p.root;
      n.depth = p.depth + 1;
      n.invariant_chain = p.invariant_chain && is_invariant(n.kind);
      if (n.invariant_chain) n.X_RF = p.X_RF * n.X_PF;
    }
    s.stack.insert(s.stack.end(), n.children.begin(), n.children.end());
  }
}

std::uint32_t allocate(State& s, std::string_view name) {
  validate_name(name);
  if (s.by_name.find(name) != s.by_name.end())
    throw InvalidFrameOperation("a frame named " + quoted(name) + " exists already");
  std::uint32_t i;
  if (!s.free_slots.empty()) {
    i = s.free_slots.back();
    s.free_slots.pop_back();
  } else {
    if (s.nodes.size() >= kNone - 1) throw InvalidFrameOperation("frame graph is full");
    i = static_cast<std::uint32_t>(s.nodes.size());
    s.nodes.emplace_back();
  }
  State::Node& n = s.nodes[i];
  n.alive = true;
  n.name = std::string(name);
  n.children.clear();
  s.by_name.emplace(n.name, i);
  ++s.count;
  return i;
}

void detach_from_parent(State& s, std::uint32_t i) {
  State::Node& n = s.nodes[i];
  if (n.parent == kNone) return;
  auto& siblings = s.nodes[n.parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), i));
  n.parent = kNone;
}

void reparent_locked(State& s, std::uint32_t i, std::uint32_t p, Relation relation) {
  State::Node& n = s.nodes[i];
  if (i == s.world) throw InvalidFrameOperation("the world frame cannot be reparented");
  for (std::uint32_t a = p; a != kNone; a = s.nodes[a].parent)
    if (a == i)
      throw CycleError("reparent " + quoted(n.name) + " under " + quoted(s.nodes[p].name) + ": " +
                       (p == i ? std::string("a frame cannot be its own parent")
                               : quoted(s.nodes[p].name) + " is below " + quoted(n.name)));
  validate_relation(n.name, relation);
  detach_from_parent(s, i);
  store_relation(n, std::move(relation));
  n.parent = p;
  s.nodes[p].children.push_back(i);
  refresh_subtree(s, i);
}

void require_kind(const State& s, std::uint32_t i, RelationKind kind, const char* operation);

// The slot of a joint frame; UnknownFrame or InvalidFrameOperation naming `operation` otherwise.
std::uint32_t joint_index(const State& s, FrameId f, const char* operation) {
  const std::uint32_t i = s.index(f);
  require_kind(s, i, RelationKind::Joint, operation);
  return i;
}

void require_kind(const State& s, std::uint32_t i, RelationKind kind, const char* operation) {
  const State::Node& n = s.nodes[i];
  if (n.parent == kNone)
    throw InvalidFrameOperation(std::string(operation) + ": frame " + quoted(n.name) + " is a root and has no relation");
  if (n.kind != kind)
    throw InvalidFrameOperation(std::string(operation) + ": frame " + quoted(n.name) + " has a " + to_string(n.kind) +
                                " relation, not a " + to_string(kind) + " one");
}

}  // namespace

// ----------------------------------------------------------------------------------------------
// FrameGraph

FrameGraph::FrameGraph(std::shared_ptr<const Clock> clock)
    : clock_(clock ? std::move(clock) : std::make_shared<SimulatedClock>()), state_(std::make_unique<State>()) {
  State& s = *state_;
  s.world = allocate(s, kWorldName);
  refresh_subtree(s, s.world);
}

FrameGraph::~FrameGraph() = default;

FrameId FrameGraph::world() const { return state_->id_of(state_->world); }

FrameId FrameGraph::add_frame(std::string_view name, FrameId parent, Relation relation) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  ++s.structure;
  const std::uint32_t p = s.index(parent);
  validate_relation(name, relation);
  const std::uint32_t i = allocate(s, name);
  State::Node& n = s.nodes[i];
  store_relation(n, std::move(relation));
  n.parent = p;
  s.nodes[p].children.push_back(i);
  refresh_subtree(s, i);
  return s.id_of(i);
}

FrameId FrameGraph::add_root(std::string_view name) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  ++s.structure;
  const std::uint32_t i = allocate(s, name);
  store_relation(s.nodes[i], FixedRelation{});
  refresh_subtree(s, i);
  return s.id_of(i);
}

void FrameGraph::set_relation(FrameId f, Relation relation) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  ++s.structure;
  const std::uint32_t i = s.index(f);
  State::Node& n = s.nodes[i];
  if (n.parent == kNone) throw InvalidFrameOperation("set_relation: frame " + quoted(n.name) + " is a root");
  validate_relation(n.name, relation);
  store_relation(n, std::move(relation));
  refresh_subtree(s, i);
}

void FrameGraph::set_fixed_pose(FrameId f, const Pose& X_PF) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  ++s.structure;
  const std::uint32_t i = s.index(f);
  require_kind(s, i, RelationKind::Fixed, "set_fixed_pose");
  s.nodes[i].X_PF = X_PF;
  refresh_subtree(s, i);
}

void FrameGraph::set_joint_value(FrameId f, double value) { set_joint_values({&f, 1}, {&value, 1}); }

void FrameGraph::set_joint_values(std::span<const FrameId> frames, std::span<const double> values) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  if (frames.size() != values.size())
    throw InvalidFrameOperation("set_joint_values: " + std::to_string(frames.size()) + " frames but " +
                                std::to_string(values.size()) + " values");
  // Validate everything before changing anything: the edit is all or nothing.
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::uint32_t i = joint_index(s, frames[k], "set_joint_values");
    if (!std::isfinite(values[k]))
      throw InvalidFrameOperation("set_joint_values: value for joint frame " + quoted(s.nodes[i].name) +
                                  " is not finite");
  }
  s.changed.clear();
  for (std::size_t k = 0; k < frames.size(); ++k) {
    State::Node& n = s.nodes[frames[k].index];
    n.joint.value = values[k];
    n.X_PF = n.joint.pose_at(values[k]);
    s.changed.push_back(frames[k].index);
  }
  // Shallowest first: one refresh covers every changed joint below it.
  std::sort(s.changed.begin(), s.changed.end(),
            [&](std::uint32_t x, std::uint32_t y) { return s.nodes[x].depth < s.nodes[y].depth; });
  ++s.pass;
  for (std::uint32_t i : s.changed)
    if (s.nodes[i].refresh_pass != s.pass) refresh_subtree(s, i);
}

void FrameGraph::add_sample(FrameId f, double t, const Pose& X_PF) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  ++s.structure;
  const std::uint32_t i = s.index(f);
  require_kind(s, i, RelationKind::Sampled, "add_sample");
  if (!std::isfinite(t))
    throw InvalidFrameOperation("add_sample: time for frame " + quoted(s.nodes[i].name) + " is not finite");
  s.nodes[i].samples->insert(t, X_PF);
}

void FrameGraph::reparent(FrameId f, FrameId new_parent) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  ++s.structure;
  const std::uint32_t i = s.index(f);
  const std::uint32_t p = s.index(new_parent);
  if (i == s.world) throw InvalidFrameOperation("the world frame cannot be reparented");
  if (s.nodes[i].root != s.nodes[p].root)
    throw NotConnected("reparent " + quoted(s.nodes[i].name) + " under " + quoted(s.nodes[p].name) +
                       " keeping its pose: the two are in different trees (" + quoted(s.nodes[s.nodes[i].root].name) +
                       " and " + quoted(s.nodes[s.nodes[p].root].name) + "); give the new relation explicitly");
  reparent_locked(s, i, p, FixedRelation{s.lookup_or_throw(p, i, clock_->now())});
}

void FrameGraph::reparent(FrameId f, FrameId new_parent, Relation relation) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  ++s.structure;
  reparent_locked(s, s.index(f), s.index(new_parent), std::move(relation));
}

void FrameGraph::remove(FrameId f, RemoveMode mode) {
  State& s = *state_;
  std::unique_lock guard(s.lock);
  ++s.structure;
  const std::uint32_t i = s.index(f);
  if (i == s.world) throw InvalidFrameOperation("the world frame cannot be removed");
  if (mode == RemoveMode::FrameOnly && !s.nodes[i].children.empty()) {
    std::string names;
    for (std::uint32_t c : s.nodes[i].children) names += (names.empty() ? "" : ", ") + quoted(s.nodes[c].name);
    throw InvalidFrameOperation("remove " + quoted(s.nodes[i].name) + ": it has children (" + names +
                                "); remove them first or use RemoveMode::WithSubtree");
  }
  detach_from_parent(s, i);
  s.stack.assign(1, i);
  while (!s.stack.empty()) {
    const std::uint32_t k = s.stack.back();
    s.stack.pop_back();
    State::Node& n = s.nodes[k];
    s.stack.insert(s.stack.end(), n.children.begin(), n.children.end());
    s.by_name.erase(n.name);
    const std::uint32_t next_generation = n.generation + 1;
    n = State::Node{};
    n.generation = next_generation;
    s.free_slots.push_back(k);
    --s.count;
  }
}

bool FrameGraph::contains(FrameId f) const {
  std::shared_lock guard(state_->lock);
  return state_->valid(f);
}

std::optional<FrameId> FrameGraph::find(std::string_view name) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  if (auto it = s.by_name.find(name); it != s.by_name.end()) return s.id_of(it->second);
  return std::nullopt;
}

FrameId FrameGraph::id(std::string_view name) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  return s.id_of(s.index(name));
}

std::string FrameGraph::name(FrameId f) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  return s.nodes[s.index(f)].name;
}

FrameId FrameGraph::parent(FrameId f) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  const std::uint32_t p = s.nodes[s.index(f)].parent;
  return p == kNone ? FrameId{} : s.id_of(p);
}

std::vector<FrameId> FrameGraph::children(FrameId f) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  std::vector<FrameId> out;
  for (std::uint32_t c : s.nodes[s.index(f)].children) out.push_back(s.id_of(c));
  return out;
}

FrameId FrameGraph::root(FrameId f) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  return s.id_of(s.nodes[s.index(f)].root);
}

RelationKind FrameGraph::relation_kind(FrameId f) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  return s.nodes[s.index(f)].kind;
}

Relation FrameGraph::relation(FrameId f) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  const State::Node& n = s.nodes[s.index(f)];
  switch (n.kind) {
    case RelationKind::Fixed: return FixedRelation{n.X_PF};
    case RelationKind::Joint: return n.joint;
    case RelationKind::Sampled: return SampledRelation{n.samples->samples(), n.samples->history()};
    case RelationKind::TimeFunction: return TimeFunctionRelation{n.time_function};
  }
  return FixedRelation{};
}

void FrameGraph::joint_values(std::span<const FrameId> frames, std::span<double> out) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  if (frames.size() != out.size())
    throw InvalidFrameOperation("joint_values: " + std::to_string(frames.size()) + " frames but room for " +
                                std::to_string(out.size()) + " values");
  for (std::size_t k = 0; k < frames.size(); ++k) out[k] = s.nodes[joint_index(s, frames[k], "joint_values")].joint.value;
}

std::size_t FrameGraph::size() const {
  std::shared_lock guard(state_->lock);
  return state_->count;
}

std::vector<FrameId> FrameGraph::frames() const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  std::vector<FrameId> out;
  for (std::uint32_t i : s.preorder()) out.push_back(s.id_of(i));
  return out;
}

Pose FrameGraph::lookup(FrameId A, FrameId B) const { return lookup(A, B, clock_->now()); }

Pose FrameGraph::lookup(FrameId A, FrameId B, double t) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  return s.lookup_or_throw(s.index(A), s.index(B), t);
}

Pose FrameGraph::lookup(std::string_view A, std::string_view B) const { return lookup(A, B, clock_->now()); }

Pose FrameGraph::lookup(std::string_view A, std::string_view B, double t) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  return s.lookup_or_throw(s.index(A), s.index(B), t);
}

std::uint64_t FrameGraph::structure_revision() const {
  std::shared_lock guard(state_->lock);
  return state_->structure;
}

Pose FrameGraph::world_pose(FrameId f) const {
  const double now = clock_->now();
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  const std::uint32_t i = s.index(f);
  return s.lookup_or_throw(s.nodes[i].root, i, now);
}

Pose FrameGraph::lookup_latest(FrameId A, FrameId B, double* t_used) const {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  const std::uint32_t a = s.index(A);
  const std::uint32_t b = s.index(B);
  double t = clock_->now();
  bool sampled = false;
  if (s.nodes[a].root == s.nodes[b].root) {
    // Every sampled relation between a (or b) and the lowest common ancestor bounds the time.
    std::uint32_t x = a;
    std::uint32_t y = b;
    double latest = std::numeric_limits<double>::infinity();
    auto visit = [&](std::uint32_t i) {
      const State::Node& n = s.nodes[i];
      if (n.kind == RelationKind::Sampled && n.parent != kNone) {
        sampled = true;
        latest = std::min(latest, n.samples->empty() ? -std::numeric_limits<double>::infinity() : n.samples->last_time());
      }
    };
    while (s.nodes[x].depth > s.nodes[y].depth) visit(x), x = s.nodes[x].parent;
    while (s.nodes[y].depth > s.nodes[x].depth) visit(y), y = s.nodes[y].parent;
    while (x != y) visit(x), visit(y), x = s.nodes[x].parent, y = s.nodes[y].parent;
    if (sampled) t = latest;
  }
  const Pose X_AB = s.lookup_or_throw(a, b, t);
  if (t_used) *t_used = t;
  return X_AB;
}

LookupStatus FrameGraph::try_lookup(FrameId A, FrameId B, double t, Pose& X_AB) const noexcept {
  const State& s = *state_;
  std::shared_lock guard(s.lock);
  if (!s.valid(A) || !s.valid(B)) return LookupStatus::UnknownFrame;
  return s.compute(A.index, B.index, t, X_AB, nullptr);
}

bool FrameGraph::can_lookup(FrameId A, FrameId B, double t, std::string* why) const {
  try {
    (void)lookup(A, B, t);
    return true;
  } catch (const FrameError& e) {
    if (why) *why = e.what();
    return false;
  }
}

}  // namespace centric
