#include "centric/run_scene.hpp"

#include "centric/joints_svg.hpp"
#include "centric/progress.hpp"
#include "centric/recorder.hpp"
#include "centric/replay_html.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"
#include "centric/summary_json.hpp"
#include "centric/trace_csv.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

namespace centric::app {
namespace {

using Clock = std::chrono::steady_clock;

std::string format(const char* fmt, double a, double b = 0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string s;
  for (const auto& p : parts) {
    if (!s.empty()) s += sep;
    s += p;
  }
  return s;
}

/// Tracks the steps of a running task: when each started and ended, who executed it. Its
/// observers run on the control thread; the main thread reads under the same lock.
class StepTracker {
 public:
  StepTracker(scene::SceneCell& scene, const scene::Task& task, Recorder& recorder, Progress& progress)
      : scene_(scene), recorder_(recorder), progress_(progress) {
    for (const auto& r : scene.robots()) robot_names_.insert(r->name());
    for (const auto& g : scene.grippers())
      if (const PhysicalObject* p = scene.world().parent_object(g->object())) gripper_robot_[g->name()] = p->name();
    for (const auto& e : task.steps) {
      StepReport s;
      s.text = e.text;
      s.where = e.where;
      s.depth = e.depth;
      s.is_block = e.is_block;
      steps_.push_back(std::move(s));
      parents_.push_back(e.parent);
      if (!e.is_block) ++leaves_;
    }
    for (std::size_t i = 0; i < task.steps.size(); ++i)
      task.steps[i].command->observe([this, i](const Command& c) { changed(i, c); });
  }

  std::vector<StepReport> reports() const {
    std::lock_guard lock(mutex_);
    std::vector<StepReport> out = steps_;
    // A block was executed by the robots of its steps.
    for (std::size_t i = out.size(); i-- > 0;) {
      const int p = parents_[i];
      if (p < 0) continue;
      auto& robots = out[static_cast<std::size_t>(p)].robots;
      for (const auto& r : out[i].robots)
        if (std::find(robots.begin(), robots.end(), r) == robots.end()) robots.push_back(r);
    }
    return out;
  }

  std::string current() const {
    std::lock_guard lock(mutex_);
    return current_;
  }

 private:
  void changed(std::size_t i, const Command& c) {
    const CommandStatus status = c.status();
    std::lock_guard lock(mutex_);
    StepReport& s = steps_[i];
    const double now = scene_.control().now();
    if (status == CommandStatus::running && std::isnan(s.start_s)) {
      s.start_s = now;
      s.status = status;
      if (!s.is_block) {
        ++started_;
        current_ = s.text;
        recorder_.set_step(static_cast<int>(i));
        progress_.line(internal_line(s, started_));
      }
    }
    if (is_final(status) && std::isnan(s.end_s)) {
      s.end_s = now;
      s.status = status;
      s.reason = c.reason();
      if (std::isnan(s.start_s)) s.start_s = now;
      if (!s.is_block) describe_executor(s, c);
      if (!s.is_block || status != CommandStatus::succeeded) progress_.line(result_line(s));
    }
  }

  std::string internal_line(const StepReport& s, int n) const {
    char head[32];
    std::snprintf(head, sizeof head, "[%d/%d] ", n, leaves_);
    return std::string(static_cast<std::size_t>(2 * s.depth), ' ') + head + s.text + "  (" + s.where.to_string() + ")";
  }

  std::string result_line(const StepReport& s) const {
    std::string l(static_cast<std::size_t>(2 * s.depth) + 6, ' ');
    l += to_string(s.status);
    l += format(" at %.3f s (%.3f s)", s.end_s, s.end_s - s.start_s);
    if (!s.robots.empty()) l += " by " + join(s.robots, " + ");
    if (!s.chain.empty()) l += ", delegated " + s.chain;
    if (!s.reason.empty()) l += ": " + s.reason;
    return l;
  }

  // Who executed the step, read off its delegation trace: the robots on the chain, and for a
  // grip or release the robot that carries the gripper.
  void describe_executor(StepReport& s, const Command& c) {
    std::vector<std::string> chain;
    for (const DelegationStep& d : c.trace().steps()) {
      if (chain.empty() || chain.back() != d.object) chain.push_back(d.object);
      std::string robot;
      if (robot_names_.count(d.object)) robot = d.object;
      else if (const auto it = gripper_robot_.find(d.object); it != gripper_robot_.end()) robot = it->second;
      if (!robot.empty() && std::find(s.robots.begin(), s.robots.end(), robot) == s.robots.end())
        s.robots.push_back(robot);
    }
    if (chain.size() > 1) s.chain = join(chain, " -> ");
  }

