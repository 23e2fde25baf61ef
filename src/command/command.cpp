#include "centric/command/command.hpp"

#include "centric/command/cell.hpp"
#include "cancel_scope.hpp"

#include <chrono>
#include <utility>
#include "internal/concat.hpp"

namespace centric {

namespace {

// Wall time of the execute() calls made inside the one running on this thread: execute()
// subtracts it from its own, so that every command counts only its own processing.
thread_local double nested_execute_s = 0.0;

std::string what_of(const std::exception_ptr& error) {
  if (!error) return "failed";
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown error";
  }
}

}  // namespace

const char* to_string(CommandStatus status) {
  switch (status) {
    case CommandStatus::created: return "created";
    case CommandStatus::running: return "running";
    case CommandStatus::succeeded: return "succeeded";
    case CommandStatus::failed: return "failed";
    case CommandStatus::cancelled: return "cancelled";
  }
  return "unknown";
}

Command::Command() : trace_(std::make_shared<DelegationTrace>()) {}

Command& Command::execute() {
  {
    std::lock_guard lock(mutex_);
    if (started_ || status_ != CommandStatus::created) {
      std::string msg = "command '";
      msg += text();
      msg += status_ == CommandStatus::cancelled && cancel_requested_
                 ? "' was cancelled before it started"
                 : "' was already executed (a command runs once; clone() it to run it again)";
      throw CommandStateError(msg);
    }
    started_ = true;
  }
  // Taken before start(): once the command is final its issuer may take the cell down while
  // this thread is still on its way out of start().
  const Cell* c = cell();
  const std::shared_ptr<PlanningTally> tally = c ? c->planning_tally() : nullptr;
  add_planning(own_wall_s([this] {
                 try {
                   const detail::CancelScope scope([this] { return cancel_requested(); });
                   start();
                 } catch (...) {
                   fail(std::current_exception());
                 }
               }),
               tally.get());
  return *this;
}

double Command::own_wall_s(const std::function<void()>& work) {
  const auto t0 = std::chrono::steady_clock::now();
  const double outer = std::exchange(nested_execute_s, 0.0);
  try {
    work();
  } catch (...) {
    nested_execute_s = outer;
    throw;
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double own = total - nested_execute_s;
  nested_execute_s = outer + total;
  return own;
}

void Command::add_planning(double wall_s, PlanningTally* tally) {
  {
    std::lock_guard lock(mutex_);
    planning_wall_s_ += wall_s;
  }
  if (tally) tally->add(wall_s);
}

double Command::planning_wall_s() const {
  std::lock_guard lock(mutex_);
  return planning_wall_s_;
}

void Command::cancel() {
  std::function<void()> canceller;
  bool never_started = false;
  {
    std::lock_guard lock(mutex_);
    if (is_final(status_)) return;
    cancel_requested_ = true;
    if (!started_) {
      started_ = true;  // it never runs: execute() now throws
      never_started = true;
    } else {
      canceller = canceller_;
    }
  }
  if (never_started) {
    cancelled("cancelled before it started");
    cancelled_unstarted();
    return;
  }
  if (canceller) canceller();
  else cancel_running();
}

void Command::cancel_running() { cancelled("cancelled"); }

namespace detail {
namespace {
thread_local std::vector<const std::function<bool()>*> starting;
}  // namespace

CancelScope::CancelScope(std::function<bool()> cancelled) : cancelled_(std::move(cancelled)) {
  starting.push_back(&cancelled_);
}
CancelScope::~CancelScope() { starting.pop_back(); }

bool cancelled_here() {
  for (const std::function<bool()>* cancelled : starting)
    if ((*cancelled)()) return true;
  return false;
}
}  // namespace detail

bool Command::cancel_requested() const {
  std::lock_guard lock(mutex_);
  return cancel_requested_;
}

CommandStatus Command::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::string Command::reason() const {
  std::lock_guard lock(mutex_);
  return reason_;
}

std::exception_ptr Command::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

double Command::progress() const {
  std::function<double()> source;
  {
    std::lock_guard lock(mutex_);
    if (status_ == CommandStatus::succeeded) return 1.0;
    if (status_ != CommandStatus::running || !progress_source_) return progress_;
    source = progress_source_;
  }
  return source();
}

CommandStatus Command::wait() const {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return settled_; });
  return status_;
}

bool Command::wait_for(double seconds) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return settled_; });
}

