#include "centric/progress.hpp"

#include <cstdio>

namespace centric::app {

void Progress::line(std::string text) {
  std::lock_guard lock(mutex_);
  queued_.push_back(std::move(text));
}

void Progress::poll(double fraction, const std::string& current, double sim_s, double wall_s) {
  std::vector<std::string> lines;
  {
    std::lock_guard lock(mutex_);
    lines.swap(queued_);
  }
  if (quiet_) return;
  if (terminal_ && status_shown_ && !lines.empty()) *out_ << "\r\033[K";
  for (const auto& l : lines) *out_ << l << '\n';
  if (terminal_) {
    char status[96];
    std::snprintf(status, sizeof status, "%3.0f%% | sim %7.3f s | wall %6.2f s | ", 100.0 * fraction, sim_s, wall_s);
    std::string s = status + current;
    if (s.size() > 110) s.resize(110);
    *out_ << "\r\033[K" << s << std::flush;
    status_shown_ = true;
  } else {
    *out_ << std::flush;
  }
}

void Progress::finish() {
  std::vector<std::string> lines;
  {
    std::lock_guard lock(mutex_);
    lines.swap(queued_);
  }
  if (quiet_) return;
  if (terminal_ && status_shown_) *out_ << "\r\033[K";
  status_shown_ = false;
  for (const auto& l : lines) *out_ << l << '\n';
  *out_ << std::flush;
}

}  // namespace centric::app
