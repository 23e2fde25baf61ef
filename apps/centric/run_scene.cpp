#include "centric/run_scene.hpp"

#include "centric/collision_monitor.hpp"
#include "centric/joints_svg.hpp"
#include "centric/output_file.hpp"
#include "centric/progress.hpp"
#include "centric/recorder.hpp"
#include "centric/replay_html.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_limits.hpp"
#include "centric/scene/physics_factory.hpp"
#include "centric/scene/scene_parser.hpp"
#include "centric/sim_time_limit.hpp"
#include "centric/step_tracker.hpp"
#include "centric/summary_json.hpp"
#include "centric/trace_csv.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

namespace centric::app {
namespace {

using Clock = std::chrono::steady_clock;

std::string format(const char* fmt, double a, double b = 0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

std::string describe(const LimitViolation& v) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s %s %s %.9g exceeds its limit %.9g at t = %.3f s", v.robot.c_str(),
                v.joint.c_str(), v.quantity.c_str(), v.value, v.limit, v.t);
  return buf;
}

// The scene and its task from the file, or the exit code with the error told.
std::optional<int> load(const RunOptions& options, std::ostream& err, std::unique_ptr<scene::SceneCell>& scene,
                        PhysicsControl*& physics, scene::Task& task) {
  try {
    scene::SceneDescription description = scene::load_scene(options.scene);
    if (options.rate != 0) {
      // The scene's own bounds on the cycle (scene_limits.hpp): 10 Hz to 10 kHz.
      if (!(options.rate >= 1.0 / scene::kMaxCycle && options.rate <= 1.0 / scene::kMinCycle)) {
        err << "centric: --rate must be in [" << 1.0 / scene::kMaxCycle << ", " << 1.0 / scene::kMinCycle
            << "] Hz, got " << options.rate << '\n';
        return exit_bad_scene;
      }
      description.control.cycle = 1.0 / options.rate;
    }
    const bool paced = options.realtime || (options.control_factory && options.factory_paces);
    scene = std::make_unique<scene::SceneCell>(std::move(description),
                                               paced ? Pacing::wall_time : Pacing::as_fast_as_possible,
                                               options.control_factory ? options.control_factory
                                               : options.physics       ? scene::physics_factory(physics)
                                                                       : scene::ControlFactory{});
    task = scene->make_task();
  } catch (const scene::SceneError& e) {
    err << e.what() << '\n';
    return exit_bad_scene;
  } catch (const Error& e) {
    err << options.scene << ": error: " << e.what() << '\n';
    return exit_bad_scene;
  }
  return std::nullopt;
}

// How a run ended early: cancelled at a control time for running longer than the limit, or
// for a signal.
struct EarlyEnd {
  std::optional<double> limit_at;
  std::optional<std::string> timeline_failure;  // the timeline's, which cancelled the task
  int signal = 0;
  double signal_at = 0;
};

// Runs the task to its end, telling progress and what the timeline changed in the cell as it
// happens; physics runs on with the robots at rest, so that what slides or topples late is seen.
EarlyEnd run_task(scene::SceneCell& scene, scene::Task& task, const RunOptions& options,
                               PhysicsControl* physics, Progress& progress, const StepTracker& tracker,
                               Clock::time_point wall_start) {
  const double t0 = scene.control().now();
  std::size_t events_told = 0;
  const auto tell_events = [&] {
    const std::vector<scene::TimelineRecord> log = scene.timeline_log();
    for (; events_told < log.size(); ++events_told) {
      const scene::TimelineRecord& e = log[events_told];
      std::string text = format("      timeline at %.3f s: ", e.t) + e.what;
      if (!e.error.empty()) text += " refused: " + e.error;
      if (e.stopped > 0) text += "; " + std::to_string(e.stopped) + " running motion(s) stopped, planning again";
      progress.line(text);
    }
  };
  EarlyEnd end;
  const SimTimeLimit limit(scene.control(), *task.root, options.max_sim_time);
  // An obstacle the timeline would have put down inside a robot, tool or piece fails the run:
  // the task is cancelled at that cycle (its robots stop within their limits).
  std::atomic<bool> timeline_failed = false;
  const int timeline_watch = scene.control().on_cycle([&](double) {
    if (!timeline_failed.load() && scene.timeline_failure()) {
      timeline_failed.store(true);
      task.root->cancel();
    }
  });
  // A signal is looked at every 50 ms of wall time: then the task is cancelled and the loop
  // goes on until its robots are at rest.
  const auto interrupted = [&] {
    if (end.signal != 0 || !options.interrupt || options.interrupt->load() == 0) return;
    end.signal = options.interrupt->load();
    end.signal_at = scene.control().now() - t0;
    task.root->cancel();
  };
  {
    // execute() plans the first motions on this thread (a search may take up to
    // `planning_time`): meanwhile another looks at the signal, and its cancel ends the search.
    std::atomic<bool> executing = true;
    std::thread watch([&] {
      while (executing && !(options.interrupt && options.interrupt->load() != 0))
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (executing) interrupted();
    });
    task.root->execute();
    executing = false;
    watch.join();
  }
  interrupted();
  while (!task.root->wait_for(0.05)) {
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
    tell_events();
    progress.poll(tracker.fraction(), tracker.current(), scene.control().now() - t0, wall);
    interrupted();
  }
  scene.control().wait_idle();
  if (physics && task.root->status() == CommandStatus::succeeded && options.physics_settle > 0)
    physics->wait(options.physics_settle).wait();
  tell_events();
  scene.control().remove_cycle_observer(timeline_watch);
  if (const std::optional<double> reached = limit.reached_at()) end.limit_at = *reached - t0;
  end.timeline_failure = scene.timeline_failure();
  return end;
}

// What makes a run that ended fail after all: a limit broken, a collision seen at a cycle.
void judge_run(RunReport& report, const Recorder& recorder, const CollisionMonitor* monitor) {
  report.limit_violations = recorder.violation_count();
  if (!recorder.violations().empty()) {
    report.first_violation = describe(recorder.violations().front());
    if (report.succeeded) report.error = "limit violation: " + report.first_violation;
    report.succeeded = false;
  }
  if (!monitor) return;
  report.collision_check = monitor->report();
  if (report.collision_check->collisions.empty()) return;
  const CollisionRecord& c = report.collision_check->collisions.front();
  const std::string what = c.a + " and " + c.b + format(" collide from %.3f s", c.first_s) +
                           format(" to %.3f s, %.1f mm deep", c.last_s, 1e3 * c.deepest_m);
  if (report.succeeded) report.error = "collision: " + what;
  report.succeeded = false;
}

// Under physics, a piece that ended away from where the program put it fails the run.
void judge_physics(RunReport& report, const PhysicsControl& physics) {
  report.physics = physics.report();
  const PhysicsOptions& tolerances = physics.options();
  for (const PhysicsObjectReport& o : report.physics->objects)
    if (report.succeeded &&
        (o.position_error > tolerances.position_tolerance || o.orientation_error > tolerances.orientation_tolerance)) {
      report.succeeded = false;
      report.error = "physics: " + o.name + format(" lies %.4f m and %.2f deg from where the program put it", o.position_error,
                                                   o.orientation_error * 180.0 / 3.14159265358979323846);
    }
  if (report.succeeded && !report.physics->failures.empty()) {
    report.succeeded = false;
    report.error = "physics: " + report.physics->failures.front();
  }
}

RunReport make_report(scene::SceneCell& scene, const scene::Task& task, const StepTracker& tracker,
                      const Recorder& recorder, const CollisionMonitor* monitor, const PhysicsControl* physics,
                      double t0) {
  const scene::SceneDescription& d = scene.description();
  RunReport report;
  report.scene = d.name;
  report.file = d.file;
  report.steps = tracker.reports();
  report.succeeded = task.root->status() == CommandStatus::succeeded;
  if (!report.succeeded) {
    // The deepest failed step says what went wrong and where it is written.
    report.error = task.root->reason();
    for (const StepReport& s : report.steps)
      if (!s.is_block && s.status == CommandStatus::failed)
        report.error = s.where.to_string() + ": step '" + s.text + "' failed: " + s.reason;
  }
  judge_run(report, recorder, monitor);
  for (const auto& r : scene.robots())
    for (const StepReport& s : report.steps)
      if (!s.is_block && std::find(s.robots.begin(), s.robots.end(), r->name()) != s.robots.end()) {
        report.robots_used.push_back(r->name());
        break;
      }
  report.sim_duration_s = scene.control().now() - t0;
  report.planning_wall_s = scene.cell().planning().wall_s;
  report.blends = scene.cell().blends();
  report.collision_policy = to_string(d.collisions.policy);
  if (const MotionGuard& guard = scene.cell().motion_guard(); guard.checks()) report.guard = guard.totals();
  report.timeline = scene.timeline_log();
  report.timeline_not_reached = scene.timeline_not_reached();
  if (physics) judge_physics(report, *physics);
  for (const auto& e : scene.objects()) {
    const PhysicalObject* o = scene.world().find_object(e.name);  // the timeline may have removed it
    if (e.role != scene::SceneObjectRole::robot && o) report.final_poses[e.name] = scene.world().pose(*o);
  }
  return report;
}

// Why a run that ended early failed: the time limit, or the signal (whichever came first).
void explain_early_end(RunReport& report, const EarlyEnd& early, const RunOptions& options) {
  const std::string at_rest = format(", at rest at %.3f s", report.sim_duration_s);
  if (early.signal != 0 && !(early.limit_at && *early.limit_at <= early.signal_at)) {
    report.succeeded = false;
    report.interrupted = true;
    report.error = std::string("interrupted by ") + (early.signal == SIGTERM ? "SIGTERM" : "SIGINT") +
                   format(": cancelled at %.3f s", early.signal_at) + at_rest;
  } else if (early.timeline_failure) {
    report.succeeded = false;
    report.error = *early.timeline_failure + ": the task was cancelled" + at_rest;
  } else if (early.limit_at) {
    report.succeeded = false;
    report.error = "the task ran longer than --max-sim-time " + format("%g s of control time", options.max_sim_time) +
                   format(": cancelled at %.3f s", *early.limit_at) + at_rest;
  }
}

// An older run's summary.json, which would say that the folder holds a complete run.
void remove_summary(const std::string& out_dir) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(out_dir + "/summary.json", ec))
    std::filesystem::remove(out_dir + "/summary.json", ec);
}

