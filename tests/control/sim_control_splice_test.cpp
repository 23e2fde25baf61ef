// The hand-over in SimControl (continue_with): a running motion continued by a blended one at a
// cycle still to come goes on without a stop, within the limits at every cycle, the first ending
// as succeeded at that cycle; a late, foreign or discontinuous hand-over is refused and nothing
// changes; a stop or a fault of the running motion before the hand-over cancels it.
#include "control_fixture.hpp"

#include "centric/motion/blend.hpp"
#include "centric/motion/time_shift.hpp"

#include "support/test_support.hpp"

#include <cmath>
#include <functional>
#include <future>
#include <mutex>

namespace centric {
namespace {

using control_test::Cell;
using control_test::limits_of;
using control_test::Recorder;
using test_support::throws;

constexpr double kDt = 1e-3;

JointVector goal_one(const JointVector& home) {
  JointVector q = home;
  q[0] += 1.2;
  q[1] -= 0.6;
  q[2] += 0.8;
  return q;
}
JointVector goal_two(const JointVector& home) {
  JointVector q = goal_one(home);
  q[0] += 0.9;
  q[1] += 0.5;
  q[3] -= 0.7;
  return q;
}

// The blend of `first` (running as `running`) into a PTP to `goal` from the cycle after now,
// handed over: the second execution.
Execution hand_over(SimControl& control, const Robot& robot, const Execution& running, const Trajectory& first,
                    const JointVector& goal, double radius) {
  const double at = control.now() + kDt;
  BlendOptions o;
  o.earliest_leave = at - running.start_time();
  const BlendedMotion b = blend_into_ptp(first, goal, radius, limits_of(robot), o);
  EXPECT_GT(b.transition, 0.0);
  const RobotMotion next{&robot, remaining(b.trajectory, o.earliest_leave, kDt)};
  return control.continue_with(running, at, std::span<const RobotMotion>(&next, 1));
}

// Robot a on its first motion, from home to goal_one; `then` runs on the control thread
// `after` seconds into it.
struct Running {
  Cell cell;
  SimControl control{cell.world};
  JointVector home = cell.a.joint_positions();
  Trajectory first{control_test::ptp(cell.a, home, goal_one(home))};
  Execution e1;
  Running() {
    control.add(cell.a);
    control.add(cell.b);
  }
  void start(double after, std::function<void()> then) {
    ControlHold hold = control.hold();
    e1 = control.execute(cell.a, first);
    control.wait(after).on_done([then = std::move(then)](const Execution&) { then(); });
  }
};

TEST(Splice, AMotionHandedOverGoesOnFromItsStateWithinLimitsWithoutAStop) {
  Running run;
  auto& [cell, control, home, first, e1] = run;
  Recorder rec;
  rec.attach(control, {&cell.a});
  std::promise<Execution> second;
  run.start(0.5 * first.duration(), [&] { second.set_value(hand_over(control, cell.a, e1, first, goal_two(home), 0.5)); });
  const Execution e2 = second.get_future().get();
  ASSERT_EQ(e2.wait(), ExecutionStatus::succeeded) << e2.reason();
  EXPECT_EQ(e1.status(), ExecutionStatus::succeeded);
  EXPECT_NEAR(e1.end_time(), e2.start_time(), 1e-12);  // handed over at one cycle
  const double stop_and_go =
      first.duration() + Trajectory(control_test::ptp(cell.a, goal_one(home), goal_two(home))).duration();
  EXPECT_LT(e2.end_time() - e1.start_time(), stop_and_go - 0.05);
  control.wait_idle();
  const RobotState end = control.state(cell.a);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(end.q[i], goal_two(home)[i], 1e-9);
  std::lock_guard lock(rec.mutex);
  const auto lim = limits_of(cell.a);
  double slowest = 1e9;
  for (std::size_t k = 1; k < rec.samples.size(); ++k) {
    const RobotState& s = rec.samples[k].states[0];
    const RobotState& p = rec.samples[k - 1].states[0];
    const bool inside = std::abs(s.time - e2.start_time()) < 0.2;  // around the hand-over
    if (inside) slowest = std::min(slowest, s.qd.norm());
    for (int i = 0; i < 6; ++i) {
      const JointLimits& l = lim[static_cast<std::size_t>(i)];
      EXPECT_LE(std::abs(s.qd[i]), l.velocity * (1 + 1e-9)) << "t " << s.time;
      EXPECT_LE(std::abs(s.qdd[i]), l.acceleration * (1 + 1e-9)) << "t " << s.time;
      EXPECT_LE(std::abs(s.qdd[i] - p.qdd[i]) / kDt, l.jerk * (1 + 1e-6)) << "t " << s.time;
    }
  }
  EXPECT_GT(slowest, 0.05);  // [rad/s] the robot does not stop where it is handed over
}

TEST(Splice, ALateForeignOrDiscontinuousHandOverIsRefusedAndNothingChanges) {
  Running run;
  auto& [cell, control, home, first, e1] = run;
  std::promise<std::vector<std::string>> refusals;
  {
    run.start(0.3, [&] {
      std::vector<std::string> out;
      const double at = control.now() + kDt;
      const RobotMotion from_rest{&cell.a, first};  // starts at home, not where the motion is
      const RobotMotion other{&cell.b, Trajectory(control_test::ptp(cell.b, home, goal_one(home)))};
      const RobotMotion late{&cell.a, remaining(first, control.now() - e1.start_time(), kDt)};
      for (auto [t, m] : {std::pair{at, from_rest}, std::pair{at, other}, std::pair{control.now(), late},
                          std::pair{at + 0.3 * kDt, late}}) {
        try {
          control.continue_with(e1, t, std::span<const RobotMotion>(&m, 1));
          out.push_back("accepted");
        } catch (const ControlError& e) {
          out.push_back(e.what());
        }
      }
      refusals.set_value(out);
    });
  }
  const std::vector<std::string> r = refusals.get_future().get();
  ASSERT_EQ(r.size(), 4u);
  EXPECT_NE(r[0].find("starts at position"), std::string::npos) << r[0];
  EXPECT_NE(r[1].find("robot 'ur10e_b' is not in the running motion"), std::string::npos) << r[1];
  EXPECT_NE(r[2].find("too late"), std::string::npos) << r[2];
  EXPECT_NE(r[3].find("not on a control cycle"), std::string::npos) << r[3];
  ASSERT_EQ(e1.wait(), ExecutionStatus::succeeded);
  control.wait_idle();
  const RobotState end = control.state(cell.a);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(end.q[i], goal_one(home)[i], 1e-12);
  // After its end the motion cannot be continued.
  const RobotMotion m{&cell.a, first};
  EXPECT_TRUE(throws<ControlError>([&] { control.continue_with(e1, control.now() + kDt, std::span<const RobotMotion>(&m, 1)); },
                                   {"not a running motion"}));
}

// A stop (or a fault) of the running motion before the hand-over: it stops within its limits,
// the continuation never starts and says why.
TEST(Splice, AStopOrAFaultBeforeTheHandOverCancelsTheContinuation) {
  for (const bool fault : {false, true}) {
    Running run;
    auto& [cell, control, home, first, e1] = run;
    std::promise<Execution> second;
    {
      run.start(0.3, [&] {
        const double at = control.now() + 0.2;  // far enough ahead for the stop to come first
        const RobotMotion next{&cell.a, remaining(first, at - e1.start_time(), kDt)};
        Execution e2 = control.continue_with(e1, at, std::span<const RobotMotion>(&next, 1));
        if (fault)
          control.inject_drive_fault(cell.a, control.now() + 0.05);
        else
          control.stop(e1);
        second.set_value(e2);
      });
    }
    const Execution e2 = second.get_future().get();
    EXPECT_EQ(e1.wait(), fault ? ExecutionStatus::failed : ExecutionStatus::stopped) << e1.reason();
    EXPECT_EQ(e2.wait(), ExecutionStatus::cancelled);
    EXPECT_NE(e2.reason().find(fault ? "ended failed" : "was stopped"), std::string::npos) << e2.reason();
    EXPECT_LT(e2.start_time(), 0.0);  // never started
    control.wait_idle();
    EXPECT_FALSE(control.state(cell.a).moving);
  }
}

}  // namespace
}  // namespace centric
