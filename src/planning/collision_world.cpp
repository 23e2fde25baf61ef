#include "centric/planning/collision_world.hpp"

#include "collision_shape.hpp"
#include "motion_bounds.hpp"

#include "centric/error.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/triangle_mesh.hpp"
#include "centric/world/world.hpp"
#include "internal/concat.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <span>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <variant>

namespace centric {

namespace {

using namespace collision_detail;

// A shape's kind and dimensions, for telling whether an object's geometry changed.
void signature(const std::vector<Geometry>& geometry, std::vector<double>& out) {
  out.clear();
  for (const Geometry& g : geometry) {
    out.push_back(static_cast<double>(g.shape.index()));
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, Box>) out.insert(out.end(), {x.size.x(), x.size.y(), x.size.z()});
          if constexpr (std::is_same_v<T, Cylinder> || std::is_same_v<T, Capsule>) out.insert(out.end(), {x.radius, x.length});
          if constexpr (std::is_same_v<T, Sphere>) out.push_back(x.radius);
          if constexpr (std::is_same_v<T, Mesh>)  // another file is another shape
            out.insert(out.end(), {x.scale.x(), x.scale.y(), x.scale.z(),
                                   static_cast<double>(std::hash<std::string>{}(x.path))});
        },
        g.shape);
    const auto& t = g.X_BG.translation();
    const auto& q = g.X_BG.rotation();
    out.insert(out.end(), {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
  }
}

std::vector<double> signature(const std::vector<Geometry>& geometry) {
  std::vector<double> out;
  signature(geometry, out);
  return out;
}

bool contains(const std::vector<std::uint32_t>& ids, std::uint32_t id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

struct Body {
  std::string name;
  std::uint32_t id = 0;  // never reused: a pair list may name a body removed since
  // The bodies this one may touch, by id: allowed (standing rules, overlaps as built, allow()),
  // and held (a piece and its gripper, now). Short lists, not a table of every pair: a cell
  // with thousands of obstacles would refill that at every update().
  std::vector<std::uint32_t> allowed, held;
  FrameId frame;
  const Robot* robot = nullptr;  // for a link: its robot
  int link = -1;                 // 0 base .. dof, -1 for objects
  const PhysicalObject* object = nullptr;
  std::vector<ShapeEntry> shapes;
  // Rigidly carried by a robot (a link, or an object hanging below one of its links): which.
  const Robot* carrier = nullptr;
  int carrier_link = -1;  // link index (dof + 1: the flange)
  bool obstacle = false;  // named by set_obstacles()
  bool floor = false;     // the cell's floor (add_floor)
  std::vector<double> signature;  // of the object's geometry when its shapes were made
  // Per shape of a body a robot carries, per joint of that robot: how far a point of its core
  // moves per unit of that joint, for any configuration (shape_joint_radii).
  std::vector<std::vector<double>> radii;
  Pose X_LB;              // the body in that link (or flange) frame
  Eigen::Isometry3d T_LB = Eigen::Isometry3d::Identity();  // the same as a matrix
};

// World-aligned bounds of a body (all its shapes).
struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  void add(const Placed& p) {
    lo = lo.cwiseMin(p.centre - p.half);
    hi = hi.cwiseMax(p.centre + p.half);
  }
  bool overlaps(const Bounds& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y() &&
           lo.z() <= o.hi.z() && o.lo.z() <= hi.z();
  }
};

Bounds bounds_of(const std::vector<Placed>& shapes) {
  Bounds b;
  for (const Placed& p : shapes) b.add(p);
  return b;
}

}  // namespace

std::string CollisionPair::describe() const {
  char buf[64];
  if (distance < 0.0)
    std::snprintf(buf, sizeof buf, "%.1f mm deep", -1e3 * distance);
  else
    std::snprintf(buf, sizeof buf, "%.1f mm apart", 1e3 * distance);
  return a + " and " + b + ": " + buf;
}

struct CollisionWorld::Impl {
  const World* world;
  std::vector<const Robot*> robots;
  CollisionOptions options;
  std::vector<Body> bodies;
  std::vector<std::vector<Placed>> placed;  // per body, at the current poses
  std::vector<Bounds> bounds;               // per body, at the current poses
  std::vector<std::string> skipped;
  std::vector<const Gripper*> grippers;
  std::uint32_t next_id = 0;
  mutable std::atomic<long> pairs_listed{0}, pairs_looked_at{0};  // CollisionWorld::counts()

  std::size_t n() const { return bodies.size(); }
  // Allowed, held, or the floor under what no robot moves (a piece resting there, a fixture).
  bool may_touch(std::size_t i, std::size_t j) const {
    const Body& a = bodies[i];
    const Body& b = bodies[j];
    return contains(a.allowed, b.id) || contains(a.held, b.id) || (a.floor && !b.carrier) || (b.floor && !a.carrier);
  }
  void allow_pair(std::size_t i, std::size_t j) {
    if (!contains(bodies[i].allowed, bodies[j].id)) bodies[i].allowed.push_back(bodies[j].id);
    if (!contains(bodies[j].allowed, bodies[i].id)) bodies[j].allowed.push_back(bodies[i].id);
  }
  void hold_pair(std::size_t i, std::size_t j) {
    if (!contains(bodies[i].held, bodies[j].id)) bodies[i].held.push_back(bodies[j].id);
    if (!contains(bodies[j].held, bodies[i].id)) bodies[j].held.push_back(bodies[i].id);
  }
  void push_body(Body b) {
    b.id = next_id++;
    bodies.push_back(std::move(b));
  }

  // Appends the shapes of `owner`'s geometry; a mesh file that cannot be used is an error that
  // names the path tried and the body.
  void add_shapes(std::vector<ShapeEntry>& to, const std::vector<Geometry>& geometry, const std::string& owner) const {
    for (const Geometry& g : geometry) {
      try {
        to.push_back(make_shape(g.shape, g.X_BG, 0.5 * options.contact_tolerance, options.clearance));
      } catch (const MeshFileError& e) {
        throw MeshFileError(e.path(), e.reason() + " (collision geometry of '" + owner + "')");
      } catch (const InvalidArgument& e) {
        throw InvalidArgument(std::string(e.what()) + " (collision geometry of '" + owner + "')");
      }
    }
  }

