// SceneCell: a work cell built from a SceneDescription: the World with its robots, grippers,
// workpieces, fixtures, obstacles and scene frames, the SimControl that runs the robots and the
// Cell that gives every object its processing strategy. The task becomes commands (make_task):
// the same object-level commands a C++ program would build, so a scene file and a program are
// two spellings of one task.
//
// A workpiece that rests and is told to move finds its manipulator in the scene's service
// directory (every robot with each gripper on its flange) and is picked (PickStrategy).
//
// Building checks what the parser cannot: that every frame named (parents, mounts, task
// frames) exists, that placements do not form a cycle, that model names and URDF files load,
// that initial joint values are within limits and that a held workpiece fits its gripper. All
// problems found are reported together as one SceneError, each at its place in the file.
//
//   auto description = scene::load_scene("scenes/stacking.yaml");
//   scene::SceneCell cell(description);
//   scene::Task task = cell.make_task();
//   task.root->execute().get();
#pragma once

#include "centric/command/cell.hpp"
#include "centric/command/command.hpp"
#include "centric/control/sim_control.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/scene/scene_description.hpp"
#include "centric/task/service_directory.hpp"
#include "centric/world/world.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace centric::scene {

/// One step of the task as a command, in file order (sequences and parallel blocks included).
struct TaskEntry {
  CommandPtr command;
  std::string text;       // the step as written: "move box1/bottom onto box2/top (lin)"
  SourceLocation where;
  int depth = 0;          // nesting: 0 for the task's own steps
  int parent = -1;        // index of the enclosing sequence / parallel entry, -1 at the top
  bool is_block = false;  // a sequence or parallel
  std::string with;       // a move's robot hint, if any
};

struct Task {
  CommandPtr root;               // a Sequence of the task's steps (an empty one if there are none)
  std::vector<TaskEntry> steps;  // every step, depth first
};

/// What the scene's timeline did while the task ran.
struct TimelineRecord {
  double t = 0.0;     // [s] of control time after the cell was built
  std::string what;   // "crate added", "crate moved", "crate removed"
  std::string error;  // why the world refused it (then nothing changed); empty if done
  int stopped = 0;    // running motions the motion guard stopped because of it
  // The event as the scene has it: its obstacle, its key, its time and where it is written.
  std::string name;
  std::string kind;   // "add_obstacle", "move_obstacle", "remove_obstacle"
  double at = 0.0;    // [s] after the task started
  std::string where;  // file:line:col
};

class Problems;
namespace detail {
class Timeline;
}

/// What a scene object is, for outputs (replay colours, the summary's final poses).
enum class SceneObjectRole { robot, gripper, workpiece, fixture, obstacle, frame };
const char* to_string(SceneObjectRole role);

class SceneCell;
/// Makes the RobotControl the cell's commands use around the cell's SimControl, once its robots
/// and grippers are registered (a physics backend: PhysicsControl).
using ControlFactory = std::function<std::unique_ptr<RobotControl>(SceneCell&)>;

class SceneCell {
 public:
  /// Builds the cell; SceneError lists every problem with its file position. Without a factory
  /// the commands run on the SimControl itself.
  explicit SceneCell(SceneDescription description, Pacing pacing = Pacing::as_fast_as_possible,
                     ControlFactory control_factory = {});
  ~SceneCell();
  SceneCell(const SceneCell&) = delete;
  SceneCell& operator=(const SceneCell&) = delete;

  const SceneDescription& description() const { return description_; }
  World& world() { return world_; }
  const World& world() const { return world_; }
  /// The controller: cycles, time, observers. The commands run on robot_control().
  SimControl& control() { return *control_; }
  /// What the factory made (a physics backend around control()), else control().
  RobotControl& robot_control() { return backend_ ? *backend_ : static_cast<RobotControl&>(*control_); }
  Cell& cell() { return *cell_; }
  /// Every robot with each gripper mounted on it; resting workpieces find their manipulators
  /// here (the cell's resting strategy is a PickStrategy on it).
  ServiceDirectory& directory() { return *directory_; }

  const std::vector<std::unique_ptr<Robot>>& robots() const { return robots_; }
  /// The robot's joints as a driver names them (the scene's `joint_names`, one per joint); empty
  /// if the scene names none (InvalidArgument for a robot not of this cell).
  const std::vector<std::string>& joint_names(const Robot& robot) const;
  const std::vector<std::unique_ptr<Gripper>>& grippers() const { return grippers_; }
  /// Every object of the scene with its role, in the order they were built.
  /// `object` is valid while the object is in the world: an obstacle the timeline removes is
  /// gone (find it by `name`).
  struct Entry {
    const PhysicalObject* object;
    SceneObjectRole role;
    std::string name;
  };
  const std::vector<Entry>& objects() const { return objects_; }

  /// What the scene relies on that its files do not give: each default filled in (a URDF
  /// robot's acceleration and jerk limits, its payload), one line each, for `centric check`.
  const std::vector<std::string>& defaults_used() const { return defaults_; }

  /// What the timeline did so far (from any thread).
  std::vector<TimelineRecord> timeline_log() const;
  /// The timeline's events not reached so far (their time had not come), in time order: of a
  /// task that has ended, those it ended before (t 0, `what` as it would have been).
  std::vector<TimelineRecord> timeline_not_reached() const;
  /// Why the timeline failed, if it did: an obstacle that would have appeared inside a robot,
  /// a tool or a piece (the event was refused; a run fails with this, file:line:col first).
  std::optional<std::string> timeline_failure() const;
  /// The obstacles the timeline puts down while the task runs (they are not in objects()).
  std::vector<std::string> timeline_obstacles() const;

  /// The task as new (not yet executed) commands; built afresh on every call. SceneError for a
  /// step that names a frame, object or robot the cell does not have (all of them at once).
  Task make_task();

 private:
  struct Builder;  // the steps of build(), in the source
  void build();
  void report_start_overlaps(Problems& problems) const;
  SourceLocation where_written(const std::string& object) const;

  SceneDescription description_;
  World world_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<std::unique_ptr<Gripper>> grippers_;
  std::vector<Entry> objects_;
  std::vector<std::string> defaults_;
  std::unique_ptr<SimControl> control_;
  ControlFactory control_factory_;
  std::unique_ptr<RobotControl> backend_;  // after the controller it wraps: it goes first
  std::unique_ptr<Cell> cell_;
  std::shared_ptr<ServiceDirectory> directory_;
  std::unique_ptr<detail::Timeline> timeline_;  // after the control and the cell: it goes first
  Pacing pacing_;
};

}  // namespace centric::scene
