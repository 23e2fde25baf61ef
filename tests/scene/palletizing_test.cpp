// scenes/palletizing.yaml: two KR 210 build a pallet of 26 boxes from two tables, every motion
// checked (the default policy, plan). The crates neither robot carries alone are shared by
// both, each robot at the grip site the scene declares on the crate's top nearer to it; every box ends where the task put it, within 1e-6 m; both robots work, never on the
// same box; an independent CollisionWorld sees no collision at any control cycle; and the
// whole pallet takes well under what one robot alone would need.
#include "centric/command/cell.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/every_cycle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <string>

namespace centric::scene {
namespace {

const std::string kScene = std::string(CENTRIC_SOURCE_DIR) + "/scenes/palletizing.yaml";

// The robots a step's trace names as chosen ("Selection" entries), in order.
std::vector<std::string> chosen(const Command& c) {
  std::vector<std::string> robots;
  for (const DelegationStep& s : c.trace().steps())
    if (s.strategy == "Selection") robots.push_back(s.object);
  return robots;
}

// Frame `a` of one object on frame `b` of another: position and orientation error within 1e-6.
void expect_on(const World& world, const std::string& a, const std::string& b) {
  const FrameGraph& f = world.frames();
  const Pose e = f.lookup(f.id(b), f.id(a));
  EXPECT_LE(e.translation().norm(), 1e-6) << a << " on " << b;
  EXPECT_LE(angular_distance(e, Pose::identity()), 1e-6) << a << " on " << b;
}

class Palletizing : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new SceneCell(load_scene(kScene));
    task_ = new Task(scene_->make_task());
    check_ = new test::EveryCycle(*scene_, {});
    task_->root->execute();
    task_->root->wait();
    scene_->control().wait_idle();
  }
  static void TearDownTestSuite() {
    delete check_;
    delete task_;
    delete scene_;
  }
  static void IsCheckedAndNothingCollidesAtAnyControlCycle();
  static void SucceedsWithEveryBoxWhereTheTaskPutIt();
  static void BothRobotsShareEachCrate();
  static void EveryLightBoxIsTakenByOneRobotAndBothWork();
  static void TheTwoTablesAreWorkedAtOnce();
  static SceneCell* scene_;
  static Task* task_;
  static test::EveryCycle* check_;
};
SceneCell* Palletizing::scene_ = nullptr;
Task* Palletizing::task_ = nullptr;
test::EveryCycle* Palletizing::check_ = nullptr;

void Palletizing::IsCheckedAndNothingCollidesAtAnyControlCycle() {
  EXPECT_EQ(scene_->description().collisions.policy, CollisionPolicy::plan);
  // The whole run, one sample a cycle: about 108 s at 1 kHz (119 s stopping at every corner).
  EXPECT_GT(check_->cycles(), 105000);
  // The picks flow: of 84 corners (24 one-robot picks, 3 each, and the 12 retreats into the next
  // pick of the same robot) at most a few stop, where a blend would collide even at a quarter of
  // its radius.
  const BlendTotals blends = scene_->cell().blends();
  EXPECT_GE(blends.blended, 80u);
  EXPECT_LE(blends.exact_stops, 4u);
  EXPECT_LE(blends.max_deviation_share, 1.0 + 1e-9);
  EXPECT_EQ(check_->collisions(), 0u) << check_->describe();
  EXPECT_GT(check_->clearance(), 0.005) << check_->describe();  // 6.6 mm: the wrists, over crate_a
  EXPECT_LE(check_->velocity_ratio(), 1.0 + 1e-9);
  EXPECT_LE(check_->acceleration_ratio(), 1.0 + 1e-9);
}

