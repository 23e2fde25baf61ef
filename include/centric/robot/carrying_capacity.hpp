// What a robot with a tool on its flange may carry: the framework's one payload rule, used by
// selection (which manipulator can take a piece) and by the strategies that carry it (alone or
// shared), so the two cannot disagree.
#pragma once

#include "centric/robot/gripper.hpp"
#include "centric/robot/robot_model.hpp"

namespace centric {

/// [kg]: the tool's rating, and no more than the robot's rated payload less the tool's mass
/// (never below 0: a tool heavier than the rating leaves nothing). An unrated robot
/// (RobotModel::payload 0) lets the tool alone decide.
double carrying_capacity(const RobotModel& robot, const GripperSpec& tool);

}  // namespace centric