void Command::get() const {
  const CommandStatus s = wait();
  if (s == CommandStatus::succeeded) return;
  std::exception_ptr e = error();
  if (e) std::rethrow_exception(e);
  std::string msg = "command '";
  msg += text();
  msg += "' ended as ";
  msg += to_string(s);
  throw CommandStateError(msg);
}

void Command::observe(Observer observer) {
  {
    std::lock_guard lock(mutex_);
    if (!is_final(status_)) {
      observers_.push_back(std::move(observer));
      return;
    }
  }
  observer(*this);  // final already: told at once, as Execution::on_done does
}

bool Command::started() const {
  std::lock_guard lock(mutex_);
  return started_;
}

std::shared_ptr<Command> Command::make_undo(std::string* why) const {
  if (why) {
    *why = internal::cat("'", text(), "' cannot be undone");
  }
  return nullptr;
}

void Command::follow(const std::shared_ptr<Command>& child) {
  child->trace_ = trace_;
  // Observe first: a cancel that comes with the canceller must find the child observed.
  auto self = shared_from_this();
  child->observe([self](const Command& c) {
    const CommandStatus s = c.status();
    if (s == CommandStatus::running) self->set_running();
    if (!is_final(s)) return;
    self->finish(s, c.error(), c.reason());
  });
  std::weak_ptr<Command> weak_child = child;
  set_progress_source([weak_child] {
    auto c = weak_child.lock();
    return c ? c->progress() : 0.0;
  });
  set_canceller([weak_child] {
    if (auto c = weak_child.lock()) c->cancel();
  });
}

void Command::set_running() {
  {
    std::lock_guard lock(mutex_);
    if (status_ != CommandStatus::created) return;
    status_ = CommandStatus::running;
  }
  notify();
}

void Command::succeed() { finish(CommandStatus::succeeded, nullptr, {}); }

void Command::fail(std::exception_ptr error) {
  std::string why = what_of(error);
  finish(CommandStatus::failed, std::move(error), std::move(why));
}

void Command::abort(std::exception_ptr error) {
  if (!error) error = std::make_exception_ptr(ExecutionFailed(internal::cat("'", text(), "' aborted")));
  {
    std::lock_guard lock(mutex_);
    if (is_final(status_) || abort_error_) return;
    abort_error_ = std::move(error);
  }
  cancel();  // whatever end it comes to, finish() makes it this failure
}

void Command::cancelled(const std::string& why) {
  std::string msg = "'";
  msg += text();
  msg += "' ";
  msg += why;
  finish(CommandStatus::cancelled, std::make_exception_ptr(CommandCancelled(msg)), why);
}

bool Command::finish(CommandStatus status, std::exception_ptr error, std::string reason) {
  std::vector<Observer> observers;
  {
    std::lock_guard lock(mutex_);
    if (is_final(status_)) return false;
    if (abort_error_) {
      status = CommandStatus::failed;
      reason = what_of(abort_error_);
      error = abort_error_;
    }
    status_ = status;
    error_ = std::move(error);
    reason_ = std::move(reason);
    if (status == CommandStatus::succeeded) progress_ = 1.0;
    progress_source_ = nullptr;
    canceller_ = nullptr;
    // Observers are told once more, then dropped: they may hold this command's parents.
    observers.swap(observers_);
  }
  for (const auto& o : observers) o(*this);
  // wait() returns only now, so a waiter never races the observers it registered.
  {
    std::lock_guard lock(mutex_);
    settled_ = true;
  }
  changed_.notify_all();
  return true;
}

void Command::notify() {
  std::vector<Observer> observers;
  {
    std::lock_guard lock(mutex_);
    observers = observers_;
  }
  changed_.notify_all();
  for (const auto& o : observers) {
    try {
      o(*this);
    } catch (...) {
      abort(std::current_exception());
    }
    if (done()) return;  // aborted: the rest heard the end from finish()
  }
}

void Command::report_progress(double fraction) {
  {
    std::lock_guard lock(mutex_);
    if (is_final(status_)) return;
    progress_ = fraction;
  }
  notify();
}

void Command::set_progress_source(std::function<double()> source) {
  std::lock_guard lock(mutex_);
  progress_source_ = std::move(source);
}

void Command::set_canceller(std::function<void()> canceller) {
  {
    std::lock_guard lock(mutex_);
    if (is_final(status_)) return;
    canceller_ = canceller;
    if (!cancel_requested_) return;
  }
  // cancel() came before there was anything to stop: stop it now.
  canceller();
}

}  // namespace centric
