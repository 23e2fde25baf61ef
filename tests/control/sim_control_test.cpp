// SimControl executing motions: exact end states, the frame graph at every cycle equal to the
// forward kinematics of the commanded state, several robots starting and being seen at the same
// cycle, refusals naming robot and axis, observers starting the next motion at the next cycle,
// determinism, no allocation in the steady state.
#include "control_fixture.hpp"

#include "support/allocation_counter.hpp"
#include "support/test_support.hpp"

#include <atomic>
#include <cstring>
#include <thread>

namespace centric {
namespace {

using control_test::Cell;
using control_test::ptp;
using control_test::Recorder;
using control_test::shifted;
using test_support::throws;

constexpr double kDt = 1e-3;

JointVector target_a() {
  JointVector q(6);
  q << 1.2, -0.8, 1.1, -0.4, 0.7, -1.5;
  return q;
}

JointVector values(const World& world, const Robot& r) {
  JointVector q(r.dof());
  std::vector<FrameId> links;
  for (int i = 1; i <= r.dof(); ++i) links.push_back(r.link(i));
  world.frames().joint_values(links, std::span<double>(q.data(), static_cast<std::size_t>(q.size())));
  return q;
}

TEST(SimControl, EndsExactlyAtTheGoalWithTheFrameGraphAtEveryCycle) {
  Cell cell;
  SimControl control(cell.world);
  control.add(cell.a);
  const Trajectory tr = ptp(cell.a, cell.a.joint_positions(), target_a());
  // From a cycle observer: link and flange poses are the forward kinematics of the commanded q.
  std::atomic<int> cycles{0}, bad{0};
  const Pose X_WB = cell.world.frames().world_pose(cell.a.base());
  control.on_cycle([&](double) {
    const RobotState s = control.state(cell.a);
    for (int i = 1; i <= cell.a.dof(); ++i)
      if (!cell.world.frames().world_pose(cell.a.link(i)).is_approx(X_WB * cell.a.kinematics().link_pose(s.q, i), 1e-12,
                                                                     1e-12))
        ++bad;
    if (!cell.a.flange_pose().is_approx(X_WB * cell.a.kinematics().flange_pose(s.q), 1e-12, 1e-12)) ++bad;
    ++cycles;
  });
  const Execution e = control.execute(cell.a, tr);
  EXPECT_EQ(e.wait(), ExecutionStatus::succeeded);
  control.wait_idle();
  EXPECT_EQ(e.reason(), "");
  EXPECT_EQ(e.progress(), 1.0);
  EXPECT_EQ(bad.load(), 0);
  // Start at the first cycle after construction, end at the first cycle at or after the duration.
  EXPECT_NEAR(e.start_time(), kDt, 1e-12);
  const auto n = static_cast<long long>(std::ceil(tr.duration() / kDt - 1e-9));
  EXPECT_NEAR(e.end_time() - e.start_time(), static_cast<double>(n) * kDt, 1e-9);
  EXPECT_EQ(cycles.load(), n + 1);
  const RobotState s = control.state(cell.a);
  EXPECT_LT((s.q - tr.goal()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(s.qd.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_FALSE(s.moving);
  EXPECT_LT((cell.a.joint_positions() - tr.goal()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(cell.world.clock().now(), e.end_time(), 1e-12);
  EXPECT_EQ(control.now(), e.end_time());
  EXPECT_EQ(control.statistics().cycles, n + 1);
  // Idle: control time stands still.
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(control.now(), e.end_time());
}

TEST(SimControl, SeveralRobotsStartTogetherAndAreSeenAtTheSameCycle) {
  Cell cell;
  SimControl control(cell.world);
  control.add(cell.a);
  control.add(cell.c);
  const Trajectory ta = ptp(cell.a, cell.a.joint_positions(), target_a());
  const Trajectory tc = ptp(cell.c, cell.c.joint_positions(), shifted(cell.c.joint_positions(), 0.3));
  ASSERT_GT(ta.duration(), tc.duration() + 0.1);
  std::atomic<int> bad{0};
  std::atomic<double> start{-1.0};
  control.on_cycle([&](double t) {
    if (start.load() < 0) start = t;  // the first cycle is the motions' first
    JointVector q, qd, qdd;
    ta.sample(t - start.load(), q, qd, qdd);
    if ((values(cell.world, cell.a) - q).cwiseAbs().maxCoeff() > 1e-12) ++bad;
    tc.sample(t - start.load(), q, qd, qdd);
    if ((values(cell.world, cell.c) - q).cwiseAbs().maxCoeff() > 1e-12) ++bad;
  });
  const RobotMotion motions[] = {{&cell.a, ta}, {&cell.c, tc}};
  const Execution e = control.execute(motions);
  EXPECT_EQ(e.wait(), ExecutionStatus::succeeded);
  control.wait_idle();
  EXPECT_EQ(bad.load(), 0);
  EXPECT_EQ(e.start_time(), start.load());
  // Ends with the longer one.
  EXPECT_NEAR(e.end_time() - e.start_time(), std::ceil(ta.duration() / kDt - 1e-9) * kDt, 1e-9);
  EXPECT_LT((control.state(cell.c).q - tc.goal()).cwiseAbs().maxCoeff(), 1e-12);
}

// Two identical robots on identical trajectories: every reader, on any thread, sees both at the
// same joint values, since each cycle writes all robots in one atomic edit.
TEST(SimControl, ReadersNeverSeeTwoRobotsFromDifferentCycles) {
  Cell cell;
  SimControl control(cell.world);
  control.add(cell.a);
  control.add(cell.b);
  const Trajectory tr = ptp(cell.a, cell.a.joint_positions(), target_a());
  std::vector<FrameId> links;
  for (const Robot* r : {&cell.a, &cell.b})
    for (int i = 1; i <= r->dof(); ++i) links.push_back(r->link(i));
  const Trajectory back = ptp(cell.a, target_a(), cell.a.joint_positions());
  std::atomic<bool> done{false};
  std::atomic<long> reads{0}, moving_reads{0}, mismatches{0};
  std::thread reader([&] {
    std::vector<double> v(links.size());
    while (!done.load()) {
      cell.world.frames().joint_values(links, v);
      for (std::size_t i = 0; i < 6; ++i)
        if (v[i] != v[i + 6]) ++mismatches;
      if (v[0] != 0.0 && v[0] != target_a()[0]) ++moving_reads;
      ++reads;
    }
  });
  while (reads.load() == 0) std::this_thread::yield();
  // Back and forth until the reader has seen enough of the motions (it shares the CPU).
  for (int k = 0; k < 40 && (k < 2 || moving_reads.load() < 100); ++k) {
    const Trajectory& t = k % 2 ? back : tr;
    const RobotMotion motions[] = {{&cell.a, t}, {&cell.b, t}};
    EXPECT_EQ(control.execute(motions).wait(), ExecutionStatus::succeeded);
  }
  done = true;
  reader.join();
  EXPECT_GT(moving_reads.load(), 0);
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(SimControl, RefusesWithNames) {
  Cell cell;
  SimControl control(cell.world);
  control.add(cell.a);
  control.add(cell.c);
  const JointVector home = cell.a.joint_positions();
  // Not from the current state.
  EXPECT_TRUE(throws<ControlError>([&] { control.execute(cell.a, ptp(cell.a, shifted(home, 0.1), target_a())); },
                                   {"robot 'ur10e'", "starts at position 0.1 rad", "joint 'shoulder_pan' (axis 0)",
                                    "the robot is at 0"}));
  // Beyond a limit: planned with twice the velocity limits.
  auto fast = control_test::limits_of(cell.a);
  for (auto& l : fast) l.velocity *= 2.0;
  JointVector wide = home;
  wide[0] += 6.0;
  EXPECT_TRUE(throws<ControlError>([&] { control.execute(cell.a, plan_ptp(home, wide, fast)); },
                                   {"robot 'ur10e'", "velocity limit", "(axis ", "exceeds 2.094395 rad/s", "at t="}));
  // Position beyond a joint range (ur5e elbow: +-pi, where the arm would fold onto itself).
  JointVector far = cell.c.joint_positions();
  far[2] = 3.5;
  EXPECT_TRUE(throws<ControlError>([&] { control.execute(cell.c, ptp(cell.c, cell.c.joint_positions(), far)); },
                                   {"robot 'ur5e'", "position limit", "joint 'elbow' (axis 2)", "is above the upper limit 3.141593 rad"}));
  // Unknown, wrong size, twice in one execution.
  EXPECT_TRUE(throws<ControlError>([&] { control.execute(cell.b, ptp(cell.b, home, target_a())); },
                                   {"robot 'ur10e_b'", "not known"}));
  EXPECT_TRUE(throws<ControlError>([&] { control.execute(cell.a, plan_ptp(JointVector::Zero(2), JointVector::Ones(2),
                                                                         std::vector<JointLimits>(2, fast[0]))); },
                                   {"robot 'ur10e'", "2 axes", "the robot 6"}));
  const Trajectory tr = ptp(cell.a, home, target_a());
  const RobotMotion twice[] = {{&cell.a, tr}, {&cell.a, tr}};
  EXPECT_TRUE(throws<ControlError>([&] { control.execute(twice); }, {"robot 'ur10e'", "twice"}));
  // Busy: the second motion of the same robot while the first has not ended (asked from a
  // cycle observer, so the first surely runs); nothing else moved.
  std::atomic<int> busy{0};
  const int id = control.on_cycle([&](double) {
    if (busy.load() == 0)
      busy = throws<ControlError>([&] { control.execute(cell.a, tr); }, {"robot 'ur10e'", "busy"}) ? 1 : 2;
  });
  const Execution first = control.execute(cell.a, tr);
  EXPECT_EQ(first.wait(), ExecutionStatus::succeeded);
  control.wait_idle();
  control.remove_cycle_observer(id);
  EXPECT_EQ(busy.load(), 1);
  EXPECT_LT((control.state(cell.c).q - cell.c.home()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_THROW(control.add(cell.a), ControlError);
  EXPECT_THROW(control.wait(-1.0), ControlError);
  // A wait of more cycles than can be counted is refused, not wrapped into a short one.
  EXPECT_TRUE(throws<ControlError>([&] { control.wait(1e300); },
                                   {"wait: 1e+300 s is more control cycles of 0.001 s than can be counted"}));
  EXPECT_THROW((void)control.state(cell.b), ControlError);
}

// A motion submitted from an on_done observer starts exactly at the next cycle; the chain is
// deterministic.
struct ChainResult {
  JointVector qa, qc;
  long long cycles = 0;
  double now = 0.0;
  std::vector<double> starts;
};

ChainResult run_chain() {
  Cell cell;
  SimControl control(cell.world);
  control.add(cell.a);
  control.add(cell.c);
  ChainResult out;
  std::vector<Execution> keep;
  std::mutex m;
  const JointVector goals[] = {target_a(), shifted(target_a(), 0.2), cell.a.home()};
  std::function<void(int)> next = [&](int k) {
    if (k == 3) return;
    const JointVector from = control.state(cell.a).q;
    const Trajectory ta = ptp(cell.a, from, goals[k]);
    const Trajectory tc = ptp(cell.c, control.state(cell.c).q, shifted(cell.c.home(), 0.1 * (k + 1)));
    const RobotMotion motions[] = {{&cell.a, ta}, {&cell.c, tc}};
    Execution e = control.execute(motions);
    {
      std::lock_guard lock(m);
      keep.push_back(e);
    }
    e.on_done([&, k](const Execution& done) {
      {
        std::lock_guard lock(m);
        out.starts.push_back(done.end_time());
      }
      next(k + 1);
    });
  };
  next(0);
  control.wait_idle();
  std::lock_guard lock(m);
  for (std::size_t i = 1; i < keep.size(); ++i) {
    EXPECT_EQ(keep[i].status(), ExecutionStatus::succeeded);
    EXPECT_NEAR(keep[i].start_time(), keep[i - 1].end_time() + kDt, 1e-12) << "motion " << i;
  }
  out.qa = control.state(cell.a).q;
  out.qc = control.state(cell.c).q;
  out.cycles = control.statistics().cycles;
  out.now = control.now();
  return out;
}

TEST(SimControl, ObserversStartTheNextMotionAtTheNextCycleDeterministically) {
  const ChainResult one = run_chain();
  const ChainResult two = run_chain();
  ASSERT_EQ(one.starts.size(), 3u);
  EXPECT_EQ(one.cycles, two.cycles);
  EXPECT_EQ(one.now, two.now);
  EXPECT_EQ(one.starts, two.starts);
  ASSERT_EQ(one.qa.size(), two.qa.size());
  EXPECT_EQ(std::memcmp(one.qa.data(), two.qa.data(), sizeof(double) * 6), 0);
  EXPECT_EQ(std::memcmp(one.qc.data(), two.qc.data(), sizeof(double) * 6), 0);
}

TEST(SimControl, SteadyCyclesDoNotAllocate) {
  Cell cell;
  SimControl control(cell.world);
  control.add(cell.a);
  control.add(cell.c);
  const Trajectory ta = ptp(cell.a, cell.a.joint_positions(), target_a());
  const Trajectory tc = ptp(cell.c, cell.c.joint_positions(), shifted(cell.c.home(), 0.5));
  std::atomic<long> at_100{-1}, at_600{-1};
  std::atomic<int> n{0};
  control.on_cycle([&](double) {
    const int k = ++n;
    if (k == 100) at_100 = test_support::g_allocations.load();
    if (k == 600) at_600 = test_support::g_allocations.load();
  });
  const RobotMotion motions[] = {{&cell.a, ta}, {&cell.c, tc}};
  const Execution e = control.execute(motions);
  e.wait();
  control.wait_idle();
  ASSERT_GT(ta.duration(), 0.7);
  ASSERT_GE(at_100.load(), 0);
  EXPECT_EQ(at_600.load() - at_100.load(), 0);
}

TEST(SimControl, ProgressWhileRunning) {
  Cell cell;
  SimControl control(cell.world);
  control.add(cell.a);
  const Trajectory tr = ptp(cell.a, cell.a.joint_positions(), target_a());
  std::atomic<int> bad{0};
  Execution e;
  std::mutex m;
  control.on_cycle([&](double t) {
    std::lock_guard lock(m);
    if (!e.valid() || e.start_time() < 0) return;
    const double expected = std::min(1.0, (t - e.start_time()) / tr.duration());
    if (std::abs(e.progress() - expected) > 1e-9) ++bad;
  });
  {
    std::lock_guard lock(m);
    e = control.execute(cell.a, tr);
  }
  e.wait();
  control.wait_idle();
  EXPECT_EQ(bad.load(), 0);
}

}  // namespace
}  // namespace centric