  // Whether the pair keeps the clearance (min_clearance, is_clear): a robot's link and a body it
  // does not carry, two robots' bodies, or what a robot carries and an obstacle.
  bool keeps_clear(std::size_t i, std::size_t j) const {
    const Body& a = bodies[i];
    const Body& b = bodies[j];
    if ((!a.carrier && !b.carrier) || a.carrier == b.carrier) return false;  // not moved, or as one
    if (a.floor || b.floor) return false;  // a robot stands on it, a tool reaches down to it
    if (a.robot || b.robot) return true;        // a link near anything it does not carry
    if (a.obstacle || b.obstacle) return true;  // a tool or held piece near an obstacle
    if (!a.carrier || !b.carrier) return false; // ... near a workpiece or fixture: may touch
    // Two robots' tools and pieces, except a tool taking a piece the other holds (sharing it).
    const auto kind = [](const Body& x) { return x.object ? x.object->kind() : ObjectKind::Robot; };
    const bool takes = (kind(a) == ObjectKind::Tool) != (kind(b) == ObjectKind::Tool);
    return !takes;
  }

  std::vector<std::string> obstacle_names;

  void add_bodies() {
    const FrameGraph& frames = world->frames();
    std::unordered_set<std::string> known;  // copies: push_body may move the bodies
    for (const Body& b : bodies) known.insert(b.name);
    for (const Robot* r : robots) {
      const auto& links = r->model().links;
      for (int i = 0; i <= r->dof(); ++i) {
        if (known.count(frames.name(r->link(i)))) continue;
        Body b;
        b.name = frames.name(r->link(i));
        b.frame = r->link(i);
        b.robot = r;
        b.link = i;
        b.carrier = r;
        b.carrier_link = i;
        add_shapes(b.shapes, links[static_cast<std::size_t>(i)].collision, b.name);
        if (b.shapes.empty()) skipped.push_back(b.name);
        push_body(std::move(b));
      }
    }
    for (const PhysicalObject* o : world->objects()) {
      if (o->kind() == ObjectKind::Robot || known.count(o->name())) continue;
      Body b;
      b.name = o->name();
      b.frame = o->base();
      b.object = o;
      b.obstacle = std::find(obstacle_names.begin(), obstacle_names.end(), b.name) != obstacle_names.end();
      b.signature = signature(o->geometry());
      add_shapes(b.shapes, o->geometry(), b.name);
      if (b.shapes.empty()) continue;  // shapeless frames are not bodies
      push_body(std::move(b));
    }
  }

