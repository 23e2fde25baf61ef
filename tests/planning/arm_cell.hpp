// Test cells of the planning tests: a fixture block, and a UR10e holding a box in its cup with a
// wall behind it.
#pragma once

#include "support/ur_holding_box.hpp"

#include <string>

namespace centric {

inline ObjectDescription block(const std::string& name, const Eigen::Vector3d& size) {
  ObjectDescription d;
  d.name = name;
  d.kind = ObjectKind::Fixture;
  d.geometry = {Geometry{Box{size}, Pose::identity()}};
  return d;
}

// A UR10e (its tool towards -x at the start), a cup on its flange holding a 0.2 m box, and a
// wall 0.6 m behind it.
struct ArmCell : test_support::UrHoldingBox {
  const PhysicalObject* wall = nullptr;
  ArmCell() : UrHoldingBox("box", {0.2, 0.2, 0.2}, 2.0) {
    wall = &world.add_object(block("wall", {0.05, 2.0, 2.0}), Pose::from_translation(0.6, 0, 1.0));
  }
};

}  // namespace centric
