#include "centric/planning/collision_world.hpp"

#include "centric/error.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/world.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <variant>

namespace centric {

namespace {

using Geom = std::shared_ptr<fcl::CollisionGeometryd>;

// The shape, every surface moved inwards by `inset` (where that leaves something; else the shape).
Geom to_fcl(const Shape& shape, double inset = 0.0) {
  const auto in = [inset](double v, double by) { return v - by > 0.0 ? v - by : v; };
  if (const auto* b = std::get_if<Box>(&shape))
    return std::make_shared<fcl::Boxd>(in(b->size.x(), 2 * inset), in(b->size.y(), 2 * inset), in(b->size.z(), 2 * inset));
  if (const auto* c = std::get_if<Cylinder>(&shape))
    return std::make_shared<fcl::Cylinderd>(in(c->radius, inset), in(c->length, 2 * inset));
  if (const auto* s = std::get_if<Sphere>(&shape)) return std::make_shared<fcl::Sphered>(in(s->radius, inset));
  if (const auto* c = std::get_if<Capsule>(&shape)) return std::make_shared<fcl::Capsuled>(in(c->radius, inset), c->length);
  return nullptr;  // meshes: not loaded yet
}

fcl::Transform3d to_fcl(const Pose& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.rotation().toRotationMatrix();
  T.translation() = X.translation();
  return T;
}

struct ShapeEntry {
  Geom geom;
  Geom core;  // inset by half the contact tolerance: two cores overlap when the shapes penetrate
  Pose X_BG;
  Eigen::Vector3d centre_G = Eigen::Vector3d::Zero();  // of its local bounding box, in its frame
  Eigen::Vector3d half_G = Eigen::Vector3d::Zero();    // that box's half extents
};

ShapeEntry entry(Geom geom, Geom core, const Pose& X_BG) {
  geom->computeLocalAABB();
  ShapeEntry s;
  s.core = std::move(core);
  s.centre_G = geom->aabb_local.center();
  s.half_G = 0.5 * (geom->aabb_local.max_ - geom->aabb_local.min_);
  s.geom = std::move(geom);
  s.X_BG = X_BG;
  return s;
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
  Pose X_LB;              // the body in that link (or flange) frame
};

// A shape placed in the world: its transform and world-aligned bounding box.
struct Placed {
  const ShapeEntry* shape;
  fcl::Transform3d T;
  Eigen::Vector3d centre, half;
};

Placed place(const ShapeEntry& s, const Pose& X_WB) {
  const Pose X_WG = X_WB * s.X_BG;
  Placed p{&s, to_fcl(X_WG), {}, {}};
  p.centre = p.T * s.centre_G;
  p.half = p.T.linear().cwiseAbs() * s.half_G;
  return p;
}

bool boxes_overlap(const Placed& a, const Placed& b) {
  return ((a.centre - b.centre).cwiseAbs() - a.half - b.half).maxCoeff() <= 0.0;
}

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

// Whether the two shapes collide: their cores overlap (they penetrate by more than about the
// contact tolerance; touching is not colliding).
bool collide(const Placed& a, const Placed& b) {
  if (!boxes_overlap(a, b)) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.shape->core.get(), a.T, b.shape->core.get(), b.T, request, result);
  return result.isCollision();
}

// How deep the shapes penetrate [m], for reports (0 if they do not).
double depth(const Placed& a, const Placed& b) {
  fcl::CollisionRequestd request(1, true);
  request.gjk_solver_type = fcl::GST_INDEP;  // libccd's MPR depth is far off for thin boxes
  fcl::CollisionResultd contacts;
  fcl::collide(a.shape->geom.get(), a.T, b.shape->geom.get(), b.T, request, contacts);
  double d = 0.0;
  for (std::size_t i = 0; i < contacts.numContacts(); ++i) d = std::max(d, contacts.getContact(i).penetration_depth);
  return d;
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
  bool may_touch(std::size_t i, std::size_t j) const { return allowed[i * n() + j] || held[i * n() + j]; }
  void allow_pair(std::size_t i, std::size_t j) {
    allowed[i * n() + j] = allowed[j * n() + i] = 1;
  }

  const Body* find(std::string_view name) const {
    for (const Body& b : bodies)
      if (b.name == name) return &b;
    return nullptr;
  }

  void add_bodies() {
    const FrameGraph& frames = world->frames();
    const double inset = 0.5 * options.contact_tolerance;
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
        for (const Geometry& g : links[static_cast<std::size_t>(i)].collision)
          if (Geom geom = to_fcl(g.shape)) b.shapes.push_back(entry(std::move(geom), to_fcl(g.shape, inset), g.X_BG));
        bodies.push_back(std::move(b));
      }
    }
    for (const PhysicalObject* o : world->objects()) {
      if (o->kind() == ObjectKind::Robot || find(o->name())) continue;
      if (std::find(skipped.begin(), skipped.end(), o->name()) != skipped.end()) continue;
      Body b;
      b.name = o->name();
      b.frame = o->base();
      b.object = o;
      for (const Geometry& g : o->geometry())
        if (Geom geom = to_fcl(g.shape)) b.shapes.push_back(entry(std::move(geom), to_fcl(g.shape, inset), g.X_BG));
      if (b.shapes.empty()) {
        if (!o->geometry().empty()) skipped.push_back(o->name());  // shapeless frames are not bodies
        continue;
      }
      bodies.push_back(std::move(b));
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

  // The first pair for `robot` at q: its links and what they carry placed from its kinematics,
  // everything else as read by update().
  // `report`: name the pair and its depth (else an empty pair says only that one collides).
  std::optional<CollisionPair> first_for(const Robot& robot, const JointVector& q, bool report) const {
    thread_local std::vector<Pose> X_BL;
    thread_local std::vector<std::size_t> moving;
    thread_local std::vector<int> slot;                // per body: its index in `moving`, or -1
    thread_local std::vector<std::vector<Placed>> at;  // per moving body
    X_BL.resize(static_cast<std::size_t>(robot.dof() + 2));
    robot.kinematics().forward(q, X_BL);
    const Pose X_WR = world->frames().world_pose(robot.base());
    moving.clear();
    slot.assign(n(), -1);
    for (std::size_t i = 0; i < n(); ++i)
      if (bodies[i].carrier == &robot) {
        slot[i] = static_cast<int>(moving.size());
        moving.push_back(i);
      }
    thread_local std::vector<Bounds> at_bounds;
    at.resize(moving.size());
    at_bounds.resize(moving.size());
    for (std::size_t k = 0; k < moving.size(); ++k) {
      const Body& b = bodies[moving[k]];
      const Pose X_WB = X_WR * X_BL[static_cast<std::size_t>(b.carrier_link)] * (b.robot ? Pose::identity() : b.X_LB);
      at[k].clear();
      for (const ShapeEntry& s : b.shapes) at[k].push_back(place(s, X_WB));
      at_bounds[k] = bounds_of(at[k]);
    }
    for (std::size_t k = 0; k < moving.size(); ++k) {
      const std::size_t i = moving[k];
      for (std::size_t j = 0; j < n(); ++j) {
        if (j == i) continue;
        const int other = slot[j];
        if (other >= 0 && j < i) continue;  // that pair was checked from j's side
        const auto o = static_cast<std::size_t>(other);
        if (!at_bounds[k].overlaps(other >= 0 ? at_bounds[o] : bounds[j]) || may_touch(i, j)) continue;
        const std::vector<Placed>& with = other >= 0 ? at[o] : placed[j];
        if (touch(at[k], with)) {
          if (!report) return CollisionPair{};
          return CollisionPair{bodies[i].name, bodies[j].name, -deepest(at[k], with).value_or(0.0)};
        }
      }
    }
    return std::nullopt;
  }
};

CollisionWorld::CollisionWorld(const World& world, std::vector<const Robot*> robots, CollisionOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.contact_tolerance >= 0.0)) throw InvalidArgument("CollisionWorld: contact_tolerance must be >= 0");
  for (const Robot* r : robots)
    if (!r) throw InvalidArgument("CollisionWorld: null robot");
  impl_->world = &world;
  impl_->robots = std::move(robots);
  impl_->options = options;
  impl_->add_bodies();
  impl_->allowed.assign(impl_->n() * impl_->n(), 0);
  impl_->read_poses();
  impl_->build_allowed();
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::update() {
  impl_->drop_removed();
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
}