  // The floor the cell stands on, as physics has one: its top at the lowest of z = 0 and every
  // body's lowest point as built (a robot's base, a fixture's feet), so that nothing stands in it;
  // as wide as the cell with 10 m to spare, no robot reaches beyond. Needs read_poses() first.
  void add_floor() {
    Bounds cell;
    cell.lo = cell.hi = Eigen::Vector3d::Zero();
    for (const Bounds& b : bounds)
      if (b.lo.allFinite() && b.hi.allFinite()) {
        cell.lo = cell.lo.cwiseMin(b.lo);
        cell.hi = cell.hi.cwiseMax(b.hi);
      }
    const double top = std::min(0.0, cell.lo.z());
    const Eigen::Vector3d margin(10.0, 10.0, 0.0);
    const Eigen::Vector3d lo = cell.lo - margin, hi = cell.hi + margin;
    const double thickness = 1.0;
    Body b;
    b.name = "the floor";
    b.frame = world->frames().world();
    b.floor = true;
    const Geometry slab{Box{{hi.x() - lo.x(), hi.y() - lo.y(), thickness}},
                        Pose::from_translation(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), top - 0.5 * thickness)};
    add_shapes(b.shapes, {slab}, b.name);
    push_body(std::move(b));
  }

  // New shapes for objects whose geometry changed (a box measured again: World::resize_box).
  // Returns whether a body a robot carries changed (its joint radii change).
  bool reshape() {
    bool carried = false;
    std::vector<double> now;
    for (Body& b : bodies) {
      if (!b.object) continue;
      signature(b.object->geometry(), now);
      if (now == b.signature) continue;
      b.signature = now;
      b.shapes.clear();
      add_shapes(b.shapes, b.object->geometry(), b.name);
      carried = carried || b.carrier;
    }
    return carried;
  }

  // Forgets the bodies of objects removed from the world (their frames are gone); returns per
  // old index the new one (-1: removed), empty if none was.
  std::vector<std::int64_t> drop_removed() {
    const FrameGraph& frames = world->frames();
    std::vector<std::int64_t> index(n(), -1);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n(); ++i)
      if (frames.contains(bodies[i].frame)) index[i] = static_cast<std::int64_t>(kept++);
    if (kept == n()) return {};
    for (std::size_t i = 0; i < index.size(); ++i)
      if (index[i] >= 0 && static_cast<std::size_t>(index[i]) != i) bodies[static_cast<std::size_t>(index[i])] = std::move(bodies[i]);
    bodies.resize(kept);
    return index;
  }

  // Which robot link (or flange) the body hangs from rigidly, walking up its frames.
  void find_carrier(Body& b) const {
    if (b.robot) return;
    const FrameGraph& frames = world->frames();
    b.carrier = nullptr;
    for (FrameId f = frames.parent(b.frame); f.valid(); f = frames.parent(f)) {
      for (const Robot* r : robots) {
        int link = -1;
        if (f == r->flange()) link = r->dof() + 1;
        for (int i = 0; i <= r->dof() && link < 0; ++i)
          if (f == r->link(i)) link = i;
        if (link >= 0) {
          b.carrier = r;
          b.carrier_link = link;
          b.X_LB = frames.lookup(f, b.frame);
          b.T_LB.linear() = b.X_LB.rotation_matrix();
          b.T_LB.translation() = b.X_LB.translation();
          return;
        }
      }
    }
  }

  // Reads every body's pose, carrier and holder again; returns whether a carrier or a holder
  // changed (the pairs to look at change with them).
  bool read_poses() {
    const FrameGraph& frames = world->frames();
    placed.resize(n());
    bool changed = false;
    for (std::size_t i = 0; i < n(); ++i) {
      Body& b = bodies[i];
      const Robot* carrier = b.carrier;
      const int link = b.carrier_link;
      const Pose X_LB = b.X_LB;
      find_carrier(b);
      changed = changed || carrier != b.carrier || link != b.carrier_link ||
                (b.carrier && !b.robot && (X_LB.translation() != b.X_LB.translation() || X_LB.rotation_matrix() != b.X_LB.rotation_matrix()));
      const Pose X_WB = frames.world_pose(b.frame);
      placed[i].clear();
      for (const ShapeEntry& s : b.shapes) placed[i].push_back(place(s, X_WB));
    }
    bounds.resize(n());
    for (std::size_t i = 0; i < n(); ++i) bounds[i] = bounds_of(placed[i]);
    std::vector<std::vector<std::uint32_t>> before(n());
    for (std::size_t i = 0; i < n(); ++i) before[i] = std::exchange(bodies[i].held, {});
    // A piece hanging from a tool is held by it, and so is one a tracked gripper holds as a
    // constraint: they touch by design.
    std::unordered_map<const PhysicalObject*, std::size_t> body;
    for (std::size_t i = 0; i < n(); ++i)
      if (bodies[i].object) body.emplace(bodies[i].object, i);
    const auto hold = [&](const PhysicalObject* piece, const PhysicalObject* tool) {
      const auto a = body.find(piece), b = body.find(tool);
      if (a != body.end() && b != body.end()) hold_pair(a->second, b->second);
    };
    for (std::size_t i = 0; i < n(); ++i) {
      const PhysicalObject* o = bodies[i].object;
      if (!o) continue;
      const PhysicalObject* parent = world->parent_object(*o);
      if (parent && parent->kind() == ObjectKind::Tool) hold(o, parent);
    }
    for (const Gripper* g : grippers)
      if (g->held()) hold(g->held(), &g->object());
    for (std::size_t i = 0; i < n() && !changed; ++i) {
      std::sort(before[i].begin(), before[i].end());
      std::vector<std::uint32_t> now = bodies[i].held;
      std::sort(now.begin(), now.end());
      changed = before[i] != now;
    }
    return changed;
  }

  void build_allowed() {
    for (Body& b : bodies) b.allowed.clear();
    apply_rules(0);
    // What overlaps as built: a robot's own links (the cover overlaps at the joints) and its
    // base on what it stands on.
    for (std::size_t i = 0; i < n(); ++i)
      for (std::size_t j = i + 1; j < n(); ++j) {
        const Body& a = bodies[i];
        const Body& b = bodies[j];
        const bool own = a.robot && a.robot == b.robot;
        const bool stand = (a.link == 0 && !b.robot) || (b.link == 0 && !a.robot);
        if ((own || stand) && !may_touch(i, j) && touch(placed[i], placed[j])) allow_pair(i, j);
      }
  }

  // The standing rules for every pair with a body from index `from` on.
  void apply_rules(std::size_t from) {
    for (std::size_t i = 0; i < n(); ++i) {
      for (std::size_t j = std::max(i + 1, from); j < n(); ++j) {
        const Body& a = bodies[i];
        const Body& b = bodies[j];
        // Adjacent links of one robot.
        if (a.robot && a.robot == b.robot && std::abs(a.link - b.link) == 1) allow_pair(i, j);
        // An object mounted on a link (a gripper on the flange) and that link.
        const auto mounted = [](const Body& object, const Body& link) {
          if (!link.robot || object.robot || object.carrier != link.robot) return false;
          const int at = object.carrier_link > link.robot->dof() ? link.robot->dof() : object.carrier_link;
          return at == link.link && object.object && object.object->kind() == ObjectKind::Tool;
        };
        if (mounted(a, b) || mounted(b, a)) allow_pair(i, j);
      }
    }
  }

  std::optional<std::size_t> body_of(const PhysicalObject* o) const {
    for (std::size_t i = 0; i < n(); ++i)
      if (bodies[i].object == o) return i;
    return std::nullopt;
  }

  void place_at(std::size_t i, const Pose& X_WB) {
    placed[i].clear();
    for (const ShapeEntry& s : bodies[i].shapes) placed[i].push_back(place(s, X_WB));
    bounds[i] = bounds_of(placed[i]);
  }

  void let_go(std::size_t i) {
    for (const std::uint32_t other : bodies[i].held)
      for (Body& b : bodies)
        if (b.id == other) std::erase(b.held, bodies[i].id);
    bodies[i].held.clear();
  }

  // `visit(j, X_PB)` for the piece's body and every object body resting on it (its frames below
  // the piece's base), X_PB: that body in the piece's base frame.
  template <class Visit>
  void with_load(const PhysicalObject& piece, Visit visit) const {
    const FrameGraph& frames = world->frames();
    for (std::size_t j = 0; j < n(); ++j) {
      if (bodies[j].robot) continue;
      for (FrameId f = bodies[j].frame; f.valid(); f = frames.parent(f))
        if (f == piece.base()) {
          visit(j, frames.lookup(piece.base(), bodies[j].frame));
          break;
        }
    }
  }

  void assume_hold(const AssumedHold& h) {
    if (!h.piece || !h.tool) throw InvalidArgument("CollisionWorld::assume: a held piece needs the piece and its tool");
    const auto t = body_of(h.tool);
    if (!t || !bodies[*t].carrier)
      throw InvalidArgument(internal::cat("CollisionWorld::assume: '", h.tool->name(), "' is no tool a robot carries"));
    const Body tool = bodies[*t];
    const Pose X_WT = world->frames().world_pose(h.tool->base());
    with_load(*h.piece, [&](std::size_t j, const Pose& X_PB) {
      Body& b = bodies[j];
      b.carrier = tool.carrier;
      b.carrier_link = tool.carrier_link;
      b.X_LB = tool.X_LB * h.X_TP * X_PB;
      b.T_LB.linear() = b.X_LB.rotation_matrix();
      b.T_LB.translation() = b.X_LB.translation();
      let_go(j);
      place_at(j, X_WT * h.X_TP * X_PB);
    });
    if (const auto i = body_of(h.piece)) hold_pair(*i, *t);
  }

  void assume_place(const AssumedPlace& p) {
    if (!p.piece) throw InvalidArgument("CollisionWorld::assume: a placed piece needs the piece");
    with_load(*p.piece, [&](std::size_t j, const Pose& X_PB) {
      bodies[j].carrier = nullptr;
      bodies[j].carrier_link = -1;
      let_go(j);
      place_at(j, p.X_WP * X_PB);
    });
  }

  // The deepest penetration of two bodies' shapes, if any pair collides.
  static std::optional<double> deepest(const std::vector<Placed>& a, const std::vector<Placed>& b) {
    std::optional<double> worst;
    for (const Placed& x : a)
      for (const Placed& y : b)
        if (collide(x, y)) worst = std::max(worst.value_or(0.0), depth(x, y));
    return worst;
  }
  static bool touch(const std::vector<Placed>& a, const std::vector<Placed>& b) {
    for (const Placed& x : a)
      for (const Placed& y : b)
        if (collide(x, y)) return true;
    return false;
  }

  // Pairs of a robot's links that no configuration within the limits brings together
  // (never_meet). free_motion leaves them out: the UR keeps its last wrist link 2 mm from link 4
  // by design, which would bound every step of the arm.
  std::vector<std::pair<std::string, std::string>> apart_pairs;

  bool never_touch(std::size_t i, std::size_t j) const {
    if (!bodies[i].robot || bodies[i].robot != bodies[j].robot) return false;
    for (const auto& [a, b] : apart_pairs)
      if ((bodies[i].name == a && bodies[j].name == b) || (bodies[i].name == b && bodies[j].name == a)) return true;
    return false;
  }

  std::optional<std::size_t> link_index(const Robot* r, int link) const {
    for (std::size_t i = 0; i < n(); ++i)
      if (bodies[i].robot == r && bodies[i].link == link && !bodies[i].shapes.empty()) return i;
    return std::nullopt;
  }

  void find_apart() {
    apart_pairs.clear();
    for (const Robot* r : robots)
      for (int c = 2; c <= r->dof(); ++c) {
        const auto ia = link_index(r, c - 2), ib = link_index(r, c);
        if (ia && ib && !may_touch(*ia, *ib) && never_meet(*r, c, bodies[*ia].shapes, bodies[*ib].shapes))
          apart_pairs.emplace_back(bodies[*ia].name, bodies[*ib].name);
      }
  }

  // A pair to look at for robots at some configuration: moving body k (its index in
  // PairPlan::moving) and body j, itself moving (its index there: other >= 0) or where update()
  // read it.
  struct Candidate {
    std::uint32_t k, j;
    std::int32_t other;
    bool clear;  // the pair keeps the clearance (keeps_clear)
    bool apart;  // no configuration brings them together (never_touch)
  };
  // The pairs to look at while robots move: per moving body (the robots' in their order, each
  // robot's in body order), its pairs with the bodies after it that may not touch it, in body
  // order (a body added later is appended where a new plan would put it).
  struct PairPlan {
    std::vector<std::size_t> moving;
    std::vector<std::uint32_t> robot_of;        // per moving body: its robot's index among the movers
    std::vector<int> slot;                      // per body: its index in `moving`, or -1
    std::vector<std::vector<Candidate>> pairs;  // per moving body
  };
  // Each robot's plan: made when the bodies, their carriers or the allowed pairs change, pairs
  // added for bodies added since.
  std::vector<std::pair<const Robot*, PairPlan>> robot_pairs;
  // The robots' bodies placed at a configuration (per thread: reused, no allocation once warm).
  struct Posed {
    std::vector<Eigen::Isometry3d> X_BL;
    std::vector<std::vector<Placed>> at;  // per moving body
    std::vector<Bounds> at_bounds;
  };

  // Appends the pairs of plan.moving with the bodies from `from` on; with `involving` (sorted
  // body indices) only the pairs with one of those in them.
  void list_pairs(PairPlan& plan, std::size_t from, const std::vector<std::size_t>* involving) const {
    plan.pairs.resize(plan.moving.size());
    long considered = 0;
    const auto consider = [&](std::size_t k, std::size_t i, std::size_t j) {
      ++considered;
      const int other = plan.slot[j];
      if (j == i || (other >= 0 && j < i) || may_touch(i, j)) return;  // a moving pair is met from its first
      plan.pairs[k].push_back({static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(j), other, keeps_clear(i, j),
                               never_touch(i, j)});
    };
    for (std::size_t k = 0; k < plan.moving.size(); ++k) {
      const std::size_t i = plan.moving[k];
      if (!involving || std::binary_search(involving->begin(), involving->end(), i)) {
        for (std::size_t j = from; j < n(); ++j) consider(k, i, j);
      } else {
        for (const std::size_t j : *involving)
          if (j >= from) consider(k, i, j);
      }
    }
    pairs_listed += considered;
  }

  void joint_radii() {
    for (Body& b : bodies)
      b.radii = b.carrier ? shape_joint_radii(*b.carrier, b.carrier_link, b.robot ? Pose::identity() : b.X_LB, b.shapes)
                          : std::vector<std::vector<double>>{};
  }

  // The bodies `robot` carries, in body order, into `plan` (as robot `r` of the movers).
  void add_movers(const Robot* robot, std::uint32_t r, PairPlan& plan) const {
    for (std::size_t i = 0; i < n(); ++i)
      if (bodies[i].carrier == robot) {
        plan.slot[i] = static_cast<int>(plan.moving.size());
        plan.moving.push_back(i);
        plan.robot_of.push_back(r);
      }
  }

  void plan_pairs() {
    joint_radii();
    robot_pairs.clear();
    for (const Robot* r : robots) {
      PairPlan p;
      p.slot.assign(n(), -1);
      add_movers(r, 0, p);
      list_pairs(p, 0, nullptr);
      robot_pairs.emplace_back(r, std::move(p));
    }
  }

  // After update() found only bodies no robot carries added from `from` on (and removed:
  // `index`, per old body its new index or -1): the plans kept, their indices moved, pairs added.
  void amend_pairs(const std::vector<std::int64_t>& index, std::size_t from) {
    for (auto& [robot, plan] : robot_pairs) {
      if (!index.empty()) {
        for (std::size_t& i : plan.moving) i = static_cast<std::size_t>(index[i]);
        for (std::vector<Candidate>& list : plan.pairs) {
          std::erase_if(list, [&](const Candidate& c) { return index[c.j] < 0; });
          for (Candidate& c : list) c.j = static_cast<std::uint32_t>(index[c.j]);
        }
      }
      plan.slot.assign(n(), -1);
      for (std::size_t k = 0; k < plan.moving.size(); ++k) plan.slot[plan.moving[k]] = static_cast<int>(k);
      list_pairs(plan, from, nullptr);
    }
  }

  // The pairs for `movers` moving at once: a robot's own plan, or one made for them into `own`
  // (only pairs with a body of `involving`, sorted body indices, if given).
  const PairPlan& plan_for(std::span<const Robot* const> movers, const std::vector<std::size_t>* involving,
                           PairPlan& own) const {
    if (movers.size() == 1 && !involving)
      for (const auto& [robot, plan] : robot_pairs)
        if (robot == movers[0]) return plan;
    own = PairPlan{};
    own.slot.assign(n(), -1);
    for (std::size_t r = 0; r < movers.size(); ++r) add_movers(movers[r], static_cast<std::uint32_t>(r), own);
    list_pairs(own, 0, involving);
    return own;
  }

  // Places the moving bodies of `plan` with robots movers[r] at qs[r].
  const Posed& pose_movers(const PairPlan& plan, std::span<const Robot* const> movers,
                           std::span<const JointVector> qs) const {
    thread_local Posed p;
    thread_local std::vector<Eigen::Isometry3d> T_WR;
    T_WR.resize(movers.size());
    p.X_BL.resize(0);
    for (std::size_t r = 0; r < movers.size(); ++r) {
      const Pose X_WR = world->frames().world_pose(movers[r]->base());
      T_WR[r].setIdentity();
      T_WR[r].linear() = X_WR.rotation_matrix();
      T_WR[r].translation() = X_WR.translation();
    }
    p.at.resize(plan.moving.size());
    p.at_bounds.resize(plan.moving.size());
    thread_local std::vector<Eigen::Isometry3d> X_BL;
    std::size_t posed_robot = movers.size();
    for (std::size_t k = 0; k < plan.moving.size(); ++k) {
      const std::size_t r = plan.robot_of[k];
      if (r != posed_robot) {
        X_BL.resize(static_cast<std::size_t>(movers[r]->dof() + 2));
        movers[r]->kinematics().forward(qs[r], X_BL);
        posed_robot = r;
      }
      const Body& b = bodies[plan.moving[k]];
      const Eigen::Isometry3d& X_RL = X_BL[static_cast<std::size_t>(b.carrier_link)];
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.linear().noalias() = T_WR[r].linear() * X_RL.linear();
      X_WB.translation().noalias() = T_WR[r].linear() * X_RL.translation();
      X_WB.translation() += T_WR[r].translation();
      if (!b.robot) {
        X_WB.translation() += X_WB.linear() * b.T_LB.translation();
        X_WB.linear() = X_WB.linear() * b.T_LB.linear();
      }
      p.at[k].clear();
      for (const ShapeEntry& s : b.shapes) p.at[k].push_back(place(s, X_WB));
      p.at_bounds[k] = bounds_of(p.at[k]);
    }
    return p;
  }

  // Adds what it counted to a total when it goes (a query may return from anywhere).
  struct Tally {
    std::atomic<long>& total;
    long count = 0;
    ~Tally() { total += count; }
  };

  // The first pair for robots[r] at qs[r] (all of them at once): their links and what they
  // carry placed from their kinematics, everything else as read by update(); the pairs `plan`'s.
  // `report`: name the pair and its depth (else an empty pair says only that one collides).
  // `padded`: pairs that keep the clearance (keeps_clear) must also stay that far apart (a pair
  // closer than that is returned with distance 0: not measured).
  // `all`: every colliding pair goes there (and the search goes on).
  std::optional<CollisionPair> first_for(const PairPlan& plan, std::span<const Robot* const> movers,
                                         std::span<const JointVector> qs, bool report, bool padded = false,
                                         std::vector<CollisionPair>* all = nullptr) const {
    const double pad = padded ? options.clearance : 0.0;
    const Posed& p = pose_movers(plan, movers, qs);
    Tally looked{pairs_looked_at};
    for (const std::vector<Candidate>& list : plan.pairs)
      for (const Candidate& c : list) {
        ++looked.count;
        const std::size_t i = plan.moving[c.k];
        const bool clear = pad > 0.0 && c.clear;
        Bounds near = p.at_bounds[c.k];
        if (clear) {
          near.lo.array() -= pad;
          near.hi.array() += pad;
        }
        const auto o = static_cast<std::size_t>(c.other);
        if (!near.overlaps(c.other >= 0 ? p.at_bounds[o] : bounds[c.j])) continue;
        const std::vector<Placed>& with = c.other >= 0 ? p.at[o] : placed[c.j];
        if (clear && too_close(p.at[c.k], with, pad)) return CollisionPair{bodies[i].name, bodies[c.j].name, 0.0};
        if (touch(p.at[c.k], with)) {
          if (!report) return CollisionPair{};
          // Cores that overlap penetrate by at least about the tolerance, whatever depth says.
          const double d = std::max(deepest(p.at[c.k], with).value_or(0.0), options.contact_tolerance);
          if (all) {
            all->push_back(CollisionPair{bodies[i].name, bodies[c.j].name, -d});
            continue;
          }
          return CollisionPair{bodies[i].name, bodies[c.j].name, -d};
        }
      }
    return std::nullopt;
  }
  // free_motion and free_span: the smallest of gap / (speed of one + speed of the other) over
  // the pairs first_for looks at, with each moving shape's speed (per unit of the motion; bodies
  // no robot moves stand still) from `speed(body, shape)`. Bodies and shapes whose bounds are
  // farther apart than the best so far allows are not measured.
  template <class Speed>
  double advance(const Robot& robot, const JointVector& q, double up_to, bool padded, Speed speed) const {
    const double pad = padded ? options.clearance : 0.0;
    const Robot* const one[] = {&robot};
    thread_local PairPlan own;
    const PairPlan& plan = plan_for(one, nullptr, own);
    const Posed& p = pose_movers(plan, one, std::span<const JointVector>(&q, 1));
    thread_local std::vector<std::vector<double>> v;  // per moving body, per shape
    thread_local std::vector<double> fastest;         // per moving body
    v.resize(plan.moving.size());
    fastest.assign(plan.moving.size(), 0.0);
    for (std::size_t k = 0; k < plan.moving.size(); ++k) {
      const Body& b = bodies[plan.moving[k]];
      v[k].resize(b.shapes.size());
      for (std::size_t x = 0; x < b.shapes.size(); ++x) fastest[k] = std::max(fastest[k], v[k][x] = speed(b, x));
    }
    // A padded box's corner reaches sqrt(3) times the padding beyond its bounds.
    const double reach = std::sqrt(3.0) * pad;
    // Whether bounds `apart` [m] apart can bound less than `best` at closing speed `closing`.
    const auto far = [](double gap_lo, double closing, double so_far) { return gap_lo > 0.0 && gap_lo >= so_far * closing; };
    double best = up_to;
    Tally looked{pairs_looked_at};
    for (const std::vector<Candidate>& list : plan.pairs)
      for (const Candidate& c : list) {
        ++looked.count;
        if (c.apart) continue;
        const bool clear = pad > 0.0 && c.clear;
        const double grow = clear ? reach : 0.0;
        const auto o = static_cast<std::size_t>(c.other);
        const Bounds& a = p.at_bounds[c.k];
        const Bounds& b = c.other >= 0 ? p.at_bounds[o] : bounds[c.j];
        const double closing = fastest[c.k] + (c.other >= 0 ? fastest[o] : 0.0);
        if (far((a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0).norm() - grow, closing, best)) continue;
        const std::vector<Placed>& with = c.other >= 0 ? p.at[o] : placed[c.j];
        for (std::size_t xi = 0; xi < p.at[c.k].size(); ++xi) {
          const Placed& x = p.at[c.k][xi];
          for (std::size_t yi = 0; yi < with.size(); ++yi) {
            const Placed& y = with[yi];
            const double pair_closing = v[c.k][xi] + (c.other >= 0 ? v[o][yi] : 0.0);
            const double apart = ((x.centre - y.centre).cwiseAbs() - x.half - y.half).cwiseMax(0.0).norm() - grow;
            if (far(apart, pair_closing, best)) continue;
            const double g = gap(x, y, clear ? pad : 0.0);
            if (g < 0.0) return g;
            if (pair_closing > 0.0) best = std::min(best, g / pair_closing);
          }
        }
      }
    return best;
  }

  double free_motion(const Robot& robot, const JointVector& q, double up_to, bool padded) const {
    // Every moving shape at speed 1, except those no joint moves.
    return advance(robot, q, up_to, padded, [](const Body& b, std::size_t x) {
      const std::vector<double>& r = b.radii[x];
      return std::any_of(r.begin(), r.end(), [](double v) { return v > 0.0; }) ? 1.0 : 0.0;
    });
  }

  double free_span(const Robot& robot, const JointVector& q, const JointVector& dq, double up_to, bool padded) const {
    return advance(robot, q, up_to, padded, [&](const Body& b, std::size_t x) {
      const std::vector<double>& r = b.radii[x];
      double speed = 0.0;
      for (std::size_t i = 0; i < r.size(); ++i) speed += r[i] * std::abs(dq[static_cast<Eigen::Index>(i)]);
      return speed;
    });
  }

  std::optional<CollisionPair> first_for(const Robot& robot, const JointVector& q, bool report, bool padded = false,
                                         std::vector<CollisionPair>* all = nullptr) const {
    const Robot* const one[] = {&robot};
    thread_local PairPlan own;
    const PairPlan& plan = plan_for(one, nullptr, own);
    return first_for(plan, one, std::span<const JointVector>(&q, 1), report, padded, all);
  }
  static bool too_close(const std::vector<Placed>& a, const std::vector<Placed>& b, double pad) {
    for (const Placed& x : a)
      for (const Placed& y : b)
        if (closer_than(x, y, pad)) return true;
    return false;
  }
  // The closest of the pairs `counts` accepts (see min_distance, min_clearance).
  template <class Counts>
  std::optional<CollisionPair> closest_pair(double within, Counts counts) const {
    const Impl& m = *this;
    std::optional<CollisionPair> best;
    for (std::size_t i = 0; i < m.n(); ++i)
      for (std::size_t j = i + 1; j < m.n(); ++j) {
        if (m.may_touch(i, j) || m.placed[i].empty() || m.placed[j].empty() || !counts(i, j)) continue;
        Bounds grown = m.bounds[i];
        grown.lo.array() -= within;
        grown.hi.array() += within;
        if (!grown.overlaps(m.bounds[j])) continue;
        for (const Placed& a : m.placed[i])
          for (const Placed& b : m.placed[j]) {
            double d;
            if (collide(a, b)) {
              d = -depth(a, b);
            } else {
              d = distance(a, b);
            }
            if (!best || d < best->distance) best = CollisionPair{m.bodies[i].name, m.bodies[j].name, d};
          }
      }
    return best;
  }
};

