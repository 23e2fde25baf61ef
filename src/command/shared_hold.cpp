#include "centric/command/shared_hold.hpp"

#include "centric/command/cell.hpp"

#include <algorithm>

namespace centric {

SharedHold shared_hold(const Cell& cell, const PhysicalObject& piece) {
  SharedHold hold;
  hold.piece = &piece;
  for (Gripper* g : cell.grippers())
    if (g->held() == &piece) hold.holders.push_back(g);
  // The pose parent first: plans and hand-overs start from it.
  std::stable_partition(hold.holders.begin(), hold.holders.end(), [](const Gripper* g) { return !g->constrained(); });
  return hold;
}

Robot* robot_of(const Cell& cell, const Gripper& gripper) {
  const World& world = cell.world();
  for (const PhysicalObject* o = world.parent_object(gripper.object()); o; o = world.parent_object(*o))
    if (Robot* r = cell.robot(*o)) return r;
  return nullptr;
}

const PhysicalObject* shared_piece_of(const Cell& cell, const Robot& robot) {
  for (const Gripper* g : cell.grippers())
    if (g->held() && robot_of(cell, *g) == &robot && shared_hold(cell, *g->held()).shared()) return g->held();
  return nullptr;
}

Pose holder_grasp(const FrameGraph& frames, const Gripper& holder) {
  return holder.constrained() ? holder.grasp() : frames.lookup(holder.tcp(), holder.held()->base());
}

void settle_after_release(const Cell& cell, const PhysicalObject& piece) {
  const SharedHold hold = shared_hold(cell, piece);
  if (hold.holders.empty() || !hold.holders.front()->constrained()) return;
  // Still carried by a manipulator that is no gripper of the cell (a flange): nothing to do.
  if (const PhysicalObject* p = cell.world().parent_object(piece))
    if (p->kind() == ObjectKind::Tool || p->kind() == ObjectKind::Robot) return;
  // Keeping the world pose (not the recorded grasp) so that the piece does not jump by the
  // chain's residual (< 1e-9 m after synchronized motions).
  cell.world().attach(piece, hold.holders.front()->tcp());
}

}  // namespace centric
