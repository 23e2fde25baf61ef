// PhysicsControl's plant: the MuJoCo model and data, the servo, the watches that turn what
// physics finds into failures, and the bookkeeping of welds and pieces. Shared by the control's
// API (physics_control.cpp) and its stepping (physics_plant.cpp), which runs on the control
// thread in a cycle observer.
#pragma once

#include "centric/control/execution_state.hpp"
#include "centric/control/physics_control.hpp"
#include "control/physics/physics_model.hpp"

#include <mujoco/mujoco.h>

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace centric {
namespace physics_detail {

/// Pose of a MuJoCo body in the world now.
Pose body_pose(const mjData* d, int body);

}  // namespace physics_detail

struct PhysicsControl::Impl {
  struct RobotPlant {
    const Robot* robot = nullptr;
    std::vector<int> qpos, dof, actuator;
    std::vector<double> effort;  // 0: not published
    RobotState command;          // of the previous cycle: the servo's reference for this step
    bool faulted = false;
  };
  struct GripPlant {
    Gripper* gripper = nullptr;
    int body = -1, weld = -1, robot = -1;
    int piece = -1;  // welded piece, -1 when empty
    Pose grasp;      // X_gripper,piece when the weld closed
  };
  struct Piece {
    const PhysicalObject* object = nullptr;
    int body = -1;
    Pose predicted;  // where the program last put it
    double max_slip = 0.0;
    int placements = 0;
    bool knocked = false;  // reported
  };

  Impl(World& w, SimControl& c, std::vector<const Robot*> robots, std::vector<Gripper*> grippers, PhysicsOptions o);

  World& world;
  SimControl& controller;
  const PhysicsOptions options;
  physics_detail::PhysicsModel names;
  // Owned here, so that they go also when the constructor throws after compiling.
  struct ModelDeleter {
    void operator()(mjModel* p) const { mj_deleteModel(p); }
  };
  struct DataDeleter {
    void operator()(mjData* p) const { mj_deleteData(p); }
  };
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;
  mjModel* m = nullptr;  // model.get()
  mjData* d = nullptr;   // data.get()
  int substeps = 1;         // MuJoCo steps per control cycle, or
  int cycles_per_step = 1;  // control cycles per MuJoCo step
  long long cycles = 0;
  int observer = -1;
  int warnings_seen[mjNWARNING] = {};

  // --- guarded by mutex (the control thread holds it while it steps) ---
  mutable std::mutex mutex;
  std::vector<RobotPlant> robots;
  std::vector<GripPlant> grips;
  std::vector<Piece> pieces;
  std::vector<double> acceleration, torque, jacobian;  // scratch, nv and 3 x nv
  PhysicsReport totals;
  // Actuations in progress: the handle given out -> the control's execution it waits for now.
  std::unordered_map<const ExecutionState*, Execution> actuations;

  void step(double t);
  void servo();
  void watch_holds(double t);
  /// A contact deeper than kDeepContact is no resting or pushing contact (those sink a fraction
  /// of a millimetre): a crash, or the collision code failing; either way the run is not physics.
  void watch_contacts(double t);
  std::string geom_owner(int geom) const;
  bool touches(int body) const;
  bool deep_contact_reported = false;
  int piece_of(const PhysicalObject* object) const;
  int grip_of(const Gripper& gripper) const;
  /// Closes the gripper's weld on the piece as it lies in physics; the failure's reason, or "".
  std::string weld(GripPlant& g, int piece);
  /// After a release: judges where the piece lies and gives the world model its pose.
  std::string judge(int piece);
  /// After every execution: the pieces nothing holds take their poses from physics; one that lies
  /// beyond the tolerances from where it was put was knocked (a failure, then loose in the world).
  void sync_loose_pieces(double t);
  bool held(const Piece& p) const;
  void fail(std::string reason) { totals.failures.push_back(std::move(reason)); }
};

}  // namespace centric
