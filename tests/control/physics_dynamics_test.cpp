// InverseDynamics against MuJoCo's mj_inverse on the physics model PhysicsControl builds
// (src/control/physics/physics_model.cpp: bodies from the same LinkModel::mass, armature
// 0.1 kg m^2 on every joint, gravity -9.81 z): what the torque check predicts is what the
// physics' drives must give.
#include "centric/control/drive_model.hpp"
#include "centric/control/physics_control.hpp"
#include "centric/control/sim_control.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/inverse_dynamics.hpp"
#include "centric/robot/link_mass.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/world.hpp"
#include "control/physics/physics_model.hpp"

#include <mujoco/mujoco.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace centric {
namespace {

mjModel* compile(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "cell.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0) return nullptr;
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], xml.data(), xml.size());
  char error[1000] = {};
  mjModel* m = mj_loadXML(name, &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

TEST(PhysicsDynamics, TorquesMatchMujocoInverseDynamics) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotModel model = RobotModel::builtin("ur10e");
  for (LinkModel& l : model.links) {
    l.mass = MassProperties::solid_box(6.0 + 4.0 * u(rng), Eigen::Vector3d(0.2, 0.12, 0.3));
    l.mass->p_BCom = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
  }
  World world;
  const Robot robot{world, "ur10e", model, Pose::identity()};
  const physics_detail::PhysicsModel pm = physics_detail::write_physics_model(world, {&robot}, {}, PhysicsOptions{});
  mjModel* m = compile(pm.xml);
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->nv, 6);
  mjData* d = mj_makeData(m);
  const std::vector<double> armature(6, 0.1);
  const InverseDynamics dynamics(Kinematics(model), armature);
  double worst = 0.0, largest = 0.0;
  for (int s = 0; s < 20; ++s) {
    JointVector q(6), qd(6), qdd(6);
    for (int i = 0; i < 6; ++i) {
      q[i] = 2.5 * u(rng);
      qd[i] = 1.5 * u(rng);
      qdd[i] = 5.0 * u(rng);
      d->qpos[i] = q[i];
      d->qvel[i] = qd[i];
      d->qacc[i] = qdd[i];
    }
    mj_inverse(m, d);
    const JointVector tau = dynamics.torques(q, qd, qdd, Eigen::Vector3d(0, 0, -9.81));
    for (int i = 0; i < 6; ++i) {
      worst = std::max(worst, std::abs(tau[i] - d->qfrc_inverse[i]) / std::max(1.0, std::abs(tau[i])));
      largest = std::max(largest, std::abs(tau[i]));
    }
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(largest, 50.0);
  mj_deleteData(d);
  mj_deleteModel(m);
}

// The built-in models have no link masses: physics fills their collision capsules at
// link_density; with_collision_masses gives the dynamics the same links.
TEST(PhysicsDynamics, CollisionMassesMatchWhatPhysicsWeighs) {
  for (const char* name : {"ur10e", "iiwa14", "panda"}) {
    const RobotModel model = RobotModel::builtin(name);
    World world;
    const Robot robot{world, name, model, Pose::identity()};
    const PhysicsOptions options;
    mjModel* m = compile(physics_detail::write_physics_model(world, {&robot}, {}, options).xml);
    ASSERT_NE(m, nullptr);
    mjData* d = mj_makeData(m);
    const int n = model.dof();
    const InverseDynamics dynamics(Kinematics(with_collision_masses(model, options.link_density)),
                                   std::vector<double>(static_cast<std::size_t>(n), 0.1));
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0, largest = 0.0;
    for (int s = 0; s < 20; ++s) {
      JointVector q(n), qd(n), qdd(n);
      for (int i = 0; i < n; ++i) {
        d->qpos[i] = q[i] = 2.0 * u(rng);
        d->qvel[i] = qd[i] = 1.5 * u(rng);
        d->qacc[i] = qdd[i] = 5.0 * u(rng);
      }
      mj_inverse(m, d);
      const JointVector tau = dynamics.torques(q, qd, qdd, Eigen::Vector3d(0, 0, -9.81));
      for (int i = 0; i < n; ++i) {
        worst = std::max(worst, std::abs(tau[i] - d->qfrc_inverse[i]) / std::max(1.0, std::abs(tau[i])));
        largest = std::max(largest, std::abs(tau[i]));
      }
    }
    // MuJoCo turns each body's summed inertia to its principal axes iteratively: the panda's
    // links of several capsules come out a few 1e-9 off.
    EXPECT_LE(worst, 1e-8) << name;
    EXPECT_GT(largest, 20.0) << name;
    mj_deleteData(d);
    mj_deleteModel(m);
  }
}

