#include "centric/command/gripper_strategy.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/command/shared_hold.hpp"
#include "centric/robot/carrying_capacity.hpp"
#include "command_reporter.hpp"
#include "delegation.hpp"
#include "release_contact.hpp"
#include "internal/concat.hpp"
#include "internal/quantity_text.hpp"

namespace centric {

namespace {

// The workpiece (only `only`, if given) with a grip frame at the TCP (within the gripper's
// tolerances), or null; `site` is that frame.
const PhysicalObject* object_at_tcp(const Cell& cell, const Gripper& g, std::string& site,
                                    const PhysicalObject* only = nullptr) {
  const FrameGraph& frames = cell.world().frames();
  for (const PhysicalObject* o : cell.world().objects()) {
    if (o->kind() != ObjectKind::Workpiece || (only && o != only)) continue;
    for (const GripSite& s : o->grip_sites()) {
      const Pose X = frames.lookup(g.tcp(), o->frame(s.frame));
      if (X.translation().norm() <= g.spec().position_tolerance &&
          angular_distance(X, Pose::identity()) <= g.spec().orientation_tolerance) {
        site = s.frame;
        return o;
      }
    }
  }
  return nullptr;
}

}  // namespace

void GripperStrategy::process(const CommandableObject& object, Command& command) {
  Cell& cell = object.cell();
  Gripper* g = cell.gripper(object.object());
  if (!g) refuse(object, *this, command, "not a gripper of this cell");
  const FrameGraph& frames = cell.world().frames();
  if (auto* grip = dynamic_cast<GripCommand*>(&command)) {
    if (g->holding()) refuse(object, *this, command, internal::cat("already holds ", g->held()->name()));
    std::string site = grip->site();
    const PhysicalObject* piece = nullptr;
    if (!grip->object_name().empty()) {
      piece = &cell.world().object(grip->object_name());
      if (site.empty()) object_at_tcp(cell, *g, site, piece);
    } else {
      piece = object_at_tcp(cell, *g, site);
      if (!piece) refuse(object, *this, command, internal::cat("no workpiece has a grip frame at ", frames.name(g->tcp())));
    }
    if (site.empty()) refuse(object, *this, command, internal::cat("no grip frame of ", piece->name(), " is at the TCP"));
    GripRecord& record = grip->record();
    record.gripper = g->name();
    record.object = piece->name();
    record.site = site;
    record.previous_parent = frames.parent(piece->base());
    // Held by another manipulator already: this grip closes the chain (Gripper::grip).
    const PhysicalObject* carrier = cell.world().parent_object(*piece);
    const bool shares = carrier && (carrier->kind() == ObjectKind::Tool || carrier->kind() == ObjectKind::Robot);
    command.shared_trace()->add({object.name(), name(),
                                 internal::cat("grips ", piece->name(), " at ", site,
                                               shares ? internal::cat(", sharing it with ", carrier->name()) : ""),
                                 command.text()});
    RobotControl& control = cell.control();
    ControlHold hold = control.hold();  // bound before it can start
    CommandReporter::bind(command, control, control.actuate(*g, GripperAction::grip, piece, site));
    return;
  }
  if (auto* release = dynamic_cast<ReleaseCommand*>(&command)) {
    if (!g->holding()) refuse(object, *this, command, "holds nothing");
    if (auto why = release_contact_problem(cell.world(), *g->held(), release->onto())) refuse(object, *this, command, *why);
    GripRecord& record = release->record();
    record.gripper = g->name();
    record.object = g->held()->name();
    record.site = g->held_site();
    record.previous_parent = g->tcp();
    command.shared_trace()->add({object.name(), name(), internal::cat("releases ", record.object), command.text()});
    RobotControl& control = cell.control();
    ControlHold hold = control.hold();  // bound before it can start
    // If another gripper still holds the piece when its pose parent lets go, it takes it over.
    const PhysicalObject* piece = g->held();
    CommandReporter::bind(command, control, control.actuate(*g, GripperAction::release, piece, {}, release->onto()),
                          [&cell, piece] { settle_after_release(cell, *piece); });
    return;
  }
  // Carried alone (a shared piece moves by its own strategy): within what the tool and the arm
  // may carry.
  if (dynamic_cast<MotionCommand*>(&command) && g->holding() && !shared_hold(cell, *g->held()).shared()) {
    const double mass = cell.world().carried_mass(*g->held());  // with what rests on it
    if (const Robot* robot = robot_of(cell, *g); robot && mass > carrying_capacity(robot->model(), g->spec()))
      refuse(object, *this, command,
             internal::cat(g->held()->name(), mass > g->held()->mass().mass ? " with what rests on it" : "",
                           " weighs ", internal::kg(mass), "; ", g->name(), " on ", robot->name(),
                           " can carry ", internal::kg(carrying_capacity(robot->model(), g->spec()))));
  }
  delegate_to_parent(object, command, *this);
}

}  // namespace centric
