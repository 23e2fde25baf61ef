// Scaling (issue 22): how the cost of `centric run` grows with the length of the task. A cell of
// N small boxes (N = 10, 20, 40, 80) and one UR10e on a 0.4 m pedestal (`--robots 2`: two, 2.6 m
// apart, facing each other, each with its own boxes) that carries every box from the floor on its
// right (y < 0) to a drop frame on its left (y > 0), one after the other, run through centric::app::run_scene as `centric run` does, with the
// default outputs (summary.json, trace.csv, joints.svg, replay.html) into a temporary folder.
//
// Protocol. The boxes (5 cm cubes, 0.5 kg) stand on a 0.1 m grid of the floor 0.45-0.95 m from
// the robot's base; the drop frames are their mirror images in the x axis. The N boxes of a cell
// are the first N of one fixed shuffle of the grid (std::mt19937 seeded 22), so a cell of 80 holds
// the cell of 10 and both spread over the whole half ring. The vacuum cup is 6 cm square; the
// collision policy is `off` (what is measured is the run and its outputs, not path planning among
// 80 boxes 5 cm apart), the scene's defaults otherwise. Every N runs in a fresh process (the
// bench runs itself with `--only-n N`), so its peak RSS is its own:
//   wall_s        run_scene's wall time (load, run, every output written)
//   peak_rss_mb   the child's ru_maxrss (wait4) [MiB]
//   output_mb     the sizes of the files in the output folder [MiB]
//   sim_s         control time of the task
//   wall_per_piece_ratio_80_10   (wall_s[80] / 80) / (wall_s[10] / 10)
//   rss_ratio_80_10              peak_rss_mb[80] / peak_rss_mb[10]
// A run that fails stops the bench with its error (exit 1).
//
// Usage: scaling [--summary] [--robots 1|2] [--only-n N] [--keep DIR]
#include "centric/run_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct Options {
  bool summary = false;
  int robots = 1;
  int only_n = 0;     // > 0: run this cell in this process and print its figures as JSON
  std::string keep;   // keep the scene and outputs here
};

constexpr double kPedestal = 0.4;  // the robots stand on pedestals this high [m]

struct Spot {
  double x = 0, y = 0;
};

// The grid points of the half ring y < 0, 0.45-0.95 m from the origin, in a fixed shuffle.
std::vector<Spot> spots() {
  std::vector<Spot> all;
  for (int i = -9; i <= 9; ++i)
    for (int j = 1; j <= 9; ++j) {
      const Spot s{0.1 * i, -0.1 * j};
      const double r = std::hypot(s.x, s.y);
      if (r >= 0.45 && r <= 0.95 && s.y <= -0.15) all.push_back(s);
    }
  std::mt19937 rng(22);
  std::shuffle(all.begin(), all.end(), rng);
  return all;
}

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

// With two robots the second stands 2.6 m away on the x axis, facing the first, and takes
// every other box of its own half ring (the same spots, turned half way round).
std::string scene_yaml(int n, int robots) {
  const std::vector<Spot> grid = spots();
  std::string y = "scene: scaling-" + std::to_string(n) + "\ncollisions: {policy: off}\nrobots:\n";
  for (int r = 0; r < robots; ++r)
    y += "  - name: r" + std::to_string(r + 1) + "\n    model: ur10e\n" +
         fmt("    base: {xyz: [%.1f, 0, %.2f], rpy: [0, 0, %.15g]}\n", 2.6 * r, kPedestal, r * 3.14159265358979323846) +
         "    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]\n";
  y += "grippers:\n";
  for (int r = 0; r < robots; ++r)
    y += "  - {name: r" + std::to_string(r + 1) + "_cup, kind: vacuum, mount: r" + std::to_string(r + 1) +
         ", tcp: {xyz: [0, 0, 0.1]}, mass: 0.5, size: [0.06, 0.06, 0.1], max_payload: 5, grip_force: 100}\n";
  y += "fixtures:\n";
  for (int r = 0; r < robots; ++r)
    y += "  - {name: pedestal" + std::to_string(r + 1) +
         fmt(", pose: {xyz: [%.1f, 0, %.3f]}, shapes: [{box: [0.3, 0.3, %.2f]}]}\n", 2.6 * r, 0.5 * kPedestal, kPedestal);
  std::string pieces = "workpieces:\n", frames = "frames:\n", task = "task:\n";
  for (int i = 0; i < n; ++i) {
    const int r = i % robots;
    const Spot s = grid[static_cast<std::size_t>(i / robots)];
    const double sign = r == 0 ? 1 : -1, x0 = 2.6 * r;
    const std::string name = std::to_string(i + 1);
    pieces += "  - {name: box" + name + ", size: [0.05, 0.05, 0.05], mass: 0.5, " +
              fmt("pose: {xyz: [%.3f, %.3f, 0.025]}}\n", x0 + sign * s.x, sign * s.y);
    frames += "  - {name: drop" + name + fmt(", xyz: [%.3f, %.3f, 0]}\n", x0 + sign * s.x, -sign * s.y);
    task += "  - move: {frame: box" + name + "/bottom, onto: drop" + name + "}\n";
  }
  if (robots == 1) return y + pieces + frames + task;
  // Two robots: each one's boxes in its own sequence, the two sequences side by side.
  std::string parallel = "task:\n  - parallel:\n";
  for (int r = 0; r < robots; ++r) {
    parallel += "      - sequence:\n";
    for (int i = r; i < n; i += robots)
      parallel += "          - move: {frame: box" + std::to_string(i + 1) + "/bottom, onto: drop" +
                  std::to_string(i + 1) + "}\n";
  }
  return y + pieces + frames + parallel;
}