CollisionWorld::CollisionWorld(const World& world, std::vector<const Robot*> robots, CollisionOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.contact_tolerance >= 0.0)) throw InvalidArgument("CollisionWorld: contact_tolerance must be >= 0");
  if (!(options.clearance >= 0.0) || !std::isfinite(options.clearance))
    throw InvalidArgument("CollisionWorld: clearance must be >= 0 and finite");
  for (const Robot* r : robots)
    if (!r) throw InvalidArgument("CollisionWorld: null robot");
  impl_->world = &world;
  impl_->robots = std::move(robots);
  impl_->options = options;
  impl_->add_bodies();
  impl_->read_poses();
  impl_->add_floor();
  impl_->read_poses();
  impl_->build_allowed();
  impl_->find_apart();
  impl_->plan_pairs();
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::update() {
  Impl& m = *impl_;
  const std::size_t old_size = m.n();
  bool carried = false;  // a body a robot carries went, or changed
  const std::vector<std::int64_t> index = m.drop_removed();
  if (!index.empty())
    for (const auto& [robot, plan] : m.robot_pairs)
      for (const std::size_t i : plan.moving) carried = carried || index[i] < 0;
  carried = m.reshape() || carried;
  const std::size_t before = m.n();
  // New bodies get the standing rules (a tool on its link), not the overlaps of the first build.
  m.add_bodies();
  const bool moved_on = m.read_poses();  // a carrier or holder changed
  if (m.n() != before) m.apply_rules(before);  // needs the carriers read_poses() found
  for (std::size_t i = before; i < m.n(); ++i) carried = carried || m.bodies[i].carrier;
  // What only added or removed bodies no robot carries (a timeline's obstacles) leaves the
  // plans as they were, but for those bodies' pairs: the cost of an update is not that of a
  // new plan for every pair.
  if (carried || moved_on) m.plan_pairs();
  else if (m.n() != old_size || !index.empty()) m.amend_pairs(index, before);
}

