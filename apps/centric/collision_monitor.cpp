#include "centric/collision_monitor.hpp"

#include "centric/control/sim_control.hpp"
#include "centric/error.hpp"

#include <algorithm>
#include <cmath>

namespace centric::app {

CollisionMonitor::CollisionMonitor(scene::SceneCell& scene, int every, double horizon, double contact_tolerance)
    : scene_(&scene) {
  if (every < 1) throw InvalidArgument("collision check: a sample every " + std::to_string(every) + " cycles");
  std::vector<const Robot*> robots;
  for (const auto& r : scene.robots()) robots.push_back(r.get());
  CollisionOptions options;
  options.contact_tolerance = contact_tolerance;
  world_ = std::make_unique<CollisionWorld>(scene.world(), std::move(robots), options);
  std::vector<const Gripper*> grippers;
  for (const auto& g : scene.grippers()) grippers.push_back(g.get());
  world_->track_grippers(std::move(grippers));
  std::vector<std::string> obstacles;
  for (const auto& e : scene.objects())
    if (e.role == scene::SceneObjectRole::obstacle) obstacles.push_back(e.object->name());
  for (std::string& name : scene.timeline_obstacles()) obstacles.push_back(std::move(name));
  world_->set_obstacles(std::move(obstacles));
  report_.every = every;
  report_.horizon_m = horizon;
  report_.contact_tolerance_m = contact_tolerance;
}

CollisionMonitor::~CollisionMonitor() { stop(); }

void CollisionMonitor::start() {
  sample(scene_->control().now());
  observer_ = scene_->control().on_cycle([this](double t) {
    if (++cycles_ % report_.every == 0) sample(t);
  });
}

void CollisionMonitor::stop() {
  if (observer_ < 0) return;
  scene_->control().remove_cycle_observer(observer_);
  observer_ = -1;
  sample(scene_->control().now());  // where everything ended
}

CollisionReport CollisionMonitor::report() const {
  std::lock_guard lock(mutex_);
  return report_;
}

void CollisionMonitor::sample(double t) {
  world_->update();
  const std::vector<CollisionPair> hits = world_->collisions();
  const auto closest = world_->min_clearance(report_.horizon_m);
  std::lock_guard lock(mutex_);
  for (const CollisionPair& p : hits) {
    auto it = std::find_if(report_.collisions.begin(), report_.collisions.end(),
                           [&](const CollisionRecord& r) { return r.a == p.a && r.b == p.b; });
    if (it == report_.collisions.end()) {
      report_.collisions.push_back({p.a, p.b, t, t, -p.distance, 0});
      it = report_.collisions.end() - 1;
    }
    it->last_s = t;
    it->deepest_m = std::max(it->deepest_m, -p.distance);
    ++it->samples;
  }
  if (closest && !(closest->distance >= report_.min_clearance_m)) {
    report_.min_clearance_m = closest->distance;
    report_.closest = closest->describe();
    report_.closest_s = t;
  }
}

}  // namespace centric::app