  scene::SceneCell& scene_;
  Recorder& recorder_;
  Progress& progress_;
  std::set<std::string> robot_names_;
  std::map<std::string, std::string> gripper_robot_;
  mutable std::mutex mutex_;
  std::vector<StepReport> steps_;
  std::vector<int> parents_;
  std::string current_;
  int leaves_ = 0, started_ = 0;
};

std::string describe(const LimitViolation& v) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s %s %s %.9g exceeds its limit %.9g at t = %.3f s", v.robot.c_str(),
                v.joint.c_str(), v.quantity.c_str(), v.value, v.limit, v.t);
  return buf;
}

}  // namespace

int run_scene(const RunOptions& options, std::ostream& out, std::ostream& err, RunReport* report_out) {
  const auto wall_start = Clock::now();
  std::unique_ptr<scene::SceneCell> scene;
  scene::Task task;
  try {
    scene::SceneDescription description = scene::load_scene(options.scene);
    if (options.rate != 0) {
      if (!(std::isfinite(options.rate) && options.rate > 0)) {
        err << "centric: --rate must be a positive number of Hz, got " << options.rate << '\n';
        return exit_bad_scene;
      }
      description.control.cycle = 1.0 / options.rate;
    }
    scene = std::make_unique<scene::SceneCell>(std::move(description),
                                               options.realtime ? Pacing::wall_time : Pacing::as_fast_as_possible);
    task = scene->make_task();
  } catch (const scene::SceneError& e) {
    err << e.what() << '\n';
    return exit_bad_scene;
  } catch (const Error& e) {
    err << options.scene << ": error: " << e.what() << '\n';
    return exit_bad_scene;
  }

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
  Recorder recorder(*scene, options.trace_every);
  {
    std::vector<std::string> texts;
    for (const auto& e : task.steps) texts.push_back(e.text);
    recorder.set_step_texts(std::move(texts));
  }
  StepTracker tracker(*scene, task, recorder, progress);

  const double t0 = scene->control().now();
  recorder.start();
  task.root->execute();
  while (!task.root->wait_for(0.05)) {
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
    progress.poll(task.root->progress(), tracker.current(), scene->control().now() - t0, wall);
  }
  scene->control().wait_idle();
  recorder.stop();
  recorder.set_step(-1);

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
  report.limit_violations = recorder.violation_count();
  if (!recorder.violations().empty()) {
    report.first_violation = describe(recorder.violations().front());
    if (report.succeeded) report.error = "limit violation: " + report.first_violation;
    report.succeeded = false;
  }
  for (const auto& r : scene->robots())
    for (const StepReport& s : report.steps)
      if (!s.is_block && std::find(s.robots.begin(), s.robots.end(), r->name()) != s.robots.end()) {
        report.robots_used.push_back(r->name());
        break;
      }
  report.sim_duration_s = scene->control().now() - t0;
  for (const auto& e : scene->objects())
    if (e.role != scene::SceneObjectRole::robot) report.final_poses[e.object->name()] = scene->world().pose(*e.object);
  report.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  progress.finish();

  int code = report.succeeded ? exit_ok : exit_task_failed;
  try {
    const Recording& recording = recorder.recording();
    write_summary_json(report, out_dir + "/summary.json");
    write_trace_csv(recording, out_dir + "/trace.csv");
    write_joints_svg(recording, out_dir + "/joints.svg");
    const double sample_period = recording.cycle * recording.decimation;
    const int factor = std::max(1, static_cast<int>(std::lround(1.0 / (options.replay_hz * sample_period))));
    write_replay_html(decimate(recording, factor), out_dir + "/replay.html");
  } catch (const Error& e) {
    err << "centric: " << e.what() << '\n';
    code = exit_io;
  }

  if (!options.quiet) {
    if (report.succeeded)
      out << "succeeded: " << report.steps.size() << " step(s) by " << join(report.robots_used, ", ")
          << format(", %.3f s of control time in %.2f s wall time", report.sim_duration_s, report.wall_s) << '\n';
    out << "wrote " << out_dir << "/{summary.json, trace.csv, joints.svg, replay.html}\n";
  }
  if (!report.succeeded) err << "centric: task failed: " << report.error << '\n';
  if (report_out) *report_out = std::move(report);
  return code;
}

}  // namespace centric::app
