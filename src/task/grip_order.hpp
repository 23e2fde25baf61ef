// The order in which selection tries a piece's grip sites. Sites keep their order, except that
// a cylinder's side grips (one grip at twelve angles around its axis) are tried those first
// whose TCP meets the arm head-on: its horizontal approach along the direction from the
// robot's base, at the pick and at the place. Selection takes the first site that works, so a
// can is taken from the robot's side wherever it stands and whatever its yaw.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/world/frame_graph.hpp"
#include "centric/world/physical_object.hpp"

#include <vector>

namespace centric::task_detail {

/// `X_W_place`: where the piece's base goes; `p_W_robot`: the robot's base [m].
std::vector<const GripSite*> grip_order(const PhysicalObject& piece, const FrameGraph& frames, const Pose& X_W_place,
                                        const Eigen::Vector3d& p_W_robot);

}  // namespace centric::task_detail
