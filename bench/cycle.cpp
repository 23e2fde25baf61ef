// Cycle time with blends: a scene's task on its cell, once with every blend 0 (the robots stop
// at every goal) and once with the scene's blends (`control: blend` and the moves' own), run as
// fast as possible in SimControl, every control cycle of every robot recorded.
//
// Reported per scene: the control time of each run, the blends (corners passed, exact stops,
// the planned saving) and, for both runs, the joint limits checked at every cycle (limit
// violations: cycles where a joint's velocity, acceleration or jerk, as the change of
// acceleration over a cycle, exceeds the model's limit by more than 1e-9 of it). The deviation:
// the farthest a moved point strayed from a corner while off the programmed path, as a share of
// the corner's radius (summary.json's blends.max_deviation_over_radius).
//
// The lower bound. From the stop-and-go run, each robot's via points are where it rests (a
// corner: at rest for less than 20 ms; a stop the task needs, a grip, a release, waiting for
// the other robot: longer). Between two needed stops, each joint alone needs at least the sum,
// over the runs in which it moves one way, of the time-optimal rest-to-rest time over that run's
// distance (it may pass the via points inside a run at any speed, but must stop where it turns
// back); the robot needs at least the largest of its joints'. Summed over the stretches that is
// a lower bound of the robot's moving time through the same via points within the same joint
// limits (it ignores the Cartesian limits of lines and the joints' synchronization, so it is
// not reachable), against which the blended run's moving time is set as a ratio.
//
// Each run is made in a process of its own, as `centric run` makes it: the searches around
// obstacles draw from one process-wide random sequence (path_planning_process.hpp), so a run
// after another in the same process may plan other detours.
//
// Usage: cycle [--summary] [--scene NAME=FILE]...  (default: stacking and palletizing)
#include "centric/control/sim_control.hpp"
#include "centric/motion/axis_profile.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#ifndef CENTRIC_SOURCE_DIR
#define CENTRIC_SOURCE_DIR "."
#endif

