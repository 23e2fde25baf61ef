#include "centric/command/macro_commands.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/hand_over.hpp"
#include "centric/command/motion_command.hpp"
#include "command_reporter.hpp"
#include "internal/concat.hpp"

namespace centric {

MacroCommand::MacroCommand(std::vector<CommandPtr> children) : children_(std::move(children)) {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    if (!children_[i]) {
      std::string msg = "macro command: child ";
      msg += std::to_string(i);
      msg += " is null";
      throw InvalidArgument(msg);
    }
  }
}

void MacroCommand::cancelled_unstarted() {
  for (const CommandPtr& c : children_)
    if (!c->started()) c->cancel();  // nested blocks pass it on in turn
}

Cell* MacroCommand::cell() const {
  for (const auto& c : children_)
    if (Cell* cell = c->cell()) return cell;
  return nullptr;
}

void MacroCommand::fail_with_child(std::size_t i, const Command& child) {
  std::string msg = text();
  msg += ": child ";
  msg += std::to_string(i + 1);
  msg += " of ";
  msg += std::to_string(children_.size());
  msg += " ('";
  msg += child.text();
  msg += "') ";
  msg += to_string(child.status());
  msg += ": ";
  msg += child.reason();
  // Keep the child's error type (NoHandlerError, MotionError, ...) when there is one; the
  // message says which child.
  CommandReporter::fail(*this, std::make_exception_ptr(CommandFailed(msg, child.error())));
}

bool MacroCommand::children_ready() {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    std::string problem;
    if (children_[i]->started()) problem = "was started before";
    for (std::size_t k = 0; k < i && problem.empty(); ++k)
      if (children_[k] == children_[i]) problem = internal::cat("is also child ", std::to_string(k + 1));
    if (problem.empty()) continue;
    std::string msg = internal::cat(text(), ": child ", std::to_string(i + 1), " ('", children_[i]->text(), "') ",
                                    problem, "; a macro runs fresh commands (clone() them)");
    CommandReporter::fail(*this, std::make_exception_ptr(CommandStateError(msg)));
    return false;
  }
  return true;
}

