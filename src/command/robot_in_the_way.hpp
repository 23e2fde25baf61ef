// Another robot in a motion's way while it works: a goal or a line blocked by another robot's
// link, its tool or the piece it holds, while that robot is moving or carrying a piece, is
// blocked for the moment only (the robot will move on). The motion waits for it and plans again,
// as an interlock between two robots' zones does, rather than failing.
#pragma once

#include "centric/command/cell.hpp"
#include "centric/planning/collision_world.hpp"

namespace centric {

/// The robot other than `self` whose body `pair` names (a link "r2/link3", a tool mounted on
/// it, a piece its tool holds) if it is at work: moving, or holding a piece; else nullptr.
const Robot* robot_at_work_in_the_way(const Cell& cell, const Robot& self, const CollisionPair& pair);

/// [s] of control time between two tries, and how long a motion waits at most before it fails
/// with what blocks it.
constexpr double kInTheWayRetry = 0.1;
constexpr double kInTheWayPatience = 30.0;

}  // namespace centric
