// Robot: a manipulator placed in a World. It is a PhysicalObject (kind Robot) whose link frames
// "<robot>/link1" .. "<robot>/linkN" hang from each other by joint relations, plus a flange
// frame "<robot>/flange"; setting joint positions moves them, and with them every frame
// attached below (a gripper, a held box).
//
//   <robot> (base, placed in its parent)
//   └── <robot>/link1   joint 1
//       └── ...
//           └── <robot>/linkN   joint N
//               └── <robot>/flange
#pragma once

#include "centric/robot/ik_solver.hpp"
#include "centric/world/world.hpp"

#include <string>
#include <vector>

namespace centric {

class Robot {
 public:
  /// Adds the robot to `world` under `parent` at X_PB, in its home configuration (each joint
  /// at zero where its range allows, else at the middle of its range). Throws InvalidObject (name taken),
  /// ModelError (model invalid, a joint without a velocity, acceleration or jerk limit, or
  /// closed-form IK parameters that disagree with the chain).
  Robot(World& world, std::string name, RobotModel model, FrameId parent, const Pose& X_PB);
  Robot(World& world, std::string name, RobotModel model, const Pose& X_WB)
      : Robot(world, std::move(name), std::move(model), world.frames().world(), X_WB) {}
  // Its IK solver refers to its kinematics: a robot stays where it was made.
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  const std::string& name() const { return object_->name(); }
  const Kinematics& kinematics() const { return kinematics_; }
  /// The robot's inverse kinematics, built once (closed form where the arm has one).
  const IkSolver& ik() const { return ik_; }
  const RobotModel& model() const { return kinematics_.model(); }
  int dof() const { return kinematics_.dof(); }
  const PhysicalObject& object() const { return *object_; }

  FrameId base() const { return object_->base(); }
  FrameId flange() const { return flange_; }
  /// Frame of link i, 1 <= i <= dof (0 gives the base).
  FrameId link(int i) const;

  /// The joint values the frame graph holds now.
  JointVector joint_positions() const;
  /// Moves the link frames (one atomic frame-graph edit). Throws InvalidArgument naming the
  /// joint, its value and range when a value is outside the limits (nothing is clamped) or when
  /// the size is wrong.
  void set_joint_positions(const JointVector& q);
  /// Home configuration used at construction.
  JointVector home() const;

  /// X_WF now, from the frame graph.
  Pose flange_pose() const;

 private:
  World* world_;
  Kinematics kinematics_;
  IkSolver ik_;
  const PhysicalObject* object_;
  std::vector<FrameId> links_;  // link1 .. linkN
  FrameId flange_;
};

}  // namespace centric
