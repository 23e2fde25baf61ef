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
// Usage: collision [--summary] [--seconds S]
#include "centric/planning/collision_world.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  bool summary = false;
  double seconds = 2.0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--summary")) {
      summary = true;
    } else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: collision [--summary] [--seconds S]\n");
      return 2;
    }
  }
  Cell cell;
  CollisionWorld cw(cell.world, {&cell.robot});
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> joint(-3.14159, 3.14159);
  std::vector<JointVector> states(100000, JointVector(6));
  for (JointVector& q : states)
    for (int i = 0; i < 6; ++i) q[i] = joint(rng);

  // The free states alone: every body pair is looked at (no early exit), the planner's common case.
  std::vector<JointVector> free_states;
  for (const JointVector& q : states)
    if (cw.is_free(cell.robot, q)) free_states.push_back(q);

  using Clock = std::chrono::steady_clock;
  const auto timed = [&](const std::vector<JointVector>& set, std::size_t& free) {
    std::size_t checks = 0;
    free = 0;
    const auto t0 = Clock::now();
    double elapsed = 0.0;
    while (elapsed < seconds) {
      for (int k = 0; k < 1000; ++k) {
        free += cw.is_free(cell.robot, set[checks % set.size()]) ? 1 : 0;
        ++checks;
      }
      elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    return static_cast<double>(checks) / elapsed;
  };
  std::size_t free = 0, all_free = 0;
  const double rate = timed(states, free);
  const double free_fraction = static_cast<double>(free_states.size()) / static_cast<double>(states.size());
  const double free_rate = timed(free_states, all_free);
  if (summary) {
    std::printf("{\"state_checks_per_s\": %.0f, \"free_state_checks_per_s\": %.0f, \"free_fraction\": %.3f, "
                "\"bodies\": %zu}\n",
                rate, free_rate, free_fraction, cw.bodies().size());
  } else {
    std::printf("%zu bodies: %.0f state checks/s over all states (%.1f %% free), %.0f/s over the free ones\n",
                cw.bodies().size(), rate, 100.0 * free_fraction, free_rate);
  }
  return 0;
}
