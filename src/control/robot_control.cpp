#include "centric/control/robot_control.hpp"

namespace centric {

Execution RobotControl::continue_with(const Execution&, double, std::span<const RobotMotion>) {
  throw ControlError("continue_with: this control cannot hand a running motion over to the next");
}

}  // namespace centric
