// Runs a scene cell's task with an independent check at every control cycle (EveryCycle) and
// expects it done: every `bottom` frame standing on its `top` frame to 1e-6, no collision and no
// joint limit exceeded at any cycle.
#pragma once

#include "centric/scene/scene_cell.hpp"
#include "support/every_cycle.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace centric::test {

inline void run_and_expect_stacked(scene::SceneCell& cell, const std::vector<std::pair<std::string, std::string>>& stacked,
                                   std::vector<std::string> obstacles = {}) {
  scene::Task task = cell.make_task();
  EveryCycle check(cell, std::move(obstacles));
  task.root->execute();
  task.root->wait();
  cell.control().wait_idle();
  ASSERT_EQ(task.root->status(), CommandStatus::succeeded) << task.root->reason();
  const FrameGraph& f = cell.world().frames();
  for (const auto& [top, bottom] : stacked) {
    const Pose e = f.lookup(f.id(top), f.id(bottom));
    EXPECT_LE(e.translation().norm(), 1e-6) << bottom;
    EXPECT_LE(angular_distance(e, Pose::identity()), 1e-6) << bottom;
  }
  EXPECT_GT(check.cycles(), 1000);
  EXPECT_EQ(check.collisions(), 0u) << check.describe();
  EXPECT_LE(check.velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check.acceleration_ratio(), 1.0 + 1e-9);
}

}  // namespace centric::test