std::vector<CollisionPair> CollisionWorld::collisions() const {
  const Impl& m = *impl_;
  std::vector<CollisionPair> out;
  for (std::size_t i = 0; i < m.n(); ++i)
    for (std::size_t j = i + 1; j < m.n(); ++j) {
      if (m.may_touch(i, j)) continue;
      if (auto d = m.deepest(m.placed[i], m.placed[j])) out.push_back({m.bodies[i].name, m.bodies[j].name, -*d});
    }
  return out;
}

std::optional<CollisionPair> CollisionWorld::min_distance(double within) const {
  const Impl& m = *impl_;
  std::optional<CollisionPair> best;
  for (std::size_t i = 0; i < m.n(); ++i)
    for (std::size_t j = i + 1; j < m.n(); ++j) {
      if (m.may_touch(i, j) || m.placed[i].empty() || m.placed[j].empty()) continue;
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
            fcl::DistanceRequestd request;
            fcl::DistanceResultd result;
            d = fcl::distance(a.shape->geom.get(), a.T, b.shape->geom.get(), b.T, request, result);
            d = std::max(d, 0.0);  // touching
          }
          if (!best || d < best->distance) best = CollisionPair{m.bodies[i].name, m.bodies[j].name, d};
        }
    }
  return best;
}

bool CollisionWorld::is_free(const Robot& robot, const JointVector& q) const {
  return !impl_->first_for(robot, q, false);
}