std::vector<CollisionPair> CollisionWorld::collisions() const {
  const Impl& m = *impl_;
  std::vector<CollisionPair> out;
  for (std::size_t i = 0; i < m.n(); ++i)
    for (std::size_t j = i + 1; j < m.n(); ++j) {
      if (m.may_touch(i, j)) continue;
      if (auto d = m.deepest(m.placed[i], m.placed[j]))
        out.push_back({m.bodies[i].name, m.bodies[j].name, -std::max(*d, m.options.contact_tolerance)});
    }
  return out;
}

std::vector<CollisionPair> CollisionWorld::collisions_with(std::string_view name) const {
  const Impl& m = *impl_;
  std::vector<CollisionPair> out;
  for (std::size_t i = 0; i < m.n(); ++i) {
    if (m.bodies[i].name != name) continue;
    for (std::size_t j = 0; j < m.n(); ++j) {
      if (j == i || m.may_touch(i, j)) continue;
      if (auto d = m.deepest(m.placed[i], m.placed[j]))
        out.push_back({m.bodies[i].name, m.bodies[j].name, -std::max(*d, m.options.contact_tolerance)});
    }
  }
  return out;
}

std::optional<CollisionPair> CollisionWorld::min_distance(double within) const {
  return impl_->closest_pair(within, [](std::size_t, std::size_t) { return true; });
}

