// Gripper: a tool mounted on a flange. A PhysicalObject (kind Tool) with a TCP frame
// "<gripper>/tcp" whose z axis is the approach direction, out of the tool. Gripping makes the
// workpiece a child of the TCP (it keeps its world pose and moves with the robot from then on);
// releasing hangs it from the world or the frame it is put on.
//
// Load sharing (a closed chain): a piece that another manipulator holds already stays that
// one's child (its pose parent); a second gripper holds it as a constraint, the grasp X_tcp,piece
// it recorded at its grip, and reports it as held. The command layer (Cell, SharedHold) moves
// such a piece only with all holders together and hands it over when its pose parent lets go.
#pragma once

#include "centric/world/world.hpp"

#include <atomic>
#include <optional>
#include <string>

namespace centric {

enum class GripperKind { Vacuum, ParallelJaw };
const char* to_string(GripperKind kind);

struct GripperSpec {
  std::string name;
  GripperKind kind = GripperKind::Vacuum;
  Pose X_BT;                     // TCP in the gripper's base (its mounting face)
  MassProperties mass;           // of the gripper itself
  double stroke = 0.0;           // parallel jaw: largest opening [m]
  double grip_force = 0.0;       // parallel jaw: clamping force [N]; vacuum: holding force [N]
  double max_payload = 0.0;      // [kg] the tool can hold (vacuum cups, jaw friction)
  std::vector<Geometry> geometry;
  /// How far [m, rad] the TCP may be from a grip frame when gripping.
  double position_tolerance = 1e-3;
  double orientation_tolerance = 1e-2;
  /// Time [s] from the command to holding (or to letting go), as a control times the device;
  /// negative: the kind's default, see actuation_time(). Chosen defaults, typical of catalogue
  /// devices: 0.2 s for vacuum (ejector build-up), 0.5 s for parallel jaws (stroke and clamping).
  double actuation_time = -1.0;
};

/// The spec's actuation time, or the kind's default (0.2 s vacuum, 0.5 s parallel jaw) if it is
/// negative.
inline double actuation_time(const GripperSpec& spec) {
  if (spec.actuation_time >= 0.0) return spec.actuation_time;
  return spec.kind == GripperKind::Vacuum ? 0.2 : 0.5;
}

class Gripper {
 public:
  /// Mounts the gripper with its base at X_MB in `mount` (usually a robot's flange).
  Gripper(World& world, GripperSpec spec, FrameId mount, const Pose& X_MB = Pose::identity());

  const std::string& name() const { return object_->name(); }
  GripperKind kind() const { return spec_.kind; }
  const GripperSpec& spec() const { return spec_; }
  const PhysicalObject& object() const { return *object_; }
  FrameId tcp() const { return tcp_; }

  /// Whether this tool can take the object at the grip site and carry it: the site accepts the
  /// tool's kind, jaws open wide enough (takes()), and the tool's part of the object's mass is
  /// not more than max_payload: all of it, or 1/`share` when `share` grippers carry it together.
  bool fits(const PhysicalObject& object, const GripSite& site, std::string* why = nullptr, int share = 1) const;
  /// Whether the site accepts the tool's kind and the jaws open wide enough, whatever it weighs.
  bool takes(const PhysicalObject& object, const GripSite& site, std::string* why = nullptr) const;

  /// Takes `object` at its grip site `site` (a frame name). The TCP must coincide with the grip
  /// frame within the spec's tolerances, the gripper must be empty and the tool must take the
  /// site (takes(): the weight is checked when the object is carried, since a piece gripped to be
  /// shared weighs on each gripper only in part: GripperStrategy, LoadSharingStrategy);
  /// otherwise InvalidArgument names the object, the site and the distance found (InvalidState:
  /// the gripper holds something already). If the object
  /// hangs from another manipulator (a tool or a robot), the frame graph is left as it is and
  /// this gripper holds it as a constraint (see constrained()).
  void grip(const PhysicalObject& object, const std::string& site);
  /// Lets go of the held object, which stays where it is and hangs from `frame` (world if
  /// invalid). A constraint just ends (the object stays with its pose parent; `frame` is not
  /// used). Throws InvalidState if nothing is held.
  void release(FrameId frame = {});

  /// From any thread (another robot's planning asks what this one holds while its grip runs).
  bool holding() const { return held() != nullptr; }
  const PhysicalObject* held() const { return held_.load(std::memory_order_acquire); }
  /// Grip site of the held object, empty if none.
  const std::string& held_site() const { return held_site_; }
  /// Whether the held object hangs from something other than this TCP: the gripper holds it as
  /// a constraint of a closed chain. Read from the frame graph, so a hand-over that hangs the
  /// object from this TCP makes this gripper its pose parent.
  bool constrained() const;
  /// X_tcp,object at the grip (identity if nothing is held): the pose a constraint keeps.
  const Pose& grasp() const { return grasp_; }

 private:
  World* world_;
  GripperSpec spec_;
  const PhysicalObject* object_;
  FrameId tcp_;
  std::atomic<const PhysicalObject*> held_{nullptr};
  std::string held_site_;
  Pose grasp_;
};

}  // namespace centric
