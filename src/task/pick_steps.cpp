#include "pick_steps.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/hand_over.hpp"

#include <algorithm>
#include <vector>

namespace centric {

namespace {

// Whether f is (or hangs below) the piece or the manipulator: such a target moves once the
// piece is picked, so the goal is taken where it is now.
bool moves_with_the_pick(const FrameGraph& frames, FrameId f, const PhysicalObject& piece, const Manipulator& m) {
  for (FrameId g = f; g.valid(); g = frames.parent(g))
    if (g == piece.base() || g == m.robot->base() || g == m.gripper->object().base()) return true;
  return false;
}

// The handle of the point the issuer moved: the piece itself or one of its frames.
CommandableObject moved_point(Cell& cell, const MotionCommand& motion, const PhysicalObject& piece) {
  const CommandableObject point = cell.frame(motion.point_name());
  return point.frame_id() == piece.base() ? cell.object(piece) : point;
}

// The approach of a pick started early: it takes the robot over from the motion before, and the
// corner it starts from is its own start (for its undo), not the issuer's.
void take_over(MotionCommand& approach, const std::shared_ptr<HandOver>& before) {
  approach.take_over_from(before);
  before->set_next_start([weak = std::weak_ptr<Command>(approach.shared_from_this())](const Pose& X_W_point) {
    if (auto a = std::static_pointer_cast<MotionCommand>(weak.lock())) a->set_start_pose(X_W_point);
  });
}

// The retreat, back along the grip frame's -z: where the issuer hands over to its next motion,
// the retreat does, within the issuer's radius and half the approach.
CommandPtr retreat_from(const CommandableObject& tcp, const CommandableObject& grip_frame, const Pose& back_off,
                        const MotionCommand& motion, double approach) {
  MotionGoal goal = lin(grip_frame, back_off).with_detour();
  const std::shared_ptr<HandOver>& next = motion.hands_over_to();
  if (next) goal = goal.with_blend(std::min(motion.goal().blend, 0.5 * approach));
  auto retreat = MotionCommand::make(tcp, goal);
  if (next) retreat->hand_over_to(next);
  return retreat;
}

}  // namespace

std::shared_ptr<Sequence> make_pick_steps(Cell& cell, const MotionCommand& motion, const PhysicalObject& piece,
                                          const Candidate& chosen, double blend, bool continues) {
  const Manipulator& m = chosen.manipulator;
  const std::string& site = chosen.site;
  const FrameGraph& frames = cell.world().frames();
  const CommandableObject tcp(cell, m.gripper->tcp(), false);
  const CommandableObject gripper = cell.object(m.gripper->object());
  const CommandableObject grip_frame = cell.object(piece).frame(site);
  const CommandableObject world(cell, frames.world(), false);
  const CommandableObject point = moved_point(cell, motion, piece);
  // The lengths the selection judged the pick with (options' or shorter ones).
  const Pose back_off = Pose::from_translation(0, 0, -chosen.approach);
  const Pose up = Pose::from_translation(0, 0, chosen.lift);
  std::string site_name = site;  // as the piece's grip sites name it: "grip_top"
  if (site_name.starts_with(piece.name() + "/")) site_name.erase(0, piece.name().size() + 1);

  const MotionGoal& goal = motion.goal();
  const bool frozen = moves_with_the_pick(frames, goal.target.frame_id(), piece, m);
  // Move: to the place pose raised along world z, relative to the target (X_W,target * offset' =
  // up * X_W,target * offset), at the issuer's speed. The transfer of a picked piece has no path
  // the task asked for (its line starts only once it is held), so it is the robot's joint move,
  // as a programmer would teach it; an arc keeps its via point. The place is the asked-for kind
  // of approach, a line.
  MotionGoal above_place = goal;
  if (above_place.kind == MotionKind::lin) above_place.kind = MotionKind::ptp;
  MotionGoal place = lin(goal.target, goal.offset).with_speed(goal.speed).with_detour();
  FrameId onto{};
  if (frozen) {
    above_place.target = world;
    above_place.offset = up * motion.goal_pose();
    place = lin(world, motion.goal_pose()).with_speed(goal.speed).with_detour();
  } else {
    const Pose X_WT = goal.target.pose();
    above_place.offset = X_WT.inverse() * up * X_WT * goal.offset;
    if (const PhysicalObject* o = cell.world().owner(goal.target.frame_id())) onto = o->base();
  }

  // The corners the robot passes without a stop: above the grip, the top of the lift, above the place.
  const double at_approach = std::min(blend, 0.5 * chosen.approach), at_lift = std::min(blend, 0.5 * chosen.lift);
  above_place = above_place.with_blend(at_lift);

  std::vector<CommandPtr> steps;
  // A numeric IK solved from the current joints may land on an arm configuration the selection
  // never checked (restarts find any): the approach goes to the one it checked. A closed-form
  // arm's goal is the free solution nearest the current joints, one of those checked.
  MotionGoal to_approach = ptp(grip_frame, back_off);
  if (chosen.q_approach.size() > 0 && !m.robot->ik().closed_form())
    to_approach = to_approach.with_arm_near(chosen.q_approach);
  auto approach = MotionCommand::make(tcp, to_approach.with_blend(at_approach));
  if (continues) take_over(*approach, motion.takes_over_from());
  steps.push_back(approach);
  // The pick's own lines are the framework's choice: blocked, they may detour.
  steps.push_back(MotionCommand::make(tcp, lin(grip_frame).with_detour()));   // onto the grip frame
  steps.push_back(GripCommand::make(gripper, piece.name(), site_name));       // grip
  steps.push_back(MotionCommand::make(tcp, lin(world, up * grip_frame.pose()).with_detour().with_blend(at_lift)));  // lift
  steps.push_back(MotionCommand::make(point, above_place));                   // move (held: delegated)
  steps.push_back(MotionCommand::make(point, place));                         // place
  steps.push_back(ReleaseCommand::make(gripper, onto));                       // release
  steps.push_back(retreat_from(tcp, grip_frame, back_off, motion, chosen.approach));
  return Sequence::make(std::move(steps));
}

std::shared_ptr<Sequence> make_team_pick_steps(Cell& cell, const MotionCommand& motion, const PhysicalObject& piece,
                                               const Team& team, const PickOptions& options) {
  const FrameGraph& frames = cell.world().frames();
  const CommandableObject world(cell, frames.world(), false);
  const CommandableObject piece_handle = cell.object(piece);
  const CommandableObject point = moved_point(cell, motion, piece);
  const Pose back_off = Pose::from_translation(0, 0, -options.approach);
  const Pose up = Pose::from_translation(0, 0, options.lift);

  // For every member: its TCP, gripper and grip frame.
  std::vector<CommandPtr> approach, onto, grips, retreat;
  for (const Candidate& c : team.members) {
    const CommandableObject tcp(cell, c.manipulator.gripper->tcp(), false);
    const CommandableObject grip_frame = piece_handle.frame(c.site);
    // In the arm configuration the selection chose for the whole shared transfer.
    MotionGoal to_approach = ptp(grip_frame, back_off);
    if (c.q_approach.size() > 0) to_approach = to_approach.with_arm_near(c.q_approach);
    approach.push_back(MotionCommand::make(tcp, to_approach));
    onto.push_back(MotionCommand::make(tcp, lin(grip_frame)));
    grips.push_back(GripCommand::make(cell.object(c.manipulator.gripper->object()), piece.name(), c.site));
    retreat.push_back(MotionCommand::make(tcp, lin(grip_frame, back_off)));
  }
  // Held by all, the piece moves as one motion of every robot (its strategy shares the load):
  // lines only, so the transfer is a line too. The goal is taken where it is now.
  const Pose X_W_goal = motion.goal_pose();
  const Pose X_W_piece = frames.world_pose(piece.base());
  FrameId onto_frame{};
  if (const PhysicalObject* o = cell.world().owner(motion.goal().target.frame_id())) onto_frame = o->base();
  const double speed = motion.goal().speed;

  std::vector<CommandPtr> steps;
  steps.push_back(Parallel::make(std::move(approach)));
  steps.push_back(Parallel::make(std::move(onto)));
  for (auto& g : grips) steps.push_back(std::move(g));  // the first holds the pose, the rest are constraints
  steps.push_back(MotionCommand::make(piece_handle, lin(world, up * X_W_piece)));       // lift
  steps.push_back(MotionCommand::make(point, lin(world, up * X_W_goal).with_speed(speed)));  // transfer
  steps.push_back(MotionCommand::make(point, lin(world, X_W_goal).with_speed(speed)));       // place
  steps.push_back(ReleaseCommand::make(piece_handle, onto_frame));  // by every holder
  steps.push_back(Parallel::make(std::move(retreat)));
  return Sequence::make(std::move(steps));
}

}  // namespace centric
