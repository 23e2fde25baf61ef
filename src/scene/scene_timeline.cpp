#include "scene/scene_timeline.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/command/motion_monitor.hpp"
#include "centric/world/frame_errors.hpp"
#include "internal/concat.hpp"
#include "scene/scene_timeline_overlap.hpp"
#include "scene/static_object.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

namespace centric::scene {

const char* to_string(TimelineEvent::Kind kind) {
  switch (kind) {
    case TimelineEvent::Kind::add_obstacle: return "add_obstacle";
    case TimelineEvent::Kind::move_obstacle: return "move_obstacle";
    case TimelineEvent::Kind::remove_obstacle: return "remove_obstacle";
  }
  return "?";
}

}  // namespace centric::scene

namespace centric::scene::detail {

using internal::cat;

namespace {

const char* verb(TimelineEvent::Kind kind) {
  switch (kind) {
    case TimelineEvent::Kind::add_obstacle: return "added";
    case TimelineEvent::Kind::move_obstacle: return "moved";
    case TimelineEvent::Kind::remove_obstacle: return "removed";
  }
  return "?";
}

std::string join_names(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", t);
  return buf;
}

}  // namespace

std::vector<Timeline::Event> Timeline::check(const SceneDescription& scene, const World& world, Problems& problems) {
  std::vector<const TimelineEvent*> order;
  for (const TimelineEvent& e : scene.timeline) order.push_back(&e);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) { return a->at < b->at; });
  std::set<std::string> present, added, fixtures;
  for (const FixtureDescription& f : scene.fixtures) (f.obstacle ? present : fixtures).insert(f.name);
  for (const TimelineEvent* e : order)
    if (e->kind == TimelineEvent::Kind::add_obstacle) added.insert(e->name);
  // The parent of a placement: the world, or a frame the cell has when it is built.
  const auto parent_of = [&](const Placement& p) -> std::optional<FrameId> {
    if (p.parent.empty() || p.parent == "world") return world.frames().world();
    if (added.count(p.parent.substr(0, p.parent.find('/')))) {
      problems.add(p.where, cat("'", p.parent, "' is put down by the timeline: an obstacle there hangs from the world ",
                                "or from a frame the cell has from the start"));
      return std::nullopt;
    }
    try {
      return world.frames().id(p.parent);
    } catch (const UnknownFrame& e) {
      problems.add(p.where, e.what());
      return std::nullopt;
    }
  };
  std::vector<Event> events;
  for (const TimelineEvent* e : order) {
    std::optional<FrameId> parent = world.frames().world();
    if (e->kind == TimelineEvent::Kind::add_obstacle) {
      parent = parent_of(e->obstacle.pose);
      if (!check_meshes(e->obstacle, problems)) parent.reset();
      present.insert(e->name);
    } else {
      if (!present.count(e->name)) {
        const char* what = e->kind == TimelineEvent::Kind::move_obstacle ? "moved" : "removed";
        problems.add(e->name_where,
                     fixtures.count(e->name)
                         ? cat("'", e->name, "' is a fixture; only obstacles are ", what, " by the timeline")
                         : cat("no obstacle '", e->name, "' is in the cell at ", seconds(e->at), " to be ", what,
                               " (obstacles then: ", join_names(present), ")"));
        continue;
      }
      if (e->kind == TimelineEvent::Kind::move_obstacle) parent = parent_of(e->pose);
      if (e->kind == TimelineEvent::Kind::remove_obstacle) present.erase(e->name);
    }
    if (parent) events.push_back({*e, *parent});
  }
  return events;
}

Timeline::Timeline(World& world, SimControl& control, const Cell& cell, std::vector<Event> events,
                   std::vector<const Robot*> robots, std::vector<const Gripper*> grippers)
    : world_(world), control_(control), cell_(cell), events_(std::move(events)), t0_(control.now()) {
  if (events_.empty()) return;
  collisions_ = std::make_unique<CollisionWorld>(world_, std::move(robots));
  collisions_->track_grippers(std::move(grippers));
  observer_ = control_.on_cycle([this](double t) { on_cycle(t); });
}

std::optional<std::string> Timeline::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

