// SharedHold: a workpiece held by several grippers at once (load sharing). The frame model
// keeps it a tree: the piece hangs from one gripper's TCP (its pose parent, as after a single
// grip), and every other holder is a constraint, the grasp X_tcp,piece it recorded at its grip
// (Gripper::grasp()). The chain stays closed only if the holders' robots move together, so while
// a piece is shared the cell gives it LoadSharingStrategy and refuses its robots' own motions.
#pragma once

#include "centric/math/pose.hpp"

#include <vector>

namespace centric {

class Cell;
class FrameGraph;
class Gripper;
class PhysicalObject;
class Robot;

struct SharedHold {
  const PhysicalObject* piece = nullptr;
  std::vector<Gripper*> holders;  // the pose parent first (if any holds it so), then the constraints
  bool shared() const { return holders.size() >= 2; }
};

/// Every gripper of the cell that holds `piece`.
SharedHold shared_hold(const Cell& cell, const PhysicalObject& piece);

/// The robot carrying `gripper` (the nearest robot object above it), or null.
Robot* robot_of(const Cell& cell, const Gripper& gripper);

/// The shared piece one of the robot's grippers holds, or null.
const PhysicalObject* shared_piece_of(const Cell& cell, const Robot& robot);

/// X_tcp,piece of a holder: the frame edge for the pose parent, the recorded grasp for a
/// constraint.
Pose holder_grasp(const FrameGraph& frames, const Gripper& holder);

/// After a release of `piece`: if grippers still hold it but none is its pose parent (the pose
/// parent let go), it is handed over: it hangs from the first holder's TCP, keeping its pose.
void settle_after_release(const Cell& cell, const PhysicalObject& piece);

}  // namespace centric
