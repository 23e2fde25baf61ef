#include "centric/command/hand_over.hpp"

#include <utility>

namespace centric {

void HandOver::set_start_next(std::function<void()> start) {
  std::lock_guard lock(mutex_);
  start_next_ = std::move(start);
}

void HandOver::offer(Offer offer) {
  std::lock_guard lock(mutex_);
  offer_ = std::move(offer);
}

void HandOver::entered() {
  std::function<void()> start;
  {
    std::lock_guard lock(mutex_);
    if (!offer_ || offer_->execution.done()) return;
    start = std::exchange(start_next_, nullptr);
  }
  if (start) start();
}

std::optional<HandOver::Offer> HandOver::take(const Robot& robot) {
  std::lock_guard lock(mutex_);
  if (!offer_ || offer_->robot != &robot || offer_->execution.done()) return std::nullopt;
  std::optional<Offer> out = std::move(offer_);
  offer_.reset();
  return out;
}

std::optional<HandOver::Offered> HandOver::offered() {
  std::lock_guard lock(mutex_);
  if (!offer_ || offer_->execution.done()) return std::nullopt;
  return Offered{offer_->robot, offer_->trajectory.goal()};
}

void HandOver::set_next_start(std::function<void(const Pose&)> record) {
  std::lock_guard lock(mutex_);
  next_start_ = std::move(record);
}

void HandOver::taken_at(const Pose& X_W_point) {
  std::function<void(const Pose&)> record;
  {
    std::lock_guard lock(mutex_);
    record = std::exchange(next_start_, nullptr);
  }
  if (record) record(X_W_point);
}

bool HandOver::first_has_ended() {
  std::lock_guard lock(mutex_);
  return first_ended_;
}

void HandOver::after_first(std::function<void(bool)> go) {
  bool ok = false;
  {
    std::lock_guard lock(mutex_);
    if (!first_ended_) {
      after_first_ = std::move(go);
      return;
    }
    ok = first_succeeded_;
  }
  go(ok);
}

void HandOver::first_ended(bool succeeded) {
  std::function<void(bool)> go;
  {
    std::lock_guard lock(mutex_);
    if (first_ended_) return;
    first_ended_ = true;
    first_succeeded_ = succeeded;
    offer_.reset();
    start_next_ = nullptr;
    go = std::exchange(after_first_, nullptr);
  }
  if (go) go(succeeded);
}

}  // namespace centric
