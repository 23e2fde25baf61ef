#include "centric/task/pick_strategy.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/error.hpp"
#include "centric/world/triangle_mesh.hpp"
#include "centric/world/world.hpp"
#include "centric/command/hand_over.hpp"
#include "command/command_reporter.hpp"
#include "command/wait_for_motion_before.hpp"
#include "pick_steps.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <variant>
#include "internal/concat.hpp"
#include "internal/quantity_text.hpp"

namespace centric {

PickStrategy::PickStrategy(std::shared_ptr<ServiceDirectory> directory, PickOptions options)
    : directory_(std::move(directory)), options_(options) {
  if (!directory_) throw InvalidArgument("PickStrategy: null service directory");
  if (!(options_.approach >= 0.0) || !(options_.lift >= 0.0) || !(options_.clearance >= 0.0) ||
      !(options_.blend >= 0.0) || !std::isfinite(options_.blend))
    throw InvalidArgument("PickStrategy: approach, lift, clearance and blend must be finite distances >= 0 m");
}

namespace {

// How far the object extends along the world's z [m]: its shapes' world-aligned bounds.
double height_of(const World& world, const PhysicalObject& object) {
  const Pose X_WB = world.pose(object);
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const Geometry& g : object.geometry()) {
    const Pose X_WG = X_WB * g.X_BG;
    const Eigen::Matrix3d R = X_WG.rotation().toRotationMatrix();
    double half = 0.0;
    if (const auto* b = std::get_if<Box>(&g.shape)) {
      half = 0.5 * (R.row(2).cwiseAbs() * b->size)(0);
    } else if (const auto* c = std::get_if<Cylinder>(&g.shape)) {
      half = 0.5 * std::abs(R(2, 2)) * c->length + c->radius;
    } else if (const auto* s = std::get_if<Sphere>(&g.shape)) {
      half = s->radius;
    } else if (const auto* k = std::get_if<Capsule>(&g.shape)) {
      half = 0.5 * std::abs(R(2, 2)) * k->length + k->radius;
    } else if (const auto* m = std::get_if<Mesh>(&g.shape)) {
      // Its vertices' heights (the file read once per process): a mesh is not centred at its frame.
      for (const Eigen::Vector3d& v : load_mesh(*m).vertices) {
        const double z = (X_WG * v).z();
        lo = any ? std::min(lo, z) : z;
        hi = any ? std::max(hi, z) : z;
        any = true;
      }
      continue;
    } else {
      continue;
    }
    const double z = X_WG.translation().z();
    lo = any ? std::min(lo, z - half) : z - half;
    hi = any ? std::max(hi, z + half) : z + half;
    any = true;
  }
  return any ? hi - lo : 0.0;
}

}  // namespace

using internal::seconds;

void PickStrategy::process(const CommandableObject& object, Command& command) {
  if (dynamic_cast<GripCommand*>(&command)) {
    resting_.process(object, command);
    return;
  }
  auto* motion = dynamic_cast<MotionCommand*>(&command);
  if (!motion) refuse(object, *this, command, internal::cat("resting; it accepts ", accepts(), ", not '", command.text(), "'"));
  // Not a piece without grip sites: fixtures (and obstacles) are the cell's structure.
  if (object.object().kind() == ObjectKind::Fixture)
    refuse(object, *this, command,
           internal::cat(object.object().name(), " is a fixture, and a fixture does not move (declare it a workpiece "
                                                 "to have it carried)"));
  pick(object, *motion);
}

