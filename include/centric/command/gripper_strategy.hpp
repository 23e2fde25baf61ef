// GripperStrategy: a gripper executes Grip and Release itself (through the robot control, with
// the device's timing), and delegates motions to the robot it is mounted on.
#pragma once

#include "centric/command/processing_strategy.hpp"

namespace centric {

class GripperStrategy final : public ProcessingStrategy {
 public:
  std::string name() const override { return "Gripper"; }
  bool takes_early_motions() const override { return true; }
  std::string accepts() const override { return "Grip, Release; motions go to its robot"; }
  void process(const CommandableObject& object, Command& command) override;
};

}  // namespace centric