std::optional<CollisionPair> CollisionWorld::min_clearance(double within) const {
  const Impl& m = *impl_;
  return m.closest_pair(within, [&](std::size_t i, std::size_t j) { return m.keeps_clear(i, j); });
}

void CollisionWorld::set_obstacles(std::vector<std::string> names) {
  Impl& m = *impl_;
  m.obstacle_names = std::move(names);
  for (Body& b : m.bodies)
    b.obstacle = std::find(m.obstacle_names.begin(), m.obstacle_names.end(), b.name) != m.obstacle_names.end();
  m.plan_pairs();
}

std::vector<CollisionPair> CollisionWorld::collisions_at(const Robot& robot, const JointVector& q) const {
  std::vector<CollisionPair> all;
  impl_->first_for(robot, q, true, false, &all);
  return all;
}

bool CollisionWorld::is_clear(const Robot& robot, const JointVector& q) const {
  return !impl_->first_for(robot, q, false, true);
}

double CollisionWorld::clearance() const { return impl_->options.clearance; }

double CollisionWorld::free_motion(const Robot& robot, const JointVector& q, double up_to, bool clear) const {
  return impl_->free_motion(robot, q, up_to, clear);
}

double CollisionWorld::free_span(const Robot& robot, const JointVector& q, const JointVector& dq, double up_to,
                                 bool clear) const {
  if (dq.size() != robot.dof()) throw InvalidArgument("CollisionWorld::free_span: dq needs " + std::to_string(robot.dof()) + " joints");
  return impl_->free_span(robot, q, dq, up_to, clear);
}

