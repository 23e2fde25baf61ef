// RobotMotionStrategy: a robot executes motion commands of a point on its flange: the goal in
// its base frame, inverse kinematics (closed form where the arm allows it, numeric otherwise,
// nearest to the current joints), a jerk-limited PTP or a Cartesian line or arc with IK along
// the path, validated against its limits, then executed by the cell's RobotControl. The command
// ends as the execution ends.
#pragma once

#include "centric/command/processing_strategy.hpp"

namespace centric {

class RobotMotionStrategy final : public ProcessingStrategy {
 public:
  std::string name() const override { return "RobotMotion"; }
  bool takes_early_motions() const override { return true; }
  std::string accepts() const override { return "Lin, Ptp, Circ of a frame on its flange"; }
  void process(const CommandableObject& object, Command& command) override;
};

}  // namespace centric
