#include "centric/scene/scene_cell.hpp"

#include "centric/planning/collision_world.hpp"
#include "centric/command/motion_guard.hpp"

#include "centric/robot/robot_model.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/task/pick_strategy.hpp"
#include "centric/world/frame_errors.hpp"
#include "centric/world/triangle_mesh.hpp"
#include "centric/world/workpiece.hpp"
#include "internal/concat.hpp"
#include "scene/build_order.hpp"
#include "scene/mesh_shape_check.hpp"
#include "scene/robot_model_loader.hpp"
#include "scene/scene_problems.hpp"
#include "scene/scene_timeline.hpp"
#include "scene/scene_timeline_overlap.hpp"
#include "scene/static_object.hpp"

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
    ObjectDescription d = Workpiece::mesh(w.name, Mesh{w.mesh.resolved, w.mesh.scale}, w.mass);
    if (auto why = detail::mesh_shape_problem(w.mesh, internal::cat("workpiece '", w.name, "'"))) {
      problems.add(w.mesh.where, *why);
      return std::nullopt;
    }
    return d;
  } catch (const MeshFileError& e) {
    problems.add(w.mesh.where, internal::cat("workpiece '", w.name, "': mesh '", w.mesh.file, "' (tried '", e.path(),
                                             "'): ", e.reason()));
  } catch (const Error& e) {
    problems.add(w.mesh.where, e.what());
  }
  return std::nullopt;
}

