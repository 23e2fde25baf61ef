// What MotionGuard keeps of a running motion it watches, and the rest of running motions from a
// control cycle on (motion_guard_running.cpp).
#pragma once

#include "centric/planning/motion_guard.hpp"

#include <vector>

namespace centric {

struct MotionGuard::Watched {
  WatchId id = 0;
  std::vector<const Robot*> robots;
  std::vector<Trajectory> trajectories;  // what the control runs (the stop, once stopping)
  Execution execution;
  RobotControl* control = nullptr;
  double start = -1.0;  // control time of the trajectories' time 0 (-1: read from the execution)
  bool stopping = false;
};

struct MotionGuard::Tails {
  std::vector<const Robot*> robots;
  std::vector<Trajectory> trajectories;
  double longest = 0.0;  // [s] the longest of them
};

}  // namespace centric