namespace {

using centric::JointLimits;
using centric::JointVector;
using centric::scene::SceneDescription;

// Every robot's commanded state at every cycle.
struct Recording {
  std::vector<std::vector<centric::RobotState>> states;  // [robot][cycle]
  std::vector<std::vector<JointLimits>> limits;          // [robot][joint]
  double cycle = 1e-3;
};

struct RunResult {
  bool succeeded = false;
  std::string reason;
  double sim_s = 0.0;
  centric::BlendTotals blends;
  Recording recording;
};

void zero_blends(std::vector<centric::scene::TaskStep>& steps) {
  for (auto& s : steps) {
    if (auto* move = std::get_if<centric::scene::MoveStep>(&s.step)) move->blend = 0.0;
    if (auto* seq = std::get_if<centric::scene::SequenceStep>(&s.step)) zero_blends(seq->steps);
    if (auto* par = std::get_if<centric::scene::ParallelStep>(&s.step)) zero_blends(par->steps);
  }
}

RunResult run(SceneDescription d, bool blends) {
  if (!blends) {
    d.control.blend = 0.0;
    zero_blends(d.task);
  }
  centric::scene::SceneCell scene(d);
  centric::scene::Task task = scene.make_task();
  centric::SimControl& control = scene.control();
  RunResult r;
  r.recording.cycle = control.cycle();
  std::vector<const centric::Robot*> robots;
  for (const auto& robot : scene.robots()) {
    robots.push_back(robot.get());
    r.recording.limits.push_back(centric::joint_limits(robot->model()));
  }
  r.recording.states.resize(robots.size());
  std::mutex mutex;
  const int observer = control.on_cycle([&](double) {
    std::lock_guard lock(mutex);
    for (std::size_t i = 0; i < robots.size(); ++i) r.recording.states[i].push_back(control.state(*robots[i]));
  });
  const double t0 = control.now();
  task.root->execute();
  task.root->wait();
  control.wait_idle();
  control.remove_cycle_observer(observer);
  r.sim_s = control.now() - t0;
  r.blends = scene.cell().blends();
  r.succeeded = task.root->status() == centric::CommandStatus::succeeded;
  r.reason = task.root->reason();
  return r;
}

// Cycles at which some joint of some robot exceeds a limit.
long violations(const Recording& rec) {
  long n = 0;
  for (std::size_t r = 0; r < rec.states.size(); ++r) {
    const auto& s = rec.states[r];
    for (std::size_t k = 1; k < s.size(); ++k) {
      bool over = false;
      for (std::size_t j = 0; j < rec.limits[r].size(); ++j) {
        const auto i = static_cast<Eigen::Index>(j);
        const JointLimits& l = rec.limits[r][j];
        const double jerk = std::abs(s[k].qdd[i] - s[k - 1].qdd[i]) / rec.cycle;
        over = over || std::abs(s[k].qd[i]) > l.velocity * (1 + 1e-9) ||
               std::abs(s[k].qdd[i]) > l.acceleration * (1 + 1e-9) || jerk > l.jerk * (1 + 1e-9);
      }
      n += over ? 1 : 0;
    }
  }
  return n;
}

bool at_rest(const centric::RobotState& s) { return s.qd.cwiseAbs().maxCoeff() <= 1e-9; }

// [s] the robot's time in motion.
double moving_time(const Recording& rec, std::size_t robot) {
  long n = 0;
  for (const auto& s : rec.states[robot]) n += at_rest(s) ? 0 : 1;
  return static_cast<double>(n) * rec.cycle;
}

// A joint's least time through `values` (rest at both ends): it stops only where it turns.
double joint_bound(const std::vector<double>& values, const JointLimits& l) {
  double total = 0.0;
  std::size_t from = 0;
  int direction = 0;
  for (std::size_t k = 1; k < values.size(); ++k) {
    const double d = values[k] - values[k - 1];
    const int sign = d > 1e-9 ? 1 : d < -1e-9 ? -1 : 0;
    if (sign == 0) continue;
    if (direction != 0 && sign != direction) {
      total += centric::time_optimal_duration(values[from], values[k - 1], l);
      from = k - 1;
    }
    direction = sign;
  }
  return total + centric::time_optimal_duration(values[from], values.back(), l);
}

// The lower bound of the robot's moving time through the stop-and-go run's via points.
double lower_bound(const Recording& rec, std::size_t robot) {
  const auto& s = rec.states[robot];
  const auto needed_stop = static_cast<std::size_t>(std::lround(0.02 / rec.cycle));
  std::vector<std::vector<JointVector>> stretches(1);
  for (std::size_t k = 0; k < s.size();) {
    if (!at_rest(s[k])) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < s.size() && at_rest(s[end])) ++end;
    stretches.back().push_back(s[k].q);
    if (end - k >= needed_stop) stretches.push_back({s[k].q});
    k = end;
  }
  double total = 0.0;
  for (const auto& via : stretches) {
    if (via.size() < 2) continue;
    double slowest = 0.0;
    for (std::size_t j = 0; j < rec.limits[robot].size(); ++j) {
      std::vector<double> values;
      for (const JointVector& q : via) values.push_back(q[static_cast<Eigen::Index>(j)]);
      slowest = std::max(slowest, joint_bound(values, rec.limits[robot][j]));
    }
    total += slowest;
  }
  return total;
}

// What one run's process reports to the bench.
struct RunFigures {
  double sim_s = 0.0;
  centric::BlendTotals blends;
  long violations = 0;
  std::vector<double> moving_s, bound_s;  // per robot
};

// The run in a child process: its figures through a pipe (exit 1 with the reason if it failed).
RunFigures run_in_child(const SceneDescription& d, bool blends, const std::string& name) {
  int fds[2];
  if (pipe(fds) != 0) {
    std::perror("cycle: pipe");
    std::exit(2);
  }
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const RunResult r = run(d, blends);
    if (!r.succeeded) {
      std::fprintf(stderr, "cycle: %s (%s) failed: %s\n", name.c_str(), blends ? "blended" : "stop and go",
                   r.reason.c_str());
      _exit(1);
    }
    std::ostringstream text;
    text.precision(17);
    text << r.sim_s << ' ' << r.blends.blended << ' ' << r.blends.exact_stops << ' ' << r.blends.saved_s << ' '
         << r.blends.max_deviation_share << ' ' << violations(r.recording);
    for (std::size_t i = 0; i < r.recording.states.size(); ++i)
      text << ' ' << moving_time(r.recording, i) << ' ' << lower_bound(r.recording, i);
    const std::string out = text.str();
    const ssize_t written = write(fds[1], out.data(), out.size());
    _exit(written == static_cast<ssize_t>(out.size()) ? 0 : 2);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::exit(1);
  std::istringstream in(text);
  RunFigures f;
  unsigned long long blended = 0, exact = 0;
  in >> f.sim_s >> blended >> exact >> f.blends.saved_s >> f.blends.max_deviation_share >> f.violations;
  f.blends.blended = blended;
  f.blends.exact_stops = exact;
  for (double moving, bound; in >> moving >> bound;) {
    f.moving_s.push_back(moving);
    f.bound_s.push_back(bound);
  }
  return f;
}

