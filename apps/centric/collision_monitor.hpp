// CollisionMonitor: `centric run --collisions`, an independent look at the run. Every N-th
// control cycle it reads the world (robots, tools, held pieces, everything else) into a
// CollisionWorld and notes each colliding pair (first and last time, deepest penetration) and
// the smallest clearance between bodies that may not touch. It watches; it changes nothing.
#pragma once

#include "centric/planning/collision_world.hpp"
#include "centric/scene/scene_cell.hpp"

#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace centric::app {

struct CollisionRecord {
  std::string a, b;
  double first_s = 0, last_s = 0;  // control time of the first and last sample it was seen in
  double deepest_m = 0;            // largest penetration seen [m]
  int samples = 0;
};

/// [m] The penetration the check counts as contact under physics. MuJoCo's contacts are soft
/// (solref 0.004 s in the physics model): a piece pressed onto another by the arm that sets it
/// down, or resting under a load, sinks into it, and the world model takes the pieces' and the
/// arm's poses from physics. Measured: 0.12 mm for a 9.5 kg box set on a 0.6 kg one
/// (tests/app, CentricRun.AHeavyBoxSetOnASmallOneUnderPhysicsIsContactNotCollision); the check
/// keeps a margin of about eight times that. A body driven into another goes deeper at once.
inline constexpr double kPhysicsContactTolerance = 1e-3;

struct CollisionReport {
  int every = 0;                 // cycles between samples
  double horizon_m = 0;          // clearances are measured up to this distance
  double contact_tolerance_m = 0;  // penetration up to about this is contact, not collision
  /// The robots' smallest clearance seen (CollisionWorld::min_clearance: a link to anything,
  /// a tool or held piece to an obstacle or another robot; negative: penetration); NaN if no
  /// such pair ever came within the horizon.
  double min_clearance_m = std::numeric_limits<double>::quiet_NaN();
  std::string closest;           // that pair, described
  double closest_s = 0;          // when
  std::vector<CollisionRecord> collisions;
};

class CollisionMonitor {
 public:
  /// `every` >= 1 control cycles between samples; clearances measured up to `horizon` [m];
  /// bodies penetrating by up to about `contact_tolerance` [m] touch (CollisionOptions).
  CollisionMonitor(scene::SceneCell& scene, int every = 10, double horizon = 0.2,
                   double contact_tolerance = CollisionOptions{}.contact_tolerance);
  ~CollisionMonitor();
  CollisionMonitor(const CollisionMonitor&) = delete;
  CollisionMonitor& operator=(const CollisionMonitor&) = delete;

  /// Samples now, then every `every` cycles until stop().
  void start();
  void stop();
  CollisionReport report() const;

 private:
  void sample(double t);

  scene::SceneCell* scene_;
  std::unique_ptr<CollisionWorld> world_;
  int observer_ = -1;
  long long cycles_ = 0;
  mutable std::mutex mutex_;
  CollisionReport report_;
};

}  // namespace centric::app
