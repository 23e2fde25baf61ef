// ServiceDirectory: the cell's manipulators and what they offer (the paper's Section II.C: a
// workpiece "can find matching manipulators"). A workpiece that is not held and receives a
// motion asks select() for the manipulators that can carry it from where it is to where it is
// to go: payload, a tool that fits one of its grip sites, both poses (and their approach poses)
// reachable within the joint limits, and not busy with another piece. Reservations make sure
// two robots never take the same piece and one robot does one thing at a time.
//
// Thread-safe once set up: selections and reservations may come from several commands at once
// (a Parallel block moving different pieces); add() the manipulators before the first select().
#pragma once

#include "centric/task/selection.hpp"

#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace centric {

class RobotControl;
class World;

class ServiceDirectory {
 public:
  /// `control` gives the robots' current joints (the start of every estimate) and their faults:
  /// a robot whose RobotState::fault is set is rejected as out of service while it lasts.
  ServiceDirectory(World& world, RobotControl& control);

  /// Offers `robot` with `gripper` (mounted on its flange; InvalidArgument otherwise).
  void add(Robot& robot, Gripper& gripper);
  const std::vector<Manipulator>& manipulators() const { return manipulators_; }

  /// Ranks the free manipulators that can do `request`; says why the others cannot. A hint
  /// that names a robot keeps only that robot's manipulators (the others are rejected as "not
  /// the robot asked for").
  Selection select(const PickRequest& request) const;

  /// Pairs of free manipulators on different robots that can carry `request`'s piece together:
  /// each judged as select() does, for half its mass, at a grip site of its own; of two sites
  /// each takes the one nearer its robot, so that their arms do not cross.
  TeamSelection select_team(const PickRequest& request) const;

  /// Reserves the manipulator for `object`: false if it is reserved already or the object is
  /// reserved by another manipulator. `X_W_place`, if given, is where the object's base is to be
  /// put: the selections made meanwhile check the later motions of their picks (the transfer,
  /// the place, the retreat) with the object there.
  bool reserve(const Manipulator& manipulator, const PhysicalObject& object,
               std::optional<Pose> X_W_place = std::nullopt);
  /// Reserves all of them for `object` at once (load sharing), or none: false if any is busy or
  /// the object is reserved already.
  bool reserve_team(const std::vector<Manipulator>& team, const PhysicalObject& object);
  /// Frees the manipulator (and its object); `wake`: call the waiters (see when_released).
  void release(const Manipulator& manipulator, bool wake = true);
  /// release(), if the manipulator is still reserved for `object` (a pick whose reservation the
  /// next pick took over with pass_on has nothing to free); true if it was.
  bool release_if_for(const Manipulator& manipulator, const PhysicalObject& object, bool wake = true);
  /// Moves the manipulator's reservation on to `object` without freeing it in between, so that
  /// no waiting pick takes the robot meanwhile: a pick that continues the robot's last motion
  /// (PickRequest::continues). False if the manipulator has no reservation, its robot has one
  /// for another of its manipulators, or `object` is reserved.
  bool pass_on(const Manipulator& manipulator, const PhysicalObject& object, std::optional<Pose> X_W_place);
  /// Who has `object` reserved ("" if nobody).
  std::string reserved_by(const PhysicalObject& object) const;

  /// How many releases there were so far: read it before select(), hand it to when_released().
  std::uint64_t releases() const;
  /// Calls `waiter` once, after the next release (on the releasing thread, with no lock held),
  /// or at once if a release happened since `seen` releases. Returns an id for forget(), or -1
  /// if it was called at once.
  int when_released(std::uint64_t seen, std::function<void()> waiter);
  /// The waiter will not be called (if it was not yet).
  void forget(int id);

 private:
  /// `share`: how many carry the piece; `taken`: a grip site another member uses; `only`: the
  /// one site to judge (empty: every site but `taken`).
  std::optional<Candidate> judge(const Manipulator& m, const PickRequest& request, Rejection* why, int share = 1,
                                 const std::string& taken = {}, const std::string& only = {}) const;
  /// Members `i` and `j` (first and second) whose sites are each nearer the other's robot would
  /// reach across each other: they swap sites if both can (the summed horizontal reach from
  /// their bases to their sites is shorter so).
  void uncross(const PickRequest& request, std::size_t i, std::size_t j, Candidate& first, Candidate& second) const;
  /// Frees the manipulator, only if it is reserved for `only_for` when that is given.
  bool free(const Manipulator& manipulator, bool wake, const PhysicalObject* only_for);

  World* world_;
  RobotControl* control_;
  std::vector<Manipulator> manipulators_;
  mutable std::mutex mutex_;
  std::vector<const PhysicalObject*> reserved_;  // per manipulator, null if free
  std::vector<std::optional<Pose>> places_;      // per manipulator: where its reserved object goes
  std::uint64_t releases_ = 0;
  int next_waiter_ = 0;
  std::vector<std::pair<int, std::function<void()>>> waiters_;
};

}  // namespace centric