struct SceneFigures {
  std::string name;
  double blend_m = 0.0;
  RunFigures stop_go, blended;
};

SceneFigures measure(const std::string& name, const std::string& file) {
  const SceneDescription d = centric::scene::load_scene(file);
  SceneFigures f;
  f.name = name;
  f.blend_m = d.control.blend;
  f.stop_go = run_in_child(d, false, name);
  f.blended = run_in_child(d, true, name);
  return f;
}

void print_list(const char* key, const std::vector<double>& v) {
  std::printf("\"%s\": [", key);
  for (std::size_t i = 0; i < v.size(); ++i) std::printf("%s%.3f", i ? ", " : "", v[i]);
  std::printf("]");
}

}  // namespace

int main(int argc, char** argv) {
  bool summary = false;
  std::vector<std::pair<std::string, std::string>> scenes;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--summary")) {
      summary = true;
    } else if (!std::strcmp(argv[i], "--scene") && i + 1 < argc && std::strchr(argv[i + 1], '=')) {
      const std::string arg = argv[++i];
      scenes.emplace_back(arg.substr(0, arg.find('=')), arg.substr(arg.find('=') + 1));
    } else {
      std::fprintf(stderr, "usage: cycle [--summary] [--scene NAME=FILE]...\n");
      return 2;
    }
  }
  if (scenes.empty())
    for (const char* name : {"stacking", "palletizing"})
      scenes.emplace_back(name, std::string(CENTRIC_SOURCE_DIR) + "/scenes/" + name + ".yaml");
  std::vector<SceneFigures> figures;
  try {
    for (const auto& [name, file] : scenes) figures.push_back(measure(name, file));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cycle: %s\n", e.what());
    return 2;
  }
  double deviation = 0.0;
  long limit_violations = 0;
  for (const SceneFigures& f : figures) {
    deviation = std::max(deviation, f.blended.blends.max_deviation_share);
    limit_violations += f.stop_go.violations + f.blended.violations;
  }
  std::printf("{");
  for (const SceneFigures& f : figures) {
    // The lower bound from the stop-and-go run's via points; the blended run's moving time against it.
    double ratio = 0.0;
    for (std::size_t i = 0; i < f.stop_go.bound_s.size() && i < f.blended.moving_s.size(); ++i)
      if (f.stop_go.bound_s[i] > 0.0) ratio = std::max(ratio, f.blended.moving_s[i] / f.stop_go.bound_s[i]);
    std::printf("\"%s_stop_go_s\": %.3f, \"%s_blended_s\": %.3f, \"%s_speedup\": %.3f, \"%s_blend_m\": %g, ",
                f.name.c_str(), f.stop_go.sim_s, f.name.c_str(), f.blended.sim_s, f.name.c_str(),
                f.stop_go.sim_s / f.blended.sim_s, f.name.c_str(), f.blend_m);
    std::printf("\"%s_blends\": {\"blended\": %llu, \"exact_stops\": %llu, \"saved_s\": %.3f}, ", f.name.c_str(),
                static_cast<unsigned long long>(f.blended.blends.blended),
                static_cast<unsigned long long>(f.blended.blends.exact_stops), f.blended.blends.saved_s);
    std::printf("\"%s_moving\": {", f.name.c_str());
    print_list("lower_bound_s", f.stop_go.bound_s);
    std::printf(", ");
    print_list("stop_go_s", f.stop_go.moving_s);
    std::printf(", ");
    print_list("blended_s", f.blended.moving_s);
    std::printf(", \"blended_over_bound\": %.3f}, ", ratio);
  }
  std::printf("\"max_deviation_over_radius\": %.6f, \"limit_violations\": %ld}\n", deviation, limit_violations);
  (void)summary;  // one JSON object either way: the figures are the output
  return 0;
}