std::optional<CollisionPair> CollisionWorld::first_collision(const Robot& robot, const JointVector& q) const {
  return impl_->first_for(robot, q, true);
}

std::optional<CollisionWorld::TrajectoryCollision> CollisionWorld::first_collision(const Robot& robot,
                                                                                   const Trajectory& trajectory,
                                                                                   double step) const {
  if (!(step > 0.0)) throw InvalidArgument("CollisionWorld: the check step must be > 0 s");
  if (trajectory.dof() != robot.dof())
    throw InvalidArgument("CollisionWorld: a trajectory of " + std::to_string(trajectory.dof()) + " axes for '" +
                          robot.name() + "' (" + std::to_string(robot.dof()) + " axes)");
  const double T = trajectory.duration();
  JointVector q(robot.dof()), qd(robot.dof()), qdd(robot.dof());
  const auto steps = static_cast<long long>(std::ceil(T / step - 1e-9));
  for (long long k = 0; k <= steps; ++k) {
    const double t = std::min(T, static_cast<double>(k) * step);
    trajectory.sample(t, q, qd, qdd);
    if (auto hit = impl_->first_for(robot, q, true)) return TrajectoryCollision{*hit, t};
  }
  return std::nullopt;
}

void CollisionWorld::track_grippers(std::vector<const Gripper*> grippers) {
  for (const Gripper* g : grippers)
    if (!g) throw InvalidArgument("CollisionWorld::track_grippers: null gripper");
  impl_->grippers = std::move(grippers);
  impl_->read_poses();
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
}

std::vector<std::string> CollisionWorld::bodies() const {
  std::vector<std::string> out;
  for (const Body& b : impl_->bodies) out.push_back(b.name);
  return out;
}

const std::vector<std::string>& CollisionWorld::skipped() const { return impl_->skipped; }

}  // namespace centric
