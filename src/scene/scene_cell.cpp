#include "centric/scene/scene_cell.hpp"

#include "centric/planning/collision_world.hpp"
#include "centric/planning/motion_guard.hpp"

#include "centric/robot/robot_model.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/task/pick_strategy.hpp"
#include "centric/world/frame_errors.hpp"
#include "centric/world/triangle_mesh.hpp"
#include "centric/world/workpiece.hpp"
#include "internal/concat.hpp"
#include "scene/robot_model_loader.hpp"
#include "scene/scene_problems.hpp"
#include "scene/scene_timeline.hpp"
#include "scene/static_object.hpp"
#include "world/closest_name.hpp"

#include <functional>
#include <map>
#include <optional>

namespace centric::scene {

const char* to_string(SceneObjectRole role) {
  switch (role) {
    case SceneObjectRole::robot: return "robot";
    case SceneObjectRole::gripper: return "gripper";
    case SceneObjectRole::workpiece: return "workpiece";
    case SceneObjectRole::fixture: return "fixture";
    case SceneObjectRole::obstacle: return "obstacle";
    case SceneObjectRole::frame: return "frame";
  }
  return "?";
}

namespace {

bool is_world(const std::string& frame) { return frame.empty() || frame == "world"; }

/// The object a frame name belongs to: "box2" for "box2/top".
std::string owner_of(const std::string& frame) { return frame.substr(0, frame.find('/')); }

/// One thing the scene places, with the object it hangs from; built once that one is.
struct Node {
  std::string name;
  std::string depends_on;  // object name; empty: the world
  SourceLocation where;    // of the reference to depends_on (or of the node)
  std::function<void()> build;
  enum class State { unvisited, visiting, done } state = State::unvisited;
  bool built = false;
};

void add_frames(ObjectDescription& d, const std::vector<ObjectFrameDescription>& frames) {
  for (const auto& f : frames) d.frames.emplace_back(f.name, f.pose, f.parent == "base" ? std::string() : f.parent);
}

/// The workpiece's description, or nullopt with a problem at its mesh's `file` when the mesh
/// cannot be used (the path tried named).
std::optional<ObjectDescription> workpiece_of(const WorkpieceDescription& w, Problems& problems) {
  switch (w.shape) {
    case WorkpieceDescription::Shape::box: return Workpiece::box(w.name, w.size, w.mass);
    case WorkpieceDescription::Shape::cylinder: return Workpiece::cylinder(w.name, w.radius, w.length, w.mass);
    case WorkpieceDescription::Shape::mesh: break;
  }
  try {
    return Workpiece::mesh(w.name, Mesh{w.mesh_file_resolved, w.mesh_scale}, w.mass);
  } catch (const MeshFileError& e) {
    problems.add(w.mesh_where, internal::cat("workpiece '", w.name, "': mesh '", w.mesh_file, "' (tried '", e.path(),
                                             "'): ", e.reason()));
  } catch (const Error& e) {
    problems.add(w.mesh_where, e.what());
  }
  return std::nullopt;
}

// Declared grips: frames of the piece, and its grip sites tried first (the only ones without
// the derived).
void add_grips(ObjectDescription& d, const WorkpieceDescription& w) {
  if (!w.derived_grips) d.grip_sites.clear();
  std::vector<GripSite> declared;
  for (const GripDescription& g : w.grips) {
    d.frames.emplace_back(g.name, g.pose, g.parent);
    ToolKinds tools = ToolKinds::None;
    for (GripperKindName k : g.tools)
      tools = tools | (k == GripperKindName::vacuum ? ToolKinds::Vacuum : ToolKinds::ParallelJaw);
    declared.push_back({g.name, tools, g.jaw_width});
  }
  d.grip_sites.insert(d.grip_sites.begin(), declared.begin(), declared.end());
}

}  // namespace

SceneCell::SceneCell(SceneDescription description, Pacing pacing, ControlFactory control_factory)
    : description_(std::move(description)), control_factory_(std::move(control_factory)), pacing_(pacing) {
  build();
  make_task();  // reports unknown frames and robots in the task before anything runs
}

SceneCell::~SceneCell() = default;

void SceneCell::build() {
  Problems problems;
  std::vector<Node> nodes;
  std::map<std::string, std::size_t> index;  // object name -> node
  const auto add_node = [&](Node n) {
    index.emplace(n.name, nodes.size());
    nodes.push_back(std::move(n));
  };

  // The frame a placement names, or null with a diagnostic.
  const auto resolve = [&](const std::string& name, const SourceLocation& where) -> std::optional<FrameId> {
    if (is_world(name)) return world_.frames().world();
    try {
      return world_.frames().id(name);
    } catch (const UnknownFrame& e) {
      problems.add(where, e.what());
      return std::nullopt;
    }
  };

  for (const RobotDescription& r : description_.robots) {
    add_node({r.name, is_world(r.base.parent) ? "" : owner_of(r.base.parent), r.base.where, [&, r] {
                const auto parent = resolve(r.base.parent, r.base.where);
                if (!parent) return;
                auto loaded = detail::load_robot_model(r, problems);
                if (!loaded) return;
                if (description_.collisions.policy != CollisionPolicy::off)
                  detail::require_collision_geometry(r, loaded->model, problems);
                defaults_.insert(defaults_.end(), loaded->defaults.begin(), loaded->defaults.end());
                auto robot = std::make_unique<Robot>(world_, r.name, std::move(loaded->model), *parent, r.base.pose);
                if (r.joints) {
                  const auto& q = *r.joints;
                  if (static_cast<int>(q.size()) != robot->dof()) {
                    problems.add(r.joints_where, internal::cat("robot '", r.name, "' has ", std::to_string(robot->dof()),
                                                               " joints, 'joints' gives ", std::to_string(q.size()), " values"));
                  } else {
                    try {
                      robot->set_joint_positions(Eigen::Map<const Eigen::VectorXd>(q.data(), robot->dof()));
                    } catch (const Error& e) {
                      problems.add(r.joints_where, internal::cat("robot '", r.name, "': ", e.what()));
                    }
                  }
                }
                objects_.push_back({&robot->object(), SceneObjectRole::robot});
                robots_.push_back(std::move(robot));
              }});
  }

  for (const GripperDescription& g : description_.grippers) {
    add_node({g.name, owner_of(g.mount), g.mount_where, [&, g] {
                // A robot's name mounts on its flange; anything else is a frame.
                std::optional<FrameId> mount;
                for (const auto& r : robots_)
                  if (r->name() == g.mount) mount = r->flange();
                if (!mount) mount = resolve(g.mount, g.mount_where);
                if (!mount) return;
                GripperSpec spec;
                spec.name = g.name;
                spec.kind = g.kind == GripperKindName::vacuum ? GripperKind::Vacuum : GripperKind::ParallelJaw;
                spec.X_BT = g.tcp;
                spec.mass = MassProperties::solid_box(g.mass, g.size);
                spec.mass.p_BCom = Eigen::Vector3d(0, 0, g.size.z() / 2);
                spec.geometry = {Geometry{Box{g.size}, Pose::from_translation(0, 0, g.size.z() / 2)}};
                spec.grip_force = g.grip_force;
                spec.max_payload = g.max_payload;
                spec.stroke = g.stroke;
                spec.actuation_time = g.actuation_time;
                auto gripper = std::make_unique<Gripper>(world_, spec, *mount, g.mount_pose);
                objects_.push_back({&gripper->object(), SceneObjectRole::gripper});
                grippers_.push_back(std::move(gripper));
              }});
  }

  for (const WorkpieceDescription& w : description_.workpieces) {
    const bool held = w.held_by.has_value();
    const std::string depends = held ? w.held_by->gripper : (is_world(w.pose->parent) ? "" : owner_of(w.pose->parent));
    add_node({w.name, depends, held ? w.held_by->where : w.pose->where, [&, w, held] {
                std::optional<ObjectDescription> described = workpiece_of(w, problems);
                if (!described) return;
                ObjectDescription d = std::move(*described);
                add_frames(d, w.frames);
                add_grips(d, w);
                if (!held) {
                  const auto parent = resolve(w.pose->parent, w.pose->where);
                  if (!parent) return;
                  objects_.push_back({&world_.add_object(std::move(d), *parent, w.pose->pose), SceneObjectRole::workpiece});
                  return;
                }
                Gripper* gripper = nullptr;
                for (const auto& g : grippers_)
                  if (g->name() == w.held_by->gripper) gripper = g.get();
                if (!gripper) {
                  problems.add(w.held_by->where, internal::cat("workpiece '", w.name, "' is held by '", w.held_by->gripper,
                                                               "', which is not a gripper of this scene"));
                  return;
                }
                auto& object = world_.add_object(std::move(d), Pose::identity());
                objects_.push_back({&object, SceneObjectRole::workpiece});
                // The grip site: the one named, else the first this gripper fits.
                std::string site = w.held_by->site;
                for (const GripSite& s : object.grip_sites())
                  if (site.empty() && gripper->fits(object, s)) site = s.frame;
                if (site.empty()) {
                  problems.add(w.held_by->where,
                               internal::cat("gripper '", gripper->name(), "' fits no grip site of '", w.name, "'"));
                  return;
                }
                std::string unfit;
                const GripSite* named = nullptr;
                for (const GripSite& s : object.grip_sites())
                  if (s.frame == site) named = &s;
                if (named && !gripper->fits(object, *named, &unfit)) {
                  problems.add(w.held_by->where, internal::cat("gripper '", gripper->name(), "' cannot hold '", w.name,
                                                               "': ", unfit));
                  return;
                }
                try {
                  world_.place(object, gripper->tcp(), world_.frames().lookup(object.frame(site), object.base()));
                  gripper->grip(object, site);
                } catch (const Error& e) {
                  problems.add(w.held_by->where, e.what());
                }
              }});
  }

  // Fixtures, obstacles and scene frames: static objects (a scene frame has no shape).
  const auto add_static = [&](const FixtureDescription& f, SceneObjectRole role) {
    add_node({f.name, is_world(f.pose.parent) ? "" : owner_of(f.pose.parent), f.pose.where, [&, f, role] {
                const auto parent = resolve(f.pose.parent, f.pose.where);
                if (!parent) return;
                ObjectDescription d = detail::static_object(f);
                objects_.push_back({&world_.add_object(std::move(d), *parent, f.pose.pose), role});
              }});
  };
  for (const FixtureDescription& f : description_.fixtures)
    add_static(f, f.obstacle ? SceneObjectRole::obstacle : SceneObjectRole::fixture);
  for (const FrameDescription& f : description_.frames) {
    FixtureDescription frame;
    frame.name = f.name;
    frame.pose = f.pose;
    frame.where = f.where;
    add_static(frame, SceneObjectRole::frame);
  }

  // Build in dependency order; a reference to something undefined or a cycle is reported once,
  // and what depends on a node that failed is skipped (its own problem is that one).
  std::vector<std::string_view> names;
  for (const Node& n : nodes) names.push_back(n.name);
  std::vector<std::size_t> path;
  std::function<bool(std::size_t)> visit = [&](std::size_t i) -> bool {
    Node& n = nodes[i];
    if (n.state == Node::State::done) return n.built;
    if (n.state == Node::State::visiting) {
      std::string cycle;
      bool on = false;
      for (std::size_t p : path) {
        on = on || p == i;
        if (on) cycle += nodes[p].name + " -> ";
      }
      cycle += n.name;
      problems.add(n.where, internal::cat("placements form a cycle: ", cycle));
      return false;
    }
    n.state = Node::State::visiting;
    path.push_back(i);
    bool ready = true;
    if (!n.depends_on.empty()) {
      const auto it = index.find(n.depends_on);
      if (it == index.end()) {
        problems.add(n.where, internal::cat("'", n.name, "' refers to '", n.depends_on, "', which is not defined",
                                            internal::did_you_mean(n.depends_on, names)));
        ready = false;
      } else {
        ready = visit(it->second);
      }
    }
    path.pop_back();
    if (n.state == Node::State::done) return n.built;  // finished while reporting a cycle through it
    n.state = Node::State::done;
    if (!ready) return false;
    const std::size_t before = problems.size();
    try {
      n.build();
    } catch (const Error& e) {
      problems.add(n.where, e.what());
    }
    n.built = problems.size() == before;
    return n.built;
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) visit(i);
  problems.throw_if_any();
  report_start_overlaps(problems);
  problems.throw_if_any();
  std::vector<detail::Timeline::Event> events = detail::Timeline::check(description_, world_, problems);
  problems.throw_if_any();

  SimControlOptions options;
  options.cycle = description_.control.cycle;
  options.following_error_limit = description_.control.following_error_limit;
  options.pacing = pacing_;
  control_ = std::make_unique<SimControl>(world_, options);
  for (const auto& r : robots_) control_->add(*r);
  for (const auto& g : grippers_) control_->add(*g);
  if (control_factory_) backend_ = control_factory_(*this);
  cell_ = std::make_unique<Cell>(world_, robot_control());
  for (const auto& r : robots_) cell_->add(*r);
  for (const auto& g : grippers_) cell_->add(*g);
  directory_ = std::make_shared<ServiceDirectory>(world_, robot_control());
  for (const auto& g : grippers_)
    for (const auto& r : robots_)
      if (world_.parent_object(g->object()) == &r->object()) directory_->add(*r, *g);
  cell_->set_resting_strategy(std::make_shared<PickStrategy>(directory_));

  const CollisionsDescription& c = description_.collisions;
  if (c.policy != CollisionPolicy::off) {
    MotionGuardOptions guard;
    guard.policy = c.policy;
    guard.line_detours = c.line_detours;
    guard.detour_approach = c.detour_approach;
    guard.max_move = c.max_move;
    guard.cycle = options.cycle;
    guard.planning.time_limit = c.planning_time;
    guard.planning.max_checks = c.planning_checks;
    guard.collision.clearance = c.clearance;
    std::vector<std::string> obstacles;
    for (const Entry& e : objects_)
      if (e.role == SceneObjectRole::obstacle) obstacles.push_back(e.object->name());
    for (const auto& e : events)
      if (e.description.kind == TimelineEvent::Kind::add_obstacle) obstacles.push_back(e.description.name);
    std::vector<const Robot*> robots;
    for (const auto& r : robots_) robots.push_back(r.get());
    std::vector<const Gripper*> grippers;
    for (const auto& g : grippers_) grippers.push_back(g.get());
    cell_->set_motion_guard(
        std::make_shared<MotionGuard>(world_, std::move(robots), std::move(grippers), guard, std::move(obstacles)));
  }
  timeline_ = std::make_unique<detail::Timeline>(world_, *control_, cell_->motion_guard(), std::move(events));
}

// A cell whose bodies interpenetrate as built cannot exist: each such pair is a problem, at the
// place in the file where the first of the two is written.
void SceneCell::report_start_overlaps(Problems& problems) const {
  std::vector<const Robot*> robots;
  for (const auto& r : robots_) robots.push_back(r.get());
  CollisionWorld collisions(world_, robots);
  std::vector<const Gripper*> grippers;
  for (const auto& g : grippers_) grippers.push_back(g.get());
  collisions.track_grippers(std::move(grippers));
  collisions.update();
  for (const CollisionPair& pair : collisions.collisions())
    problems.add(where_written(owner_of(pair.a)), internal::cat("the cell cannot exist as written: ", pair.describe(),
                                                                " at the start (move one of them)"));
}

SourceLocation SceneCell::where_written(const std::string& object) const {
  for (const auto& r : description_.robots)
    if (r.name == object) return r.base.where;
  for (const auto& g : description_.grippers)
    if (g.name == object) return g.where;
  for (const auto& w : description_.workpieces)
    if (w.name == object) return w.where;
  for (const auto& f : description_.fixtures)
    if (f.name == object) return f.where;
  return {description_.file, 0, 0};
}

std::vector<TimelineRecord> SceneCell::timeline_log() const { return timeline_->log(); }

std::vector<std::string> SceneCell::timeline_obstacles() const { return timeline_->added_obstacles(); }

}  // namespace centric::scene
