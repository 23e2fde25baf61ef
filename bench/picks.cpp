// Picks (issue 24): random cells run through `centric run` as a new user would, counting the
// tasks that finish, the ones refused before anything moved and the ones that failed half done.
//
// Protocol. Cell K of a run seeded S comes from std::mt19937 seeded with {S, K}
// (bench/picks_cells.cpp): one or two UR10e (the second 1.8-2.4 m from the first, facing it),
// each on the floor or (p = 0.3) on a 0.3 m square pedestal 0.2-0.6 m high, with a vacuum cup
// (0.8 kg, max_payload 12 kg, TCP 0.12 m out); two to four boxes with edges of 0.12-0.4 m,
// 0.5-10 kg, standing on the floor 0.45-1.05 m from a random robot's base at a random bearing
// and yaw, 2 cm apart and 0.25 m (footprint to base) clear of every robot. The task puts box1 on
// box2 (and box3 on box4 in a parallel block when there are four); a third box is only in the
// way. Collision policy `plan`, the scene defaults otherwise. A layout the scene refuses as
// written (the arm's start pose in a box) is drawn again from the same generator. Each cell is
// written as a scene file to a temporary folder and run with centric::app::run_scene, quiet,
// `collisions_every = 1` (an independent CollisionMonitor every control cycle); the first
// --physics-cells cells run a second time with `physics = true` (MuJoCo). Per run:
//   succeeded              run_scene's report succeeded (task done, no collision seen, no limit
//                          broken, under physics every piece where the program put it)
//   refused_before_motion  it did not, and no gripper ended away from where it started (1e-6 m,
//                          1e-6 rad; RunReport::final_poses against the built cell): no robot moved
//   failed_after_motion    it did not, and a robot moved
//   collisions             runs whose independent check saw any collision
//   limit_violations       runs whose recorder saw any joint limit broken
//   feasible               every moved piece (box1, box3) has a manipulator that carries it
//                          (carrying_capacity(robot model, cup) >= its mass, Gripper::fits) and
//                          reaches it at both ends: the robot's IK (Reach::solve: joint limits,
//                          no collision check, no approach or lift pose) puts the cup's TCP on one
//                          of the piece's grip sites (grip_top and the four sides) where it stands
//                          and where that site would be once the piece's bottom lies on the
//                          target's top (at one of four turns of 90 deg about the tool axis, the
//                          same at both ends). A necessary condition, not a plan
//   success_rate_feasible  succeeded and feasible / feasible
//   plan_ms_per_pick_median  median over runs of RunReport::planning_wall_s (selection, IK,
//                          pick expansion, trajectory and collision planning) per moved piece
//   failure_kinds          the runs that did not succeed, by before/after motion and the kind of
//                          their error text (classify() below), "(infeasible)" for cells that are
//                          not feasible; failure_examples has the first of each kind (cut at 400
//                          characters)
// Without --summary a line per run: cell, seed, kinematic or physics, outcome, feasible, kind,
// error; `--only K` runs cell K alone (kinematic, and under physics unless --physics-cells 0);
// `--keep DIR` writes the scene files and run outputs (summary.json, replay.html, ...) there and
// keeps them. Cells do not depend on each other: cell K is the same with any --cells.
//
// Usage: picks [--summary] [--cells N] [--physics-cells M] [--seed S] [--only K] [--keep DIR]
#include "picks_cells.hpp"

#include "centric/robot/carrying_capacity.hpp"
#include "centric/robot/reach.hpp"
#include "centric/run_scene.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using centric::Pose;
using centric::bench::CellSpec;

constexpr double kPi = 3.14159265358979323846;

struct Options {
  bool summary = false;
  int cells = 500, physics_cells = 100, only = -1;
  std::uint32_t seed = 24;
  std::string keep;  // keep scene files and outputs here (default: a temporary folder, removed)
};

struct Outcome {
  int cell = 0;
  bool physics = false, feasible = false, succeeded = false, moved = false, collided = false, violated = false;
  int pieces = 0;
  double plan_ms = 0;
  std::string kind, error;
};

