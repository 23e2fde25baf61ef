// Progress: what `centric run` shows while a task runs. On a terminal a status line is redrawn
// in place (percent of the task, current step, simulated and wall time) above which each step
// prints when it starts and ends (which robot executed it and through which chain); elsewhere
// (a pipe, a CI log) only those plain lines. Events arrive from the control thread and are
// printed by the thread that calls poll(), so printing never slows a control cycle.
#pragma once

#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace centric::app {

class Progress {
 public:
  Progress(std::ostream& out, bool terminal, bool quiet) : out_(&out), terminal_(terminal), quiet_(quiet) {}

  /// Queues a line (any thread).
  void line(std::string text);
  /// Prints the queued lines and, on a terminal, the status line (the calling thread).
  void poll(double fraction, const std::string& current, double sim_s, double wall_s);
  /// Prints what is queued and ends the status line.
  void finish();

 private:
  std::ostream* out_;
  bool terminal_, quiet_;
  bool status_shown_ = false;
  std::mutex mutex_;
  std::vector<std::string> queued_;
};

}  // namespace centric::app
