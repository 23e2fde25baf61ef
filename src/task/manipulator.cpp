#include "centric/task/manipulator.hpp"

#include <algorithm>

namespace centric {

double Manipulator::payload() const {
  const double tool = gripper->spec().max_payload;
  const double rated = robot->model().payload;
  if (rated <= 0.0) return tool;
  return std::max(0.0, std::min(rated - gripper->spec().mass.mass, tool));
}

}  // namespace centric
