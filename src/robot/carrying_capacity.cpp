#include "centric/robot/carrying_capacity.hpp"

#include <algorithm>

namespace centric {

double carrying_capacity(const RobotModel& robot, const GripperSpec& tool) {
  if (robot.payload <= 0.0) return tool.max_payload;
  return std::max(0.0, std::min(robot.payload - tool.mass.mass, tool.max_payload));
}

}  // namespace centric
