// HandOver: how a Sequence lets a motion command pass its robot on to the next motion command
// before it ends, so that the robot blends through the corner instead of stopping there (as a
// vendor's controller does with its advance run: KUKA's C_DIS, UR's blend radius).
//
// The first command's robot offers its running motion (offer) and says when the moved point has
// entered the blend radius (entered); the Sequence then starts the next command early. That
// command's robot takes the offer (take), plans its motion from the corner, blends it into the
// running one from the next control cycle on and hands over (RobotControl::continue_with): the
// first command ends then, the second goes on. Where it cannot (another robot, a control that
// cannot hand over, a blend that would collide or exceed a limit), the next command waits until
// the first has ended (after_first) and starts from rest at the corner, as without a blend.
#pragma once

#include "centric/control/execution.hpp"
#include "centric/math/pose.hpp"
#include "centric/motion/trajectory.hpp"

#include <functional>
#include <mutex>
#include <optional>

namespace centric {

class Robot;

class HandOver {
 public:
  /// A running motion that may be continued.
  struct Offer {
    const Robot* robot = nullptr;
    Execution execution;    // the running motion (one robot)
    Trajectory trajectory;  // what it runs, time 0 at execution.start_time()
    Pose X_FP;              // the moved point on the flange
    double radius = 0.0;    // [m] the blend radius at the corner (the trajectory's end), at most
                            // half the motion's straight length
    double asked = 0.0;     // [m] the radius the motion asked for
  };

  /// The Sequence: how to start the next command early (run at most once, by entered()).
  void set_start_next(std::function<void()> start);
  /// The first command's robot strategy: its running motion (replacing an earlier one, after
  /// a replan), and, once the moved point is within the radius, entered().
  void offer(Offer offer);
  void entered();
  /// The next command's robot strategy: the offer, if it is `robot`'s and still running; taken
  /// once.
  std::optional<Offer> take(const Robot& robot);
  /// Whose motion is offered and where it ends, without taking it: for a next command that
  /// chooses its robot first (a pick, which selects the offering robot if it is the best).
  struct Offered {
    const Robot* robot = nullptr;
    JointVector q_end;
  };
  std::optional<Offered> offered();
  /// The Sequence: where to record the next command's start (for its undo) once it took over.
  void set_next_start(std::function<void(const Pose& X_W_point)> record);
  /// The next command's robot strategy, having taken over: its point's pose at the corner.
  void taken_at(const Pose& X_W_point);
  bool first_has_ended();
  /// Runs go(ok) once the first command has ended (at once if it has): ok whether it succeeded.
  void after_first(std::function<void(bool ok)> go);
  /// The Sequence, when the first command has ended.
  void first_ended(bool succeeded);

 private:
  std::mutex mutex_;
  std::optional<Offer> offer_;
  std::function<void()> start_next_;
  std::function<void(bool)> after_first_;
  std::function<void(const Pose&)> next_start_;
  bool first_ended_ = false;
  bool first_succeeded_ = false;
};

}  // namespace centric
