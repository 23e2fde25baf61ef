// Path planning around obstacles: plan_joint_path (OMPL RRTConnect with centric's collision
// checks, then shortcutting) over a seeded set of obstacle problems for a UR10e holding a
// 0.3 x 0.2 x 0.2 m box in a vacuum cup.
//
// Protocol. Three cells, each with a floor plate under the robot: a shelf (three boards on two
// posts, 0.8 m in front), a wall (1.6 m long, 1 m high, 0.6 m beside the base) and a pallet
// (1.2 x 0.8 m with a stack of eight boxes and a post beside it). For each cell, configurations
// are drawn uniformly within +-pi on every joint (fixed seed) until the problem set holds
// pairs (start, goal) that are both free and whose straight joint-space segment is not: every
// problem needs a search. 100 problems in all, a third per cell. Each is planned once with a
// 1 s limit and max_move 5 mm; a result counts as solved only when an independent check finds
// every segment free at max_move 1 mm. Timed: wall time of plan_joint_path per problem.
//
// Problems that no planner can solve are left out (and counted: infeasible_dropped): the upper
// arm (link 2) turns with the base and shoulder joints only, and the base joint turns it about
// the vertical through the middle of the floor plate (1.5 m each way, beyond its reach), so
// whether it reaches into the floor depends on the shoulder angle alone. A path in joint space
// passes every shoulder angle between its start's and its goal's: where one of them puts the
// upper arm into the floor, start and goal are not connected. --keep-infeasible keeps them
// (the problem set before this filter).
//
// Usage: planning [--summary] [--problems N] [--keep-infeasible]
#include "centric/planning/joint_path_planner.hpp"
#include "centric/planning/path_planning_process.hpp"
#include "support/ur_holding_box.hpp"

#include <algorithm>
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

enum class Kind { shelf, wall, pallet };
const char* name(Kind k) { return k == Kind::shelf ? "shelf" : k == Kind::wall ? "wall" : "pallet"; }

struct Cell : test_support::UrHoldingBox {
  int fixtures = 0;

  void fixture(const Eigen::Vector3d& size, const Pose& X_W) {
    ObjectDescription d;
    d.name = "fixture" + std::to_string(fixtures++);
    d.kind = ObjectKind::Fixture;
    d.geometry = {Geometry{Box{size}, Pose::identity()}};
    world.add_object(std::move(d), X_W);
  }

  explicit Cell(Kind kind) : UrHoldingBox("held", {0.3, 0.2, 0.2}, 3.0) {
    fixture({3.0, 3.0, 0.02}, Pose::from_translation(0, 0, -0.03));  // the floor, 2 cm below the base
    switch (kind) {
      case Kind::shelf:
        for (double z : {0.3, 0.7, 1.1}) fixture({0.4, 1.2, 0.03}, Pose::from_translation(0.8, 0, z));
        for (double y : {-0.62, 0.62}) fixture({0.4, 0.04, 1.2}, Pose::from_translation(0.8, y, 0.6));
        break;
      case Kind::wall:
        fixture({1.6, 0.05, 1.0}, Pose::from_translation(0.2, 0.6, 0.5));
        break;
      case Kind::pallet:
        fixture({1.2, 0.8, 0.15}, Pose::from_translation(0.9, 0.0, 0.075));
        for (int i = 0; i < 8; ++i)
          fixture({0.3, 0.4, 0.25}, Pose::from_translation(0.6 + 0.3 * (i % 4), i < 4 ? -0.2 : 0.2, 0.275));
        fixture({0.1, 0.1, 1.4}, Pose::from_translation(0.2, -0.7, 0.7));
        break;
    }
  }
};

struct Problem {
  Kind kind;
  JointVector start, goal;
};

// Shoulder angles within +-pi (1 mrad apart) at which the upper arm reaches into the floor.
std::vector<double> floor_cuts(const CollisionWorld& cw, const Robot& robot) {
  std::vector<double> cuts;
  for (double a = -3.141592653589793; a <= 3.141592653589793; a += 1e-3) {
    JointVector q = JointVector::Zero(6);
    q[1] = a;
    for (const CollisionPair& p : cw.collisions_at(robot, q))
      if ((p.a == "ur10e/link2" && p.b == "fixture0") || (p.b == "ur10e/link2" && p.a == "fixture0")) cuts.push_back(a);
  }
  return cuts;
}

bool connected(const std::vector<double>& cuts, const Problem& p) {
  const double lo = std::min(p.start[1], p.goal[1]), hi = std::max(p.start[1], p.goal[1]);
  return std::none_of(cuts.begin(), cuts.end(), [&](double a) { return a > lo && a < hi; });
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double at = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

}  // namespace

