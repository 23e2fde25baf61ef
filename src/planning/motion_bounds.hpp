// How far a robot's shapes can move per joint, and which of its link pairs no configuration
// brings together: the bounds behind CollisionWorld::free_motion and free_span. Internal to
// src/planning.
#pragma once

#include "collision_shape.hpp"

#include "centric/robot/robot.hpp"

#include <vector>

namespace centric::collision_detail {

/// Per shape (carried by `robot` on link `carrier_link`, dof + 1 for the flange, at X_LB in it),
/// per joint: how far a point of its core moves per unit of that joint, for any configuration.
/// For the last joint that moves it, its core points' distance from that joint's axis (it turns
/// about that axis rigidly: 0 for a segment on it); for an earlier joint, the chain's longest
/// way from that joint's axis point to the last one's plus the points' distance from the last
/// one's axis point (as CollisionWorld::motion_radii); 1 for a prismatic joint; 0 for joints
/// that do not move it.
std::vector<std::vector<double>> shape_joint_radii(const Robot& robot, int carrier_link, const Pose& X_LB,
                                                   const std::vector<ShapeEntry>& shapes);

/// Whether links c-2 and c of `robot`, with shapes a and b, never meet within the joint limits:
/// true only when b's shapes are segments on link c's own joint axis, so that their relative
/// pose (as far as the shapes tell) turns with joint c-2 alone, and a sweep of that joint over its
/// range, in steps their gap cannot close, keeps them over 0.01 mm apart.
bool never_meet(const Robot& robot, int c, const std::vector<ShapeEntry>& a, const std::vector<ShapeEntry>& b);

}  // namespace centric::collision_detail
