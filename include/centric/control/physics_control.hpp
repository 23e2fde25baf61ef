// PhysicsControl: a RobotControl that checks with physics what the program claims. SimControl
// stays the controller (trajectories, timing, stops, holds, grippers in the world model); a
// MuJoCo model of the cell built from the world model is the plant, stepped at every control
// cycle: the robots' joints are driven by a computed-torque servo tracking the commanded state,
// workpieces are free bodies with their masses, fixtures and obstacles are static geometry, a
// gripper holds by a weld (vacuum, and parallel jaws modelled the same way, their friction as the
// weld's limit), gravity acts.
//
// The physics is the judge, so what it finds fails commands with the reason:
//   - a tracking error above the limit, or a drive torque above the axis's published effort
//     (saturation): the robot faults (SimControl::report_fault) and its execution fails;
//   - a vacuum whose weld must pull more than the gripper's grip_force (its holding force; 0:
//     unlimited), or parallel jaws more than the friction of grip_force on both faces (2 x 0.8 x
//     grip_force), let go while the piece touches nothing: it drops;
//   - a held piece that slips from its gripper by more than slip_tolerance;
//   - a contact deeper than 2 cm (a crash the kinematic model let through) stops the run, naming
//     both objects;
//   - after a release the piece settles for settle_time; if it then lies farther than the
//     tolerances from where the program placed it (released above its target, off an edge, a
//     stack that topples), the release fails, naming the piece and the distances.
// After every release the world model takes the piece's pose from physics (it is where MuJoCo
// says), so later commands pick it up where it really lies; after every execution so do the
// pieces nothing holds, and one found beyond the tolerances from where it was put (pushed by a
// carried piece, a stack that toppled) is reported as knocked.
//
// The physics steps every `timestep` (several steps per cycle, or a step every few cycles); the
// servo's reference is the commanded state at the start of each step.
//
// Left to the kinematic model: robots and grippers have no contacts in the physics model (the
// collision guard keeps them clear); obstacles the timeline adds after construction are not in
// it. Links without inertial data (the built-in models publish none) get their collision shapes
// filled at link_density. The physics runs on the control thread, in a cycle observer.
#pragma once

#include "centric/control/robot_control.hpp"
#include "centric/control/sim_control.hpp"

#include <memory>
#include <string>
#include <vector>

namespace centric {

struct PhysicsOptions {
  /// [s] MuJoCo step; the control cycle must be a whole multiple or fraction of it. chosen:
  /// 2 ms, MuJoCo's own default: stacked boxes settle as with 1 ms and it runs twice as fast.
  double timestep = 2e-3;
  /// Natural frequency [Hz] of the joint servo (critically damped, in acceleration terms).
  double servo_frequency = 20.0;
  /// [rad or m] tracking error at which a drive faults (a scene passes its following error limit).
  double tracking_error_limit = 0.01;
  /// [s] of settling after a release before the placed piece is judged.
  double settle_time = 0.3;
  /// How far a placed piece may lie from where the program put it [m, rad].
  double position_tolerance = 5e-3;
  double orientation_tolerance = 0.0349065850398866;  // 2 degrees
  /// [m] how far a held piece may move against its gripper while carried.
  double slip_tolerance = 5e-3;
  /// [kg/m^3] fills the collision shapes of links without inertial data. chosen: 1000, about
  /// what hollow cast-aluminium arm housings weigh per volume enclosed; a UR10e comes out near
  /// its published 33.5 kg.
  double link_density = 1000.0;
};

/// What physics found for one workpiece.
struct PhysicsObjectReport {
  std::string name;
  /// Where MuJoCo has it now against where the program last put it (its initial pose if it was
  /// never placed, its gripper's grasp while held) [m, rad].
  double position_error = 0.0;
  double orientation_error = 0.0;
  /// Largest movement against a gripper that held it [m].
  double max_slip = 0.0;
  int placements = 0;  // releases judged
};

struct PhysicsReport {
  double max_tracking_error = 0.0;  // [rad or m] over every axis and cycle
  std::string worst_axis;           // "ur10e axis 2"
  double max_torque_ratio = 0.0;    // largest |torque| / effort over axes with a published effort
  double simulated_time = 0.0;      // [s] of physics
  double wall_time = 0.0;           // [s] spent stepping it
  std::vector<PhysicsObjectReport> objects;
  std::vector<std::string> failures;  // what physics failed, in order
};

class PhysicsControl final : public RobotControl {
 public:
  /// Builds the MuJoCo model from the world as it is now: `robots` and `grippers` must be
  /// registered with `controller`, which must outlive this control. ControlError if MuJoCo
  /// refuses the model (the message quotes it) or the cycle is no multiple of the timestep.
  PhysicsControl(World& world, SimControl& controller, std::vector<const Robot*> robots, std::vector<Gripper*> grippers,
                 PhysicsOptions options = {});
  ~PhysicsControl() override;
  PhysicsControl(const PhysicsControl&) = delete;
  PhysicsControl& operator=(const PhysicsControl&) = delete;

  using RobotControl::execute;
  Execution execute(std::span<const RobotMotion> motions) override;
  /// The hand-over is the controller's: the drives follow the commanded trajectory through it.
  Execution continue_with(const Execution& running, double at, std::span<const RobotMotion> motions) override;
  /// A grip welds the piece to the gripper as it lies in physics (failing if that is farther
  /// than the tolerances from the grip site); a release ends the weld, lets the piece settle and
  /// judges where it lies (see above).
  Execution actuate(Gripper& gripper, GripperAction action, const PhysicalObject* object = nullptr,
                    const std::string& site = {}, FrameId onto = {}) override;
  Execution wait(double seconds) override;
  ControlHold hold() override;
  void stop(const Execution& execution) override;
  void cancel(const Execution& execution) override;
  RobotState state(const Robot& robot) const override;
  /// The drives as the plant models them (links with mass data or filled at link_density, the
  /// rotor inertia, the tools and held pieces on the flange), with a margin of 10 %.
  std::shared_ptr<const DriveModel> drives(const Robot& robot) const override;
  double now() const override;
  double cycle() const override;

  /// From any thread.
  PhysicsReport report() const;
  /// Pose of a workpiece's base in MuJoCo's world now (InvalidArgument if it is not in the model).
  Pose physics_pose(const PhysicalObject& workpiece) const;
  /// The MJCF the model was compiled from.
  const std::string& model_xml() const;
  /// What it was built with (tolerances, limits).
  const PhysicsOptions& options() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace centric
