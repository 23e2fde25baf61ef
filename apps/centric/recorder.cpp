#include "centric/recorder.hpp"

#include "centric/world/mesh_cache.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <set>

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

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
// A body's replay record: sample index (4 bytes), present (1), pose (7 doubles).
constexpr std::size_t kBodyRecord = 4 + 1 + sizeof(PoseSample);
// A sample time's record: t (a double), the running step (4 bytes).
constexpr std::size_t kTimeRecord = sizeof(double) + 4;

// q, qd, qdd of every joint of every robot: the series of joints.svg's envelope.
std::size_t joint_series(const scene::SceneCell& scene) {
  std::size_t n = 0;
  for (const auto& robot : scene.robots()) n += 3 * robot->model().joints.size();
  return n;
}

}  // namespace

Recorder::Recorder(scene::SceneCell& scene, int trace_every, int replay_every)
    : scene_(&scene),
      trace_every_(std::max(1, trace_every)),
      replay_every_(trace_every_ * std::max(1, replay_every / trace_every_)),
      envelope_(joint_series(scene)),
      states_(scene.robots().size()) {
  World& world = scene.world();
  recording_.scene = scene.description().name;
  recording_.cycle = scene.control().cycle();
  recording_.decimation = replay_every_;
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
  // Obstacles of the scene that the timeline removes: drawn, like the ones it puts down, only
  // while they are there (their frames go with them).
  std::set<std::string> removed;
  for (const scene::TimelineEvent& e : scene.description().timeline)
    if (e.kind == scene::TimelineEvent::Kind::remove_obstacle) removed.insert(e.name);
  for (const auto& e : scene.objects()) {
    if (e.role == scene::SceneObjectRole::robot) continue;
    if (e.role == scene::SceneObjectRole::obstacle && removed.count(e.object->name())) {
      BodyTrack b;
      b.name = e.object->name();
      b.kind = "obstacle";
      b.comes_and_goes = true;
      b.shapes = shapes_of(e.object->description().geometry, recording_.meshes);
      b.poses.push_back(sample_of(world.frames().world_pose(e.object->base())));
      passing_.emplace_back(recording_.bodies.size(), b.name);
      recording_.bodies.push_back(std::move(b));
      body_frames_.push_back(FrameId{});
      workpieces_.push_back(nullptr);
      continue;
    }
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
    b.comes_and_goes = true;
    b.shapes = shapes_of(e.obstacle.shapes, recording_.meshes);
    const scene::Placement& at = e.obstacle.pose;
    const bool on_world = at.parent.empty() || at.parent == "world";
    b.poses.push_back(sample_of(on_world ? at.pose : world.frames().world_pose(world.frames().id(at.parent)) * at.pose));
    passing_.emplace_back(recording_.bodies.size(), e.name);
    recording_.bodies.push_back(std::move(b));
    body_frames_.push_back(FrameId{});
    workpieces_.push_back(nullptr);
  }
  poses_.resize(recording_.bodies.size());
  present_.assign(recording_.bodies.size(), 1);
  for (const RobotTrack& track : recording_.robots) {
    joint_offset_.push_back(joint_offset_.empty() ? 0 : joint_offset_.back() + joint_count_.back());
    joint_count_.push_back(3 * track.joints.size());
  }
  resting_.assign(recording_.bodies.size(), 0);
  kept_.resize(recording_.bodies.size());
  kept_at_.assign(recording_.bodies.size(), kNone);
  for (const auto& [b, name] : passing_) kept_[b] = recording_.bodies[b].poses.front();
  // Tracks: the times, each joint of each robot, each body.
  first_body_track_ = 1 + (joint_offset_.empty() ? 0 : (joint_offset_.back() + joint_count_.back()) / 3);
  spill_ = std::make_unique<SampleSpill>(first_body_track_ + recording_.bodies.size());
  tracks_ = std::make_unique<Tracks>(*this);
}

// The replay's tracks read back from the spill, one at a time.
class Recorder::Tracks : public ReplayTracks {
 public:
  explicit Tracks(const Recorder& r) : r_(r) {}