double folder_mb(const fs::path& dir) {
  double bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) bytes += static_cast<double>(e.file_size());
  return bytes / (1024.0 * 1024.0);
}

// Runs the cell of n boxes here; prints {"n", "wall_s", "sim_s", "output_mb"} or the error.
int run_one(const Options& o) {
  const fs::path dir = o.keep.empty() ? fs::temp_directory_path() / ("centric-scaling-" + std::to_string(::getpid()))
                                      : fs::path(o.keep) / std::to_string(o.only_n);
  fs::create_directories(dir);
  const std::string scene = (dir / "scene.yaml").string();
  std::ofstream(scene) << scene_yaml(o.only_n, o.robots);
  centric::app::RunOptions options;
  options.scene = scene;
  options.out = (dir / "out").string();
  options.quiet = true;
  centric::app::RunReport report;
  std::ostringstream out, err;
  const auto w0 = std::chrono::steady_clock::now();
  const int code = centric::app::run_scene(options, out, err, &report);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double mb = folder_mb(dir / "out");
  if (o.keep.empty()) fs::remove_all(dir);
  if (code != centric::app::exit_ok) {
    std::fprintf(stderr, "scaling: %d boxes: exit %d: %s%s\n", o.only_n, code, report.error.c_str(), err.str().c_str());
    return 1;
  }
  std::printf("{\"n\": %d, \"wall_s\": %.3f, \"sim_s\": %.3f, \"output_mb\": %.2f}\n", o.only_n, wall,
              report.sim_duration_s, mb);
  return 0;
}

struct Figures {
  int n = 0;
  double wall_s = 0, sim_s = 0, output_mb = 0, rss_mb = 0;
};

// This program again with --only-n n, its stdout read back and its peak RSS from wait4.
bool run_child(const Options& o, int n, Figures& f) {
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) return false;
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    ::dup2(pipe_fd[1], STDOUT_FILENO);
    ::close(pipe_fd[0]);
    ::close(pipe_fd[1]);
    const std::string robots = std::to_string(o.robots), only = std::to_string(n);
    std::vector<const char*> args{"scaling", "--robots", robots.c_str(), "--only-n", only.c_str()};
    const std::string keep = o.keep;
    if (!keep.empty()) args.insert(args.end(), {"--keep", keep.c_str()});
    args.push_back(nullptr);
    ::execv("/proc/self/exe", const_cast<char* const*>(args.data()));
    std::_Exit(127);
  }
  ::close(pipe_fd[1]);
  std::string text;
  char buf[512];
  for (ssize_t got; (got = ::read(pipe_fd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(got));
  ::close(pipe_fd[0]);
  int status = 0;
  rusage usage{};
  if (::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  f.n = n;
  f.rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  return std::sscanf(text.c_str(), "{\"n\": %*d, \"wall_s\": %lf, \"sim_s\": %lf, \"output_mb\": %lf}", &f.wall_s,
                     &f.sim_s, &f.output_mb) == 3;
}

std::string json_map(const std::vector<Figures>& all, double Figures::*field, const char* format) {
  std::string s = "{";
  for (const Figures& f : all) {
    if (s.size() > 1) s += ", ";
    s.append("\"").append(std::to_string(f.n)).append("\": ").append(fmt(format, f.*field));
  }
  return s + "}";
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--summary")) o.summary = true;
    else if (!std::strcmp(argv[i], "--robots") && has_value) o.robots = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--only-n") && has_value) o.only_n = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--keep") && has_value) o.keep = argv[++i];
    else return false;
  }
  return (o.robots == 1 || o.robots == 2) && o.only_n >= 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: scaling [--summary] [--robots 1|2] [--only-n N] [--keep DIR]\n");
    return 2;
  }
  if (o.only_n > 0) return run_one(o);
  std::vector<Figures> all;
  for (int n : {10, 20, 40, 80}) {
    Figures f;
    if (!run_child(o, n, f)) {
      std::fprintf(stderr, "scaling: the run of %d boxes failed\n", n);
      return 1;
    }
    all.push_back(f);
    if (!o.summary)
      std::printf("%d boxes: %.1f s simulated, %.2f s wall, %.0f MiB peak RSS, %.1f MiB of outputs\n", n, f.sim_s,
                  f.wall_s, f.rss_mb, f.output_mb);
  }
  const Figures &a = all.front(), &b = all.back();
  std::printf("{\"robots\": %d, \"sim_s\": %s, \"wall_s\": %s, \"peak_rss_mb\": %s, \"output_mb\": %s, "
              "\"wall_per_piece_ratio_80_10\": %.3f, \"rss_ratio_80_10\": %.3f}\n",
              o.robots, json_map(all, &Figures::sim_s, "%.1f").c_str(), json_map(all, &Figures::wall_s, "%.2f").c_str(),
              json_map(all, &Figures::rss_mb, "%.0f").c_str(), json_map(all, &Figures::output_mb, "%.1f").c_str(),
              (b.wall_s / b.n) / (a.wall_s / a.n), b.rss_mb / a.rss_mb);
  return 0;
}
