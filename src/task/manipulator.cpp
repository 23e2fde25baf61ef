#include "centric/task/manipulator.hpp"

#include "centric/robot/carrying_capacity.hpp"

namespace centric {

double Manipulator::payload() const { return carrying_capacity(robot->model(), gripper->spec()); }

}  // namespace centric
