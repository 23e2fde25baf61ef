// The commands a thread is starting, innermost last: a search deep below a command's start() (a
// path planned for its motion, which may take up to `planning_time`) asks whether any of them
// was cancelled and ends early, so that cancelling a task takes effect while it plans. Per
// thread: a command's start() runs on the thread that executes it.
#pragma once

#include <functional>

namespace centric::detail {

/// While it lives, a command is one of this thread's commands being started; `cancelled` asks
/// it whether a cancel was asked of it.
class CancelScope {
 public:
  explicit CancelScope(std::function<bool()> cancelled);
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  std::function<bool()> cancelled_;
};

/// Whether a cancel was asked of one of the commands this thread is starting.
bool cancelled_here();

}  // namespace centric::detail