bool CollisionWorld::is_free(const Robot& robot, const JointVector& q) const {
  return !impl_->first_for(robot, q, false);
}

std::optional<CollisionPair> CollisionWorld::first_collision(const Robot& robot, const JointVector& q) const {
  return impl_->first_for(robot, q, true);
}

std::vector<double> CollisionWorld::motion_radii(const Robot& robot) const {
  const Impl& m = *impl_;
  const int dof = robot.dof();
  const auto& joints = robot.model().joints;
  std::vector<Pose> X_BL(static_cast<std::size_t>(dof + 2));
  robot.kinematics().forward(robot.kinematics().middle(), X_BL);
  // Link c (1..dof) has its origin on joint c-1's axis; the flange hangs from the last joint.
  const auto axis_point = [&](int joint) { return X_BL[static_cast<std::size_t>(joint + 1)].translation(); };
  const auto prismatic = [&](int joint) { return joints[static_cast<std::size_t>(joint)].type == JointType::Prismatic; };
  // along[i]: the longest way from joint i's axis point to joint dof-1's, over all configurations.
  std::vector<double> along(static_cast<std::size_t>(dof), 0.0);
  for (int i = dof - 2; i >= 0; --i) {
    double segment = (axis_point(i + 1) - axis_point(i)).norm();
    if (prismatic(i + 1)) {
      const JointLimits& l = joints[static_cast<std::size_t>(i + 1)].limits;
      segment += std::abs(l.upper - l.lower);
    }
    along[static_cast<std::size_t>(i)] = along[static_cast<std::size_t>(i + 1)] + segment;
  }
  std::vector<double> r(static_cast<std::size_t>(dof), 0.0);
  for (const Body& b : m.bodies) {
    if (b.carrier != &robot || b.carrier_link < 1) continue;  // the base does not move
    const int last = std::min(b.carrier_link, dof) - 1;        // the last joint that moves it
    const Pose X_BB = X_BL[static_cast<std::size_t>(b.carrier_link)] * (b.robot ? Pose::identity() : b.X_LB);
    double extent = 0.0;  // from that joint's axis point to the body's farthest bounding corner
    for (const ShapeEntry& s : b.shapes)
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? s.half_G.x() : -s.half_G.x(), c & 2 ? s.half_G.y() : -s.half_G.y(),
                                     c & 4 ? s.half_G.z() : -s.half_G.z());
        const Eigen::Vector3d p = X_BB * (s.X_BG * (s.centre_G + corner));
        extent = std::max(extent, (p - axis_point(last)).norm());
      }
    for (int i = 0; i <= last; ++i) {
      const auto k = static_cast<std::size_t>(i);
      r[k] = prismatic(i) ? 1.0 : std::max(r[k], along[k] - along[static_cast<std::size_t>(last)] + extent);
    }
  }
  return r;
}

std::optional<CollisionWorld::TrajectoryCollision> CollisionWorld::first_collision_within(const Robot& robot,
                                                                                          const Trajectory& trajectory,
                                                                                          double max_move,
                                                                                          double cycle) const {
  const Robot* const robots[] = {&robot};
  return first_collision_within(robots, std::span<const Trajectory>(&trajectory, 1), max_move, cycle);
}

std::optional<CollisionWorld::TrajectoryCollision> CollisionWorld::first_collision_within(
    std::span<const Robot* const> robots, std::span<const Trajectory> trajectories, double max_move,
    double cycle) const {
  return first_collision_of(robots, trajectories, max_move, cycle, nullptr);
}