// The tool's body: its box from the mount face, or its mesh in its base frame, weighed as a
// uniform box of the mesh's bounds (the mesh need not be closed). False with a problem at the
// mesh's `file` when it cannot be used.
bool tool_body(const GripperDescription& g, GripperSpec& spec, Problems& problems) {
  if (g.mesh.file.empty()) {
    spec.mass = MassProperties::solid_box(g.mass, g.size);
    spec.mass.p_BCom = Eigen::Vector3d(0, 0, g.size.z() / 2);
    spec.geometry = {Geometry{Box{g.size}, Pose::from_translation(0, 0, g.size.z() / 2)}};
    return true;
  }
  const Mesh mesh{g.mesh.resolved, g.mesh.scale};
  if (auto why = detail::mesh_shape_problem(g.mesh, internal::cat("gripper '", g.name, "'"))) {
    problems.add(g.mesh.where, *why);
    return false;
  }
  try {
    const auto [lo, hi] = load_mesh(mesh).bounds();
    spec.mass = MassProperties::solid_box(g.mass, hi - lo);
    spec.mass.p_BCom = 0.5 * (lo + hi);
  } catch (const Error& e) {  // the file changed since it was checked
    problems.add(g.mesh.where, internal::cat("gripper '", g.name, "': ", e.what()));
    return false;
  }
  spec.geometry = {Geometry{mesh, Pose::identity()}};
  return true;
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

// The parts of build(): each element of the description becomes a node of the build order,
// which makes it once the object it hangs from exists.
struct SceneCell::Builder {
  SceneCell& cell;
  Problems problems;
  detail::BuildOrder order{problems};

  // The frame a placement names, or null with a problem.
  std::optional<FrameId> resolve(const std::string& name, const SourceLocation& where) {
    if (is_world(name)) return cell.world_.frames().world();
    try {
      return cell.world_.frames().id(name);
    } catch (const UnknownFrame& e) {
      problems.add(where, e.what());
      return std::nullopt;
    }
  }

  void add_robot(const RobotDescription& r);
  void check_joint_names(const RobotDescription& r, const Robot& robot);
  void add_gripper(const GripperDescription& g);
  void add_workpiece(const WorkpieceDescription& w);
  void hold(PhysicalObject& object, const WorkpieceDescription& w);
  void add_static(const FixtureDescription& f, SceneObjectRole role);
  void make_control_and_cell();
  void make_guard(const std::vector<detail::Timeline::Event>& events);
};

void SceneCell::Builder::add_robot(const RobotDescription& r) {
  order.add(r.name, is_world(r.base.parent) ? "" : owner_of(r.base.parent), r.base.where, [this, r] {
    const auto parent = resolve(r.base.parent, r.base.where);
    if (!parent) return;
    auto loaded = detail::load_robot_model(r, problems);
    if (!loaded || !detail::check_link_meshes(r, loaded->model, problems)) return;
    if (cell.description_.collisions.policy != CollisionPolicy::off)
      detail::require_collision_geometry(r, loaded->model, problems);
    cell.defaults_.insert(cell.defaults_.end(), loaded->defaults.begin(), loaded->defaults.end());
    auto robot = std::make_unique<Robot>(cell.world_, r.name, std::move(loaded->model), *parent, r.base.pose);
    if (r.joints) {
      const auto& q = *r.joints;
      if (static_cast<int>(q.size()) != robot->dof()) {
        problems.add(r.joints_where, internal::cat("robot '", r.name, "' has ", std::to_string(robot->dof()),
                                                   " joints, 'joints' gives ", std::to_string(q.size()), " values"));
      } else {
        try {
          robot->set_joint_positions(Eigen::Map<const Eigen::VectorXd>(q.data(), robot->dof()));
        } catch (const Error& e) {
          problems.add(r.joints_where, e.what());  // it names the robot and the joint
        }
      }
    }
    check_joint_names(r, *robot);
    cell.objects_.push_back({&robot->object(), SceneObjectRole::robot, robot->object().name()});
    cell.robots_.push_back(std::move(robot));
  });
}

// A driver's joint names: one per joint, none that another robot's names use too.
void SceneCell::Builder::check_joint_names(const RobotDescription& r, const Robot& robot) {
  if (r.joint_names.empty()) return;
  if (static_cast<int>(r.joint_names.size()) != robot.dof())
    problems.add(r.joint_names_where, internal::cat("robot '", r.name, "' has ", std::to_string(robot.dof()),
                                                    " joints, 'joint_names' gives ", std::to_string(r.joint_names.size()),
                                                    " names"));
  for (const RobotDescription& other : cell.description_.robots) {
    if (other.name == r.name) break;  // the robots before this one in the file
    for (const std::string& name : r.joint_names)
      if (std::find(other.joint_names.begin(), other.joint_names.end(), name) != other.joint_names.end())
        problems.add(r.joint_names_where,
                     internal::cat("joint name '", name, "' of robot '", r.name, "' is robot '", other.name, "'s too"));
  }
}

void SceneCell::Builder::add_gripper(const GripperDescription& g) {
  // `world` is the world frame, as for any placement: a tool standing in the cell (a clamp).
  order.add(g.name, is_world(g.mount) ? "" : owner_of(g.mount), g.mount_where, [this, g] {
    // A robot's name mounts on its flange; anything else is a frame.
    std::optional<FrameId> mount;
    for (const auto& r : cell.robots_)
      if (r->name() == g.mount) mount = r->flange();
    if (!mount) mount = resolve(g.mount, g.mount_where);
    if (!mount) return;
    GripperSpec spec;
    spec.name = g.name;
    spec.kind = g.kind == GripperKindName::vacuum ? GripperKind::Vacuum : GripperKind::ParallelJaw;
    spec.X_BT = g.tcp;
    if (!tool_body(g, spec, problems)) return;
    spec.grip_force = g.grip_force;
    spec.max_payload = g.max_payload;
    spec.stroke = g.stroke;
    spec.actuation_time = g.actuation_time;
    auto gripper = std::make_unique<Gripper>(cell.world_, spec, *mount, g.mount_pose);
    cell.objects_.push_back({&gripper->object(), SceneObjectRole::gripper, gripper->object().name()});
    cell.grippers_.push_back(std::move(gripper));
  });
}

void SceneCell::Builder::add_workpiece(const WorkpieceDescription& w) {
  const bool held = w.held_by.has_value();
  const std::string depends = held ? w.held_by->gripper : (is_world(w.pose->parent) ? "" : owner_of(w.pose->parent));
  order.add(w.name, depends, held ? w.held_by->where : w.pose->where, [this, w, held] {
    std::optional<ObjectDescription> described = workpiece_of(w, problems);
    if (!described) return;
    ObjectDescription d = std::move(*described);
    add_frames(d, w.frames);
    add_grips(d, w);
    if (!held) {
      const auto parent = resolve(w.pose->parent, w.pose->where);
      if (!parent) return;
      const PhysicalObject& added = cell.world_.add_object(std::move(d), *parent, w.pose->pose);
      cell.objects_.push_back({&added, SceneObjectRole::workpiece, added.name()});
      return;
    }
    auto& object = cell.world_.add_object(std::move(d), Pose::identity());
    cell.objects_.push_back({&object, SceneObjectRole::workpiece, object.name()});
    hold(object, w);
  });
}

// A workpiece the scene starts with in a gripper: at the site named, else the first the gripper
// fits, with the TCP on it.
void SceneCell::Builder::hold(PhysicalObject& object, const WorkpieceDescription& w) {
  Gripper* gripper = nullptr;
  for (const auto& g : cell.grippers_)
    if (g->name() == w.held_by->gripper) gripper = g.get();
  if (!gripper) {
    problems.add(w.held_by->where, internal::cat("workpiece '", w.name, "' is held by '", w.held_by->gripper,
                                                 "', which is not a gripper of this scene"));
    return;
  }
  std::string site = w.held_by->site;
  for (const GripSite& s : object.grip_sites())
    if (site.empty() && gripper->fits(object, s)) site = s.frame;
  if (site.empty()) {
    problems.add(w.held_by->where, internal::cat("gripper '", gripper->name(), "' fits no grip site of '", w.name, "'"));
    return;
  }
  std::string unfit;
  const GripSite* named = nullptr;
  for (const GripSite& s : object.grip_sites())
    if (s.frame == site) named = &s;
  if (named && !gripper->fits(object, *named, &unfit)) {
    problems.add(w.held_by->where,
                 internal::cat("gripper '", gripper->name(), "' cannot hold '", w.name, "': ", unfit));
    return;
  }
  try {
    cell.world_.place(object, gripper->tcp(), cell.world_.frames().lookup(object.frame(site), object.base()));
    gripper->grip(object, site);
  } catch (const Error& e) {
    problems.add(w.held_by->where, e.what());
  }
}

// Fixtures, obstacles and scene frames: static objects (a scene frame has no shape).
void SceneCell::Builder::add_static(const FixtureDescription& f, SceneObjectRole role) {
  order.add(f.name, is_world(f.pose.parent) ? "" : owner_of(f.pose.parent), f.pose.where, [this, f, role] {
    const auto parent = resolve(f.pose.parent, f.pose.where);
    if (!parent || !detail::check_meshes(f, problems)) return;
    ObjectDescription d = detail::static_object(f);
    const PhysicalObject& added = cell.world_.add_object(std::move(d), *parent, f.pose.pose);
    cell.objects_.push_back({&added, role, added.name()});
  });
}

void SceneCell::Builder::make_control_and_cell() {
  SimControlOptions options;
  options.cycle = cell.description_.control.cycle;
  options.following_error_limit = cell.description_.control.following_error_limit;
  options.pacing = cell.pacing_;
  cell.control_ = std::make_unique<SimControl>(cell.world_, options);
  for (const auto& r : cell.robots_) cell.control_->add(*r);
  for (const auto& g : cell.grippers_) cell.control_->add(*g);
  if (cell.control_factory_) cell.backend_ = cell.control_factory_(cell);
  cell.cell_ = std::make_unique<Cell>(cell.world_, cell.robot_control());
  for (const auto& r : cell.robots_) cell.cell_->add(*r);
  for (const auto& g : cell.grippers_) cell.cell_->add(*g);
  cell.directory_ = std::make_shared<ServiceDirectory>(cell.world_, cell.robot_control());
  for (const auto& g : cell.grippers_)
    for (const auto& r : cell.robots_)
      if (cell.world_.parent_object(g->object()) == &r->object()) cell.directory_->add(*r, *g);
  PickOptions picks;
  picks.blend = cell.description_.control.blend;
  cell.cell_->set_resting_strategy(std::make_shared<PickStrategy>(cell.directory_, picks));
}

// The scene's collision settings as the cell's motion guard (policy off: the cell's own, which
// checks nothing), keeping clear of the obstacles it starts with and those its timeline puts down.
void SceneCell::Builder::make_guard(const std::vector<detail::Timeline::Event>& events) {
  const CollisionsDescription& c = cell.description_.collisions;
  if (c.policy == CollisionPolicy::off) return;
  MotionGuardOptions guard;
  guard.policy = c.policy;
  guard.line_detours = c.line_detours;
  guard.detour_approach = c.detour_approach;
  guard.max_move = c.max_move;
  guard.cycle = cell.description_.control.cycle;
  guard.planning.time_limit = c.planning_time;
  guard.planning.max_checks = c.planning_checks;
  guard.collision.clearance = c.clearance;
  std::vector<std::string> obstacles;
  for (const Entry& e : cell.objects_)
    if (e.role == SceneObjectRole::obstacle) obstacles.push_back(e.object->name());
  for (const auto& e : events)
    if (e.description.kind == TimelineEvent::Kind::add_obstacle) obstacles.push_back(e.description.name);
  std::vector<const Robot*> robots;
  for (const auto& r : cell.robots_) robots.push_back(r.get());
  std::vector<const Gripper*> grippers;
  for (const auto& g : cell.grippers_) grippers.push_back(g.get());
  cell.cell_->set_motion_guard(
      std::make_shared<MotionGuard>(cell.world_, std::move(robots), std::move(grippers), guard, std::move(obstacles)));
}

void SceneCell::build() {
  Builder b{*this};
  for (const RobotDescription& r : description_.robots) b.add_robot(r);
  for (const GripperDescription& g : description_.grippers) b.add_gripper(g);
  for (const WorkpieceDescription& w : description_.workpieces) b.add_workpiece(w);
  for (const FixtureDescription& f : description_.fixtures)
    b.add_static(f, f.obstacle ? SceneObjectRole::obstacle : SceneObjectRole::fixture);
  for (const FrameDescription& f : description_.frames) {
    FixtureDescription frame;
    frame.name = f.name;
    frame.pose = f.pose;
    frame.where = f.where;
    b.add_static(frame, SceneObjectRole::frame);
  }
  b.order.run();
  b.problems.throw_if_any();
  report_start_overlaps(b.problems);
  b.problems.throw_if_any();
  std::vector<detail::Timeline::Event> events = detail::Timeline::check(description_, world_, b.problems);
  b.problems.throw_if_any();
  {
    std::vector<const Robot*> robots;
    for (const auto& r : robots_) robots.push_back(r.get());
    std::vector<const Gripper*> grippers;
    for (const auto& g : grippers_) grippers.push_back(g.get());
    detail::check_timeline_placements(events, description_, world_, std::move(robots), std::move(grippers), b.problems);
  }
  b.problems.throw_if_any();
  b.make_control_and_cell();
  b.make_guard(events);
  std::vector<const Robot*> robots;
  for (const auto& r : robots_) robots.push_back(r.get());
  std::vector<const Gripper*> grippers;
  for (const auto& g : grippers_) grippers.push_back(g.get());
  timeline_ = std::make_unique<detail::Timeline>(world_, *control_, *cell_, std::move(events), std::move(robots),
                                                 std::move(grippers));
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

const std::vector<std::string>& SceneCell::joint_names(const Robot& robot) const {
  for (const RobotDescription& r : description_.robots)
    if (r.name == robot.name()) return r.joint_names;
  throw InvalidArgument("scene '" + description_.name + "' has no robot '" + robot.name() + "'");
}

std::vector<TimelineRecord> SceneCell::timeline_log() const { return timeline_->log(); }

std::vector<TimelineRecord> SceneCell::timeline_not_reached() const { return timeline_->not_reached(); }

std::optional<std::string> SceneCell::timeline_failure() const { return timeline_->failure(); }

std::vector<std::string> SceneCell::timeline_obstacles() const { return timeline_->added_obstacles(); }

}  // namespace centric::scene
