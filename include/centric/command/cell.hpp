// Cell: a work cell for object-centric programs: the world, the robot control that executes
// basic motions, the robots and grippers in it, and the processing strategy of every object and
// frame. Strategies follow the context: a robot gets RobotMotionStrategy, a gripper
// GripperStrategy, a frame and a held workpiece DelegationStrategy, a workpiece that rests
// RestingStrategy, a workpiece held by several grippers and the robots carrying it
// LoadSharingStrategy (see shared_hold.hpp); grips and releases swap them; set_strategy()
// overrides any of them at run time (thread-safe).
#pragma once

#include "centric/command/commandable_object.hpp"
#include "centric/command/blend_tally.hpp"
#include "centric/command/planning_tally.hpp"
#include "centric/command/processing_strategy.hpp"
#include "centric/command/transformation.hpp"
#include "centric/control/robot_control.hpp"
#include "centric/motion/cartesian_limits.hpp"

#include <map>
#include <memory>
#include <mutex>
#include <string_view>
#include <utility>
#include <vector>

namespace centric {

class MotionGuard;

class Cell {
 public:
  Cell(World& world, RobotControl& control);
  Cell(const Cell&) = delete;
  Cell& operator=(const Cell&) = delete;

  World& world() const { return *world_; }
  RobotControl& control() const { return *control_; }

  /// Registers a robot or gripper already in the world (the control must know it too).
  void add(Robot& robot);
  void add(Gripper& gripper);
  /// The robot / gripper whose object this is, or null.
  Robot* robot(const PhysicalObject& object) const;
  Gripper* gripper(const PhysicalObject& object) const;
  const std::vector<Gripper*>& grippers() const { return grippers_; }
  /// The gripper holding `object` (of several sharing it, its pose parent first), or null.
  Gripper* holder(const PhysicalObject& object) const;

  /// Handles; UnknownObject / UnknownFrame (with the closest names) if there is no such thing.
  CommandableObject object(std::string_view name);
  CommandableObject frame(std::string_view name);
  CommandableObject object(const PhysicalObject& object);

  /// The strategy of a handle now: the one set for it, else the default for its context.
  std::shared_ptr<ProcessingStrategy> strategy(const CommandableObject& handle) const;
  void set_strategy(const CommandableObject& handle, std::shared_ptr<ProcessingStrategy> strategy);
  /// Back to the default for its context.
  void clear_strategy(const CommandableObject& handle);
  /// The strategy of workpieces that rest (RestingStrategy unless replaced, e.g. by a pick strategy).
  void set_resting_strategy(std::shared_ptr<ProcessingStrategy> strategy);

  /// The transformation of the edge from `child` to its parent (GeometricTransformation unless set).
  std::shared_ptr<Transformation> transformation(const CommandableObject& child) const;
  void set_transformation(const CommandableObject& child, std::shared_ptr<Transformation> transformation);

  /// What the cell's commands spent processing so far: how many were executed and their
  /// Command::planning_wall_s() summed [s] (selection, IK and trajectory planning).
  PlanningTotals planning() const { return planning_->totals(); }
  /// The tally the commands add to (see planning_tally.hpp).
  std::shared_ptr<PlanningTally> planning_tally() const { return planning_; }
  /// The corners its robots passed without a stop and those where they stopped (blend_tally.hpp).
  BlendTotals blends() const { return blends_->totals(); }
  BlendTally& blend_tally() const { return *blends_; }

  /// The collision check every robot trajectory passes before it is executed (see
  /// motion_guard.hpp); a new cell's checks nothing (policy off). Set before commands run;
  /// InvalidArgument if null.
  void set_motion_guard(std::shared_ptr<MotionGuard> guard);
  MotionGuard& motion_guard() const { return *guard_; }

  /// Cartesian limits of lines and arcs (per robot if set, else the cell's default).
  CartesianLimits cartesian_limits(const Robot& robot) const;
  void set_cartesian_limits(CartesianLimits limits) { cartesian_limits_ = limits; }

 private:
  using Key = std::pair<std::uint64_t, bool>;  // frame (index, generation), is_object
  static Key key(const CommandableObject& h);

  World* world_;
  RobotControl* control_;
  std::vector<Robot*> robots_;
  std::vector<Gripper*> grippers_;
  mutable std::mutex mutex_;
  std::map<Key, std::shared_ptr<ProcessingStrategy>> strategies_;
  std::map<Key, std::shared_ptr<Transformation>> transformations_;
  std::shared_ptr<ProcessingStrategy> robot_strategy_, gripper_strategy_, delegation_, resting_, load_sharing_;
  std::shared_ptr<Transformation> geometric_;
  CartesianLimits cartesian_limits_;
  std::shared_ptr<PlanningTally> planning_ = std::make_shared<PlanningTally>();
  std::shared_ptr<BlendTally> blends_ = std::make_shared<BlendTally>();
  std::shared_ptr<MotionGuard> guard_;
};

}  // namespace centric
