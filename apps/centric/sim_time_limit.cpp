#include "centric/sim_time_limit.hpp"

namespace centric::app {

SimTimeLimit::SimTimeLimit(SimControl& control, Command& task, double seconds) : control_(control) {
  const double end = control.now() + seconds;
  id_ = control.on_cycle([this, &task, end](double t) {
    if (t <= end || reached_.load()) return;
    reached_at_ = t;
    reached_.store(true);  // after reached_at_: the reader loads the flag first
    task.cancel();
  });
}

SimTimeLimit::~SimTimeLimit() { control_.remove_cycle_observer(id_); }

std::optional<double> SimTimeLimit::reached_at() const {
  if (!reached_.load()) return std::nullopt;
  return reached_at_;
}

}  // namespace centric::app
