// A KUKA iiwa14 whose links are meshes: each capsule of the built-in model's collision cover
// becomes a convex capsule mesh (16 segments, 4 rings per cap: 256 triangles) in a binary STL
// file, and the arm carries a vacuum tool (a 32-sided prism mesh) holding a box-shaped part (a
// box mesh): the arm of the mesh collision tests and of the collision bench's mesh figure.
#pragma once

#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"
#include "support/mesh_files.hpp"

#include <memory>
#include <string>
#include <variant>

namespace centric::test_support {

// The model with every capsule replaced by a capsule mesh of its size, written into `dir`.
inline RobotModel meshed(RobotModel model, const TempDir& dir) {
  int n = 0;
  for (LinkModel& link : model.links)
    for (Geometry& g : link.collision)
      if (const auto* c = std::get_if<Capsule>(&g.shape)) {
        const std::string file = dir.file(model.name + "_" + std::to_string(n++) + ".stl");
        write_stl_binary(file, capsule_mesh(c->radius, c->length, 16, 4));
        g.shape = Mesh{file};
      }
  return model;
}

struct MeshArm {
  TempDir dir;  // first: the files outlive everything that reads them
  World world;
  Robot robot;
  std::unique_ptr<Gripper> cup;
  const PhysicalObject* part = nullptr;

  static JointVector start() {
    JointVector q(7);
    q << 0.0, 0.6, 0.0, -1.4, 0.0, 1.1, 0.0;
    return q;
  }

  MeshArm() : robot(world, "iiwa", meshed(RobotModel::builtin("iiwa14"), dir), Pose::identity()) {
    write_stl_binary(dir.file("cup.stl"), prism_mesh(0.05, 0.12, 32));
    write_stl_binary(dir.file("part.stl"), box_mesh({0.2, 0.15, 0.1}));
    GripperSpec s;
    s.name = "cup";
    s.X_BT = Pose::from_translation(0, 0, 0.12);
    s.mass = MassProperties::solid_box(0.8, {0.1, 0.1, 0.12});
    s.max_payload = 10;
    s.geometry = {Geometry{Mesh{dir.file("cup.stl")}, Pose::from_translation(0, 0, 0.06)}};
    cup = std::make_unique<Gripper>(world, s, robot.flange());
    robot.set_joint_positions(start());
    ObjectDescription d = Workpiece::box("part", {0.2, 0.15, 0.1}, 2.0);
    for (Geometry& g : d.geometry) g.shape = Mesh{dir.file("part.stl")};
    part = &world.add_object(std::move(d), Pose::identity());
    world.place(*part, cup->tcp(), world.frames().lookup(part->frame("grip_top"), part->base()));
    cup->grip(*part, "grip_top");
  }
};

}  // namespace centric::test_support
