// Timeline: the scene's `timeline:` applied while the task runs. At the first control cycle at
// or after an event's time (counted from the control time the cell was built at) the obstacle is
// added to, moved in or removed from the world, on the control thread between two cycles (as
// every change a command makes), and the motion guard is told: running motions whose paths it
// now blocks stop within limits and plan again.
#pragma once

#include "centric/scene/scene_cell.hpp"
#include "scene/scene_problems.hpp"

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace centric {
class Cell;
class CollisionWorld;
class Gripper;
class Robot;
}

namespace centric::scene::detail {

class Timeline {
 public:
  /// One event, checked against the cell: its parent frame resolved (add, move).
  struct Event {
    TimelineEvent description;
    FrameId parent;
  };

  /// The events in time order (equal times in file order), each checked against the cell and
  /// the events before it: an obstacle is added once under a free name, only an obstacle there
  /// at that time is moved or removed, parents are the world or frames the cell has from the
  /// start. What is wrong goes to `problems`.
  static std::vector<Event> check(const SceneDescription& scene, const World& world, Problems& problems);

  /// `cell`: whose guard's monitor is told what changed. An obstacle that would appear inside
  /// one of `robots`, a tool or a piece is not put down (or moved): the event is refused and
  /// the timeline has failed (failure()).
  Timeline(World& world, SimControl& control, const Cell& cell, std::vector<Event> events,
           std::vector<const Robot*> robots, std::vector<const Gripper*> grippers);
  ~Timeline();
  Timeline(const Timeline&) = delete;
  Timeline& operator=(const Timeline&) = delete;

  /// The names of the obstacles it adds (the guard and monitors keep clear of them).
  std::vector<std::string> added_obstacles() const;
  std::vector<TimelineRecord> log() const;
  std::vector<TimelineRecord> not_reached() const;
  /// Why the timeline failed (an obstacle inside a robot, tool or piece; the first), if it did.
  std::optional<std::string> failure() const;

 private:
  void on_cycle(double t);
  TimelineRecord apply(const Event& e, double t);
  TimelineRecord record_of(const Event& e) const;
  // Why the obstacle `d` just put down or moved is inside a robot, tool or piece, if it is.
  std::optional<std::string> inside(const TimelineEvent& d, double t);

  World& world_;
  SimControl& control_;
  const Cell& cell_;
  std::vector<Event> events_;
  double t0_;
  std::size_t next_ = 0;  // written on the control thread, under mutex_
  int observer_ = -1;
  mutable std::mutex mutex_;
  std::vector<TimelineRecord> log_;
  std::optional<std::string> failure_;
  std::unique_ptr<CollisionWorld> collisions_;  // the control thread's, for inside()
};

}  // namespace centric::scene::detail
