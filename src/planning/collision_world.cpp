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
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <span>
#include <type_traits>
#include <variant>

namespace centric {

namespace {

using namespace collision_detail;

// A shape's kind and dimensions, for telling whether an object's geometry changed.
std::vector<double> signature(const std::vector<Geometry>& geometry) {
  std::vector<double> out;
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
  return out;
}

struct Body {
  std::string name;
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
  std::vector<std::uint8_t> allowed;        // bodies x bodies
  std::vector<std::uint8_t> held;           // bodies x bodies: a piece and its gripper, now
  std::vector<std::string> skipped;
  std::vector<const Gripper*> grippers;

  std::size_t n() const { return bodies.size(); }
  // Allowed, held, or the floor under what no robot moves (a piece resting there, a fixture).
  bool may_touch(std::size_t i, std::size_t j) const {
    return allowed[i * n() + j] || held[i * n() + j] || (bodies[i].floor && !bodies[j].carrier) ||
           (bodies[j].floor && !bodies[i].carrier);
  }
  void allow_pair(std::size_t i, std::size_t j) {
    allowed[i * n() + j] = allowed[j * n() + i] = 1;
  }

  const Body* find(std::string_view name) const {
    for (const Body& b : bodies)
      if (b.name == name) return &b;
    return nullptr;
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
    for (const Robot* r : robots) {
      const auto& links = r->model().links;
      for (int i = 0; i <= r->dof(); ++i) {
        if (find(frames.name(r->link(i)))) continue;
        Body b;
        b.name = frames.name(r->link(i));
        b.frame = r->link(i);
        b.robot = r;
        b.link = i;
        b.carrier = r;
        b.carrier_link = i;
        add_shapes(b.shapes, links[static_cast<std::size_t>(i)].collision, b.name);
        if (b.shapes.empty()) skipped.push_back(b.name);
        bodies.push_back(std::move(b));
      }
    }
    for (const PhysicalObject* o : world->objects()) {
      if (o->kind() == ObjectKind::Robot || find(o->name())) continue;
      Body b;
      b.name = o->name();
      b.frame = o->base();
      b.object = o;
      b.obstacle = std::find(obstacle_names.begin(), obstacle_names.end(), b.name) != obstacle_names.end();
      b.signature = signature(o->geometry());
      add_shapes(b.shapes, o->geometry(), b.name);
      if (b.shapes.empty()) continue;  // shapeless frames are not bodies
      bodies.push_back(std::move(b));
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
    bodies.push_back(std::move(b));
  }

  // New shapes for objects whose geometry changed (a box measured again: World::resize_box).
  void reshape() {
    for (Body& b : bodies) {
      if (!b.object) continue;
      std::vector<double> now = signature(b.object->geometry());
      if (now == b.signature) continue;
      b.signature = std::move(now);
      b.shapes.clear();
      add_shapes(b.shapes, b.object->geometry(), b.name);
    }
  }

  // Forgets the bodies of objects removed from the world (their frames are gone).
  void drop_removed() {
    const FrameGraph& frames = world->frames();
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < n(); ++i)
      if (frames.contains(bodies[i].frame)) keep.push_back(i);
    if (keep.size() == n()) return;
    std::vector<Body> kept;
    std::vector<std::uint8_t> kept_allowed(keep.size() * keep.size(), 0);
    for (std::size_t a = 0; a < keep.size(); ++a) {
      kept.push_back(std::move(bodies[keep[a]]));
      for (std::size_t b = 0; b < keep.size(); ++b) kept_allowed[a * keep.size() + b] = allowed[keep[a] * n() + keep[b]];
    }
    bodies = std::move(kept);
    allowed = std::move(kept_allowed);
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

  void read_poses() {
    const FrameGraph& frames = world->frames();
    placed.assign(n(), {});
    held.assign(n() * n(), 0);
    for (std::size_t i = 0; i < n(); ++i) {
      Body& b = bodies[i];
      find_carrier(b);
      const Pose X_WB = frames.world_pose(b.frame);
      for (const ShapeEntry& s : b.shapes) placed[i].push_back(place(s, X_WB));
    }
    bounds.assign(n(), {});
    for (std::size_t i = 0; i < n(); ++i) bounds[i] = bounds_of(placed[i]);
    // A piece hanging from a tool is held by it, and so is one a tracked gripper holds as a
    // constraint: they touch by design.
    const auto hold = [&](const PhysicalObject* piece, const PhysicalObject* tool) {
      for (std::size_t i = 0; i < n(); ++i)
        if (bodies[i].object == piece)
          for (std::size_t j = 0; j < n(); ++j)
            if (bodies[j].object == tool) held[i * n() + j] = held[j * n() + i] = 1;
    };
    for (std::size_t i = 0; i < n(); ++i) {
      const PhysicalObject* o = bodies[i].object;
      if (!o) continue;
      const PhysicalObject* parent = world->parent_object(*o);
      if (parent && parent->kind() == ObjectKind::Tool) hold(o, parent);
    }
    for (const Gripper* g : grippers)
      if (g->held()) hold(g->held(), &g->object());
  }

  void build_allowed() {
    allowed.assign(n() * n(), 0);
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
    for (std::size_t j = 0; j < n(); ++j) held[i * n() + j] = held[j * n() + i] = 0;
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
    if (const auto i = body_of(h.piece)) held[*i * n() + *t] = held[*t * n() + *i] = 1;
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

  // A pair to look at for robots at some configuration: moving body k (its index in Posed::
  // moving) and body j, itself moving (its index there: other >= 0) or where update() read it.
  struct Candidate {
    std::uint32_t k, j;
    std::int32_t other;
    bool clear;  // the pair keeps the clearance (keeps_clear)
    bool apart;  // no configuration brings them together (never_touch)
  };
  // The robots' bodies placed at a configuration (per thread: reused, no allocation once warm).
  struct Posed {
    std::vector<Eigen::Isometry3d> X_BL;
    std::vector<std::size_t> moving;
    std::vector<int> slot;                // per body: its index in `moving`, or -1
    std::vector<std::vector<Placed>> at;  // per moving body
    std::vector<Bounds> at_bounds;
    std::vector<Candidate> own;          // the pairs of robots that have none planned
    std::span<const Candidate> pairs;    // the pairs to look at (planned, or `own`)
  };
  // Per robot, the pairs of its bodies with everything else that may not touch, in the order
  // first_for meets them: made when the bodies, their carriers or the allowed pairs change.
  struct RobotPairs {
    const Robot* robot;
    std::vector<Candidate> pairs;
  };
  std::vector<RobotPairs> robot_pairs;

  void candidates(std::span<const int> slot, std::span<const std::size_t> moving, std::vector<Candidate>& out) const {
    out.clear();
    for (std::size_t k = 0; k < moving.size(); ++k) {
      const std::size_t i = moving[k];
      for (std::size_t j = 0; j < n(); ++j) {
        if (j == i) continue;
        const int other = slot[j];
        if (other >= 0 && j < i) continue;  // that pair is met from j's side
        if (may_touch(i, j)) continue;
        out.push_back({static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(j), other, keeps_clear(i, j),
                       never_touch(i, j)});
      }
    }
  }

  void joint_radii() {
    for (Body& b : bodies)
      b.radii = b.carrier ? shape_joint_radii(*b.carrier, b.carrier_link, b.robot ? Pose::identity() : b.X_LB, b.shapes)
                          : std::vector<std::vector<double>>{};
  }

  void plan_pairs() {
    joint_radii();
    robot_pairs.clear();
    for (const Robot* r : robots) {
      std::vector<int> slot(n(), -1);
      std::vector<std::size_t> moving;
      for (std::size_t i = 0; i < n(); ++i)
        if (bodies[i].carrier == r) {
          slot[i] = static_cast<int>(moving.size());
          moving.push_back(i);
        }
      RobotPairs p{r, {}};
      candidates(slot, moving, p.pairs);
      robot_pairs.push_back(std::move(p));
    }
  }

  // Places robots[r]'s bodies at qs[r] and lists the pairs to look at.
  Posed& pose_movers(std::span<const Robot* const> movers, std::span<const JointVector> qs) const {
    thread_local Posed p;
    p.moving.clear();
    p.slot.assign(n(), -1);
    for (std::size_t r = 0; r < movers.size(); ++r) {
      const Robot& robot = *movers[r];
      p.X_BL.resize(static_cast<std::size_t>(robot.dof() + 2));
      robot.kinematics().forward(qs[r], p.X_BL);
      const Pose X_WR = world->frames().world_pose(robot.base());
      Eigen::Isometry3d T_WR = Eigen::Isometry3d::Identity();
      T_WR.linear() = X_WR.rotation_matrix();
      T_WR.translation() = X_WR.translation();
      for (std::size_t i = 0; i < n(); ++i) {
        const Body& b = bodies[i];
        if (b.carrier != &robot) continue;
        p.slot[i] = static_cast<int>(p.moving.size());
        p.moving.push_back(i);
        const Eigen::Isometry3d& X_RL = p.X_BL[static_cast<std::size_t>(b.carrier_link)];
        Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
        X_WB.linear().noalias() = T_WR.linear() * X_RL.linear();
        X_WB.translation().noalias() = T_WR.linear() * X_RL.translation();
        X_WB.translation() += T_WR.translation();
        if (!b.robot) {
          X_WB.translation() += X_WB.linear() * b.T_LB.translation();
          X_WB.linear() = X_WB.linear() * b.T_LB.linear();
        }
        p.at.resize(p.moving.size());
        p.at_bounds.resize(p.moving.size());
        p.at.back().clear();
        for (const ShapeEntry& s : b.shapes) p.at.back().push_back(place(s, X_WB));
        p.at_bounds.back() = bounds_of(p.at.back());
      }
    }
    const RobotPairs* planned = nullptr;
    if (movers.size() == 1)
      for (const RobotPairs& rp : robot_pairs)
        if (rp.robot == movers[0]) planned = &rp;
    if (planned) {
      p.pairs = planned->pairs;
    } else {
      candidates(p.slot, p.moving, p.own);
      p.pairs = p.own;
    }
    return p;
  }

  // The first pair for robots[r] at qs[r] (all of them at once): their links and what they
  // carry placed from their kinematics, everything else as read by update().
  // `report`: name the pair and its depth (else an empty pair says only that one collides).
  // `padded`: pairs that keep the clearance (keeps_clear) must also stay that far apart (a pair
  // closer than that is returned with distance 0: not measured).
  // `all`: every colliding pair goes there (and the search goes on).
  std::optional<CollisionPair> first_for(std::span<const Robot* const> movers, std::span<const JointVector> qs,
                                         bool report, bool padded = false,
                                         std::vector<CollisionPair>* all = nullptr) const {
    const double pad = padded ? options.clearance : 0.0;
    const Posed& p = pose_movers(movers, qs);
    for (const Candidate& c : p.pairs) {
      const std::size_t i = p.moving[c.k];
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
    const Posed& p = pose_movers(one, std::span<const JointVector>(&q, 1));
    thread_local std::vector<std::vector<double>> v;  // per moving body, per shape
    thread_local std::vector<double> fastest;         // per moving body
    v.resize(p.moving.size());
    fastest.assign(p.moving.size(), 0.0);
    for (std::size_t k = 0; k < p.moving.size(); ++k) {
      const Body& b = bodies[p.moving[k]];
      v[k].resize(b.shapes.size());
      for (std::size_t x = 0; x < b.shapes.size(); ++x) fastest[k] = std::max(fastest[k], v[k][x] = speed(b, x));
    }
    // A padded box's corner reaches sqrt(3) times the padding beyond its bounds.
    const double reach = std::sqrt(3.0) * pad;
    // Whether bounds `apart` [m] apart can bound less than `best` at closing speed `closing`.
    const auto far = [](double gap_lo, double closing, double so_far) { return gap_lo > 0.0 && gap_lo >= so_far * closing; };
    double best = up_to;
    for (const Candidate& c : p.pairs) {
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

  std::optional<CollisionPair> first_for(const Robot& robot, const JointVector& q, bool report,
                                         bool padded = false) const {
    const Robot* const one[] = {&robot};
    return first_for(one, std::span<const JointVector>(&q, 1), report, padded);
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
  impl_->allowed.assign(impl_->n() * impl_->n(), 0);
  impl_->read_poses();
  impl_->add_floor();
  impl_->allowed.assign(impl_->n() * impl_->n(), 0);
  impl_->read_poses();
  impl_->build_allowed();
  impl_->find_apart();
  impl_->plan_pairs();
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::update() {
  impl_->drop_removed();
  impl_->reshape();
  const std::size_t before = impl_->n();
  impl_->add_bodies();
  if (impl_->n() != before) {
    // Keep what was allowed; new bodies get the standing rules (a tool on its link), not the
    // overlaps of the first build.
    std::vector<std::uint8_t> old = std::move(impl_->allowed);
    impl_->allowed.assign(impl_->n() * impl_->n(), 0);
    for (std::size_t i = 0; i < before; ++i)
      for (std::size_t j = 0; j < before; ++j) impl_->allowed[i * impl_->n() + j] = old[i * before + j];
  }
  impl_->read_poses();
  if (impl_->n() != before) impl_->apply_rules(before);  // needs the carriers read_poses() found
  impl_->plan_pairs();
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
  const Robot* const one[] = {&robot};
  impl_->first_for(one, std::span<const JointVector>(&q, 1), true, false, &all);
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
  std::optional<TrajectoryCollision> hit;
  const auto check = [&](double t) {
    sample(t, at);
    if (auto pair = impl_->first_for(robots, at, true)) hit = TrajectoryCollision{*pair, t};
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