// What PhysicsControl tells a planner of its drives (RobotControl::drives) is its plant: the
// torques equal mj_inverse on the model it built, with the links filled at link_density, a tool
// without mass data filled alike and the armature, for a robot on a tilted base (the gravity
// turned into its base frame).
TEST(PhysicsDynamics, TheControlsDrivesAreItsPlant) {
  World world(std::make_shared<SimulatedClock>());
  Robot robot(world, "tilted", RobotModel::builtin("ur10e"), Pose::from_xyz_rpy(0.1, -0.2, 0.5, 0.9, -0.4, 0.3));
  GripperSpec spec;
  spec.name = "cup";
  spec.X_BT = Pose::from_translation(0.0, 0.0, 0.15);
  spec.geometry = {Geometry{Box{Eigen::Vector3d(0.12, 0.08, 0.15)}, Pose::from_translation(0.02, 0.0, 0.075)}};
  Gripper cup(world, spec, robot.flange());
  SimControl control(world);
  control.add(robot);
  control.add(cup);
  PhysicsControl physics(world, control, {&robot}, {&cup});
  const std::shared_ptr<const DriveModel> drives = physics.drives(robot);
  ASSERT_NE(drives, nullptr);
  EXPECT_DOUBLE_EQ(drives->margin, 0.1);
  mjModel* m = compile(physics.model_xml());
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m);
  std::vector<int> dof;
  for (int i = 1; i <= 6; ++i) dof.push_back(m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, ("robot0_joint" + std::to_string(i)).c_str())]);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0, largest = 0.0;
  for (int s = 0; s < 20; ++s) {
    JointVector q(6), qd(6), qdd(6);
    for (int i = 0; i < 6; ++i) {
      const auto k = static_cast<std::size_t>(i);
      d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, ("robot0_joint" + std::to_string(i + 1)).c_str())]] = q[i] = 2.0 * u(rng);
      d->qvel[dof[k]] = qd[i] = 1.5 * u(rng);
      d->qacc[dof[k]] = qdd[i] = 5.0 * u(rng);
    }
    mj_inverse(m, d);
    const JointVector tau = drives->dynamics.torques(q, qd, qdd, drives->gravity_B);
    for (int i = 0; i < 6; ++i) {
      const double plant = d->qfrc_inverse[dof[static_cast<std::size_t>(i)]];
      worst = std::max(worst, std::abs(tau[i] - plant) / std::max(1.0, std::abs(tau[i])));
      largest = std::max(largest, std::abs(tau[i]));
    }
  }
  EXPECT_LE(worst, 1e-8);
  EXPECT_GT(largest, 20.0);
  // Without the tool's weight the model would be off by far more than that.
  const InverseDynamics bare(Kinematics(with_collision_masses(robot.model(), PhysicsOptions{}.link_density)),
                             std::vector<double>(6, 0.1));
  const JointVector q0 = JointVector::Zero(6);
  EXPECT_GT((bare.gravity_torques(q0, drives->gravity_B) - drives->dynamics.gravity_torques(q0, drives->gravity_B)).norm(), 0.5);
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace centric
