// Blends across the motion commands of a Sequence: the first hands its robot over to the next
// where its point enters the radius, so the robot passes the corner without stopping. Every
// transition kind (lin/ptp into lin/ptp) keeps the joint limits at every control cycle, cuts the
// corner within the radius, never stops there and is faster than stop-and-go; the outcomes are
// still judged in order, a cancel stops within limits, and undo returns through the corner.
#include "centric/command/command_history.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/command/motion_monitor.hpp"
#include "centric/command/processing_strategy.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/world/workpiece.hpp"

#include "command/stacking_cell.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <tuple>
#include <vector>

namespace centric {
namespace {

using test_support::poses_near;
using test_support::StackingCell;

constexpr double kDt = 1e-3;
constexpr double kRadius = 0.05;

// Every cycle's commanded state of the robot and where box1's bottom is.
struct Recording {
  struct Sample {
    double t;
    RobotState state;
    Eigen::Vector3d point;
  };
  std::mutex mutex;
  std::vector<Sample> samples;

  explicit Recording(StackingCell& c) {
    const FrameId bottom = c.box1->frame("bottom");
    c.control->on_cycle([this, &c, bottom](double t) {
      Sample s{t, c.control->state(c.robot), c.world.frames().world_pose(bottom).translation()};
      std::lock_guard lock(mutex);
      samples.push_back(std::move(s));
    });
  }
};

// The corner P1 0.25 m beside the start, the end P2 0.2 m below the corner (box1's bottom, world).
struct Corner {
  Pose start, p1, p2;
  explicit Corner(StackingCell& c) {
    start = c.world.frames().world_pose(c.box1->frame("bottom"));
    p1 = Pose::from_translation(0.25, 0.0, 0.0) * start;
    p2 = Pose::from_translation(0.0, 0.0, -0.2) * p1;
  }
};

MotionGoal goal(MotionKind kind, StackingCell& c, const Pose& X_W) {
  CommandableObject world = c.cell->frame("world");
  return kind == MotionKind::lin ? lin(world, X_W) : ptp(world, X_W);
}

std::shared_ptr<Sequence> corner_sequence(StackingCell& c, const Corner& k, MotionKind a, MotionKind b, double radius) {
  auto bottom = c.cell->object("box1").frame("bottom");
  return Sequence::make({MotionCommand::make(bottom, goal(a, c, k.p1).with_blend(radius)),
                         MotionCommand::make(bottom, goal(b, c, k.p2))});
}

// Distance of x from the segment a-b.
double from_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double s = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (x - (a + s * d)).norm();
}

// The worst ratio of |qd|, |qdd|, |jerk| to their limits over all cycles (<= 1: kept).
double worst_limit_ratio(const std::vector<Recording::Sample>& s, const std::vector<JointLimits>& lim) {
  double worst = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k)
    for (std::size_t i = 0; i < lim.size(); ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      worst = std::max({worst, std::abs(s[k].state.qd[j]) / lim[i].velocity,
                        std::abs(s[k].state.qdd[j]) / lim[i].acceleration,
                        std::abs(s[k].state.qdd[j] - s[k - 1].state.qdd[j]) / kDt / lim[i].jerk});
    }
  return worst;
}

double sequence_time(MotionKind a, MotionKind b, double radius) {
  StackingCell c;
  const Corner k(c);
  auto seq = corner_sequence(c, k, a, b, radius);
  seq->execute();
  EXPECT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  c.control->wait_idle();
  return c.control->now();
}

std::string kind_name(const ::testing::TestParamInfo<std::tuple<MotionKind, MotionKind>>& kinds) {
  return std::string(to_string(std::get<0>(kinds.param))) + "_into_" + to_string(std::get<1>(kinds.param));
}

class EveryTransition : public ::testing::TestWithParam<std::tuple<MotionKind, MotionKind>> {};

