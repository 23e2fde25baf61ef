// Collision checking: how many robot states CollisionWorld::is_free judges per second, one
// thread, for a UR10e with a vacuum tool and a held 0.3 x 0.2 x 0.2 m box in a cell of 50 boxes.
//
// Protocol. The 50 boxes (edges 0.1-0.4 m) stand at seeded random places 0.45-1.4 m from the
// robot's base axis, 0-1.2 m high, all around it. 100,000 configurations are drawn uniformly
// within +-pi on every joint (fixed seed) before timing; the timed loop calls is_free on them in
// turn, for at least --seconds (default 2) of wall time: state_checks_per_s. A colliding state
// is judged at its first collision, so the same is timed over the free states alone (every pair
// looked at): free_state_checks_per_s. Also: the share of free states, the bodies in the cell.
//
// Meshes: the same for a 7-axis arm whose links are meshes (a KUKA iiwa14, each capsule of its
// built-in cover a 256-triangle convex capsule mesh in an STL file, support/mesh_arm.hpp), with a
// mesh tool (a 32-sided prism) holding a mesh part (a box mesh), among --mesh-objects (default 50)
// mesh obstacles: alternately box meshes (edges 0.1-0.4 m) and 24-sided prisms (radius
// 0.05-0.2 m, height 0.1-0.6 m), placed as the boxes are. Every mesh is checked as its convex
// hull. 100,000 configurations within the iiwa's limits: mesh_state_checks_per_s and
// mesh_free_state_checks_per_s.
//
// Usage: collision [--summary] [--seconds S] [--mesh-objects N]
#include "centric/planning/collision_world.hpp"
#include "support/mesh_arm.hpp"
#include "support/test_support.hpp"
#include "support/ur_holding_box.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace centric;

struct Cell : test_support::UrHoldingBox {
  Cell() : UrHoldingBox("held", {0.3, 0.2, 0.2}, 3.0) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159), radius(0.45, 1.4), height(0.0, 1.2),
        edge(0.1, 0.4);
    for (int i = 0; i < 50; ++i) {
      ObjectDescription d;
      d.name = "box" + std::to_string(i);
      d.kind = ObjectKind::Fixture;
      d.geometry = {Geometry{Box{{edge(rng), edge(rng), edge(rng)}}, Pose::identity()}};
      const double a = angle(rng), r = radius(rng);
      world.add_object(std::move(d), Pose::from_xyz_rpy(r * std::cos(a), r * std::sin(a), height(rng), 0, 0, angle(rng)));
    }
  }
};

// The mesh arm among n mesh obstacles.
struct MeshCell : test_support::MeshArm {
  explicit MeshCell(int n) {
    test_support::write_stl_binary(dir.file("prism.stl"), test_support::prism_mesh(1.0, 1.0, 24));
    test_support::write_stl_binary(dir.file("box.stl"), test_support::box_mesh(Eigen::Vector3d::Ones()));
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159), radius(0.45, 1.4), height(0.0, 1.2),
        edge(0.1, 0.4), round(0.05, 0.2), tall(0.1, 0.6);
    for (int i = 0; i < n; ++i) {
      ObjectDescription d;
      d.name = "mesh" + std::to_string(i);
      d.kind = ObjectKind::Fixture;
      const bool prism = i % 2 == 1;
      const double r = prism ? round(rng) : 0.0;
      const Eigen::Vector3d scale = prism ? Eigen::Vector3d(r, r, tall(rng)) : Eigen::Vector3d(edge(rng), edge(rng), edge(rng));
      d.geometry = {Geometry{Mesh{dir.file(prism ? "prism.stl" : "box.stl"), scale}, Pose::identity()}};
      const double a = angle(rng), at = radius(rng);
      world.add_object(std::move(d), Pose::from_xyz_rpy(at * std::cos(a), at * std::sin(a), height(rng), 0, 0, angle(rng)));
    }
  }
};

struct Rates {
  double all = 0.0, free = 0.0, free_fraction = 0.0;
  std::size_t bodies = 0;
};

// is_free over `states` for at least `seconds`, then over the free ones alone.
Rates measure(const CollisionWorld& cw, const Robot& robot, const std::vector<JointVector>& states, double seconds) {
  // The free states alone: every body pair is looked at (no early exit), the planner's common case.
  std::vector<JointVector> free_states;
  for (const JointVector& q : states)
    if (cw.is_free(robot, q)) free_states.push_back(q);
  using Clock = std::chrono::steady_clock;
  const auto timed = [&](const std::vector<JointVector>& set) {
    std::size_t checks = 0, free = 0;
    const auto t0 = Clock::now();
    double elapsed = 0.0;
    while (elapsed < seconds) {
      for (int k = 0; k < 1000; ++k) {
        free += cw.is_free(robot, set[checks % set.size()]) ? 1 : 0;
        ++checks;
      }
      elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    return static_cast<double>(checks) / elapsed;
  };
  Rates r;
  r.all = timed(states);
  r.free_fraction = static_cast<double>(free_states.size()) / static_cast<double>(states.size());
  r.free = free_states.empty() ? 0.0 : timed(free_states);
  r.bodies = cw.bodies().size();
  return r;
}

Rates box_cell(double seconds) {
  Cell cell;
  CollisionWorld cw(cell.world, {&cell.robot});
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> joint(-3.14159, 3.14159);
  std::vector<JointVector> states(100000, JointVector(6));
  for (JointVector& q : states)
    for (int i = 0; i < 6; ++i) q[i] = joint(rng);
  return measure(cw, cell.robot, states, seconds);
}

Rates mesh_cell(int objects, double seconds) {
  MeshCell cell(objects);
  CollisionWorld cw(cell.world, {&cell.robot});
  std::mt19937 rng(1);
  std::vector<JointVector> states(100000);
  for (JointVector& q : states) q = test_support::random_within_limits(cell.robot.kinematics(), rng);
  return measure(cw, cell.robot, states, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  bool summary = false;
  double seconds = 2.0;
  int mesh_objects = 50;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--summary")) {
      summary = true;
    } else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--mesh-objects") && i + 1 < argc) {
      mesh_objects = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: collision [--summary] [--seconds S] [--mesh-objects N]\n");
      return 2;
    }
  }
  const Rates boxes = box_cell(seconds);
  const Rates meshes = mesh_cell(mesh_objects, seconds);
  if (summary) {
    std::printf("{\"state_checks_per_s\": %.0f, \"free_state_checks_per_s\": %.0f, \"free_fraction\": %.3f, "
                "\"bodies\": %zu, \"mesh_state_checks_per_s\": %.0f, \"mesh_free_state_checks_per_s\": %.0f, "
                "\"mesh_free_fraction\": %.3f, \"mesh_bodies\": %zu}\n",
                boxes.all, boxes.free, boxes.free_fraction, boxes.bodies, meshes.all, meshes.free, meshes.free_fraction,
                meshes.bodies);
  } else {
    std::printf("%zu bodies: %.0f state checks/s over all states (%.1f %% free), %.0f/s over the free ones\n",
                boxes.bodies, boxes.all, 100.0 * boxes.free_fraction, boxes.free);
    std::printf("meshes, %zu bodies: %.0f state checks/s over all states (%.1f %% free), %.0f/s over the free ones\n",
                meshes.bodies, meshes.all, 100.0 * meshes.free_fraction, meshes.free);
  }
  return 0;
}