void Palletizing::SucceedsWithEveryBoxWhereTheTaskPutIt() {
  ASSERT_EQ(task_->root->status(), CommandStatus::succeeded) << task_->root->reason();
  const World& world = scene_->world();
  ASSERT_EQ(scene_->description().workpieces.size(), 26u);
  expect_on(world, "crate_a/bottom", "pallet/left_half");
  expect_on(world, "crate_b/bottom", "pallet/right_half");
  for (const char* t : {"a", "b"}) {
    const std::string table = t;
    // Boxes 7..12 onto the crate's slots, then 1..6 onto them (the file's order).
    for (int k = 0; k < 6; ++k) {
      const std::string lower = table + std::to_string(7 + k), upper = table + std::to_string(1 + k);
      expect_on(world, lower + "/bottom", "crate_" + table + "/slot" + std::to_string(k + 1));
      expect_on(world, upper + "/bottom", lower + "/top");
      EXPECT_EQ(world.parent_object(world.object(upper)), &world.object(lower)) << upper << " rests on " << lower;
    }
  }
  for (const auto& g : scene_->grippers()) EXPECT_FALSE(g->holding()) << g->name();
}

void Palletizing::BothRobotsShareEachCrate() {
  for (int i = 0; i < 2; ++i) {
    const Command& crate = *task_->steps[static_cast<std::size_t>(i)].command;
    EXPECT_THAT(chosen(crate), ::testing::UnorderedElementsAre("left", "right")) << crate.trace().to_text();
    // From above, at the two sites declared on its top (the derived ones are off), each robot
    // at the one nearer to it: half the crate at each cup, none of it beyond.
    EXPECT_THAT(crate.trace().to_text(),
                ::testing::HasSubstr("no single manipulator can carry it; shared by left+left_cup at grip_top_nx and "
                                     "right+right_cup at grip_top_px"));
  }
}

void Palletizing::EveryLightBoxIsTakenByOneRobotAndBothWork() {
  std::map<std::string, int> boxes_per_robot;
  int moves = 0;
  for (const TaskEntry& e : task_->steps) {
    if (e.is_block || e.depth == 0) continue;  // the crates are the top-level moves
    const auto robots = chosen(*e.command);
    ASSERT_EQ(robots.size(), 1u) << e.text << ": " << e.command->trace().to_text();
    ++boxes_per_robot[robots.front()];
    ++moves;
  }
  EXPECT_EQ(moves, 24);
  EXPECT_GE(boxes_per_robot["left"], 8);
  EXPECT_GE(boxes_per_robot["right"], 8);
}

void Palletizing::TheTwoTablesAreWorkedAtOnce() {
  // The parallel blocks' sequences overlap in time: the whole run (about 118 s) takes far less
  // than the crates (about 21 s) and the 24 boxes one after the other (about 7.5 s each).
  const double total = scene_->control().now();
  EXPECT_LT(total, 130.0);
  EXPECT_GT(total, 60.0);
  EXPECT_GT(scene_->cell().planning().commands, 26u * 8u);  // every pick's steps were planned
}

// One test, so that the cell is run once: each test of a suite runs in its own process under
// CTest, and the checked run costs about 15 s.
TEST_F(Palletizing, BuildsThePalletCheckedAtEveryCycle) {
  {
    SCOPED_TRACE("IsCheckedAndNothingCollidesAtAnyControlCycle");
    IsCheckedAndNothingCollidesAtAnyControlCycle();
  }
  {
    SCOPED_TRACE("SucceedsWithEveryBoxWhereTheTaskPutIt");
    SucceedsWithEveryBoxWhereTheTaskPutIt();
  }
  {
    SCOPED_TRACE("BothRobotsShareEachCrate");
    BothRobotsShareEachCrate();
  }
  {
    SCOPED_TRACE("EveryLightBoxIsTakenByOneRobotAndBothWork");
    EveryLightBoxIsTakenByOneRobotAndBothWork();
  }
  {
    SCOPED_TRACE("TheTwoTablesAreWorkedAtOnce");
    TheTwoTablesAreWorkedAtOnce();
  }
}

}  // namespace
}  // namespace centric::scene
