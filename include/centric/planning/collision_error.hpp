// CollisionError: a trajectory that would collide, with the robot, what it was doing, the two
// bodies and when.
#pragma once

#include "centric/error.hpp"
#include "centric/planning/collision_world.hpp"

#include <string>
#include <utility>

namespace centric {

class CollisionError : public Error {
 public:
  CollisionError(const std::string& message, std::string robot, CollisionPair pair, double time)
      : Error(message), robot_(std::move(robot)), pair_(std::move(pair)), time_(time) {}
  const std::string& robot() const { return robot_; }
  const CollisionPair& pair() const { return pair_; }
  double time() const { return time_; }  // [s] into the trajectory

 private:
  std::string robot_;
  CollisionPair pair_;
  double time_;
};

}  // namespace centric