TEST_P(EveryTransition, PassesTheCornerWithinTheRadiusAndTheLimitsWithoutStopping) {
  const auto [a, b] = GetParam();
  StackingCell c;
  const Corner k(c);
  Recording run(c);
  auto seq = corner_sequence(c, k, a, b, kRadius);
  seq->execute();
  ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  c.control->wait_idle();
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.p2, 1e-6));
  const auto& second = *std::static_pointer_cast<MotionCommand>(seq->children()[1]);
  EXPECT_NE(second.trace().to_text().find("blended from the motion before"), std::string::npos) << second.trace().to_text();
  std::lock_guard lock(run.mutex);
  const std::vector<Recording::Sample>& s = run.samples;
  EXPECT_LE(worst_limit_ratio(s, joint_limits(c.robot.model())), 1.0 + 1e-9);
  const Eigen::Vector3d p0 = k.start.translation(), p1 = k.p1.translation(), p2 = k.p2.translation();
  double closest = 1e9, slowest_inside = 1e9, off_line = 0.0, outside_after = 0.0;
  bool passed = false;  // the point was within the radius of the corner and left it again
  for (const Recording::Sample& x : s) {
    const double r = (x.point - p1).norm();
    closest = std::min(closest, r);
    if (r < kRadius) {
      slowest_inside = std::min(slowest_inside, x.state.qd.norm());
      passed = true;
      continue;
    }
    // Outside the radius the path is the one programmed: the line before the corner, the line after.
    if (!passed && a == MotionKind::lin) off_line = std::max(off_line, from_segment(x.point, p0, p1));
    if (passed && b == MotionKind::lin) outside_after = std::max(outside_after, from_segment(x.point, p1, p2));
  }
  EXPECT_GT(closest, 1e-4);          // the corner was cut ...
  EXPECT_LT(closest, kRadius);       // ... within the radius
  EXPECT_GT(slowest_inside, 0.02);   // [rad/s] and the robot never stopped there
  EXPECT_LE(off_line, 1e-6);
  EXPECT_LE(outside_after, 1e-6);
  // Faster than stop-and-go, the same motions with blend 0.
  EXPECT_LT(c.control->now(), sequence_time(a, b, 0.0) - 0.02);
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryTransition,
                         ::testing::Values(std::tuple{MotionKind::lin, MotionKind::lin},
                                           std::tuple{MotionKind::lin, MotionKind::ptp},
                                           std::tuple{MotionKind::ptp, MotionKind::lin},
                                           std::tuple{MotionKind::ptp, MotionKind::ptp}),
                         kind_name);

// A line lies within the radius of the corner wherever the transition is: the moved point
// never strays farther from the programmed corner than the radius.
TEST(Blends, ALineIntoALineKeepsWithinTheRadiusOfTheCorner) {
  StackingCell c;
  const Corner k(c);
  Recording run(c);
  auto seq = corner_sequence(c, k, MotionKind::lin, MotionKind::lin, kRadius);
  seq->execute();
  ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  c.control->wait_idle();
  std::lock_guard lock(run.mutex);
  const Eigen::Vector3d p0 = k.start.translation(), p1 = k.p1.translation(), p2 = k.p2.translation();
  double worst = 0.0;  // distance from the programmed path beyond what the radius allows
  for (const Recording::Sample& x : run.samples) {
    const double off = std::min(from_segment(x.point, p0, p1), from_segment(x.point, p1, p2));
    if ((x.point - p1).norm() >= kRadius) worst = std::max(worst, off);
  }
  EXPECT_LE(worst, 1e-6);
}

