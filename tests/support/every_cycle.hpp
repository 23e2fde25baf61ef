// EveryCycle: an independent check of a scene's run, at every control cycle. A CollisionWorld
// of its own (not the motion guard's) reads the world after each cycle: collisions, the robots'
// clearance to the named obstacles and everything else, and every robot's commanded joint
// velocities and accelerations against its model's limits; and when each robot was at rest.
#pragma once

#include "centric/planning/collision_world.hpp"
#include "centric/scene/scene_cell.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace centric::test {

class EveryCycle {
 public:
  EveryCycle(scene::SceneCell& scene, std::vector<std::string> obstacles) : scene_(scene) {
    std::vector<const Robot*> robots;
    for (const auto& r : scene.robots()) robots.push_back(r.get());
    world_ = std::make_unique<CollisionWorld>(scene.world(), robots);
    std::vector<const Gripper*> grippers;
    for (const auto& g : scene.grippers()) grippers.push_back(g.get());
    world_->track_grippers(grippers);
    world_->set_obstacles(std::move(obstacles));
    rests_.resize(robots.size());
    observer_ = scene.control().on_cycle([this](double t) { sample(t); });
  }
  ~EveryCycle() { scene_.control().remove_cycle_observer(observer_); }
  EveryCycle(const EveryCycle&) = delete;
  EveryCycle& operator=(const EveryCycle&) = delete;

  long cycles() const { std::lock_guard lock(mutex_); return cycles_; }
  std::size_t collisions() const { std::lock_guard lock(mutex_); return collisions_; }
  double clearance() const { std::lock_guard lock(mutex_); return clearance_; }
  /// The largest |qd| / velocity limit and |qdd| / acceleration limit of any axis at any cycle.
  double velocity_ratio() const { std::lock_guard lock(mutex_); return velocity_ratio_; }
  double acceleration_ratio() const { std::lock_guard lock(mutex_); return acceleration_ratio_; }
  /// Control times at which robot r was at rest (all joint velocities 0) after moving.
  std::vector<double> rests(std::size_t r) const { std::lock_guard lock(mutex_); return rests_[r]; }
  std::string describe() const {
    std::lock_guard lock(mutex_);
    return "first collision: " + first_ + "; closest: " + closest_;
  }

 private:
  void sample(double t) {
    world_->update();
    const auto hits = world_->collisions();
    const auto closest = world_->min_clearance(0.3);
    std::lock_guard lock(mutex_);
    ++cycles_;
    collisions_ += hits.size();
    if (!hits.empty() && first_.empty()) first_ = hits.front().describe() + " at " + std::to_string(t) + " s";
    if (closest && closest->distance < clearance_) {
      clearance_ = closest->distance;
      closest_ = closest->describe();
    }
    for (std::size_t r = 0; r < scene_.robots().size(); ++r) {
      const Robot& robot = *scene_.robots()[r];
      const RobotState s = scene_.control().state(robot);
      double speed = 0.0;
      for (int i = 0; i < robot.dof(); ++i) {
        const JointLimits& l = robot.model().joints[static_cast<std::size_t>(i)].limits;
        velocity_ratio_ = std::max(velocity_ratio_, std::abs(s.qd[i]) / l.velocity);
        acceleration_ratio_ = std::max(acceleration_ratio_, std::abs(s.qdd[i]) / l.acceleration);
        speed = std::max(speed, std::abs(s.qd[i]));
      }
      if (speed == 0.0 && moved_.size() > r && moved_[r]) rests_[r].push_back(t);
      if (moved_.size() <= r) moved_.resize(r + 1, false);
      moved_[r] = speed > 0.0;
    }
  }

  scene::SceneCell& scene_;
  std::unique_ptr<CollisionWorld> world_;
  int observer_ = -1;
  mutable std::mutex mutex_;
  long cycles_ = 0;
  std::size_t collisions_ = 0;
  double clearance_ = std::numeric_limits<double>::infinity();
  double velocity_ratio_ = 0.0, acceleration_ratio_ = 0.0;
  std::vector<bool> moved_;
  std::vector<std::vector<double>> rests_;
  std::string first_, closest_;
};

}  // namespace centric::test
