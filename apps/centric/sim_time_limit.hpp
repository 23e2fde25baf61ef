// SimTimeLimit: the bound of `centric run --max-sim-time` on a task's control time.
#pragma once

#include "centric/command/command.hpp"
#include "centric/control/sim_control.hpp"

#include <atomic>
#include <optional>

namespace centric::app {

// Cancels the task at the first cycle after it has run `seconds` of control time (its motions
// stop within their limits). A cycle observer rather than a wait beside the task: a wait would
// keep the control cycling while the task plans, which costs it no control time otherwise.
class SimTimeLimit {
 public:
  SimTimeLimit(SimControl& control, Command& task, double seconds);
  ~SimTimeLimit();
  SimTimeLimit(const SimTimeLimit&) = delete;
  SimTimeLimit& operator=(const SimTimeLimit&) = delete;
  /// The control time at which the task was cancelled, if it was.
  std::optional<double> reached_at() const;

 private:
  SimControl& control_;
  int id_ = 0;
  double reached_at_ = 0;
  std::atomic<bool> reached_{false};
};

}  // namespace centric::app
