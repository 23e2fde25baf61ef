// SceneDescription: a work cell and its task as read from a scene file, before anything is
// built. Plain values; every element keeps where it was written (file, line, column) so that
// the checks that run later (unknown frames, cycles, unreachable targets) can point at it.
// parse_scene() fills it in, SceneCell builds a World, robots, grippers, objects, a SimControl
// and a Cell from it and turns the task into commands. docs/scene-format.md describes the file.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/planning/collision_policy.hpp"
#include "centric/robot/limit_defaults.hpp"

#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace centric::scene {

/// Where something was written; line and column count from 1 (0: not from a file).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:col" (or just the file when line is 0).
  std::string to_string() const;
};

/// A pose relative to a frame: `parent` is a frame name ("world", "box2", "box2/top",
/// "ur10e/flange", a scene frame); empty means the world.
struct Placement {
  std::string parent;
  Pose pose;  // X_parent,this
  SourceLocation where;
};

/// `urdf:` of a robot: a file name, or {file, base_link, tip_link, package_paths}.
struct UrdfDescription {
  std::string file;           // as written (relative paths are relative to the scene file)
  std::string file_resolved;  // absolute or relative to the working directory
  std::string base_link;      // empty: the URDF's root
  std::string tip_link;       // empty: the only leaf below the base
  std::map<std::string, std::string> package_paths;  // package -> folder (resolved like file)
};

struct RobotDescription {
  std::string name;
  std::string model;  // built-in model name, or empty when `urdf` is given
  std::optional<UrdfDescription> urdf;
  Placement base;
  std::optional<std::vector<double>> joints;  // initial positions [rad or m]; default: home
  LimitOverrides limits;                      // over the model's own (limit_defaults.hpp)
  std::optional<double> payload;              // rated payload [kg] over the model's own
  /// The joints' names on the wire (a driver's, one per joint); empty: "<robot>_<joint>".
  std::vector<std::string> joint_names;
  SourceLocation where, model_where, joints_where, limits_where, payload_where, joint_names_where;
};

/// `mesh: {file, scale}` of a workpiece, a fixture's or obstacle's shape, or a gripper.
struct MeshFileDescription {
  std::string file;                // as written (relative to the scene file)
  std::string resolved;            // absolute or relative to the working directory
  Eigen::Vector3d scale{1, 1, 1};  // per axis, applied about the file's origin
  SourceLocation where;            // of `file`
};

enum class GripperKindName { vacuum, parallel_jaw };

struct GripperDescription {
  std::string name;
  GripperKindName kind = GripperKindName::vacuum;
  std::string mount;  // robot name (its flange) or a frame name
  Pose mount_pose;    // X_mount,gripper base
  Pose tcp = Pose::from_translation(0, 0, 0.1);  // X_base,tcp
  double mass = 0.5;                                // [kg]
  Eigen::Vector3d size{0.08, 0.08, 0.1};            // tool body, a box from the mount face [m]
  MeshFileDescription mesh;                         // the body instead of the box; file empty: none
  double max_payload = 10.0;                        // [kg]
  double grip_force = 200.0;                        // [N]
  double stroke = 0.0;                              // parallel jaw opening [m]
  double actuation_time = -1.0;                     // [s]; negative: the kind's default
  /// How a robot program drives it (`io:`): the digital output that grips while set, and the
  /// input that reads set once gripped (none: the program waits the actuation time).
  struct Io {
    int output = 0;
    std::optional<int> input;
    SourceLocation where;
  };
  std::optional<Io> io;
  SourceLocation where, mount_where;
};

/// A shape of a fixture or obstacle, placed in its base frame.
struct ShapeDescription {
  enum class Type { box, cylinder, sphere, mesh } type = Type::box;
  Eigen::Vector3d size{1, 1, 1};  // box: full edge lengths
  double radius = 0.5, length = 1.0;
  MeshFileDescription mesh;  // type mesh: the file
  Pose pose;  // X_base,shape
  SourceLocation where;
};

/// An extra named frame of an object: "<object>/<name>", placed relative to the object's base
/// or to another of its frames (`parent`, a frame name of the same object, empty: the base).
struct ObjectFrameDescription {
  std::string name;
  std::string parent;
  Pose pose;
  SourceLocation where;
};

/// Starts in a gripper: the object's grip frame `site` is put on the gripper's TCP.
struct HeldBy {
  std::string gripper;
  std::string site;  // empty: the first grip site the gripper fits
  SourceLocation where;
};

/// A grip site declared in the scene (`grips:` of a workpiece): a frame "<workpiece>/<name>"
/// placed like an extra frame (on the surface, z into the piece), where `tools` may take it.
struct GripDescription {
  std::string name;
  std::string parent;  // a frame of the same workpiece; empty: its base
  Pose pose;           // X_parent,grip
  std::vector<GripperKindName> tools;
  double jaw_width = 0.0;  // [m] parallel jaws close over it along the frame's y
  SourceLocation where;
};

