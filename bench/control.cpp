// SimControl timing: how well a 1 kHz control cycle paced to wall time keeps its deadlines,
// against a bare loop that only sleeps to the same kind of absolute deadlines on the same
// machine at the same time, and how fast the control runs when it need not wait.
//
// Protocol. Paced part (default 10 s): SimControl at 1 kHz paced to wall time with two robots
// (UR10e, UR5e), each fed back-to-back random PTP moves (goals uniform within +-0.4 rad of home
// on every axis, fixed seed) by its own thread; it alternates in 1 s windows with a bare loop
// (DeadlinePacer::sleep / advance, the calls SimControl paces with), so both see the same
// machine noise. At the end of a SimControl window the feeders stop and the running moves
// finish before the bare window starts. Reported: lateness of each wake-up past its deadline
// (bare_*, cycle_*), the compute time of a SimControl cycle (work_p99_us, observers excluded),
// cycles that ended after the next deadline (overruns). SCHED_FIFO (priority 80) is asked for
// both loops and used if permitted ("sched": "fifo", else "other"). Fast part: the same two
// robots, 40 moves of each, as fast as possible; sim_speedup = simulated s / wall s.
//
// Usage: control [--summary] [--seconds N]
#include "centric/control/deadline_pacer.hpp"
#include "centric/control/sim_control.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/robot/model_limits.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using centric::DeadlinePacer;
using centric::JointLimits;
using centric::JointVector;
using centric::LatencyHistogram;
using centric::Robot;

constexpr int kFifoPriority = 80;

std::vector<JointLimits> limits_of(const Robot& r) { return joint_limits(r.model()); }

JointVector random_goal(const Robot& r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  JointVector q = r.home();
  for (int i = 0; i < q.size(); ++i) q[i] += u(rng);
  return q;
}

double wall_now() { return static_cast<double>(DeadlinePacer::now_ns()) * 1e-9; }

struct Cell {
  centric::World world;
  Robot ur10{world, "ur10e", centric::RobotModel::builtin("ur10e"), centric::Pose::identity()};
  Robot ur5{world, "ur5e", centric::RobotModel::builtin("ur5e"), centric::Pose::from_translation(1.5, 0, 0)};
};

// Moves `robot` back to back until `run` is false; the move then running finishes.
void feed(centric::SimControl& control, const Robot& robot, const std::atomic<bool>& run, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto lim = limits_of(robot);
  while (run.load()) {
    const JointVector from = control.state(robot).q;
    control.execute(robot, centric::plan_ptp(from, random_goal(robot, rng), lim)).wait();
  }
}

LatencyHistogram bare_window(double seconds) {
  LatencyHistogram h;
  DeadlinePacer pacer(1e-3);
  const long long end = DeadlinePacer::now_ns() + static_cast<long long>(seconds * 1e9);
  pacer.restart_at(DeadlinePacer::now_ns() + pacer.period_ns());
  while (pacer.deadline_ns() < end) {
    h.add(static_cast<double>(pacer.sleep()) * 1e-3);
    pacer.advance(DeadlinePacer::now_ns());
  }
  return h;
}

double fast_speedup() {
  Cell cell;
  centric::SimControl control(cell.world);
  control.add(cell.ur10);
  control.add(cell.ur5);
  std::mt19937_64 rng(7);
  struct Move {
    centric::Trajectory a, b;
  };
  std::vector<Move> moves;
  JointVector qa = cell.ur10.home(), qb = cell.ur5.home();
  const auto la = limits_of(cell.ur10), lb = limits_of(cell.ur5);
  for (int k = 0; k < 40; ++k) {
    moves.push_back({centric::plan_ptp(qa, random_goal(cell.ur10, rng), la), centric::plan_ptp(qb, random_goal(cell.ur5, rng), lb)});
    qa = moves.back().a.goal();
    qb = moves.back().b.goal();
  }
  const double t0 = wall_now();
  for (const Move& m : moves) {
    const centric::RobotMotion both[] = {{&cell.ur10, m.a}, {&cell.ur5, m.b}};
    control.execute(both).wait();
  }
  return control.now() / (wall_now() - t0);
}

}  // namespace

int main(int argc, char** argv) {
  bool summary = false;
  double seconds = 10.0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--summary") == 0) {
      summary = true;
    } else if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--summary] [--seconds N]\n", argv[0]);
      return 2;
    }
  }
  if (!(seconds >= 2.0)) seconds = 2.0;

  const bool bare_fifo = DeadlinePacer::prepare_thread(kFifoPriority);
  LatencyHistogram bare;
  centric::CycleStatistics cycles;
  bool control_fifo = false;
  {
    Cell cell;
    centric::SimControlOptions o;
    o.pacing = centric::Pacing::wall_time;
    o.realtime_priority = kFifoPriority;
    centric::SimControl control(cell.world, o);
    control.add(cell.ur10);
    control.add(cell.ur5);
    const int windows = static_cast<int>(seconds);
    for (int w = 0; w < windows; ++w) {
      if (w % 2 == 0) {
        std::atomic<bool> run{true};
        std::thread a([&] { feed(control, cell.ur10, run, 100 + static_cast<std::uint64_t>(w)); });
        std::thread b([&] { feed(control, cell.ur5, run, 200 + static_cast<std::uint64_t>(w)); });
        std::this_thread::sleep_for(std::chrono::seconds(1));
        run = false;
        a.join();
        b.join();
        control.wait_idle();
      } else {
        bare.merge(bare_window(1.0));
      }
    }
    cycles = control.statistics();
    control_fifo = control.realtime_scheduling();
  }
  const double speedup = fast_speedup();
  const char* sched = bare_fifo && control_fifo ? "fifo" : "other";

  if (summary) {
    std::printf(
        "{\"bare_p99_us\": %.2f, \"bare_p999_us\": %.2f, \"cycle_p99_us\": %.2f, \"cycle_p999_us\": %.2f, "
        "\"work_p99_us\": %.2f, \"overruns\": %lld, \"sim_speedup\": %.0f, \"sched\": \"%s\", \"cycles\": %lld, "
        "\"bare_wakeups\": %lld}\n",
        bare.percentile_us(0.99), bare.percentile_us(0.999), cycles.lateness.percentile_us(0.99),
        cycles.lateness.percentile_us(0.999), cycles.work.percentile_us(0.99), cycles.overruns, speedup, sched,
        cycles.cycles, bare.count());
  } else {
    std::printf("scheduling: %s\n", sched);
    std::printf("bare loop:  %lld wake-ups, lateness p99 %.1f us, p99.9 %.1f us, max %.1f us\n", bare.count(),
                bare.percentile_us(0.99), bare.percentile_us(0.999), bare.max_us());
    std::printf("SimControl: %lld cycles, lateness p99 %.1f us, p99.9 %.1f us, max %.1f us; work p99 %.2f us, "
                "max %.1f us; %lld overruns\n",
                cycles.cycles, cycles.lateness.percentile_us(0.99), cycles.lateness.percentile_us(0.999),
                cycles.lateness.max_us(), cycles.work.percentile_us(0.99), cycles.work.max_us(), cycles.overruns);
    std::printf("as fast as possible: %.0f x real time (two robots)\n", speedup);
  }
  return 0;
}