int main(int argc, char** argv) {
  bool summary = false, keep_infeasible = false;
  int total = 100;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--summary") == 0) {
      summary = true;
    } else if (std::strcmp(argv[i], "--keep-infeasible") == 0) {
      keep_infeasible = true;
    } else if (std::strcmp(argv[i], "--problems") == 0 && i + 1 < argc) {
      total = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: planning [--summary] [--problems N] [--keep-infeasible]\n");
      return 2;
    }
  }
  if (total < 3) total = 3;
  set_path_planning_process({.quiet = true, .seed = 1});  // before the first search

  const std::vector<Kind> kinds{Kind::shelf, Kind::wall, Kind::pallet};
  std::vector<double> wall_ms;
  std::vector<double> per_kind_ms[3];
  int solved = 0, problems = 0, straight = 0, dropped = 0;
  long checks = 0;
  std::size_t waypoints = 0;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> angle(-3.141592653589793, 3.141592653589793);
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    Cell cell(kinds[k]);
    CollisionWorld cw(cell.world, {&cell.robot});
    const std::vector<double> radii = cw.motion_radii(cell.robot);
    const int wanted = total / 3 + (static_cast<int>(k) < total % 3 ? 1 : 0);
    const auto draw_free = [&] {
      for (;;) {
        JointVector q(6);
        for (int i = 0; i < 6; ++i) q[i] = angle(rng);
        if (cw.is_free(cell.robot, q)) return q;
      }
    };
    const std::vector<double> cuts = floor_cuts(cw, cell.robot);
    std::vector<Problem> set;
    while (static_cast<int>(set.size()) < wanted) {
      Problem p{kinds[k], draw_free(), draw_free()};
      if (segment_is_free(cw, cell.robot, radii, p.start, p.goal, 0.005)) continue;
      if (!keep_infeasible && !connected(cuts, p)) {
        ++dropped;
        continue;
      }
      set.push_back(p);
    }
    PathPlanningOptions options;
    options.time_limit = 1.0;
    options.max_move = 0.005;
    for (std::size_t i = 0; i < set.size(); ++i) {
      options.seed = static_cast<unsigned>(1 + i + 1000 * k);
      ++problems;
      const auto t0 = std::chrono::steady_clock::now();
      bool ok = false;
      try {
        const JointPath path = plan_joint_path(cw, cell.robot, set[i].start, set[i].goal, options);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ok = true;
        for (std::size_t w = 1; w < path.waypoints.size() && ok; ++w)
          ok = segment_is_free(cw, cell.robot, radii, path.waypoints[w - 1], path.waypoints[w], 0.001);
        wall_ms.push_back(ms);
        per_kind_ms[k].push_back(ms);
        checks += path.checks;
        waypoints += path.waypoints.size();
        if (!path.searched) ++straight;
      } catch (const PathPlanningError& e) {
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        wall_ms.push_back(ms);
        per_kind_ms[k].push_back(ms);
        if (!summary) std::printf("  %s problem %zu: %s\n", name(kinds[k]), i, e.what());
      }
      if (ok) ++solved;
    }
  }
  const double rate = problems ? static_cast<double>(solved) / problems : 0.0;
  if (summary) {
    std::printf(
        "{\"problems\": %d, \"success_rate\": %.4f, \"median_ms\": %.3f, \"p95_ms\": %.3f, \"max_ms\": %.3f, "
        "\"mean_checks\": %.0f, \"mean_waypoints\": %.2f, \"median_ms_shelf\": %.3f, \"median_ms_wall\": %.3f, "
        "\"median_ms_pallet\": %.3f, \"infeasible_dropped\": %d}\n",
        problems, rate, percentile(wall_ms, 0.5), percentile(wall_ms, 0.95), percentile(wall_ms, 1.0),
        problems ? static_cast<double>(checks) / solved : 0.0,
        solved ? static_cast<double>(waypoints) / solved : 0.0, percentile(per_kind_ms[0], 0.5),
        percentile(per_kind_ms[1], 0.5), percentile(per_kind_ms[2], 0.5), dropped);
  } else {
    std::printf("%d problems (every straight segment blocked), %d solved and verified (%.1f %%); %d infeasible left out\n",
                problems, solved, 100 * rate, dropped);
    std::printf("wall time per problem: median %.3f ms, p95 %.3f ms, max %.3f ms\n", percentile(wall_ms, 0.5),
                percentile(wall_ms, 0.95), percentile(wall_ms, 1.0));
    for (std::size_t k = 0; k < kinds.size(); ++k)
      std::printf("  %-6s median %.3f ms, p95 %.3f ms\n", name(kinds[k]), percentile(per_kind_ms[k], 0.5),
                  percentile(per_kind_ms[k], 0.95));
    std::printf("mean configurations checked %.0f, mean waypoints %.2f, straight %d\n",
                solved ? static_cast<double>(checks) / solved : 0.0,
                solved ? static_cast<double>(waypoints) / solved : 0.0, straight);
  }
  return 0;
}