// Cycles between the replay's samples: `replay_hz` of control time, a multiple of the trace's.
int replay_every(const RunOptions& options, double cycle) {
  const int trace_every = trace_every_cycles(options, cycle);
  const double sample_period = cycle * trace_every;
  return trace_every * std::max(1, static_cast<int>(std::lround(1.0 / (options.replay_hz * sample_period))));
}

// trace.csv (written during the run), joints.svg, replay.html (and physics.xml), then summary.json: a folder with a
// summary.json has every output of its run (an older run's summary is removed first). exit_io
// if one cannot be written.
int write_outputs(const RunReport& report, const Recorder& recorder, StreamedOutputFile& trace,
                  const PhysicsControl* physics, const std::string& out_dir, std::ostream& err) {
  try {
    remove_summary(out_dir);
    trace.finish();
    write_joints_svg(recorder.joint_recording(), out_dir + "/joints.svg");
    write_replay_html(recorder.layout(), recorder.replay_tracks(), out_dir + "/replay.html");
    if (physics) {
      // The MJCF the physics ran on, for MuJoCo's own viewer (`simulate physics.xml`).
      const std::string xml = physics->model_xml();
      write_output_file(out_dir + "/physics.xml", "physics.xml", [&](std::ostream& out) { out << xml; });
    }
    write_summary_json(report, out_dir + "/summary.json");
  } catch (const Error& e) {
    err << "centric: " << e.what() << '\n';
    return exit_io;
  }
  return report.succeeded ? exit_ok : report.interrupted ? exit_interrupted : exit_task_failed;
}

}  // namespace