// Commands addressed to different frames blend too (box1's bottom, then the gripper's TCP:
// the same robot's motions), and a grip or a wait between two motions is an exact stop.
TEST(Blends, AcrossFramesTheyBlendAndAWaitBetweenIsAnExactStop) {
  StackingCell c;
  const Corner k(c);
  auto bottom = c.cell->object("box1").frame("bottom");
  auto tcp = c.cell->object("gripper").frame("tcp");
  const Pose X_bottom_tcp = c.world.frames().lookup(c.box1->frame("bottom"), c.gripper.tcp());
  auto first = MotionCommand::make(bottom, goal(MotionKind::lin, c, k.p1).with_blend(kRadius));
  auto second = MotionCommand::make(tcp, goal(MotionKind::lin, c, k.p2 * X_bottom_tcp).with_blend(kRadius));
  auto pause = WaitCommand::make(*c.cell, 0.2);
  auto third = MotionCommand::make(bottom, goal(MotionKind::lin, c, k.p1).with_blend(kRadius));
  Recording run(c);
  auto seq = Sequence::make({first, second, pause, third});
  seq->execute();
  ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  c.control->wait_idle();
  EXPECT_NE(second->trace().to_text().find("blended from the motion before"), std::string::npos) << second->trace().to_text();
  EXPECT_EQ(third->trace().to_text().find("blended"), std::string::npos) << third->trace().to_text();
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.p1, 1e-6));
  EXPECT_FALSE(c.control->state(c.robot).moving);
  // The wait is spent at rest at P2: the second motion's blend had no motion to blend into.
  std::lock_guard lock(run.mutex);
  int longest = 0, at_rest = 0;
  for (const Recording::Sample& x : run.samples) {
    if (x.state.qd.norm() > 1e-9 || (x.point - k.p2.translation()).norm() > 1e-6) {
      at_rest = 0;
      continue;
    }
    longest = std::max(longest, ++at_rest);
  }
  EXPECT_GE(longest, 199);
}

// The cell's guard checks every motion (no clearance asked); `appearing`: obstacles that may
// appear while motions run.
void guard(StackingCell& c, std::vector<std::string> appearing = {}) {
  MotionGuardOptions options;
  options.collision.clearance = 0.0;
  c.cell->set_motion_guard(std::make_shared<MotionGuard>(c.world, std::vector<const Robot*>{&c.robot},
                                                         std::vector<const Gripper*>{&c.gripper}, options,
                                                         std::move(appearing)));
}

// A strategy of the program's own (as a pick is) that notes whether the robot still moved when
// the motion reached it.
class Noting final : public ProcessingStrategy {
 public:
  explicit Noting(StackingCell& c) : c_(c) {}
  std::string name() const override { return "Noting"; }
  std::string accepts() const override { return "anything"; }
  void process(const CommandableObject& object, Command& command) override {
    robot_moved = c_.control->state(c_.robot).moving;
    ++count;
    refuse(object, *this, command, "noted, not moved");
  }
  std::atomic<int> count{0};
  std::atomic<bool> robot_moved{true};

 private:
  StackingCell& c_;
};

// box1 to the corner with a blend, then box2 (handled by Noting) somewhere.
struct ToANotingStrategy {
  StackingCell c;
  const Corner k{c};
  std::shared_ptr<Noting> noting = std::make_shared<Noting>(c);
  std::shared_ptr<MotionCommand> first, second;
  ToANotingStrategy() {
    c.cell->object("box2").set_strategy(noting);
    first = MotionCommand::make(c.cell->object("box1").frame("bottom"), goal(MotionKind::lin, c, k.p1).with_blend(kRadius));
    second = MotionCommand::make(c.cell->object("box2"), goal(MotionKind::lin, c, k.p2));
  }
};

// A motion started early whose addressee does not hand it to a robot that takes over reaches
// its strategy only once the motion before has ended: a blend never starts a pick early.
TEST(Blends, AMotionForAnotherStrategyWaitsForTheOneBefore) {
  ToANotingStrategy t;
  auto& [c, k, noting, first, second] = t;
  auto seq = Sequence::make({first, second});
  seq->execute();
  EXPECT_EQ(seq->wait(), CommandStatus::failed);
  EXPECT_EQ(first->status(), CommandStatus::succeeded);
  EXPECT_EQ(noting->count.load(), 1);
  EXPECT_FALSE(noting->robot_moved.load());
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.p1, 1e-6));  // an exact stop
  EXPECT_TRUE(test_support::throws<CommandFailed>([&] { seq->get(); }, {"child 2 of 2", "noted, not moved"}));
}