std::optional<std::string> Timeline::inside(const TimelineEvent& d, double t) {
  collisions_->update();
  // A robot's link is a body but no object; the floor is neither robot, tool nor piece.
  const auto moves = [&](const std::string& body) {
    const PhysicalObject* o = world_.find_object(body);
    return o ? o->kind() == ObjectKind::Tool || o->kind() == ObjectKind::Workpiece : body != "the floor";
  };
  const auto pair = deepest_inside(*collisions_, d.name, moves);
  if (!pair) return std::nullopt;
  return cat(d.where.to_string(), ": ", inside_message(d, *pair, t - t0_, CollisionOptions{}.contact_tolerance));
}

Timeline::~Timeline() {
  if (observer_ >= 0) control_.remove_cycle_observer(observer_);
}

std::vector<std::string> Timeline::added_obstacles() const {
  std::vector<std::string> names;
  for (const Event& e : events_)
    if (e.description.kind == TimelineEvent::Kind::add_obstacle) names.push_back(e.description.name);
  return names;
}

std::vector<TimelineRecord> Timeline::log() const {
  std::lock_guard lock(mutex_);
  return log_;
}

std::vector<TimelineRecord> Timeline::not_reached() const {
  std::lock_guard lock(mutex_);
  std::vector<TimelineRecord> out;
  for (std::size_t i = next_; i < events_.size(); ++i) out.push_back(record_of(events_[i]));
  return out;
}

TimelineRecord Timeline::record_of(const Event& e) const {
  const TimelineEvent& d = e.description;
  TimelineRecord record;
  record.what = cat(d.name, " ", verb(d.kind));
  record.name = d.name;
  record.kind = to_string(d.kind);
  record.at = d.at;
  record.where = d.where.to_string();
  return record;
}

void Timeline::on_cycle(double t) {
  bool changed = false;
  std::size_t next = next_;
  std::vector<std::string> in_the_way;  // obstacles put down or moved: only their pairs are new
  std::vector<TimelineRecord> done;
  // Half a cycle early counts: control times are sums of cycles and carry rounding.
  while (next < events_.size() && t0_ + events_[next].description.at <= t + 0.5 * control_.cycle()) {
    const TimelineEvent& d = events_[next].description;
    done.push_back(apply(events_[next], t));
    changed = changed || done.back().error.empty();
    if (done.back().error.empty() && d.kind != TimelineEvent::Kind::remove_obstacle) in_the_way.push_back(d.name);
    ++next;
  }
  if (done.empty()) return;
  // The monitor checks the running motions once for everything that changed at this cycle.
  if (changed)
    done.back().stopped = cell_.motion_guard().monitor().world_changed({}, std::span<const std::string>(in_the_way));
  std::lock_guard lock(mutex_);
  next_ = next;
  log_.insert(log_.end(), done.begin(), done.end());
}

TimelineRecord Timeline::apply(const Event& e, double t) {
  const TimelineEvent& d = e.description;
  TimelineRecord record = record_of(e);
  record.t = t - t0_;
  try {
    switch (d.kind) {
      case TimelineEvent::Kind::add_obstacle:
        world_.add_object(static_object(d.obstacle), e.parent, d.obstacle.pose.pose);
        if (auto why = inside(d, t)) {
          world_.remove_object(d.name);  // refused: the world as it was
          record.error = *why;
        }
        break;
      case TimelineEvent::Kind::move_obstacle: {
        const PhysicalObject& o = world_.object(d.name);
        const FrameGraph& frames = world_.frames();
        const FrameId parent = frames.parent(o.base());
        const Pose was = frames.lookup(parent, o.base());
        world_.place(o, e.parent, d.pose.pose);
        if (auto why = inside(d, t)) {
          world_.place(o, parent, was);
          record.error = *why;
        }
        break;
      }
      case TimelineEvent::Kind::remove_obstacle: world_.remove_object(d.name); break;
    }
    if (!record.error.empty()) {
      std::lock_guard lock(mutex_);
      if (!failure_) failure_ = record.error;
    }
  } catch (const Error& error) {
    record.error = cat(d.where.to_string(), ": ", error.what());
  }
  return record;
}

}  // namespace centric::scene::detail