struct WorkpieceDescription {
  /// `size:` makes a box, `cylinder:` an upright cylinder, `mesh:` the solid a mesh file encloses
  /// (Workpiece::box, Workpiece::cylinder, Workpiece::mesh).
  enum class Shape { box, cylinder, mesh };
  std::string name;
  Shape shape = Shape::box;
  Eigen::Vector3d size{0.2, 0.2, 0.2};  // box edge lengths [m]
  double radius = 0.05, length = 0.1;   // cylinder radius and height along z [m]
  MeshFileDescription mesh;             // shape mesh: the file
  double mass = 1.0;                    // [kg]
  std::optional<Placement> pose;        // exactly one of pose and held_by
  std::optional<HeldBy> held_by;
  std::vector<ObjectFrameDescription> frames;
  std::vector<GripDescription> grips;  // tried before the derived ones
  bool derived_grips = true;           // false: only `grips` are grip sites
  SourceLocation where;
};

/// Fixtures (tables, pallets, conveyors) and obstacles: static objects with shapes. Obstacles
/// are what later collision checking keeps robots away from; fixtures are where things stand.
struct FixtureDescription {
  std::string name;
  bool obstacle = false;
  Placement pose;
  std::vector<ShapeDescription> shapes;
  std::vector<ObjectFrameDescription> frames;
  SourceLocation where;
};

/// A frame of the scene itself (a drop point, a via point): object "<name>" with no shape.
struct FrameDescription {
  std::string name;
  Placement pose;
  SourceLocation where;
};

// --- the task --------------------------------------------------------------------------------

enum class MotionKindName { lin, ptp, circ };

struct MoveStep {
  std::string frame;   // the moved frame: "box1/bottom", "box1" (its base), "gripper/tcp"
  std::string target;  // `onto:` / `to:` — the frame the moved frame is made to coincide with
  std::string via;     // circ only: the arc passes through this frame's origin
  MotionKindName motion = MotionKindName::lin;
  Pose offset;         // goal = target * offset
  double speed = 1.0;  // (0, 1]
  std::optional<double> blend;  // [m] approximate positioning at the goal; none: control's
  std::string with;    // optional robot hint (empty: none)
  SourceLocation frame_where, target_where, via_where, with_where;
};

struct GripStep {
  std::string object;   // the workpiece (its gripper is found), or
  std::string gripper;  // a gripper (then `object` is what it takes; may be empty)
  std::string site;     // grip frame; empty: found
  SourceLocation object_where, gripper_where;
};

struct ReleaseStep {
  std::string object;   // a held workpiece, or
  std::string gripper;  // a gripper
  std::string onto;     // frame it then hangs from; empty: the world
  SourceLocation object_where, gripper_where, onto_where;
};

struct WaitStep {
  double seconds = 0.0;
};

struct TaskStep;
struct SequenceStep {
  std::vector<TaskStep> steps;
};
struct ParallelStep {
  std::vector<TaskStep> steps;
};

struct TaskStep {
  std::variant<MoveStep, GripStep, ReleaseStep, WaitStep, SequenceStep, ParallelStep> step;
  SourceLocation where;
};

struct ControlDescription {
  double cycle = 1e-3;                   // [s]
  double following_error_limit = 0.01;   // [rad or m]
  double blend = 0.0;                    // [m] the blend radius of move steps that give none
};

/// `collisions:` how robot trajectories are checked before they run (see motion_guard.hpp).
struct CollisionsDescription {
  CollisionPolicy policy = CollisionPolicy::plan;
  bool line_detours = false;
  double detour_approach = 0.1;  // [m]
  double max_move = 0.005;       // [m]
  double planning_time = 10.0;   // [s] of wall time per search, at most
  long planning_checks = 60000;  // configuration checks per search, at most (repeatable)
  double clearance = 0.01;       // [m] planned paths keep this from obstacles and other robots
  SourceLocation where;
};

/// One entry of `timeline:`: what changes in the cell while the task runs, at a control time
/// counted from the task's start (an obstacle put down, moved or taken away by someone else).
struct TimelineEvent {
  enum class Kind { add_obstacle, move_obstacle, remove_obstacle };
  Kind kind = Kind::add_obstacle;
  double at = 0.0;              // [s] after the task started
  FixtureDescription obstacle;  // add_obstacle: as in `obstacles:`
  std::string name;             // move_obstacle, remove_obstacle: which one
  Placement pose;               // move_obstacle: where it goes
  SourceLocation where, name_where;
};

/// The event's key in a scene file: "add_obstacle", "move_obstacle", "remove_obstacle".
const char* to_string(TimelineEvent::Kind kind);

struct SceneDescription {
  std::string name;         // `scene:`; default: the file's stem
  std::string description;  // free text
  std::string file;         // as given to load_scene
  ControlDescription control;
  CollisionsDescription collisions;
  std::vector<RobotDescription> robots;
  std::vector<GripperDescription> grippers;
  std::vector<WorkpieceDescription> workpieces;
  std::vector<FixtureDescription> fixtures;  // fixtures and obstacles, in file order
  std::vector<FrameDescription> frames;
  std::vector<TaskStep> task;
  std::vector<TimelineEvent> timeline;  // in file order
  /// `task_file:` instead of `task:` — a file holding the task (so that one task runs unchanged
  /// against several cells). As written, and resolved relative to the scene file; load_scene
  /// reads it into `task`.
  std::string task_file, task_file_resolved;
  SourceLocation task_file_where;
  /// The file's top-level keys as written, with where their values are (a task file may hold
  /// only some of them).
  std::vector<std::pair<std::string, SourceLocation>> top_level_keys;
};

}  // namespace centric::scene
