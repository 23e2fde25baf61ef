// PickStrategy: the strategy of workpieces that rest (it takes Cell::set_resting_strategy's
// slot). A grip is handled as RestingStrategy does. A motion of the piece (or of one of its
// frames) asks the ServiceDirectory for a manipulator, reserves the best one and expands the
// command into the steps a programmer would have written for that robot:
//
//   approach  ptp of the TCP to the grip frame, backed off along the frame's -z
//   grip      lin onto the grip frame, then the grip itself
//   lift      lin straight up (world z), by PickOptions::lift or the piece's height plus clearance
//   transfer  a joint move (ptp; an arc keeps its via point) to above the place pose
//   place     lin down onto the place pose
//   release   onto the target's object (it rests there from then on)
//   retreat   lin of the TCP back along the grip frame's -z
//
// The piece's strategy changes on its own: held (delegation) after the grip, resting (this
// one again) after the release. No manipulator can do it: the command fails before any motion
// with NoHandlerError naming the piece and why every candidate was rejected. Only busy ones
// could (another piece has them, e.g. in a Parallel block with more pieces than robots): the
// command waits, running, and tries again when a manipulator is released. No single one can
// but two on different robots can together: they share the load — both approach and grip, the
// piece then moves as one synchronized line of both robots (LoadSharingStrategy), both release
// and retreat; while a member they need is busy, the command waits for it the same way. The
// manipulators stay reserved until the expanded sequence is final. In a Sequence whose motion
// before (the last pick's, with a blend) hands over early, the next pick started meanwhile
// continues the same robot from its retreat without a stop when that robot is the best for it:
// the retreat blends into the next approach, and the reservation passes on from piece to piece.
//
// The lift and the move go to poses computed when the command is processed (the place pose
// raised along world z, the target being static while the piece is picked); the place itself
// looks the target up again, so a target that moved meanwhile is honoured. A target that
// moves with the piece or the manipulator is frozen where it was at that moment.
#pragma once

#include "centric/command/processing_strategy.hpp"
#include "centric/command/resting_strategy.hpp"
#include "centric/task/service_directory.hpp"

#include <memory>

namespace centric {

class HandOver;
class MotionCommand;

struct PickOptions {
  double approach = 0.1;  // distance [m] along the grip frame's -z to approach and retreat
  double lift = 0.1;      // height [m] lifted after the grip and lowered before the release
  /// The lift is at least the piece's own height plus this [m], so that the transfer clears
  /// neighbours as tall as the piece (boxes side by side on a table).
  double clearance = 0.05;
  /// The blend radius [m] of the pick's own corners (above the grip, at the top of the lift,
  /// above the place): the robot passes them without stopping (hand_over.hpp), by at most half
  /// the approach or lift, so that it leaves and joins those lines on the lines themselves.
  /// 0: exact stops. Grip and release are exact stops whatever it is.
  double blend = 0.0;
};

class PickStrategy final : public ProcessingStrategy {
 public:
  explicit PickStrategy(std::shared_ptr<ServiceDirectory> directory, PickOptions options = {});
  std::string name() const override { return "Pick"; }
  std::string accepts() const override { return "Lin, Ptp, Circ (picks the piece first), Grip"; }
  void process(const CommandableObject& object, Command& command) override;
  /// A pick a Sequence starts early (the motion before, the last pick's retreat, still runs)
  /// continues that robot without a stop if it is the one to pick (continue_robot).
  bool takes_early_motions() const override { return true; }

  ServiceDirectory& directory() const { return *directory_; }

 private:
  /// Selects, reserves and starts the pick steps, or waits for a busy manipulator.
  void pick(const CommandableObject& object, MotionCommand& command);
  /// No single manipulator can: a team shares the load (see make_team_pick_steps); if a
  /// member was taken since the selection (`seen` releases before it), it waits.
  bool continue_robot(const CommandableObject& object, MotionCommand& command, PickRequest request, HandOver& before);
  void start_steps(const CommandableObject& object, MotionCommand& command, const Candidate& chosen,
                   const Selection& selection, bool continues);
  void pick_together(const CommandableObject& object, MotionCommand& command, const TeamSelection& teams,
                     std::uint64_t seen, const PickOptions& options);
  /// The command runs, waiting for `why` ("a manipulator: ..."): the next release in the
  /// directory tries the pick again; cancelling it stops the wait.
  void wait_for_manipulator(const CommandableObject& object, MotionCommand& command, std::uint64_t seen,
                            const std::string& why);

  std::shared_ptr<ServiceDirectory> directory_;
  PickOptions options_;
  RestingStrategy resting_;  // handles grips
};

}  // namespace centric