std::optional<CollisionWorld::TrajectoryCollision> CollisionWorld::first_collision_involving(
    std::span<const Robot* const> robots, std::span<const Trajectory> trajectories,
    std::span<const std::string> involving, double max_move, double cycle) const {
  std::vector<std::size_t> bodies;
  for (std::size_t i = 0; i < impl_->n(); ++i)
    if (std::find(involving.begin(), involving.end(), impl_->bodies[i].name) != involving.end()) bodies.push_back(i);
  return first_collision_of(robots, trajectories, max_move, cycle, &bodies);
}

CollisionWorld::Counts CollisionWorld::counts() const { return {impl_->pairs_listed, impl_->pairs_looked_at}; }

std::optional<CollisionWorld::TrajectoryCollision> CollisionWorld::first_collision_of(
    std::span<const Robot* const> robots, std::span<const Trajectory> trajectories, double max_move, double cycle,
    const std::vector<std::size_t>* involving) const {
  if (!(max_move > 0.0) || !(cycle > 0.0))
    throw InvalidArgument("CollisionWorld: the largest move between checks and the cycle must be > 0");
  if (robots.size() != trajectories.size() || robots.empty())
    throw InvalidArgument("CollisionWorld: one trajectory per robot, and at least one");
  const std::size_t m = robots.size();
  std::vector<std::vector<double>> radii(m);
  double T = 0.0;
  for (std::size_t r = 0; r < m; ++r) {
    if (!robots[r]) throw InvalidArgument("CollisionWorld: null robot");
    if (trajectories[r].dof() != robots[r]->dof())
      throw InvalidArgument("CollisionWorld: a trajectory of " + std::to_string(trajectories[r].dof()) + " axes for '" +
                            robots[r]->name() + "' (" + std::to_string(robots[r]->dof()) + " axes)");
    radii[r] = motion_radii(*robots[r]);
    T = std::max(T, trajectories[r].duration());
  }
  // Every robot's state at t (a trajectory that has ended rests at its goal).
  std::vector<JointVector> q(m), q_prev(m), at(m);
  JointVector qd, qdd;
  const auto sample = [&](double t, std::vector<JointVector>& out) {
    for (std::size_t r = 0; r < m; ++r) {
      out[r].resize(robots[r]->dof());
      qd.resize(robots[r]->dof());
      qdd.resize(robots[r]->dof());
      trajectories[r].sample(t, out[r], qd, qdd);
    }
  };
  // The pairs are the same at every check: listed once.
  Impl::PairPlan listed;
  const Impl::PairPlan& plan = impl_->plan_for(robots, involving, listed);
  if (involving && std::all_of(plan.pairs.begin(), plan.pairs.end(), [](const auto& l) { return l.empty(); }))
    return std::nullopt;
  std::optional<TrajectoryCollision> hit;
  const auto check = [&](double t) {
    sample(t, at);
    if (auto pair = impl_->first_for(plan, robots, at, true)) hit = TrajectoryCollision{*pair, t};
    return hit.has_value();
  };
  if (check(0.0)) return hit;
  sample(0.0, q_prev);
  const auto steps = static_cast<long long>(std::ceil(T / cycle - 1e-9));
  double moved = 0.0;  // bound on the travel of any robot's point since the last check
  double t_prev = 0.0;
  for (long long k = 1; k <= steps; ++k) {
    const double t = std::min(T, static_cast<double>(k) * cycle);
    sample(t, q);
    double step = 0.0;  // bound on the travel from t_prev to t (the fastest robot's)
    for (std::size_t r = 0; r < m; ++r) {
      double own = 0.0;
      for (int i = 0; i < q[r].size(); ++i) own += radii[r][static_cast<std::size_t>(i)] * std::abs(q[r][i] - q_prev[r][i]);
      step = std::max(step, own);
    }
    if (moved + step > max_move) {
      if (moved > 0.0 && check(t_prev)) return hit;
      moved = 0.0;
      // Faster than max_move per cycle: checks in between, as if the cycle's travel were even.
      const auto parts = static_cast<int>(std::ceil(step / max_move));
      for (int j = 1; j < parts; ++j)
        if (check(t_prev + (t - t_prev) * j / parts)) return hit;
      if (parts > 1) step /= parts;
    }
    moved += step;
    q_prev = q;
    t_prev = t;
  }
  if (T > 0.0 && check(T)) return hit;
  return std::nullopt;
}

void CollisionWorld::track_grippers(std::vector<const Gripper*> grippers) {
  for (const Gripper* g : grippers)
    if (!g) throw InvalidArgument("CollisionWorld::track_grippers: null gripper");
  impl_->grippers = std::move(grippers);
  impl_->read_poses();
  impl_->plan_pairs();
}

void CollisionWorld::assume(const AssumedState& state) {
  Impl& m = *impl_;
  for (const AssumedHold& h : state.held) m.assume_hold(h);
  for (const AssumedPlace& p : state.placed) m.assume_place(p);
  const auto left_out = [&](const Body& b) {
    const auto& robots = state.absent_robots;
    const auto& objects = state.absent_objects;
    return (b.carrier && std::find(robots.begin(), robots.end(), b.carrier) != robots.end()) ||
           (b.object && std::find(objects.begin(), objects.end(), b.object) != objects.end());
  };
  for (std::size_t i = 0; i < m.n(); ++i)
    if (left_out(m.bodies[i])) {
      m.placed[i].clear();
      m.bounds[i] = Bounds{};
    }
  m.plan_pairs();
}

void CollisionWorld::allow(std::string_view a, std::string_view b) {
  Impl& m = *impl_;
  std::optional<std::size_t> ia, ib;
  for (std::size_t i = 0; i < m.n(); ++i) {
    if (m.bodies[i].name == a) ia = i;
    if (m.bodies[i].name == b) ib = i;
  }
  if (!ia || !ib)
    throw InvalidArgument("CollisionWorld::allow: no body '" + std::string(!ia ? a : b) + "'");
  m.allow_pair(*ia, *ib);
  m.plan_pairs();
}

std::vector<std::string> CollisionWorld::bodies() const {
  std::vector<std::string> out;
  for (const Body& b : impl_->bodies) out.push_back(b.name);
  return out;
}

const std::vector<std::string>& CollisionWorld::skipped() const { return impl_->skipped; }

}  // namespace centric