  std::vector<double> times() const override {
    std::vector<double> t;
    const std::vector<char> bytes = r_.spill_->read(0);
    for (std::size_t at = 0; at + kTimeRecord <= bytes.size(); at += kTimeRecord) {
      double v = 0;
      std::memcpy(&v, bytes.data() + at, sizeof v);
      t.push_back(v);
    }
    return t;
  }
  std::vector<int> command_at() const override {
    std::vector<int> steps;
    const std::vector<char> bytes = r_.spill_->read(0);
    for (std::size_t at = 0; at + kTimeRecord <= bytes.size(); at += kTimeRecord) {
      std::int32_t v = 0;
      std::memcpy(&v, bytes.data() + at + sizeof(double), sizeof v);
      steps.push_back(v);
    }
    return steps;
  }
  JointTrack joint(std::size_t r, std::size_t j) const override {
    JointTrack track = r_.recording_.robots[r].joints[j];
    const std::vector<char> bytes = r_.spill_->read(1 + r_.joint_offset_[r] / 3 + j);
    for (std::size_t at = 0; at + 3 * sizeof(double) <= bytes.size(); at += 3 * sizeof(double)) {
      double v[3];
      std::memcpy(v, bytes.data() + at, sizeof v);
      track.q.push_back(v[0]);
      track.qd.push_back(v[1]);
      track.qdd.push_back(v[2]);
    }
    return track;
  }
  BodyTrack body(std::size_t b) const override {
    BodyTrack body = r_.recording_.bodies[b];
    if (body.fixed) return body;
    const bool passing = !r_.body_frames_[b].valid();
    body.poses.clear();
    const std::vector<char> bytes = r_.spill_->read(r_.first_body_track_ + b);
    for (std::size_t at = 0; at + kBodyRecord <= bytes.size(); at += kBodyRecord) {
      std::uint32_t i = 0;
      PoseSample pose{};
      std::memcpy(&i, bytes.data() + at, 4);
      std::memcpy(pose.data(), bytes.data() + at + 5, sizeof pose);
      body.poses.push_back(pose);
      if (passing) body.present.push_back(bytes[at + 4]);
      else body.at.push_back(i);
    }
    return body;
  }

 private:
  const Recorder& r_;
};

const ReplayTracks& Recorder::replay_tracks() const { return *tracks_; }

Recorder::~Recorder() {
  tracks_.reset();
  if (observer_ >= 0) scene_->control().remove_cycle_observer(observer_);
}

void Recorder::start() {
  read_states();
  sample(scene_->control().now(), true, true);
  observer_ = scene_->control().on_cycle([this](double t) { on_cycle(t); });
}

void Recorder::stop() {
  if (observer_ < 0) return;
  scene_->control().remove_cycle_observer(observer_);
  observer_ = -1;
  // The last state, in the trace and the replay, unless the last cycle was sampled already.
  const double t = scene_->control().now();
  const bool traced = last_sample_t_ >= t;
  const bool replayed = replay_samples_ > 0 && last_replay_t_ >= t;
  if (!traced || !replayed) {
    read_states();
    sample(t, !traced, !replayed);
  }
  if (trace_out_) trace_out_->flush();
}

void Recorder::read_states() {
  joint_values_.clear();
  for (std::size_t r = 0; r < scene_->robots().size(); ++r) {
    RobotState& s = states_[r];
    s = scene_->robot_control().state(*scene_->robots()[r]);
    for (Eigen::Index j = 0; j < s.q.size(); ++j) {
      joint_values_.push_back(s.q[j]);
      joint_values_.push_back(s.qd.size() > j ? s.qd[j] : 0.0);
      joint_values_.push_back(s.qdd.size() > j ? s.qdd[j] : 0.0);
    }
  }
}

void Recorder::on_cycle(double t) {
  read_states();  // once per cycle, for the limit check, the envelope and the samples
  check_limits(t);
  envelope_.add(t, joint_values_);
  ++cycles_;
  const bool trace = cycles_ % trace_every_ == 0, replay = cycles_ % replay_every_ == 0;
  if (trace || replay) sample(t, trace, replay);
}

// The replay's sample first: it keeps the fixed bodies' poses, which the trace's header lists.
void Recorder::sample(double t, bool trace, bool replay) {
  if (envelope_.added() == 0) envelope_.add(t, joint_values_);  // the state before the run
  read_poses();
  if (replay) keep_replay_sample(t);
  if (trace) write_trace_row(t);
}