// Cancelled while it waits for the motion before, a motion never reaches its strategy.
TEST(Blends, AWaitingMotionCancelledNeverRuns) {
  ToANotingStrategy t;
  auto& [c, k, noting, first, second] = t;
  second->observe([&](const Command& s) {
    if (s.status() == CommandStatus::running) second->cancel();  // started early, waiting
  });
  auto seq = Sequence::make({first, second});
  seq->execute();
  EXPECT_EQ(seq->wait(), CommandStatus::failed);
  EXPECT_EQ(first->status(), CommandStatus::succeeded);
  EXPECT_EQ(second->status(), CommandStatus::cancelled);
  EXPECT_NE(second->reason().find("waiting for the motion before it"), std::string::npos) << second->reason();
  c.control->wait_idle();
  EXPECT_EQ(noting->count.load(), 0);
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.p1, 1e-6));
}

// With the guard checking, a blend whose cut corner would take box1 into a post below the
// first line is refused at its radius; a smaller one keeps clear, or the robot stops exactly.
// The exact path keeps 3 cm above the post and 2 cm beside it; nothing collides.
TEST(Blends, ABlendThatWouldCollideIsRefusedAndTheRunKeepsClear) {
  StackingCell c;
  const Corner k(c);
  const Eigen::Vector3d p1 = k.p1.translation();
  const double e = 0.15 * std::sqrt(2.0);  // box1's half footprint, whatever its yaw
  const Eigen::Vector3d post_size(0.1, 0.3, 0.2);
  c.world.add_object(Workpiece::box("post", post_size, 5.0),
                     Pose::from_translation(p1.x() - e - 0.01 - 0.05, p1.y(), p1.z() - 0.015 - 0.1));
  guard(c);
  // The corner's second line is 0.2 m long: the radius is at most its half.
  auto seq = corner_sequence(c, k, MotionKind::lin, MotionKind::lin, 0.1);
  seq->execute();
  ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  c.control->wait_idle();
  const std::string trace = seq->children()[1]->trace().to_text();
  EXPECT_NE(trace.find("the blend would collide (within 0.1 m: box1 and post"), std::string::npos) << trace;
  EXPECT_EQ(trace.find("blended from the motion before (within 0.1 m"), std::string::npos) << trace;
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.p2, 1e-6));
  const GuardTotals totals = c.cell->motion_guard().totals();
  EXPECT_EQ(totals.refused, 0);  // a refused blend is not a refused motion
}

// A radius beyond half of either motion would leave the first one at once and pass its corner
// far off: it is cut to half the shorter line (0.25 m then 0.2 m here: 0.1 m), and the trace says
// so; the point then passes the corner within that.
TEST(Blends, ARadiusBeyondHalfAMotionIsCutToItAndSaysSo) {
  StackingCell c;
  const Corner k(c);
  guard(c);
  Recording run(c);
  auto seq = corner_sequence(c, k, MotionKind::lin, MotionKind::lin, 1000.0);
  seq->execute();
  ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  c.control->wait_idle();
  const std::string trace = seq->children()[1]->trace().to_text();
  EXPECT_NE(trace.find("blended from the motion before (within 0.1 m of the corner"), std::string::npos) << trace;
  EXPECT_NE(trace.find("the radius asked, 1e+03 m, is more than half of a motion"), std::string::npos) << trace;
  double closest = 1e9;
  for (const Recording::Sample& x : run.samples) closest = std::min(closest, (x.point - k.p1.translation()).norm());
  EXPECT_LE(closest, 0.1);
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.p2, 1e-6));
}

