// LoadSharingStrategy: the strategy of a workpiece held by several grippers (a shared load, see
// SharedHold) and of the robots carrying it; the cell gives it to them while the piece is
// shared. A lin of the piece (or, delegated, of one of its frames) is planned for all holders'
// robots at once with plan_object_lin: each robot's base pose, the moved point on its flange
// through its grasp, the tightest of their Cartesian limits and each one's joint limits. It runs
// as one execution, so all robots start at one control cycle, follow one path parameter and stop
// together when cancelled: the grippers keep their relative pose at every cycle. The command
// ends as the execution ends; planning errors (out of reach, singular, joint limits) fail it
// before any motion, naming the robot.
//
// Refused: ptp (its joint paths would pull the grippers apart) and circ (not planned for
// several robots), a share of the load (mass / holders) heavier than a holder can carry, and a
// robot's own motion while its gripper shares a load. A release addressed to the piece becomes
// a Parallel of releases by all holders; a grip addressed to it is refused (address it to the
// gripper that is to take it).
#pragma once

#include "centric/command/processing_strategy.hpp"

namespace centric {

class LoadSharingStrategy final : public ProcessingStrategy {
 public:
  std::string name() const override { return "LoadSharing"; }
  std::string accepts() const override { return "Lin of the piece or its frames, Release (by all holders)"; }
  void process(const CommandableObject& object, Command& command) override;
};

}  // namespace centric