// Which bodies rest: those whose chain to the root is fixed relations only (a piece on the
// floor or a table, not one in a gripper), and whose pose no physics gives.
void Recorder::find_resting() {
  const FrameGraph& frames = scene_->world().frames();
  for (std::size_t b = 0; b < body_frames_.size(); ++b) {
    bool fixed_chain = body_frames_[b].valid() && !(pose_source_ && workpieces_[b] != nullptr);
    for (FrameId f = body_frames_[b]; fixed_chain && frames.parent(f).valid(); f = frames.parent(f))
      fixed_chain = frames.relation_kind(f) == RelationKind::Fixed;
    resting_[b] = fixed_chain;
  }
}

// Every body's pose now, and whether a timeline body is in the cell. A resting body's pose is
// read again only when the frame tree changed (a grip, a release, an object added): what
// rests costs nothing per sample.
void Recorder::read_poses() {
  const FrameGraph& frames = scene_->world().frames();
  const std::uint64_t revision = frames.structure_revision();
  const bool changed = revision != revision_;
  if (changed) find_resting();
  revision_ = revision;
  for (std::size_t b = 0; b < body_frames_.size(); ++b) {
    if (!body_frames_[b].valid() || (resting_[b] && !changed)) continue;
    std::optional<Pose> X;
    if (pose_source_ && workpieces_[b] != nullptr) X = pose_source_(*workpieces_[b]);
    poses_[b] = sample_of(X ? *X : frames.world_pose(body_frames_[b]));
  }
  passing_now_.resize(passing_.size());
  for (std::size_t p = 0; p < passing_.size(); ++p) {
    const auto& [b, name] = passing_[p];
    auto& [object, rests] = passing_now_[p];
    if (changed) {
      object = scene_->world().find_object(name);
      rests = object != nullptr;
      for (FrameId f = object ? object->base() : FrameId{}; rests && frames.parent(f).valid(); f = frames.parent(f))
        rests = frames.relation_kind(f) == RelationKind::Fixed;
    }
    present_[b] = object != nullptr;
    // Before it first appears the pose the timeline puts it at, after it went the last it had.
    if (!object) poses_[b] = kept_[b];
    else if (changed || !rests) poses_[b] = sample_of(frames.world_pose(object->base()));
  }
}

// The replay keeps a body's pose where it moved: at a sample where it differs from the last one
// kept, with the sample before it too when the body rested until then (so that the viewer
// moves it from there rather than jumping).
void Recorder::keep_replay_sample(double t) {
  const std::uint32_t i = replay_samples_++;
  last_replay_t_ = t;
  const std::int32_t step = step_.load();
  spill_->append(0, &t, sizeof t);
  spill_->append(0, &step, sizeof step);
  for (std::size_t k = 0; 3 * k < joint_values_.size(); ++k)
    spill_->append(1 + k, joint_values_.data() + 3 * k, 3 * sizeof(double));
  const std::size_t first_body = first_body_track_;
  const auto keep = [&](std::size_t b, std::uint32_t at, const PoseSample& pose) {
    char record[kBodyRecord];
    const char there = present_[b];
    std::memcpy(record, &at, 4);
    std::memcpy(record + 4, &there, 1);
    std::memcpy(record + 5, pose.data(), sizeof pose);
    spill_->append(first_body + b, record, sizeof record);
    kept_[b] = pose;
    kept_at_[b] = at;
  };
  for (std::size_t b = 0; b < body_frames_.size(); ++b) {
    BodyTrack& body = recording_.bodies[b];
    if (!body_frames_[b].valid()) continue;
    if (body.fixed) {
      if (body.poses.empty()) body.poses.push_back(poses_[b]);
      continue;
    }
    if (kept_at_[b] != kNone && kept_[b] == poses_[b]) continue;
    if (kept_at_[b] != kNone && kept_at_[b] + 1 < i) keep(b, i - 1, kept_[b]);
    keep(b, i, poses_[b]);
  }
  for (const auto& entry : passing_) keep(entry.first, i, poses_[entry.first]);
}

void Recorder::write_trace_row(double t) {
  last_sample_t_ = t;
  if (!trace_out_) return;
  if (!trace_) trace_ = std::make_unique<TraceCsvWriter>(recording_, trace_every_, *trace_out_);
  std::vector<double>& q = trace_joints_;
  q.clear();
  for (const RobotState& s : states_)
    for (Eigen::Index j = 0; j < s.q.size(); ++j) q.push_back(s.q[j]);
  trace_->row(t, q, poses_, present_);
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

}  // namespace centric::app
