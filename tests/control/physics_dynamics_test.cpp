// InverseDynamics against MuJoCo's mj_inverse on the physics model PhysicsControl builds
// (src/control/physics/physics_model.cpp: bodies from the same LinkModel::mass, armature
// 0.1 kg m^2 on every joint, gravity -9.81 z): what the torque check predicts is what the
// physics' drives must give.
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

}  // namespace
}  // namespace centric
