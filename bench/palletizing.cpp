// Palletizing: scenes/palletizing.yaml run as fast as possible (SimControl not paced, no
// outputs written), timing what the task costs beyond the control cycles.
//
// Protocol. The scene is loaded once; each run builds a fresh cell from it, executes the task
// and waits until the control is idle. Reported for the scene as it is (median of --runs):
//   boxes                 workpieces in the scene (every one is moved by the task)
//   robots                robots in the cell
//   plan_wall_ms_per_box  wall time spent processing commands (Cell::planning(): selection, IK,
//                         pick expansion, trajectory planning) per box [ms]
//   sim_duration_s        control time from the first command to the last cycle [s]
//   wall_s                wall time of the same span [s]
// Two robots against one: the same task on the same cell with every workpiece made light enough
// for one manipulator (--light-mass, so nothing has to be shared), once with all robots and once
// with the first robot only (the others, their grippers and the `with:` hints naming them
// removed). speedup = one robot's sim_duration_s / all robots' sim_duration_s.
//
// Usage: palletizing [--summary] [--scene FILE] [--runs N] [--light-mass KG]
#include "centric/command/cell.hpp"
#include "centric/command/command.hpp"
#include "centric/control/sim_control.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <variant>
#include <vector>

#ifndef CENTRIC_SOURCE_DIR
#define CENTRIC_SOURCE_DIR "."
#endif

namespace {

using centric::scene::SceneDescription;

struct RunResult {
  bool succeeded = false;
  std::string reason;
  std::size_t boxes = 0, robots = 0;
  double plan_wall_s = 0, sim_duration_s = 0, wall_s = 0;
};

RunResult run_once(const SceneDescription& description) {
  centric::scene::SceneCell scene(description);
  centric::scene::Task task = scene.make_task();
  RunResult r;
  r.boxes = description.workpieces.size();
  r.robots = description.robots.size();
  const double t0 = scene.control().now();
  const auto w0 = std::chrono::steady_clock::now();
  task.root->execute();
  task.root->wait();
  scene.control().wait_idle();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.sim_duration_s = scene.control().now() - t0;
  r.plan_wall_s = scene.cell().planning().wall_s;
  r.succeeded = task.root->status() == centric::CommandStatus::succeeded;
  r.reason = task.root->reason();
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Median wall and planning times over `runs` (the simulated time is the same every run).
RunResult run(const SceneDescription& description, int runs, const char* what) {
  std::vector<double> wall, plan;
  RunResult last;
  for (int i = 0; i < runs; ++i) {
    last = run_once(description);
    if (!last.succeeded) {
      std::fprintf(stderr, "palletizing: the %s run failed: %s\n", what, last.reason.c_str());
      std::exit(1);
    }
    wall.push_back(last.wall_s);
    plan.push_back(last.plan_wall_s);
  }
  last.wall_s = median(wall);
  last.plan_wall_s = median(plan);
  return last;
}

SceneDescription light(SceneDescription d, double mass) {
  for (auto& w : d.workpieces) w.mass = std::min(w.mass, mass);
  return d;
}

// `with:` hints that name a robot no longer in the cell are dropped: the one robot does it all.
void drop_hints_except(std::vector<centric::scene::TaskStep>& steps, const std::string& keep) {
  for (auto& s : steps) {
    if (auto* move = std::get_if<centric::scene::MoveStep>(&s.step); move && move->with != keep) move->with.clear();
    if (auto* seq = std::get_if<centric::scene::SequenceStep>(&s.step)) drop_hints_except(seq->steps, keep);
    if (auto* par = std::get_if<centric::scene::ParallelStep>(&s.step)) drop_hints_except(par->steps, keep);
  }
}

SceneDescription first_robot_only(SceneDescription d) {
  const std::string keep = d.robots.front().name;
  d.robots.resize(1);
  std::erase_if(d.grippers, [&](const auto& g) { return g.mount != keep; });
  drop_hints_except(d.task, keep);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  bool summary = false;
  std::string file = std::string(CENTRIC_SOURCE_DIR) + "/scenes/palletizing.yaml";
  int runs = 3;
  double light_mass = 150.0;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--summary")) {
      summary = true;
    } else if (!std::strcmp(argv[i], "--scene") && has_value) {
      file = argv[++i];
    } else if (!std::strcmp(argv[i], "--runs") && has_value) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--light-mass") && has_value) {
      light_mass = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: palletizing [--summary] [--scene FILE] [--runs N] [--light-mass KG]\n");
      return 2;
    }
  }
  SceneDescription description;
  try {
    description = centric::scene::load_scene(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "palletizing: %s\n", e.what());
    return 2;
  }
  if (description.robots.empty()) {
    std::fprintf(stderr, "palletizing: %s has no robots\n", file.c_str());
    return 2;
  }

  const RunResult full = run(description, runs, "scene's");
  const RunResult all = run(light(description, light_mass), runs, "light, all robots'");
  const RunResult one = run(first_robot_only(light(description, light_mass)), runs, "light, one robot's");
  const double per_box_ms = 1e3 * full.plan_wall_s / static_cast<double>(std::max<std::size_t>(full.boxes, 1));
  const double speedup = one.sim_duration_s / all.sim_duration_s;

  if (!summary) {
    std::printf("%s: %zu boxes, %zu robots\n", file.c_str(), full.boxes, full.robots);
    std::printf("  as is:            sim %.3f s, wall %.3f s, planning %.2f ms per box\n", full.sim_duration_s,
                full.wall_s, per_box_ms);
    std::printf("  light, %zu robots: sim %.3f s, wall %.3f s\n", all.robots, all.sim_duration_s, all.wall_s);
    std::printf("  light, 1 robot:   sim %.3f s, wall %.3f s\n", one.sim_duration_s, one.wall_s);
    std::printf("  speedup (one robot's time / all robots'): %.2fx\n", speedup);
    return 0;
  }
  std::printf(
      "{\"boxes\": %zu, \"robots\": %zu, \"plan_wall_ms_per_box\": %.4f, \"sim_duration_s\": %.3f, \"wall_s\": %.4f, "
      "\"light_mass_kg\": %g, \"light_all_robots_sim_duration_s\": %.3f, \"light_one_robot_sim_duration_s\": %.3f, "
      "\"speedup\": %.3f, \"runs\": %d}\n",
      full.boxes, full.robots, per_box_ms, full.sim_duration_s, full.wall_s, light_mass, all.sim_duration_s,
      one.sim_duration_s, speedup, runs);
  return 0;
}
