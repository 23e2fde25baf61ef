// Straight joint-space edges checked by conservative advancement: CollisionWorld::free_span at a
// configuration says how far along the edge (either way) the robot surely stays free, so one
// distance query clears a whole stretch of the edge instead of a check every max_move. A piece
// is free when the spans at its ends cover it; a piece that moves no point more than max_move
// (motion_radii) needs nothing more (the spacing of dense checks, the planner's promise).
// Internal to src/planning.
#pragma once

#include "centric/planning/collision_world.hpp"

#include <atomic>
#include <vector>

namespace centric::planning_detail {

class EdgeCheck {
 public:
  EdgeCheck(const CollisionWorld& world, const Robot& robot, std::vector<double> radii, double max_move, bool clear,
            std::atomic<long>& checks)
      : world_(world), robot_(robot), radii_(std::move(radii)), max_move_(max_move), clear_(clear), checks_(checks) {}

  /// Whether the edge a-b is free (clear), a included.
  bool free(const JointVector& a, const JointVector& b) const;
  /// Walking from a (taken as free): true if the edge is free, else false and in `last` the
  /// fraction of the edge to the last configuration found free.
  bool free_from(const JointVector& a, const JointVector& b, double& last) const;
  /// How far any point of the robot moves along a-b (sum of radii times joint travel) [m].
  double travel(const JointVector& a, const JointVector& b) const;

 private:
  double span(const JointVector& q, const JointVector& dq, double up_to) const;

  const CollisionWorld& world_;
  const Robot& robot_;
  std::vector<double> radii_;
  double max_move_;
  bool clear_;
  std::atomic<long>& checks_;
};

}  // namespace centric::planning_detail
