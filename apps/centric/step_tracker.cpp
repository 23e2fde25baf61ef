#include "centric/step_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace centric::app {

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string s;
  for (const auto& p : parts) {
    if (!s.empty()) s += separator;
    s += p;
  }
  return s;
}

StepTracker::StepTracker(scene::SceneCell& scene, const scene::Task& task, Recorder& recorder, Progress& progress)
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
  for (std::size_t i = 0; i < task.steps.size(); ++i) {
    commands_.push_back(task.steps[i].command.get());
    task.steps[i].command->observe([this, i](const Command& c) { changed(i, c); });
  }
}

double StepTracker::fraction() const {
  std::vector<const Command*> running;
  double done = 0;
  {
    std::lock_guard lock(mutex_);
    if (leaves_ == 0) return 1.0;
    done = finished_;
    for (std::size_t i : running_) running.push_back(commands_[i]);
  }
  // Asked outside the lock: a command's progress may ask its execution.
  for (const Command* c : running) done += c->progress();
  return done / leaves_;
}

std::vector<StepReport> StepTracker::reports() const {
  std::lock_guard lock(mutex_);
  std::vector<StepReport> out = steps_;
  // A block was executed by the robots of its steps, in the steps' order. Last step first, so
  // that a nested block has its robots before its parent takes them: each step's robots go in
  // front of what the later steps gave.
  for (std::size_t i = out.size(); i-- > 0;) {
    const int p = parents_[i];
    if (p < 0) continue;
    auto& robots = out[static_cast<std::size_t>(p)].robots;
    std::vector<std::string> merged = out[i].robots;
    for (const auto& r : robots)
      if (std::find(merged.begin(), merged.end(), r) == merged.end()) merged.push_back(r);
    robots = std::move(merged);
  }
  return out;
}

std::string StepTracker::current() const {
  std::lock_guard lock(mutex_);
  return current_;
}

void StepTracker::changed(std::size_t i, const Command& c) {
  const CommandStatus status = c.status();
  std::lock_guard lock(mutex_);
  StepReport& s = steps_[i];
  const double now = scene_.control().now();
  if (status == CommandStatus::running && std::isnan(s.start_s)) {
    s.start_s = now;
    s.status = status;
    if (!s.is_block) {
      number(i);
      running_.insert(i);
      current_ = s.text;
      recorder_.set_step(static_cast<int>(i));
      progress_.line(start_line(s, started_));
    }
  }
  if (is_final(status) && std::isnan(s.end_s)) {
    s.end_s = now;
    s.status = status;
    s.reason = c.reason();
    if (std::isnan(s.start_s)) s.start_s = now;
    if (!s.is_block) {
      describe_executor(s, c);
      running_.erase(i);
      ++finished_;
    }
    if (!s.is_block || status != CommandStatus::succeeded) {
      // A step that ends without a start line shown (a block, or a step that failed or was
      // cancelled before it ran) gets one, so that its result says what it is the result of.
      if (s.is_block) {
        progress_.line(start_line(s, 0));
      } else if (i >= numbers_.size() || numbers_[i] == 0) {
        number(i);
        progress_.line(start_line(s, started_));
      }
      // Another step started since (a parallel block): say which one this is.
      const int n = !s.is_block && i != last_started_ ? numbers_[i] : 0;
      progress_.line(result_line(s, n));
    }
  }
}

void StepTracker::number(std::size_t i) {
  ++started_;
  if (numbers_.size() <= i) numbers_.resize(steps_.size(), 0);
  numbers_[i] = started_;
  last_started_ = i;
}

std::string StepTracker::start_line(const StepReport& s, int n) const {
  char head[32] = "";
  if (n > 0) std::snprintf(head, sizeof head, "[%d/%d] ", n, leaves_);
  return std::string(static_cast<std::size_t>(2 * s.depth), ' ') + head + s.text + "  (" + s.where.to_string() + ")";
}

std::string StepTracker::result_line(const StepReport& s, int n) const {
  std::string l(static_cast<std::size_t>(2 * s.depth) + 6, ' ');
  if (n > 0) {
    char head[32];
    std::snprintf(head, sizeof head, "[%d/%d] ", n, leaves_);
    l += head;
  }
  l += to_string(s.status);
  char times[64];
  std::snprintf(times, sizeof times, " at %.3f s (%.3f s)", s.end_s, s.end_s - s.start_s);
  l += times;
  if (!s.robots.empty()) l += " by " + join(s.robots, " + ");
  if (!s.chain.empty()) l += ", delegated " + s.chain;
  if (!s.reason.empty()) l += ": " + s.reason;
  return l;
}

// Who executed the step, read off its delegation trace: the robots on the chain, and for a
// grip or release the robot that carries the gripper.
void StepTracker::describe_executor(StepReport& s, const Command& c) {
  std::vector<std::string> chain;
  for (const DelegationStep& d : c.trace().steps()) {
    if (chain.empty() || chain.back() != d.object) chain.push_back(d.object);
    if (d.strategy == "Pick" || d.strategy == "Selection") s.selection.push_back(d.object + ": " + d.action);
    std::string robot;
    if (robot_names_.count(d.object)) robot = d.object;
    else if (const auto it = gripper_robot_.find(d.object); it != gripper_robot_.end()) robot = it->second;
    if (!robot.empty() && std::find(s.robots.begin(), s.robots.end(), robot) == s.robots.end())
      s.robots.push_back(robot);
  }
  if (chain.size() > 1) s.chain = join(chain, " -> ");
}

}  // namespace centric::app
