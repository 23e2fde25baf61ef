// Motion commands: Lin (a straight line), Ptp (joint-interpolated, the path is the robot's
// choice) and Circ (an arc through an auxiliary frame). Each moves a *point*: a frame of the
// target object, which after delegation is a frame of a parent plus the rigid offset to the
// original point, so a gripper or a robot that executes the command moves the box's bottom on
// the line, not its own flange. The goal is a target frame times an offset, looked up when the
// robot plans (so a target that moved in the meantime is honoured).
//
//   box1.frame("bottom").move(lin(box2.frame("top")));
//   box1.frame("bottom").move(ptp(box2.frame("top"), Pose::from_xyz_rpy(0, 0, 0.1, 0, 0, 0)).with_speed(0.5));
#pragma once

#include "centric/command/object_command.hpp"
#include "centric/robot/kinematics.hpp"

#include <memory>
#include <optional>
#include <string>

namespace centric {

class HandOver;

enum class MotionKind { lin, ptp, circ };
const char* to_string(MotionKind kind);

/// Where to go and how: built by lin(), ptp(), circ(), given to CommandableObject::move().
struct MotionGoal {
  MotionKind kind = MotionKind::lin;
  CommandableObject target;  // the frame the moved point goes to ...
  Pose offset;               // ... times this offset: X_W,goal = X_W,target * offset
  std::optional<CommandableObject> via;  // circ: the arc passes through this frame's origin
  double speed = 1.0;  // fraction (0, 1] of the robot's Cartesian (lin, circ) or joint (ptp) limits
  /// A robot the issuer wants to do it (a scene's `with:`); manipulator selection keeps only
  /// that robot's manipulators. Empty: any.
  std::string robot_hint;
  /// A PTP's arm configuration chosen ahead (as a robot program's status and turn bits do):
  /// of the joint solutions at the goal, the one nearest these joints rather than the robot's
  /// current ones (of those where nothing collides, with a motion guard). Empty: the current.
  std::optional<JointVector> arm_near;
  /// A line the framework chose, not the issuer (a pick's way onto its grip, lift, place and
  /// retreat): where it is blocked it becomes a planned detour under the `plan` policy even when
  /// the cell keeps the issuer's lines straight (MotionGuardOptions::line_detours off).
  bool may_detour = false;
  /// Approximate positioning [m]: within this radius of the goal the moved point leaves the
  /// path for the next motion of the same robot, without stopping (a Sequence hands the robot
  /// over early, hand_over.hpp); outside it the path is the one programmed. 0: an exact stop.
  /// The transition keeps within the radius of the goal for a line or an arc next; a PTP next
  /// goes its own way from where it leaves. No next motion of the robot: an exact stop.
  double blend = 0.0;

  MotionGoal with_speed(double fraction) const;
  MotionGoal with_blend(double radius) const;
  MotionGoal with_offset(const Pose& X_target_goal) const;
  MotionGoal with_robot(std::string robot) const;
  MotionGoal with_arm_near(const JointVector& q) const;
  MotionGoal with_detour() const;
};

MotionGoal lin(const CommandableObject& target, const Pose& offset = Pose::identity());
MotionGoal ptp(const CommandableObject& target, const Pose& offset = Pose::identity());
MotionGoal circ(const CommandableObject& via, const CommandableObject& target, const Pose& offset = Pose::identity());

class MotionCommand : public ObjectCommand {
 public:
  /// A motion of `point` (a frame) to `goal`.
  static std::shared_ptr<MotionCommand> make(const CommandableObject& point, MotionGoal goal);

  const MotionGoal& goal() const { return goal_; }
  /// The frame being moved (the addressee's frame until delegated, then the frame of the parent
  /// that holds the child: gripper/tcp, robot/flange).
  FrameId moved_frame() const { return moved_; }
  /// The point that follows the path, in the moved frame (identity until delegated).
  const Pose& X_moved_point() const { return X_MP_; }
  /// The original point's name ("box1/bottom"): what the path is about.
  const std::string& point_name() const { return point_name_; }
  /// X_W,goal now.
  Pose goal_pose() const;
  /// World pose of the point when the command started (for undo); identity before. A motion
  /// that took its robot over from the one before starts, for its undo, at that one's goal.
  const Pose& start_pose() const { return start_pose_; }

  /// A Sequence's link to the next motion (this command offers its robot, given a blend) and
  /// to the one before (this command may take that one's robot over); carried along delegation.
  void hand_over_to(std::shared_ptr<HandOver> next) { hands_over_to_ = std::move(next); }
  void take_over_from(std::shared_ptr<HandOver> before) { takes_over_from_ = std::move(before); }
  const std::shared_ptr<HandOver>& hands_over_to() const { return hands_over_to_; }
  const std::shared_ptr<HandOver>& takes_over_from() const { return takes_over_from_; }
  /// The robot strategy, having taken over: the point starts (for undo) at `X_W_start`.
  void set_start_pose(const Pose& X_W_start) { start_pose_ = X_W_start; }

  std::string text() const override;
  std::shared_ptr<Command> clone() const override;
  /// The same kind of motion back to where the point was at the start.
  std::shared_ptr<Command> make_undo(std::string* why) const override;
  /// Addressed to `parent`, moving `parent_frame` so that the same point follows the same path.
  std::shared_ptr<ObjectCommand> transformed_for(const CommandableObject& parent, FrameId parent_frame,
                                                 const Pose& X_PC) const override;


 protected:
  MotionCommand(CommandableObject target, FrameId moved, MotionGoal goal, Pose X_MP, std::string point_name);
  void start() override;
  void cancel_running() override {}  // the canceller set by the executing robot stops it

 private:
  MotionGoal goal_;
  FrameId moved_;
  Pose X_MP_;
  std::string point_name_;
  Pose start_pose_;
  std::shared_ptr<HandOver> hands_over_to_, takes_over_from_;
};

}  // namespace centric
