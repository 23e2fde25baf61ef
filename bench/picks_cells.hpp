// The random cells of bench/picks.cpp (issue 24): one or two UR10e with vacuum cups, on the
// floor or on a pedestal, and two to four boxes around them; the task puts box1 on box2 (and
// box3 on box4 at the same time where there are four). Each cell comes from its own seeded
// std::mt19937, so a cell is reproduced by its number and the bench's seed alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace centric::bench {

struct RobotSpec {
  double x = 0, y = 0, yaw = 0;  // base on the floor plan
  double pedestal = 0;           // height of the pedestal the base stands on [m]; 0: the floor
};

struct BoxSpec {
  double sx = 0, sy = 0, sz = 0;  // edges [m]
  double mass = 0;                // [kg]
  double x = 0, y = 0, yaw = 0;   // centre on the floor plan, standing on the floor
  int near_robot = 0;             // the robot whose base it was placed around
};

struct CellSpec {
  int number = 0;
  std::uint32_t seed = 0;  // the bench's seed; the cell's generator is seeded with {seed, number}
  int attempt = 0;         // how many generated layouts came before this one (0: the first)
  std::vector<RobotSpec> robots;
  std::vector<BoxSpec> boxes;
};

/// Cell `number` of the bench run seeded with `seed`; `attempt` > 0 draws the next layout of the
/// same generator (for a layout the scene refuses as written).
CellSpec generate_cell(std::uint32_t seed, int number, int attempt = 0);

/// The cell as a scene file's text (collision policy `plan`, the task inline).
std::string scene_yaml(const CellSpec& cell);

/// Robot i's name and its gripper's: "r1"/"r1_cup", "r2"/"r2_cup".
std::string robot_name(int i);
std::string gripper_name(int i);

}  // namespace centric::bench