int trace_every_cycles(const RunOptions& options, double cycle) {
  if (options.trace_every > 0) return options.trace_every;
  return std::max(1, static_cast<int>(std::lround(kTraceSpacing / cycle)));
}

int run_scene(const RunOptions& options, std::ostream& out, std::ostream& err, RunReport* report_out) {
  const auto wall_start = Clock::now();
  std::unique_ptr<scene::SceneCell> scene;
  PhysicsControl* physics = nullptr;  // owned by the scene, with --physics
  scene::Task task;
  if (const auto failed = load(options, err, scene, physics, task)) return *failed;

  const scene::SceneDescription& d = scene->description();
  const std::string out_dir = options.out.empty() ? "out/" + d.name : options.out;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    err << "centric: cannot create the output folder '" << out_dir << "': " << ec.message() << '\n';
    return exit_io;
  }

  Progress progress(out, options.terminal, options.quiet);
  progress.line("scene " + d.name + " (" + d.file + "): " + std::to_string(scene->robots().size()) + " robot(s), " +
                std::to_string(d.workpieces.size()) + " workpiece(s), " + std::to_string(task.steps.size()) +
                " step(s), control cycle " + format("%g ms", 1e3 * scene->control().cycle()));
  // trace.csv is written while the task runs: an older run's summary must not vouch for it.
  remove_summary(out_dir);
  std::optional<StreamedOutputFile> trace;
  try {
    trace.emplace(out_dir + "/trace.csv", "trace.csv");
  } catch (const Error& e) {
    err << "centric: " << e.what() << '\n';
    return exit_io;
  }
  const double cycle = scene->control().cycle();
  Recorder recorder(*scene, trace_every_cycles(options, cycle), replay_every(options, cycle));
  recorder.set_trace(trace->stream());
  {
    std::vector<std::string> texts;
    for (const auto& e : task.steps) texts.push_back(e.text);
    recorder.set_step_texts(std::move(texts));
  }
  if (physics)
    recorder.set_workpiece_poses([physics](const PhysicalObject& piece) -> std::optional<Pose> {
      try {
        return physics->physics_pose(piece);
      } catch (const Error&) {
        return std::nullopt;  // not in the physics model (added after it was built)
      }
    });
  StepTracker tracker(*scene, task, recorder, progress);
  std::unique_ptr<CollisionMonitor> monitor;
  if (options.collisions_every > 0)
    monitor = std::make_unique<CollisionMonitor>(*scene, options.collisions_every, 0.2,
                                                 physics ? kPhysicsContactTolerance : CollisionOptions{}.contact_tolerance);

  const double t0 = scene->control().now();
  recorder.start();
  if (monitor) monitor->start();
  const EarlyEnd early = run_task(*scene, task, options, physics, progress, tracker, wall_start);
  recorder.stop();
  if (monitor) monitor->stop();
  recorder.set_step(-1);

  RunReport report = make_report(*scene, task, tracker, recorder, monitor.get(), physics, t0);
  explain_early_end(report, early, options);
  report.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  progress.finish();
  // An event the task ended before did not happen: said, not passed over.
  for (const scene::TimelineRecord& e : report.timeline_not_reached)
    err << e.where << ": warning: timeline event " << e.kind << " '" << e.name << "' at " << format("%g", e.at)
        << " s not reached: the task ended at " << format("%.3f", report.sim_duration_s) << " s\n";
  const int code = write_outputs(report, recorder, *trace, physics, out_dir, err);
  if (!options.quiet) {
    if (report.succeeded)
      out << "succeeded: " << report.steps.size() << " step(s) by "
          << (report.robots_used.empty() ? "no robot" : join(report.robots_used, ", "))
          << format(", %.3f s of control time in %.2f s wall time", report.sim_duration_s, report.wall_s) << '\n';
    out << "wrote " << out_dir << "/{summary.json, trace.csv, joints.svg, replay.html" << (physics ? ", physics.xml" : "")
        << "}\n";
  }
  if (!report.succeeded) err << "centric: " << (report.interrupted ? "" : "task failed: ") << report.error << '\n';
  if (options.finished) options.finished(*scene, report);
  if (report_out) *report_out = std::move(report);
  return code;
}

}  // namespace centric::app