// What the bench knows of a cell before running it: its grippers' start poses, feasibility.
struct Prepared {
  CellSpec spec;
  std::string file;
  std::vector<Pose> gripper_start;  // in the order of the scene's grippers
  bool feasible = false;
  int pieces = 0;
};

std::vector<std::pair<std::string, std::string>> moved_pieces(const CellSpec& spec) {
  std::vector<std::pair<std::string, std::string>> moves{{"box1", "box2"}};
  if (spec.boxes.size() == 4) moves.emplace_back("box3", "box4");
  return moves;
}

// Some manipulator carries `piece` and reaches one of its grip sites where it stands and on
// `target`.
bool piece_feasible(centric::scene::SceneCell& scene, const std::string& piece, const std::string& target) {
  const auto& frames = scene.world().frames();
  const centric::PhysicalObject& p = scene.world().object(piece);
  const centric::PhysicalObject& t = scene.world().object(target);
  const Pose X_W_bottom = frames.world_pose(p.frame("bottom"));
  const Pose X_W_top = frames.world_pose(t.frame("top"));
  for (std::size_t i = 0; i < scene.robots().size() && i < scene.grippers().size(); ++i) {
    const centric::Robot& robot = *scene.robots()[i];
    const centric::Gripper& cup = *scene.grippers()[i];
    if (centric::carrying_capacity(robot.model(), cup.spec()) < p.mass().mass) continue;
    const centric::Reach reach(robot.ik());
    const Pose X_B_W = frames.world_pose(robot.base()).inverse();
    const Pose X_F_T = frames.lookup(robot.flange(), cup.tcp());
    const auto seed = robot.joint_positions();
    for (const centric::GripSite& site : p.grip_sites()) {
      if (!cup.fits(p, site)) continue;
      const Pose X_W_grip = frames.world_pose(p.frame(site.frame));
      const Pose X_W_place = X_W_top * X_W_bottom.inverse_times(X_W_grip);
      for (int k = 0; k < 4; ++k) {
        const Pose turn = Pose::from_xyz_rpy(0, 0, 0, 0, 0, k * kPi / 2);
        if (reach.can_reach(X_B_W * X_W_grip * turn, seed, X_F_T) &&
            reach.can_reach(X_B_W * X_W_place * turn, seed, X_F_T))
          return true;
      }
    }
  }
  return false;
}

// Writes cell `number` (drawing again while the scene refuses it) and judges it.
Prepared prepare(const Options& o, int number, const fs::path& dir) {
  Prepared prep;
  for (int attempt = 0;; ++attempt) {
    prep.spec = centric::bench::generate_cell(o.seed, number, attempt);
    prep.file = (dir / ("cell" + std::to_string(number) + ".yaml")).string();
    std::ofstream(prep.file) << centric::bench::scene_yaml(prep.spec);
    try {
      centric::scene::SceneCell scene(centric::scene::load_scene(prep.file));
      prep.gripper_start.clear();
      for (const auto& g : scene.grippers()) prep.gripper_start.push_back(scene.world().pose(g->object()));
      prep.feasible = true;
      prep.pieces = 0;
      for (const auto& [piece, target] : moved_pieces(prep.spec)) {
        prep.feasible = piece_feasible(scene, piece, target) && prep.feasible;
        ++prep.pieces;
      }
      return prep;
    } catch (const std::exception& e) {
      if (attempt >= 50) {
        std::fprintf(stderr, "picks: cell %d: no layout in 50 attempts: %s\n", number, e.what());
        std::exit(2);
      }
    }
  }
}

