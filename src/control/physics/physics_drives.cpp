// The drives physics models, as a motion planner must know them: the arm's links weighed as the
// plant weighs them, the plant's rotor inertia, the tools on the flange and the held pieces.
#include "centric/control/drive_model.hpp"
#include "centric/robot/link_mass.hpp"
#include "control/physics/physics_plant.hpp"

#include <vector>

namespace centric {
namespace {

// What a body weighs in the plant: its mass data, else its shapes filled at `density`.
MassProperties plant_mass(const PhysicalObject& object, double density) {
  if (object.mass().mass > 0.0) return object.mass();
  return mass_from_geometry(object.geometry(), density, "object '" + object.name() + "'");
}

// A piece held by several grippers: each carries its share at its TCP, as the plant feeds it
// forward (the others hold the rest, and the moment about it).
CarriedBody share_at_tcp(const MassProperties& piece, int holders, const Pose& X_FP, const Pose& X_FT) {
  MassProperties m = piece;
  m.mass /= holders;
  m.I_Com /= holders;
  m.p_BCom = X_FP.inverse() * X_FT.translation();
  return {m, X_FP};
}

}  // namespace

std::shared_ptr<const DriveModel> PhysicsControl::drives(const Robot& robot) const {
  const Impl& im = *impl_;
  const FrameGraph& frames = im.world.frames();
  int index = -1;
  for (std::size_t r = 0; r < im.names.robots.size(); ++r)
    if (im.names.robots[r].robot == &robot) index = static_cast<int>(r);
  if (index < 0) return nullptr;
  std::vector<CarriedBody> carried;
  for (const physics_detail::GripperNames& g : im.names.grippers) {
    if (g.robot != index) continue;
    const PhysicalObject& tool = g.gripper->object();
    carried.push_back({plant_mass(tool, im.options.link_density), frames.lookup(robot.flange(), tool.base())});
    const PhysicalObject* piece = g.gripper->held();
    if (!piece) continue;
    int holders = 0;  // the plant shares a piece's weight among the grippers holding it
    for (const physics_detail::GripperNames& h : im.names.grippers) holders += h.gripper->held() == piece ? 1 : 0;
    const MassProperties weight = plant_mass(*piece, physics_detail::kPieceDensity);
    const Pose X_FP = frames.lookup(robot.flange(), piece->base());
    if (holders == 1) {
      carried.push_back({weight, X_FP});
    } else {
      carried.push_back(share_at_tcp(weight, holders, X_FP, frames.lookup(robot.flange(), tool.base()) * g.gripper->spec().X_BT));
    }
  }
  const std::vector<double> armature(static_cast<std::size_t>(robot.dof()), physics_detail::kArmature);
  const Eigen::Vector3d gravity_W(0.0, 0.0, -9.81);
  return std::make_shared<const DriveModel>(DriveModel{
      InverseDynamics(Kinematics(with_collision_masses(robot.model(), im.options.link_density)), armature, carried),
      frames.world_pose(robot.base()).rotation_matrix().transpose() * gravity_W, 0.1});
}

}  // namespace centric
