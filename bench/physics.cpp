// Physics: shipped scenes run on PhysicsControl (MuJoCo behind SimControl, as fast as possible,
// no outputs written), against the same scenes on SimControl alone in the same run.
//
// Protocol. Each scene is loaded once; each run builds a fresh cell, executes the task and
// waits until the control is idle. Reported per scene (median of --runs):
//   succeeded          the task succeeded under physics (else "error" says why)
//   robots, pieces     in the cell
//   sim_s              control time of the run [s]
//   wall_s             wall time of the run with physics [s]
//   realtime_factor    sim_s / wall_s: simulated seconds per wall second, everything included
//                      (planning, control, physics)
//   physics_factor     physics' own: simulated seconds per wall second spent stepping MuJoCo
//   kinematic_wall_s   wall time of the same task on SimControl alone
//   cost_ratio         wall_s / kinematic_wall_s
//
// Usage: physics [--summary] [--runs N] [--scene NAME ...]   (NAME: a file in scenes/)
#include "centric/control/physics_control.hpp"
#include "centric/scene/physics_factory.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#ifndef CENTRIC_SOURCE_DIR
#define CENTRIC_SOURCE_DIR "."
#endif

namespace {

using namespace centric;

struct Run {
  bool succeeded = false;
  std::string error;
  double sim_s = 0, wall_s = 0, physics_sim_s = 0, physics_wall_s = 0;
};

Run run_once(const scene::SceneDescription& description, bool physics) {
  PhysicsControl* plant = nullptr;
  const auto w0 = std::chrono::steady_clock::now();
  scene::SceneCell cell(description, Pacing::as_fast_as_possible,
                        physics ? scene::physics_factory(plant) : scene::ControlFactory{});
  scene::Task task = cell.make_task();
  const double t0 = cell.control().now();
  task.root->execute();
  task.root->wait();
  cell.control().wait_idle();
  Run r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.sim_s = cell.control().now() - t0;
  r.succeeded = task.root->status() == CommandStatus::succeeded;
  if (!r.succeeded) r.error = task.root->reason();
  if (plant) {
    const PhysicsReport p = plant->report();
    r.physics_sim_s = p.simulated_time;
    r.physics_wall_s = p.wall_time;
    if (r.succeeded && !p.failures.empty()) {
      r.succeeded = false;
      r.error = p.failures.front();
    }
  }
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  bool summary = false;
  int runs = 3;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--summary") == 0) {
      summary = true;
    } else if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--scene") == 0 && i + 1 < argc) {
      names.emplace_back(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: physics [--summary] [--runs N] [--scene NAME ...]\n");
      return 2;
    }
  }
  if (names.empty()) names = {"stacking", "load_sharing", "palletizing"};

  std::string json = "{";
  std::string factors = "\"realtime_factor\": {";
  for (std::size_t s = 0; s < names.size(); ++s) {
    const scene::SceneDescription description =
        scene::load_scene(std::string(CENTRIC_SOURCE_DIR) + "/scenes/" + names[s] + ".yaml");
    std::vector<double> wall, kinematic, physics_factor;
    Run last;
    for (int k = 0; k < runs; ++k) {
      last = run_once(description, true);
      wall.push_back(last.wall_s);
      physics_factor.push_back(last.physics_wall_s > 0 ? last.physics_sim_s / last.physics_wall_s : 0.0);
      kinematic.push_back(run_once(description, false).wall_s);
    }
    const double w = median(wall), kw = median(kinematic);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s\"%s\": {\"succeeded\": %s, \"robots\": %zu, \"pieces\": %zu, \"sim_s\": %.3f, \"wall_s\": %.3f, "
                  "\"realtime_factor\": %.2f, \"physics_factor\": %.2f, \"kinematic_wall_s\": %.3f, \"cost_ratio\": %.2f",
                  s ? ", " : "", names[s].c_str(), last.succeeded ? "true" : "false", description.robots.size(),
                  description.workpieces.size(), last.sim_s, w, last.sim_s / w, median(physics_factor), kw, w / kw);
    json += buf;
    if (!last.succeeded) json += ", \"error\": " + json_string(last.error);
    json += "}";
    std::snprintf(buf, sizeof buf, "%s\"%s\": %.2f", s ? ", " : "", names[s].c_str(), last.sim_s / w);
    factors += buf;
    if (!summary)
      std::printf("%-14s %s  %zu robot(s) %2zu piece(s)  %.2f s simulated in %.3f s: %.1fx real time (physics alone "
                  "%.1fx); kinematic only %.3f s\n",
                  names[s].c_str(), last.succeeded ? "ok    " : "FAILED", description.robots.size(),
                  description.workpieces.size(), last.sim_s, w, last.sim_s / w, median(physics_factor), kw);
  }
  json = "{" + factors + "}, \"scenes\": " + json + "}}";
  if (summary) std::printf("%s\n", json.c_str());
  return 0;
}