// An obstacle that appears in the blended motion's way (where box1 is to end) has the monitor
// stop it within the limits; taken away again while it brakes, the motion plans again from
// where it stopped and ends at its goal.
TEST(Blends, ABlendedMotionStoppedByTheMonitorPlansAgainFromWhereItStopped) {
  StackingCell c;
  const Corner k(c);
  guard(c, {"blocker"});
  Recording run(c);
  auto seq = corner_sequence(c, k, MotionKind::lin, MotionKind::lin, kRadius);
  std::atomic<int> phase{0};  // 0 before the hand-over, 1 blocked, 2 cleared
  std::atomic<double> blocked_at{-1.0};
  c.control->on_cycle([&](double t) {
    if (phase == 0 && seq->children()[0]->status() == CommandStatus::succeeded) {
      c.world.add_object(Workpiece::box("blocker", {0.1, 0.1, 0.1}, 1.0),
                         Pose::from_translation(0, 0, 0.1) * k.p2);
      blocked_at = t;
      phase = 1;
      c.cell->motion_guard().monitor().world_changed();
    } else if (phase == 1 && t >= blocked_at + 0.02) {
      c.world.remove_object("blocker");
      phase = 2;
      c.cell->motion_guard().monitor().world_changed();
    }
  });
  seq->execute();
  ASSERT_EQ(seq->wait(), CommandStatus::succeeded) << seq->reason();
  c.control->wait_idle();
  const std::string trace = seq->children()[1]->trace().to_text();
  EXPECT_NE(trace.find("blended from the motion before"), std::string::npos) << trace;
  EXPECT_NE(trace.find("stopped: the path became blocked"), std::string::npos) << trace;
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.p2, 1e-6));
  EXPECT_EQ(c.cell->motion_guard().totals().stops, 1);
  std::lock_guard lock(run.mutex);
  EXPECT_LE(worst_limit_ratio(run.samples, joint_limits(c.robot.model())), 1.0 + 1e-9);
  // It came to rest where it stopped, off the goal, before it went on.
  bool rested_short = false;
  for (const Recording::Sample& x : run.samples)
    rested_short = rested_short || (x.t > blocked_at && x.state.qd.norm() <= 1e-9 && (x.point - k.p2.translation()).norm() > 1e-3);
  EXPECT_TRUE(rested_short);
}

// Cancelled during the blend, the robot stops within its limits and the sequence says so.
TEST(Blends, ACancelDuringTheBlendStopsWithinTheLimits) {
  StackingCell c;
  const Corner k(c);
  Recording run(c);
  auto seq = corner_sequence(c, k, MotionKind::lin, MotionKind::lin, kRadius);
  auto second = std::static_pointer_cast<MotionCommand>(seq->children()[1]);
  seq->children()[0]->observe([&](const Command& first) {
    if (first.status() == CommandStatus::succeeded) seq->cancel();  // the cycle the second took over
  });
  seq->execute();
  EXPECT_EQ(seq->wait(), CommandStatus::cancelled) << seq->reason();
  c.control->wait_idle();
  EXPECT_EQ(seq->children()[0]->status(), CommandStatus::succeeded);
  EXPECT_EQ(second->status(), CommandStatus::cancelled);
  EXPECT_FALSE(c.control->state(c.robot).moving);
  std::lock_guard lock(run.mutex);
  EXPECT_LE(worst_limit_ratio(run.samples, joint_limits(c.robot.model())), 1.0 + 1e-9);
  // It stopped short of the goal, not at it.
  EXPECT_GT((c.world.frames().world_pose(c.box1->frame("bottom")).translation() - k.p2.translation()).norm(), 0.01);
}

// Undo of a blended sequence returns through the corner to the start.
TEST(Blends, UndoReturnsThroughTheCornerToTheStart) {
  StackingCell c;
  const Corner k(c);
  CommandHistory h;
  h.execute(corner_sequence(c, k, MotionKind::lin, MotionKind::lin, kRadius));
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.p2, 1e-6));
  Recording run(c);
  h.undo();
  EXPECT_TRUE(poses_near(c.world.frames().world_pose(c.box1->frame("bottom")), k.start, 1e-6));
  std::lock_guard lock(run.mutex);
  double closest = 1e9;
  for (const Recording::Sample& x : run.samples) closest = std::min(closest, (x.point - k.p1.translation()).norm());
  EXPECT_LT(closest, kRadius);  // back along the way it came, past the corner
}

}  // namespace
}  // namespace centric
