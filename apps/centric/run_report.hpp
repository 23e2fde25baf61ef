// RunReport: the outcome of running a scene's task, step by step: what summary.json holds.
#pragma once

#include "centric/collision_monitor.hpp"
#include "centric/command/command.hpp"
#include "centric/control/physics_control.hpp"
#include "centric/math/pose.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_description.hpp"

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace centric::app {

struct StepReport {
  std::string text;
  scene::SourceLocation where;
  int depth = 0;
  bool is_block = false;
  CommandStatus status = CommandStatus::created;
  std::string reason;                // why it failed or was cancelled
  std::vector<std::string> robots;   // robots that executed it (or its children)
  std::string chain;                 // "box1/bottom -> box1 -> gripper -> ur10e"
  /// How its manipulators were chosen: "box1: selected ur10e+gripper at grip_top: ...
  /// rejected: ur5e+cup: payload 4.2 kg < 6 kg" (for a piece that was picked).
  std::vector<std::string> selection;
  double start_s = std::numeric_limits<double>::quiet_NaN();  // control time
  double end_s = std::numeric_limits<double>::quiet_NaN();
};

struct RunReport {
  std::string scene;
  std::string file;
  bool succeeded = false;
  bool interrupted = false;  // by a signal; then not succeeded, and `error` says which
  std::string error;
  std::vector<StepReport> steps;
  std::vector<std::string> robots_used;
  double sim_duration_s = 0;
  double wall_s = 0;
  double planning_wall_s = 0;  // of it, processing commands: selection, IK, trajectory planning
  BlendTotals blends;          // corners passed without a stop, exact stops where a blend was asked
  std::map<std::string, Pose> final_poses;  // every object but the robots
  std::size_t limit_violations = 0;
  std::string first_violation;  // described, if any
  std::optional<CollisionReport> collision_check;  // with --collisions
  // What the cell's motion guard did (the scene's `collisions:` policy; none when off).
  std::string collision_policy = "off";
  std::optional<GuardTotals> guard;
  std::vector<scene::TimelineRecord> timeline;  // what the scene's timeline did
  std::vector<scene::TimelineRecord> timeline_not_reached;  // its events after the task's end
  std::optional<PhysicsReport> physics;         // with --physics
};

}  // namespace centric::app