// The kind of a run's error text, coarse enough to count and fine enough to tell what to fix.
std::string classify(const std::string& error) {
  const auto has = [&](const char* s) { return error.find(s) != std::string::npos; };
  if (error.rfind("limit violation", 0) == 0) return "limit_violation";
  if (error.rfind("collision:", 0) == 0) return "collision_check";
  if (error.rfind("physics:", 0) == 0) return has("lies") ? "physics_piece_off" : "physics_other";
  if (has("saturates")) return "torque_saturation";
  if (has("slips")) return "slip";
  if (has("tracking error")) return "tracking_error";
  if (has("breaks the")) return "trajectory_limit_check";
  if (has("would leave its range")) return "joint_range_on_line";
  if (has("singular")) return "singularity";
  if (has("goal collides") || (has("the goal [") && has("collides"))) return "goal_collides";
  if (has("no collision-free path")) return "no_path";
  if (has("would collide")) return has("lin ") ? "blocked_line" : "blocked_motion";
  if (has("no manipulator can carry")) return has("payload") ? "no_manipulator_payload" : "no_manipulator_reach";
  if (has("cannot be continued")) return "path_not_continued";
  if (has("reach") || has("IK")) return "unreachable";
  return "other";
}

// The rotation angle between two orientations and the distance between two origins.
bool same_pose(const Pose& a, const Pose& b) {
  const Pose d = a.inverse_times(b);
  const double angle = 2.0 * std::acos(std::min(1.0, std::abs(d.rotation().w())));
  return d.translation().norm() < 1e-6 && angle < 1e-6;
}

Outcome run_cell(const Prepared& prep, bool physics, const fs::path& dir) {
  centric::app::RunOptions options;
  options.scene = prep.file;
  options.out = (dir / ("out" + std::to_string(prep.spec.number) + (physics ? "p" : "k"))).string();
  options.quiet = true;
  options.collisions_every = 1;
  options.physics = physics;
  centric::app::RunReport report;
  std::ostringstream out, err;
  const int code = centric::app::run_scene(options, out, err, &report);
  Outcome o;
  o.cell = prep.spec.number;
  o.physics = physics;
  o.feasible = prep.feasible;
  o.pieces = prep.pieces;
  o.succeeded = code == centric::app::exit_ok && report.succeeded;
  o.error = report.error.empty() ? err.str() : report.error;
  // The scene file's folder is temporary: name the file alone ("cell7.yaml:19:5: ...").
  for (std::size_t at; (at = o.error.find(dir.string() + "/")) != std::string::npos;)
    o.error.erase(at, dir.string().size() + 1);
  if (!o.succeeded) o.kind = classify(o.error);
  for (std::size_t i = 0; i < prep.gripper_start.size(); ++i) {
    const auto it = report.final_poses.find(centric::bench::gripper_name(static_cast<int>(i)));
    o.moved = o.moved || (it != report.final_poses.end() && !same_pose(prep.gripper_start[i], it->second));
  }
  o.collided = report.collision_check && !report.collision_check->collisions.empty();
  o.violated = report.limit_violations > 0;
  o.plan_ms = 1e3 * report.planning_wall_s / std::max(1, prep.pieces);
  return o;
}

}  // namespace

namespace {

struct Totals {
  int cells = 0, succeeded = 0, refused = 0, failed_after = 0, collisions = 0, violations = 0, feasible = 0,
      feasible_succeeded = 0;
  std::vector<double> plan_ms;
  std::map<std::string, int> kinds;
  std::map<std::string, std::string> examples;  // kind -> "cell K: error" of its first run

