#include "centric/recorder.hpp"

#include "centric/world/mesh_cache.hpp"

#include <cmath>
#include <memory>

namespace centric::app {
namespace {

PoseSample sample_of(const Pose& X) {
  const auto& p = X.translation();
  const auto& q = X.rotation();
  return {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
}

// The index of `path`'s triangles in `meshes`, read once (the process's mesh cache) however many
// shapes draw it; -1 when the file cannot be read (the run already checked what collides).
int mesh_index(const std::string& path, std::vector<MeshSample>& meshes) {
  for (std::size_t i = 0; i < meshes.size(); ++i)
    if (meshes[i].path == path) return static_cast<int>(i);
  std::shared_ptr<const TriangleMesh> mesh;
  try {
    mesh = MeshCache::shared().get(path);
  } catch (const MeshFileError&) {
    return -1;
  }
  MeshSample m;
  m.path = path;
  for (const Eigen::Vector3d& v : mesh->vertices)
    for (int k = 0; k < 3; ++k) m.vertices.push_back(static_cast<float>(v[k]));
  for (const auto& t : mesh->triangles)
    for (int k = 0; k < 3; ++k) m.triangles.push_back(static_cast<std::uint32_t>(t[static_cast<std::size_t>(k)]));
  meshes.push_back(std::move(m));
  return static_cast<int>(meshes.size()) - 1;
}

std::vector<ShapeSample> shapes_of(const std::vector<Geometry>& geometry, std::vector<MeshSample>& meshes) {
  std::vector<ShapeSample> shapes;
  for (const Geometry& g : geometry) {
    ShapeSample s;
    s.pose = sample_of(g.X_BG);
    if (const auto* b = std::get_if<Box>(&g.shape)) {
      s.type = ShapeSample::Type::box;
      s.size = {b->size.x(), b->size.y(), b->size.z()};
    } else if (const auto* c = std::get_if<Cylinder>(&g.shape)) {
      s.type = ShapeSample::Type::cylinder;
      s.size = {c->radius, c->radius, c->length};
    } else if (const auto* sp = std::get_if<Sphere>(&g.shape)) {
      s.type = ShapeSample::Type::sphere;
      s.size = {sp->radius, sp->radius, sp->radius};
    } else if (const auto* cap = std::get_if<Capsule>(&g.shape)) {
      s.type = ShapeSample::Type::capsule;
      s.size = {cap->radius, cap->radius, cap->length};
    } else if (const auto* mesh = std::get_if<Mesh>(&g.shape)) {
      s.type = ShapeSample::Type::mesh;
      s.size = {mesh->scale.x(), mesh->scale.y(), mesh->scale.z()};
      s.mesh = mesh_index(mesh->path, meshes);
      if (s.mesh < 0) continue;
    } else {
      continue;
    }
    shapes.push_back(s);
  }
  return shapes;
}

std::vector<ShapeSample> shapes_of(const std::vector<scene::ShapeDescription>& described,
                                   std::vector<MeshSample>& meshes) {
  std::vector<ShapeSample> shapes;
  for (const scene::ShapeDescription& d : described) {
    ShapeSample s;
    s.pose = sample_of(d.pose);
    switch (d.type) {
      case scene::ShapeDescription::Type::box: s.type = ShapeSample::Type::box; s.size = {d.size.x(), d.size.y(), d.size.z()}; break;
      case scene::ShapeDescription::Type::cylinder: s.type = ShapeSample::Type::cylinder; s.size = {d.radius, d.radius, d.length}; break;
      case scene::ShapeDescription::Type::sphere: s.type = ShapeSample::Type::sphere; s.size = {d.radius, d.radius, d.radius}; break;
      case scene::ShapeDescription::Type::mesh:
        s.type = ShapeSample::Type::mesh;
        s.size = {d.mesh.scale.x(), d.mesh.scale.y(), d.mesh.scale.z()};
        s.mesh = mesh_index(d.mesh.resolved, meshes);
        break;
    }
    if (d.type == scene::ShapeDescription::Type::mesh && s.mesh < 0) continue;
    shapes.push_back(s);
  }
  return shapes;
}

const char* kind_of(scene::SceneObjectRole role) {
  switch (role) {
    case scene::SceneObjectRole::gripper: return "gripper";
    case scene::SceneObjectRole::workpiece: return "workpiece";
    case scene::SceneObjectRole::fixture: return "fixture";
    case scene::SceneObjectRole::obstacle: return "obstacle";
    case scene::SceneObjectRole::frame: return "frame";
    case scene::SceneObjectRole::robot: return "link";
  }
  return "frame";
}

// A relative tolerance on limits: the motion layer plans to the limit, and a sample exactly at
// it must not count.
bool exceeds(double value, double limit) { return std::abs(value) > limit * (1 + 1e-9) + 1e-12; }

}  // namespace

Recorder::Recorder(scene::SceneCell& scene, int every)
    : scene_(&scene), every_(every < 1 ? 1 : every), states_(scene.robots().size()) {
  World& world = scene.world();
  recording_.scene = scene.description().name;
  recording_.cycle = scene.control().cycle();
  recording_.decimation = every_;
  const auto add_body = [&](FrameId f, std::string kind, std::vector<ShapeSample> shapes, bool fixed) {
    BodyTrack b;
    b.name = world.frames().name(f);
    b.kind = std::move(kind);
    b.shapes = std::move(shapes);
    b.fixed = fixed;
    recording_.bodies.push_back(std::move(b));
    body_frames_.push_back(f);
    workpieces_.push_back(nullptr);
    return static_cast<int>(recording_.bodies.size()) - 1;
  };
  for (const auto& robot : scene.robots()) {
    RobotTrack track;
    track.name = robot->name();
    track.model = robot->model().name;
    for (const JointModel& j : robot->model().joints) {
      JointTrack jt;
      jt.name = j.name;
      jt.lower = j.limits.lower;
      jt.upper = j.limits.upper;
      jt.max_velocity = j.limits.velocity;
      jt.max_acceleration = j.limits.acceleration;
      track.joints.push_back(std::move(jt));
    }
    // Each link drawn as its visual shapes where the model has them, else as its collision
    // shapes, in the link's frame.
    const auto& links = robot->model().links;
    const auto drawn = [&](const LinkModel& l) { return shapes_of(l.visual.empty() ? l.collision : l.visual, recording_.meshes); };
    track.chain.push_back(add_body(robot->base(), "link", drawn(links.front()), false));
    for (int i = 1; i <= robot->dof(); ++i)
      track.chain.push_back(add_body(robot->link(i), "link", drawn(links[static_cast<std::size_t>(i)]), false));
    track.chain.push_back(add_body(robot->flange(), "link", {}, false));
    recording_.robots.push_back(std::move(track));
  }
  for (const auto& e : scene.objects()) {
    if (e.role == scene::SceneObjectRole::robot) continue;
    const bool on_world = world.parent_object(*e.object) == nullptr &&
                          world.frames().parent(e.object->base()) == world.frames().world();
    const bool fixed = on_world && (e.role == scene::SceneObjectRole::fixture ||
                                    e.role == scene::SceneObjectRole::obstacle || e.role == scene::SceneObjectRole::frame);
    add_body(e.object->base(), kind_of(e.role), shapes_of(e.object->description().geometry, recording_.meshes), fixed);
    if (e.role == scene::SceneObjectRole::workpiece) workpieces_.back() = e.object;
  }
  // Obstacles the timeline puts down: drawn only while they are there, where they are then.
  for (const scene::TimelineEvent& e : scene.description().timeline) {
    if (e.kind != scene::TimelineEvent::Kind::add_obstacle) continue;
    BodyTrack b;
    b.name = e.name;
    b.kind = "obstacle";
    b.shapes = shapes_of(e.obstacle.shapes, recording_.meshes);
    const scene::Placement& at = e.obstacle.pose;
    const bool on_world = at.parent.empty() || at.parent == "world";
    b.poses.push_back(sample_of(on_world ? at.pose : world.frames().world_pose(world.frames().id(at.parent)) * at.pose));
    passing_.emplace_back(recording_.bodies.size(), e.name);
    recording_.bodies.push_back(std::move(b));
    body_frames_.push_back(FrameId{});
    workpieces_.push_back(nullptr);
  }
}

Recorder::~Recorder() {
  if (observer_ >= 0) scene_->control().remove_cycle_observer(observer_);
}

void Recorder::start() {
  read_states();
  sample(scene_->control().now());
  observer_ = scene_->control().on_cycle([this](double t) { on_cycle(t); });
}

void Recorder::stop() {
  if (observer_ < 0) return;
  scene_->control().remove_cycle_observer(observer_);
  observer_ = -1;
  // The last state, unless the last cycle was sampled already.
  const double t = scene_->control().now();
  if (recording_.t.empty() || recording_.t.back() < t) {
    read_states();
    sample(t);
  }
}

void Recorder::read_states() {
  for (std::size_t r = 0; r < scene_->robots().size(); ++r) states_[r] = scene_->robot_control().state(*scene_->robots()[r]);
}

void Recorder::on_cycle(double t) {
  read_states();  // once per cycle, for the limit check and the sample
  check_limits(t);
  if (++cycles_ % every_ == 0) sample(t);
}

void Recorder::sample(double t) {
  recording_.t.push_back(t);
  recording_.command_at.push_back(step_.load());
  for (std::size_t r = 0; r < scene_->robots().size(); ++r) {
    const RobotState& s = states_[r];
    auto& joints = recording_.robots[r].joints;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      joints[j].q.push_back(s.q[i]);
      joints[j].qd.push_back(s.qd.size() > i ? s.qd[i] : 0.0);
      joints[j].qdd.push_back(s.qdd.size() > i ? s.qdd[i] : 0.0);
    }
  }
  const FrameGraph& frames = scene_->world().frames();
  for (std::size_t b = 0; b < body_frames_.size(); ++b) {
    BodyTrack& body = recording_.bodies[b];
    if (!body_frames_[b].valid()) continue;
    if (body.fixed && !body.poses.empty()) continue;
    std::optional<Pose> X;
    if (pose_source_ && workpieces_[b] != nullptr) X = pose_source_(*workpieces_[b]);
    body.poses.push_back(sample_of(X ? *X : frames.world_pose(body_frames_[b])));
  }
  for (const auto& [b, name] : passing_) {
    BodyTrack& body = recording_.bodies[b];
    const PhysicalObject* object = scene_->world().find_object(name);
    const bool there = object != nullptr;
    // Before it first appears the pose the timeline puts it at (the track's first entry).
    const PoseSample last = body.poses.back();
    if (body.present.empty()) body.poses.clear();
    body.poses.push_back(there ? sample_of(frames.world_pose(object->base())) : last);
    body.present.push_back(there ? 1 : 0);
  }
}

void Recorder::check_limits(double t) {
  for (std::size_t r = 0; r < scene_->robots().size(); ++r) {
    const Robot* robot = scene_->robots()[r].get();
    const RobotState& s = states_[r];
    const auto& joints = robot->model().joints;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      const JointLimits& l = joints[j].limits;
      const auto report = [&](const char* quantity, double value, double limit) {
        ++violation_count_;
        if (violations_.size() < 20) violations_.push_back({t, robot->name(), joints[j].name, quantity, value, limit});
      };
      if (!l.contains(s.q[i], 1e-9)) report("position", s.q[i], s.q[i] < l.lower ? l.lower : l.upper);
      if (l.velocity > 0 && s.qd.size() > i && exceeds(s.qd[i], l.velocity)) report("velocity", s.qd[i], l.velocity);
      if (l.acceleration > 0 && s.qdd.size() > i && exceeds(s.qdd[i], l.acceleration))
        report("acceleration", s.qdd[i], l.acceleration);
    }
  }
}

Recording decimate(const Recording& in, int factor) {
  if (factor <= 1 || in.t.size() < 2) return in;
  const auto f = static_cast<std::size_t>(factor);
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < in.t.size(); i += f) keep.push_back(i);
  if (keep.back() != in.t.size() - 1) keep.push_back(in.t.size() - 1);
  const auto pick = [&](const auto& v) {
    std::decay_t<decltype(v)> out;
    out.reserve(keep.size());
    for (std::size_t i : keep) out.push_back(v[i]);
    return out;
  };
  Recording out = in;
  out.decimation = in.decimation * factor;
  out.t = pick(in.t);
  out.command_at = pick(in.command_at);
  for (auto& r : out.robots)
    for (auto& j : r.joints) {
      j.q = pick(j.q);
      j.qd = pick(j.qd);
      j.qdd = pick(j.qdd);
    }
  for (auto& b : out.bodies) {
    if (!b.fixed) b.poses = pick(b.poses);
    if (!b.present.empty()) b.present = pick(b.present);
  }
  return out;
}

}  // namespace centric::app