void PickStrategy::pick(const CommandableObject& object, MotionCommand& command) {
  MotionCommand* motion = &command;
  Cell& cell = object.cell();
  const PhysicalObject& piece = object.object();
  const FrameGraph& frames = cell.world().frames();
  // A target on the piece itself, or on something resting on it, would go where the piece goes:
  // the piece would be put down in the air, onto nothing that stays.
  for (FrameId f = motion->goal().target.frame_id(); f.valid(); f = frames.parent(f))
    if (f == piece.base())
      refuse(object, *this, command,
             internal::cat("its target ", frames.name(motion->goal().target.frame_id()), " moves with ", piece.name(),
                           " (it is on ", piece.name(), " or rests on it): a resting piece is put onto something else"));
  // X_W,base at the goal = X_W,goal * X_point,base (the point rigid on the piece).
  const Pose X_base_point = frames.lookup(piece.base(), motion->moved_frame()) * motion->X_moved_point();
  PickRequest request;
  request.object = &piece;
  request.X_W_place = motion->goal_pose() * X_base_point.inverse();
  request.hint = motion->goal().robot_hint;
  PickOptions options = options_;
  options.lift = std::max(options_.lift, height_of(cell.world(), piece) + options_.clearance);
  request.approach = options.approach;
  request.lift = options.lift;
  request.guard = cell.motion_guard().checks() ? &cell.motion_guard() : nullptr;
  request.cell = &cell;
  request.speed = motion->goal().speed;
  // Started early by a hand-over: the robot before may be continued; else this waits for its
  // motion to end and is picked then as without a blend.
  if (const std::shared_ptr<HandOver> before = motion->takes_over_from(); before && !before->first_has_ended()) {
    if (!continue_robot(object, command, request, *before))
      wait_for_motion_before(command, *before, [this, object, &command] { pick(object, command); });
    return;
  }
  const std::uint64_t seen = directory_->releases();  // before selecting: no release is missed
  const Selection selection = directory_->select(request);
  const std::string asked = request.hint.empty() ? std::string() : internal::cat(" (asked for ", request.hint, ")");
  if (selection.worth_waiting()) {
    wait_for_manipulator(object, command, seen, internal::cat("a manipulator: ", selection.describe()));
    return;
  }
  if (!selection.ok()) {
    const TeamSelection team = directory_->select_team(request);
    if (team.worth_waiting()) {
      wait_for_manipulator(object, command, seen, internal::cat("a team to share it: ", team.describe()));
      return;
    }
    if (!team.ok())
      refuse(object, *this, command,
             internal::cat("no manipulator can carry ", piece.name(), asked, ": ", selection.describe(),
                           "; no two together: ", team.describe()));
    pick_together(object, command, team, seen, options);
    return;
  }

  // Best first; one taken since the selection (a parallel pick) gives way to the next.
  const Candidate* chosen = nullptr;
  for (const Candidate& c : selection.ranked) {
    if (directory_->reserve(c.manipulator, piece, request.X_W_place)) {
      chosen = &c;
      break;
    }
  }
  if (!chosen) {
    // Taken by a parallel pick since the selection: wait for it to be free again.
    wait_for_manipulator(object, command, seen, internal::cat("a manipulator: ", selection.describe()));
    return;
  }
  start_steps(object, command, *chosen, selection, false);
}

// Started early by a Sequence's hand-over, while the robot of the motion before still runs it
// (the retreat of its pick): the pick continues that robot's motion without a stop if that
// robot is the best to make it, judged from where its motion ends. Its reservation passes on
// to this piece, so no waiting pick takes the robot in between. False: it is not.
bool PickStrategy::continue_robot(const CommandableObject& object, MotionCommand& command, PickRequest request,
                                  HandOver& before) {
  const std::optional<HandOver::Offered> offered = before.offered();
  if (!offered) return false;
  request.continues = offered->robot;
  request.q_continued = offered->q_end;
  const Selection selection = directory_->select(request);
  if (!selection.ok() || selection.ranked.front().manipulator.robot != offered->robot) return false;
  const Candidate& chosen = selection.ranked.front();
  if (!directory_->pass_on(chosen.manipulator, *request.object, request.X_W_place)) return false;
  start_steps(object, command, chosen, selection, true);
  return true;
}

