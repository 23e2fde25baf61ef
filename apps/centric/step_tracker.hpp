// StepTracker: follows the steps of a running task through their commands' observers (which
// run on the control thread): when each started and ended, its status and reason, and which
// robots executed it through which chain of delegation (read off its delegation trace). It
// queues a progress line as each step starts and ends; the main thread reads the reports and
// the share of the task done under the same lock.
#pragma once

#include "centric/progress.hpp"
#include "centric/recorder.hpp"
#include "centric/run_report.hpp"
#include "centric/scene/scene_cell.hpp"

#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace centric::app {

class StepTracker {
 public:
  /// Observes every step of `task` (not yet executed); tells `recorder` the running step.
  StepTracker(scene::SceneCell& scene, const scene::Task& task, Recorder& recorder, Progress& progress);

  /// Share of the task done: finished steps, plus how far the running ones are.
  double fraction() const;
  /// The steps so far; a block's robots are those of its steps.
  std::vector<StepReport> reports() const;
  /// The text of the step that started last.
  std::string current() const;

 private:
  void changed(std::size_t i, const Command& c);
  /// Step i is the next one shown: its "[n/N]" number.
  void number(std::size_t i);
  /// "[n/N] text  (where)"; without the number for n = 0 (a block).
  std::string start_line(const StepReport& s, int n) const;
  /// `n` > 0: prefixed with the step's "[n/N]" (its start line is not the last one shown).
  std::string result_line(const StepReport& s, int n = 0) const;
  void describe_executor(StepReport& s, const Command& c);

  scene::SceneCell& scene_;
  Recorder& recorder_;
  Progress& progress_;
  std::set<std::string> robot_names_;
  std::map<std::string, std::string> gripper_robot_;  // gripper -> the robot carrying it
  mutable std::mutex mutex_;
  std::vector<StepReport> steps_;
  std::vector<int> parents_;
  std::vector<const Command*> commands_;
  std::set<std::size_t> running_;
  std::string current_;
  int leaves_ = 0, started_ = 0, finished_ = 0;
  std::vector<int> numbers_;           // per step: its "[n/N]" number once started (0 before)
  std::size_t last_started_ = SIZE_MAX;  // the step whose start line came last
};

/// "a, b" — the parts joined by `separator`.
std::string join(const std::vector<std::string>& parts, const char* separator);

}  // namespace centric::app