namespace {
std::string list_text(const char* kind, const std::vector<CommandPtr>& children) {
  std::string out = kind;
  out += " of ";
  out += std::to_string(children.size());
  out += children.size() == 1 ? " command" : " commands";
  return out;
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Sequence

std::shared_ptr<Sequence> Sequence::make(std::vector<CommandPtr> children) {
  return std::shared_ptr<Sequence>(new Sequence(std::move(children)));
}

std::string Sequence::text() const { return list_text("sequence", children_); }

std::shared_ptr<Command> Sequence::clone() const {
  std::vector<CommandPtr> copies;
  for (const auto& c : children_) copies.push_back(c->clone());
  return make(std::move(copies));
}

std::shared_ptr<Command> Sequence::make_undo(std::string* why) const {
  std::vector<CommandPtr> undos;
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
    auto u = (*it)->make_undo(why);
    if (!u) return nullptr;
    undos.push_back(std::move(u));
  }
  return make(std::move(undos));
}

void Sequence::start() {
  if (!children_ready()) return;
  hand_overs_.assign(children_.size(), nullptr);
  CommandReporter::running(*this);
  run(0);
}

// Child i - 1 has succeeded (or i is 0): child i runs, unless a hand-over started it already.
void Sequence::run(std::size_t i) {
  if (is_final(status())) return;
  if (i == children_.size()) {
    CommandReporter::succeed(*this);
    return;
  }
  if (children_[i]->started() && !cancel_requested()) {
    if (is_final(children_[i]->status())) child_done(i);
    return;
  }
  if (cancel_requested()) {
    for (std::size_t k = i; k < children_.size(); ++k) children_[k]->cancel();
    CommandReporter::cancelled(*this, "cancelled");
    return;
  }
  start_child(i);
}

void Sequence::start_child(std::size_t i) {
  auto self = std::static_pointer_cast<Sequence>(shared_from_this());
  const CommandPtr& child = children_[i];
  link_hand_over(i);
  child->observe([self, i](const Command& c) {
    if (is_final(c.status())) self->child_done(i);
  });
  std::weak_ptr<Sequence> weak = self;
  set_canceller([weak] {
    if (auto s = weak.lock())
      for (const CommandPtr& c : s->children_)
        if (c->started() && !is_final(c->status())) c->cancel();
  });
  try {
    if (!child->started()) child->execute();  // not if cancelled meanwhile
  } catch (...) {
    // A child that cannot start (already executed) fails the sequence like a failed child.
    for (std::size_t k = i + 1; k < children_.size(); ++k) children_[k]->cancel();
    CommandReporter::fail(*this, std::current_exception());
  }
}

// A motion with a blend followed by a motion: the first may hand its robot over to the second,
// which then starts early (hand_over.hpp).
void Sequence::link_hand_over(std::size_t i) {
  if (i + 1 >= children_.size()) return;
  auto* first = dynamic_cast<MotionCommand*>(children_[i].get());
  auto next = std::dynamic_pointer_cast<MotionCommand>(children_[i + 1]);
  if (!first || !next || !(first->goal().blend > 0.0)) return;
  auto link = std::make_shared<HandOver>();
  std::weak_ptr<Sequence> weak = std::static_pointer_cast<Sequence>(shared_from_this());
  link->set_start_next([weak, i] {
    auto s = weak.lock();
    if (!s || s->cancel_requested() || s->children_[i + 1]->started()) return;
    s->start_child(i + 1);
  });
  link->set_next_start([weak_next = std::weak_ptr<MotionCommand>(next)](const Pose& X_W_point) {
    if (auto n = weak_next.lock()) n->set_start_pose(X_W_point);
  });
  first->hand_over_to(link);
  next->take_over_from(link);
  hand_overs_[i] = std::move(link);
}

// Child i ended. Judged first; only then is what waited for it told (the next motion, started
// early, may then end and with it this sequence, after which nothing here may touch the cell).
void Sequence::child_done(std::size_t i) {
  const bool succeeded = children_[i]->status() == CommandStatus::succeeded;
  judge_child(i);
  if (hand_overs_[i]) hand_overs_[i]->first_ended(succeeded);
}

// A child started early by a hand-over that ends before the one before it is judged when that
// one has ended (the sequence's order of outcomes stays); a sequence that has ended judges none.
void Sequence::judge_child(std::size_t i) {
  if (is_final(status())) return;
  const Command& c = *children_[i];
  if (i > 0 && !is_final(children_[i - 1]->status())) return;
  if (c.status() == CommandStatus::succeeded) {
    report_progress(static_cast<double>(i + 1) / static_cast<double>(children_.size()));
    run(i + 1);
    return;
  }
  for (std::size_t k = i + 1; k < children_.size(); ++k) children_[k]->cancel();
  if (c.status() == CommandStatus::cancelled && cancel_requested()) {
    CommandReporter::cancelled(*this, "cancelled");
  } else {
    fail_with_child(i, c);
  }
}

void Sequence::cancel_running() {}  // the canceller (the running child) was set by run()

// ---------------------------------------------------------------------------------------------
// Parallel

std::shared_ptr<Parallel> Parallel::make(std::vector<CommandPtr> children) {
  return std::shared_ptr<Parallel>(new Parallel(std::move(children)));
}

std::string Parallel::text() const { return list_text("parallel", children_); }

std::shared_ptr<Command> Parallel::clone() const {
  std::vector<CommandPtr> copies;
  for (const auto& c : children_) copies.push_back(c->clone());
  return make(std::move(copies));
}

std::shared_ptr<Command> Parallel::make_undo(std::string* why) const {
  std::vector<CommandPtr> undos;
  for (const auto& c : children_) {
    auto u = c->make_undo(why);
    if (!u) return nullptr;
    undos.push_back(std::move(u));
  }
  return make(std::move(undos));
}

void Parallel::start() {
  if (!children_ready()) return;
  CommandReporter::running(*this);
  if (children_.empty()) {
    CommandReporter::succeed(*this);
    return;
  }
  auto self = std::static_pointer_cast<Parallel>(shared_from_this());
  for (std::size_t i = 0; i < children_.size(); ++i) {
    children_[i]->observe([self, i](const Command& c) {
      if (is_final(c.status())) self->child_done(i);
    });
  }
  std::vector<std::weak_ptr<Command>> weak(children_.begin(), children_.end());
  set_canceller([weak] {
    for (const auto& w : weak)
      if (auto c = w.lock()) c->cancel();
  });
  // Children start at one control cycle, however long planning them takes.
  ControlHold hold;
  if (Cell* c = cell()) hold = c->control().hold();
  for (std::size_t i = 0; i < children_.size(); ++i) {
    if (children_[i]->started()) continue;  // cancelled meanwhile: its observer counted it
    children_[i]->execute();
  }
}

void Parallel::child_done(std::size_t i) {
  bool first_failure = false, all_done = false;
  double fraction = 0.0;
  {
    std::lock_guard lock(mutex_);
    ++finished_;
    const CommandStatus s = children_[i]->status();
    if (s != CommandStatus::succeeded && !failed_) {
      failed_ = true;
      first_failure = true;
      first_failed_ = i;
    }
    all_done = finished_ == children_.size();
    fraction = static_cast<double>(finished_) / static_cast<double>(children_.size());
  }
  if (first_failure)
    for (std::size_t k = 0; k < children_.size(); ++k)
      if (k != i) children_[k]->cancel();
  report_progress(fraction);
  if (!all_done) return;
  if (!failed_) {
    CommandReporter::succeed(*this);
  } else if (cancel_requested()) {
    CommandReporter::cancelled(*this, "cancelled");
  } else {
    fail_with_child(first_failed_, *children_[first_failed_]);
  }
}

void Parallel::cancel_running() {}  // the canceller (every child) was set by start()

}  // namespace centric