// The reserved manipulator's steps, freed when they end, before the issuer is told. Only a pick
// that succeeded wakes the picks waiting for a manipulator: after a failure the gripper may still
// hold the piece, and the issuer (a Parallel) cancels the waiting siblings rather than have them
// fail on it. A reservation the next pick took over (pass_on) is not this pick's to free.
void PickStrategy::start_steps(const CommandableObject& object, MotionCommand& command, const Candidate& chosen,
                               const Selection& selection, bool continues) {
  const PhysicalObject& piece = object.object();
  const Manipulator m = chosen.manipulator;
  std::shared_ptr<Sequence> steps;
  try {
    steps = make_pick_steps(object.cell(), command, piece, chosen, options_.blend, continues);
  } catch (...) {
    (void)directory_->release_if_for(m, piece);
    throw;
  }
  auto directory = directory_;
  auto released = std::make_shared<std::atomic<bool>>(false);  // a running report may see it final too
  steps->observe([directory, m, &piece, released](const Command& c) {
    if (c.done() && !released->exchange(true))
      (void)directory->release_if_for(m, piece, c.status() == CommandStatus::succeeded);
  });
  command.shared_trace()->add({piece.name(), name(),
                               internal::cat("selected ", m.name(), " at ", chosen.site,
                                             continues ? " (continuing its motion before)" : "", ": ",
                                             selection.describe()),
                               command.text()});
  command.shared_trace()->add({m.robot->name(), "Selection",
                               internal::cat("chosen for ", piece.name(), " (est. ", seconds(chosen.estimated_s), ")"),
                               command.text()});
  command.follow(steps);
  if (!steps->started()) steps->execute();  // not if cancelled meanwhile
}

void PickStrategy::pick_together(const CommandableObject& object, MotionCommand& command, const TeamSelection& teams,
                                 std::uint64_t seen, const PickOptions& options) {
  const PhysicalObject& piece = object.object();
  // The best team whose members are all still free.
  const Team* chosen = nullptr;
  for (const Team& t : teams.ranked) {
    std::vector<Manipulator> members;
    for (const Candidate& c : t.members) members.push_back(c.manipulator);
    if (directory_->reserve_team(members, piece)) {
      chosen = &t;
      break;
    }
  }
  if (!chosen) {
    // A member was taken by a parallel pick since the selection: wait for it to be free again.
    wait_for_manipulator(object, command, seen, internal::cat("a team to share it: ", teams.describe()));
    return;
  }
  const Team team = *chosen;
  std::shared_ptr<Sequence> steps;
  try {
    steps = make_team_pick_steps(object.cell(), command, piece, team, options);
  } catch (...) {
    for (const Candidate& c : team.members) directory_->release(c.manipulator, false);
    throw;
  }
  auto directory = directory_;
  auto released = std::make_shared<std::atomic<bool>>(false);
  steps->observe([directory, team, released](const Command& c) {
    if (!c.done() || released->exchange(true)) return;
    for (const Candidate& m : team.members) directory->release(m.manipulator, c.status() == CommandStatus::succeeded);
  });
  command.shared_trace()->add({piece.name(), name(),
                               internal::cat("no single manipulator can carry it; shared by ", team.describe()),
                               command.text()});
  for (const Candidate& c : team.members)
    command.shared_trace()->add({c.manipulator.robot->name(), "Selection",
                                 internal::cat("shares ", piece.name(), " (est. ", seconds(c.estimated_s), ")"),
                                 command.text()});
  command.follow(steps);
  if (!steps->started()) steps->execute();
}

void PickStrategy::wait_for_manipulator(const CommandableObject& object, MotionCommand& command, std::uint64_t seen,
                                        const std::string& why) {
  CommandReporter::running(command);
  command.shared_trace()->add({object.object().name(), name(), internal::cat("waiting for ", why), command.text()});
  // The waiter keeps the command alive and tries again on the releasing thread; what it throws
  // fails the command as a refusal here would.
  auto self = std::static_pointer_cast<MotionCommand>(command.shared_from_this());
  const int id = directory_->when_released(seen, [this, object, self] {
    if (self->done()) return;
    CommandReporter::process_timed(*self, [&] {
      try {
        pick(object, *self);
      } catch (...) {
        CommandReporter::fail(*self, std::current_exception());
      }
    });
  });
  if (id < 0) return;  // tried again already
  auto directory = directory_;
  std::weak_ptr<MotionCommand> weak = self;
  CommandReporter::set_canceller(command, [directory, id, weak] {
    directory->forget(id);
    if (auto c = weak.lock()) CommandReporter::cancelled(*c, "cancelled while waiting for a manipulator");
  });
}

}  // namespace centric
