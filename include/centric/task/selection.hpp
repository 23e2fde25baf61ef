// Manipulator selection: what a workpiece asks the service directory for, and the answer. A
// request names the piece, where it is to go and an optional robot hint; the answer ranks the
// manipulators that can do it (shortest estimated execution time first) and says for every
// other one why not: "ur5e+cup: payload 4.6 kg < 6 kg", "ur10e+gripper: cannot reach box1 at
// grip_top at the place pose", "panda+jaws: no grip site of box1 fits a parallel-jaw gripper".
#pragma once

#include "centric/math/pose.hpp"
#include "centric/robot/kinematics.hpp"
#include "centric/task/manipulator.hpp"

#include <string>
#include <vector>

namespace centric {

class Cell;
class MotionGuard;

class PhysicalObject;

struct PickRequest {
  const PhysicalObject* object = nullptr;
  Pose X_W_place;    // where the object's base is to be put (world)
  std::string hint;  // a robot name the user asked for (`with:`); empty: any
  /// Distances [m] of the approach and retreat (along the grip frame's -z) and of the lift
  /// (world z) at both ends: those poses must be reachable too.
  double approach = 0.1;
  double lift = 0.1;
  /// The cell's motion guard, if it checks: then a grip site counts only where some arm
  /// configuration reaches its approach and the piece without colliding (as things are now).
  /// Null: no geometric check.
  MotionGuard* guard = nullptr;
  /// The cell (its Cartesian limits and control cycle), if set: then a grip site counts only
  /// where the pick's straight lines (onto it, the lift, down onto the place, the retreat) can be
  /// followed in the arm configuration chosen, at `speed` for the place (the issuer's fraction).
  const Cell* cell = nullptr;
  double speed = 1.0;
  /// A robot whose running motion (the retreat of its current pick) this pick is to continue
  /// without a stop (hand_over.hpp): it is judged as free, from `q_continued` (where that motion
  /// ends), with the piece it is busy with on its place and the other robots where they are.
  const Robot* continues = nullptr;
  JointVector q_continued;
};

/// One manipulator that can do it, with the plan it was judged by.
struct Candidate {
  Manipulator manipulator;
  std::string site;        // the grip frame it would take the piece at
  JointVector q_pick;      // TCP on the grip frame where the piece is now
  JointVector q_approach;  // TCP at the approach to it (the arm configuration of q_pick)
  JointVector q_place;     // TCP on the grip frame at the place pose
  double estimated_s = 0;  // PTP durations start -> pick -> place [s], the ranking key
  /// The approach (and retreat) distance and the lift the pick was judged with [m]: the ones
  /// asked for, or shorter ones where those are out of reach or blocked.
  double approach = 0.1;
  double lift = 0.1;
};

/// Manipulators that carry one piece together (load sharing), each at its own grip site.
struct Team {
  std::vector<Candidate> members;
  double estimated_s = 0;  // the slowest member's estimate
  /// "a+ga at grip_px and b+gb at grip_nx (est. 3.1 s)".
  std::string describe() const;
};

struct Rejection {
  std::string manipulator;  // "ur5e+cup"
  std::string reason;       // "payload 4.6 kg < 6 kg"
  bool busy = false;        // only because it works on another piece now (it will be free)
};

struct Selection {
  std::vector<Candidate> ranked;  // best first
  std::vector<Rejection> rejected;
  bool ok() const { return !ranked.empty(); }
  /// No one can do it now, but a busy manipulator might when it is free.
  bool worth_waiting() const;
  /// "ur10e+gripper (est. 3.2 s); rejected: ur5e+cup: payload 4.6 kg < 6 kg".
  std::string describe() const;
};

/// Pairs that could share a piece no single manipulator can carry, best first, with why the
/// members were rejected when no pair works.
struct TeamSelection {
  std::vector<Team> ranked;
  std::vector<Rejection> rejected;  // per manipulator, judged for half the load
  int able_robots = 0;  // robots with a manipulator that could take a share now
  int busy_robots = 0;  // other robots, only busy with another piece
  bool ok() const { return !ranked.empty(); }
  /// No team now, but there would be robots enough for one once the busy ones are free.
  bool worth_waiting() const { return !ok() && busy_robots > 0 && able_robots + busy_robots >= 2; }
  std::string describe() const;
};

}  // namespace centric