  void add(const Outcome& o) {
    ++cells;
    if (o.succeeded) ++succeeded;
    else if (o.moved) ++failed_after;
    else ++refused;
    collisions += o.collided;
    violations += o.violated;
    feasible += o.feasible;
    feasible_succeeded += o.feasible && o.succeeded;
    plan_ms.push_back(o.plan_ms);
    if (o.succeeded) return;
    std::string kind = (o.moved ? "after_motion/" : "before_motion/") + o.kind;
    if (!o.feasible) kind += " (infeasible)";
    if (kinds[kind]++ > 0) return;
    // The first of each kind, cut short: `--only K` tells the rest.
    std::string error = o.error.size() > 400 ? o.error.substr(0, 400) + " ..." : o.error;
    examples[kind] = "cell " + std::to_string(o.cell) + ": " + error;
  }
};

std::string json_string(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    if (c == '\n') {
      r += "\\n";
      continue;
    }
    if (static_cast<unsigned char>(c) < 0x20) continue;
    r += c;
  }
  return r + "\"";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string totals_json(const Totals& t) {
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "{\"cells\": %d, \"succeeded\": %d, \"refused_before_motion\": %d, \"failed_after_motion\": %d, "
                "\"collisions\": %d, \"limit_violations\": %d, \"feasible\": %d, \"succeeded_feasible\": %d, "
                "\"success_rate_feasible\": %.4f, \"plan_ms_per_pick_median\": %.2f",
                t.cells, t.succeeded, t.refused, t.failed_after, t.collisions, t.violations, t.feasible,
                t.feasible_succeeded, t.feasible ? static_cast<double>(t.feasible_succeeded) / t.feasible : 0.0,
                median(t.plan_ms));
  std::string s = buf;
  s += ", \"failure_kinds\": {";
  const char* sep = "";
  for (const auto& [kind, n] : t.kinds) {
    s.append(sep).append(json_string(kind)).append(": ").append(std::to_string(n));
    sep = ", ";
  }
  s += "}, \"failure_examples\": {";
  sep = "";
  for (const auto& [kind, e] : t.examples) {
    s.append(sep).append(json_string(kind)).append(": ").append(json_string(e));
    sep = ", ";
  }
  return s + "}}";
}

void print_line(const Prepared& prep, const Outcome& o) {
  const char* outcome = o.succeeded ? "succeeded" : o.moved ? "failed_after_motion" : "refused_before_motion";
  std::string error = o.error;
  std::replace(error.begin(), error.end(), '\n', ' ');
  std::printf("cell %d seed %u attempt %d %s: %s, %s%s%s%s%s%s\n", o.cell, prep.spec.seed, prep.spec.attempt,
              o.physics ? "physics" : "kinematic", outcome, o.feasible ? "feasible" : "infeasible",
              o.collided ? ", collision" : "", o.violated ? ", limit violation" : "", o.succeeded ? "" : ", ",
              o.kind.c_str(), o.succeeded ? "" : (": " + error).c_str());
  std::fflush(stdout);
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--summary")) o.summary = true;
    else if (!std::strcmp(argv[i], "--cells") && has_value) o.cells = std::max(0, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--physics-cells") && has_value) o.physics_cells = std::max(0, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--seed") && has_value)
      o.seed = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    else if (!std::strcmp(argv[i], "--only") && has_value) o.only = std::max(0, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--keep") && has_value) o.keep = argv[++i];
    else return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: picks [--summary] [--cells N] [--physics-cells M] [--seed S] [--only K] [--keep DIR]\n");
    return 2;
  }
  const fs::path dir = o.keep.empty() ? fs::temp_directory_path() / ("centric-picks-" + std::to_string(::getpid()))
                                      : fs::path(o.keep);
  fs::create_directories(dir);
  Totals kinematic, physics;
  const auto w0 = std::chrono::steady_clock::now();
  const int first = o.only >= 0 ? o.only : 0, end = o.only >= 0 ? o.only + 1 : o.cells;
  for (int k = first; k < end; ++k) {
    const Prepared prep = prepare(o, k, dir);
    const Outcome a = run_cell(prep, false, dir);
    kinematic.add(a);
    if (!o.summary) print_line(prep, a);
    if (o.only >= 0 ? o.physics_cells > 0 : k < o.physics_cells) {
      const Outcome b = run_cell(prep, true, dir);
      physics.add(b);
      if (!o.summary) print_line(prep, b);
    }
    if (o.keep.empty())
      for (const char* suffix : {"k", "p"}) fs::remove_all(dir / ("out" + std::to_string(k) + suffix));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  if (o.keep.empty()) fs::remove_all(dir);
  if (o.summary) {
    std::string s = totals_json(kinematic);
    s.pop_back();
    std::printf("%s, \"seed\": %u, \"wall_s\": %.1f, \"physics\": %s}\n", s.c_str(), o.seed, wall,
                totals_json(physics).c_str());
  } else {
    std::printf("kinematic: %s\nphysics: %s\nwall %.1f s\n", totals_json(kinematic).c_str(),
                totals_json(physics).c_str(), wall);
  }
  return 0;
}
