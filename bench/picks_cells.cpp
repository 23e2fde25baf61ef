#include "picks_cells.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

namespace centric::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRobotRadius = 0.25;  // a base or pedestal (0.3 m square) and a margin, on the floor plan
constexpr double kGap = 0.02;          // boxes keep at least this apart [m]

using Rng = std::mt19937;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// Separating axis test of two boxes' footprints, each grown by half of `gap`.
bool footprints_overlap(const BoxSpec& a, const BoxSpec& b, double gap) {
  const std::array<double, 2> yaws{a.yaw, b.yaw};
  const double dx = b.x - a.x, dy = b.y - a.y;
  for (double yaw : yaws)
    for (int k = 0; k < 2; ++k) {
      const double ax = std::cos(yaw + k * kPi / 2), ay = std::sin(yaw + k * kPi / 2);
      const auto radius = [&](const BoxSpec& s) {
        const double c = std::cos(s.yaw), n = std::sin(s.yaw);
        return 0.5 * (s.sx * std::abs(c * ax + n * ay) + s.sy * std::abs(-n * ax + c * ay)) + 0.5 * gap;
      };
      if (std::abs(dx * ax + dy * ay) > radius(a) + radius(b)) return false;
    }
  return true;
}

// Distance from a point to a box's footprint (0 inside).
double distance_to_footprint(const BoxSpec& b, double x, double y) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double u = c * (x - b.x) + s * (y - b.y), v = -s * (x - b.x) + c * (y - b.y);
  const double du = std::max(0.0, std::abs(u) - 0.5 * b.sx), dv = std::max(0.0, std::abs(v) - 0.5 * b.sy);
  return std::hypot(du, dv);
}

std::vector<RobotSpec> draw_robots(Rng& rng) {
  std::vector<RobotSpec> robots(std::uniform_int_distribution<int>(1, 2)(rng));
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotSpec& r = robots[i];
    if (i == 1) {  // facing the first across the cell
      r.x = uniform(rng, 1.8, 2.4);
      r.y = uniform(rng, -0.3, 0.3);
      r.yaw = kPi;
    }
    if (uniform(rng, 0, 1) < 0.3) r.pedestal = uniform(rng, 0.2, 0.6);
  }
  return robots;
}

// Boxes placed one by one around a random robot's base until none overlaps another or a robot.
bool draw_boxes(Rng& rng, CellSpec& cell) {
  const int count = std::uniform_int_distribution<int>(2, 4)(rng);
  for (int i = 0; i < count; ++i) {
    bool placed = false;
    for (int tries = 0; tries < 200 && !placed; ++tries) {
      BoxSpec b;
      b.sx = uniform(rng, 0.12, 0.4);
      b.sy = uniform(rng, 0.12, 0.4);
      b.sz = uniform(rng, 0.12, 0.4);
      b.mass = uniform(rng, 0.5, 10.0);
      b.near_robot = std::uniform_int_distribution<int>(0, static_cast<int>(cell.robots.size()) - 1)(rng);
      const RobotSpec& r = cell.robots[static_cast<std::size_t>(b.near_robot)];
      const double distance = uniform(rng, 0.45, 1.05), bearing = uniform(rng, -kPi, kPi);
      b.x = r.x + distance * std::cos(bearing);
      b.y = r.y + distance * std::sin(bearing);
      b.yaw = uniform(rng, -kPi, kPi);
      placed = std::none_of(cell.robots.begin(), cell.robots.end(),
                            [&](const RobotSpec& o) { return distance_to_footprint(b, o.x, o.y) < kRobotRadius; }) &&
               std::none_of(cell.boxes.begin(), cell.boxes.end(),
                            [&](const BoxSpec& o) { return footprints_overlap(b, o, kGap); });
      if (placed) cell.boxes.push_back(b);
    }
    if (!placed) return false;
  }
  return true;
}

std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

}  // namespace

std::string robot_name(int i) { return fmt("r%.0f", i + 1.0); }
std::string gripper_name(int i) { return robot_name(i) + "_cup"; }

CellSpec generate_cell(std::uint32_t seed, int number, int attempt) {
  std::seed_seq seq{seed, static_cast<std::uint32_t>(number)};
  Rng rng(seq);
  CellSpec cell;
  for (int a = 0; a <= attempt; ++a) {
    do {
      cell = CellSpec{};
      cell.robots = draw_robots(rng);
    } while (!draw_boxes(rng, cell));
  }
  cell.number = number;
  cell.seed = seed;
  cell.attempt = attempt;
  return cell;
}

std::string scene_yaml(const CellSpec& cell) {
  std::string y = "scene: picks-" + std::to_string(cell.number) + "\ncollisions: {policy: plan}\nrobots:\n";
  for (std::size_t i = 0; i < cell.robots.size(); ++i) {
    const RobotSpec& r = cell.robots[i];
    y += "  - name: " + robot_name(static_cast<int>(i)) + "\n    model: ur10e\n";
    y += fmt("    base: {xyz: [%.4f, %.4f, %.4f], rpy: [0, 0, %.6f]}\n", r.x, r.y, r.pedestal, r.yaw);
    y += "    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]\n";
  }
  y += "grippers:\n";
  for (std::size_t i = 0; i < cell.robots.size(); ++i)
    y += "  - {name: " + gripper_name(static_cast<int>(i)) + ", kind: vacuum, mount: " +
         robot_name(static_cast<int>(i)) +
         ", tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12, grip_force: 300}\n";
  bool pedestals = false;
  for (std::size_t i = 0; i < cell.robots.size(); ++i) {
    const RobotSpec& r = cell.robots[i];
    if (r.pedestal <= 0) continue;
    if (!pedestals) y += "fixtures:\n";
    pedestals = true;
    y += "  - name: pedestal" + std::to_string(i + 1) + "\n";
    y += fmt("    pose: {xyz: [%.4f, %.4f, %.4f], rpy: [0, 0, %.6f]}\n", r.x, r.y, 0.5 * r.pedestal, r.yaw);
    y += fmt("    shapes: [{box: [0.3, 0.3, %.4f]}]\n", r.pedestal);
  }
  y += "workpieces:\n";
  for (std::size_t i = 0; i < cell.boxes.size(); ++i) {
    const BoxSpec& b = cell.boxes[i];
    y += "  - {name: box" + std::to_string(i + 1) + fmt(", size: [%.4f, %.4f, %.4f]", b.sx, b.sy, b.sz) +
         fmt(", mass: %.3f", b.mass) +
         fmt(", pose: {xyz: [%.4f, %.4f, %.4f], rpy: [0, 0, %.6f]}}\n", b.x, b.y, 0.5 * b.sz, b.yaw);
  }
  y += "task:\n";
  if (cell.boxes.size() == 4)
    y += "  - parallel:\n      - move: {frame: box1/bottom, onto: box2/top}\n"
         "      - move: {frame: box3/bottom, onto: box4/top}\n";
  else
    y += "  - move: {frame: box1/bottom, onto: box2/top}\n";
  return y;
}

}  // namespace centric::bench
