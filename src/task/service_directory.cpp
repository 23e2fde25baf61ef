#include "centric/task/service_directory.hpp"
#include "grip_order.hpp"
#include "pick_lines.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/robot/reach.hpp"

#include "centric/control/robot_control.hpp"
#include "centric/error.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/world/physical_object.hpp"
#include "centric/world/world.hpp"
#include "internal/concat.hpp"
#include "internal/quantity_text.hpp"

#include <algorithm>
#include <cstdio>

namespace centric {
namespace {

using internal::kg;

}  // namespace

ServiceDirectory::ServiceDirectory(World& world, RobotControl& control) : world_(&world), control_(&control) {}

void ServiceDirectory::add(Robot& robot, Gripper& gripper) {
  const PhysicalObject* mount = world_->parent_object(gripper.object());
  if (mount != &robot.object())
    throw InvalidArgument(internal::cat("service directory: gripper '", gripper.name(), "' is not mounted on robot '",
                                        robot.name(), "'"));
  Manipulator m;
  m.robot = &robot;
  m.gripper = &gripper;
  m.reach = std::make_shared<Reach>(robot.ik());
  m.X_FT = world_->frames().lookup(robot.flange(), gripper.tcp());
  std::lock_guard lock(mutex_);
  manipulators_.push_back(std::move(m));
  reserved_.push_back(nullptr);
  places_.emplace_back();
}

Selection ServiceDirectory::select(const PickRequest& request) const {
  if (!request.object) throw InvalidArgument("service directory: a pick request needs an object");
  Selection selection;
  for (const Manipulator& m : manipulators_) {
    Rejection why{m.name(), {}, false};
    if (auto candidate = judge(m, request, &why)) {
      selection.ranked.push_back(std::move(*candidate));
    } else {
      selection.rejected.push_back(std::move(why));
    }
  }
  std::stable_sort(selection.ranked.begin(), selection.ranked.end(),
                   [](const Candidate& a, const Candidate& b) { return a.estimated_s < b.estimated_s; });
  return selection;
}

TeamSelection ServiceDirectory::select_team(const PickRequest& request) const {
  if (!request.object) throw InvalidArgument("service directory: a pick request needs an object");
  TeamSelection selection;
  std::vector<std::optional<Candidate>> alone(manipulators_.size());
  std::vector<const Robot*> able, busy;
  for (std::size_t i = 0; i < manipulators_.size(); ++i) {
    Rejection why{manipulators_[i].name(), {}, false};
    alone[i] = judge(manipulators_[i], request, &why, 2);
    const Robot* robot = manipulators_[i].robot;
    if (alone[i]) {
      if (std::find(able.begin(), able.end(), robot) == able.end()) able.push_back(robot);
    } else {
      if (why.busy && std::find(busy.begin(), busy.end(), robot) == busy.end()) busy.push_back(robot);
      selection.rejected.push_back(std::move(why));
    }
  }
  std::erase_if(busy, [&](const Robot* r) { return std::find(able.begin(), able.end(), r) != able.end(); });
  selection.able_robots = static_cast<int>(able.size());
  selection.busy_robots = static_cast<int>(busy.size());
  for (std::size_t i = 0; i < manipulators_.size(); ++i) {
    for (std::size_t j = i + 1; j < manipulators_.size(); ++j) {
      if (!alone[i] || !alone[j] || manipulators_[i].robot == manipulators_[j].robot) continue;
      // Each at its own site: the first keeps its best one, the second takes another.
      Rejection why{manipulators_[j].name(), {}, false};
      std::optional<Candidate> second = judge(manipulators_[j], request, &why, 2, alone[i]->site);
      Candidate first = *alone[i];
      if (!second) {
        second = alone[j];
        Rejection why_first{manipulators_[i].name(), {}, false};
        auto other = judge(manipulators_[i], request, &why_first, 2, alone[j]->site);
        if (!other) {
          // Both want the same site and neither can take another: say why, per member.
          selection.rejected.push_back(
              {internal::cat(manipulators_[i].name(), " with ", manipulators_[j].name()),
               internal::cat("both at ", alone[i]->site, "; otherwise ", manipulators_[j].name(), ": ", why.reason,
                             "; ", manipulators_[i].name(), ": ", why_first.reason),
               false});
          continue;
        }
        first = *other;
      }
      uncross(request, i, j, first, *second);
      Team team;
      team.members = {first, *second};
      team.estimated_s = std::max(first.estimated_s, second->estimated_s);
      selection.ranked.push_back(std::move(team));
    }
  }
  std::stable_sort(selection.ranked.begin(), selection.ranked.end(),
                   [](const Team& a, const Team& b) { return a.estimated_s < b.estimated_s; });
  return selection;
}

void ServiceDirectory::uncross(const PickRequest& request, std::size_t i, std::size_t j, Candidate& first,
                               Candidate& second) const {
  const FrameGraph& frames = world_->frames();
  const PhysicalObject& piece = *request.object;
  // Horizontal distance from a member's robot base to a grip site, where the piece is now.
  const auto reach = [&](std::size_t k, const std::string& site) {
    Eigen::Vector3d d = frames.world_pose(piece.frame(site)).translation() -
                        frames.world_pose(manipulators_[k].robot->base()).translation();
    d.z() = 0.0;
    return d.norm();
  };
  constexpr double kMargin = 0.01;  // [m] a swap must shorten the reaches by more than this
  if (reach(i, first.site) + reach(j, second.site) <= reach(i, second.site) + reach(j, first.site) + kMargin) return;
  Rejection ignored{"", {}, false};
  auto swapped_first = judge(manipulators_[i], request, &ignored, 2, {}, second.site);
  auto swapped_second = judge(manipulators_[j], request, &ignored, 2, {}, first.site);
  if (!swapped_first || !swapped_second) return;
  first = std::move(*swapped_first);
  second = std::move(*swapped_second);
}

namespace {

// A pose of the TCP the pick stops at ("the approach to "), in the robot's base frame, and
// what the check assumes of the piece there (held, placed; null: where it is now).
struct PickStop {
  Pose X_B;
  const char* what;
  const AssumedState* assumed = nullptr;
};

// Some arm configuration reaches each stop with nothing in the way (a neighbouring box,
// another robot where the stop's assumption has it: a side grip whose wrist would stand in a
// neighbour is not offered); else the note says what blocks.
template <class Note>
bool free_at(MotionGuard& guard, const Manipulator& m, std::initializer_list<PickStop> stops, const JointVector& seed,
             const AssumedState& otherwise, const std::string& site, const std::string& piece, const Note& note) {
  for (const PickStop& stop : stops) {
    const FreeConfiguration found =
        guard.free_configuration(*m.robot, stop.X_B, seed, m.X_FT, stop.assumed ? *stop.assumed : otherwise);
    if (found.q) continue;
    const std::vector<CollisionPair>& hits = found.blocking;
    note(internal::cat(stop.what, piece, " at ", site, " is blocked", hits.empty() ? "" : ": ",
                       hits.empty() ? "" : hits.front().describe()));
    return false;
  }
  return true;
}

// For a piece carried together (its line keeps each holder's arm configuration from the grip
// on): of the configurations at the grip, nearest first, one with which the robot, alone in
// the cell as it is now, is free at the approach, the grip, above it, halfway across, above the
// place and at the place. None: nullopt.
std::optional<JointVector> transfer_configuration(MotionGuard& guard, const Manipulator& m, const Pose& X_B_pick,
                                                  const Pose& X_B_approach, const Pose& X_B_lift,
                                                  const Pose& X_B_above_place, const Pose& X_B_place,
                                                  const JointVector& q_now, std::string* blocking) {
  const Robot& robot = *m.robot;
  IkSolver::Candidates all;
  const int n = m.reach->candidates(X_B_pick, q_now, all, m.X_FT);
  // The grip, then the approach; then the lift and the transfer in tenths, and the place.
  std::vector<Pose> poses{X_B_approach};
  for (int i = 0; i <= 10; ++i) poses.push_back(interpolate(X_B_lift, X_B_above_place, i / 10.0));
  poses.push_back(X_B_place);
  for (int k = 0; k < n; ++k) {
    const JointVector& q_pick = all[static_cast<std::size_t>(k)];
    std::vector<JointVector> along{q_pick};
    bool reached = true;
    for (const Pose& X : poses) {
      const JointVector& from = along.size() == 2 ? along.front() : along.back();  // the lift from the grip
      const IkResult r = m.reach->solve(X, from, m.X_FT);
      // The arm joints stay (a wrist may turn over: the line follows it there).
      if (!r.ok() || (r.q - from).head(3).cwiseAbs().maxCoeff() > 2.0) {  // another configuration
        reached = false;
        break;
      }
      along.push_back(r.q);
    }
    if (!reached) continue;
    bool free = true;
    for (const JointVector& q : along) free = free && guard.first_free(robot, std::span<const JointVector>(&q, 1)).has_value();
    if (!free && blocking && blocking->empty()) {
      for (const JointVector& q : along)
        if (auto hits = guard.collisions_at(robot, q); !hits.empty() && blocking->empty()) *blocking = hits.front().describe();
    }
    if (free) return q_pick;
  }
  return std::nullopt;
}

// One piece's selection for one manipulator: the poses a grip site puts the TCP at (in the
// robot's base frame), and where the reasons against each site are collected.
struct SiteQuery {
  const Manipulator& m;
  const PickRequest& request;
  const FrameGraph& frames;
  const std::vector<Manipulator>& all;
  int share;
  Pose X_BW;
  JointVector q_now;
  Pose back;  // along the grip frame's -z: the approach and the retreat
  Pose up;    // in the world: the lift and above the place
  // Busy with this piece: it will be elsewhere when the manipulator is free (at its place, if
  // the reservation says), and so will the other robots: the checks leave them out.
  const PhysicalObject* busy_with;
  std::optional<Pose> busy_place;
  // Busy, but this pick continues the robot's running motion (PickRequest::continues): q_now is
  // where that motion ends, and the other robots stay where they are.
  bool continues;
  // The pieces other picks have reserved, at the places they go to: where they will be when
  // this pick carries its piece across.
  std::vector<AssumedPlace> set_down;
  std::string reasons;

  // The other manipulators' robots, each once.
  std::vector<const Robot*> other_robots() const {
    std::vector<const Robot*> out;
    for (const Manipulator& o : all)
      if (o.robot != m.robot && std::find(out.begin(), out.end(), o.robot) == out.end()) out.push_back(o.robot);
    return out;
  }
  // Up to the lift: the cell as it is now, or, busy, as it will be once free.
  AssumedState as_now() const {
    AssumedState a;
    if (!busy_with) return a;
    if (busy_place)
      a.placed.push_back({busy_with, *busy_place});
    else
      a.absent_objects.push_back(busy_with);
    if (!continues) a.absent_robots = other_robots();
    return a;
  }
  // From the transfer on: the other robots moved on, the other picks' pieces set down.
  AssumedState later() const {
    AssumedState a = as_now();
    a.absent_robots = other_robots();
    a.placed.insert(a.placed.end(), set_down.begin(), set_down.end());
    return a;
  }

  // The piece taken at `site`: its base in the tool's base frame once gripped, in the world once
  // placed, and the cell before and after the lift.
  PickPiece taken_at(const GripSite& site) const {
    const PhysicalObject& piece = *request.object;
    return {&piece,
            frames.lookup(m.gripper->object().base(), m.gripper->tcp()) *
                frames.lookup(piece.frame(site.frame), piece.base()),
            request.X_W_place, as_now(), later()};
  }

  void note(const std::string& r) {
    if (reasons.find(r) != std::string::npos) return;  // the same for several sites
    if (!reasons.empty()) reasons += "; ";
    reasons += r;
  }
};

// The pick at the site: its configuration (for a shared piece, one that carries it clear of the
// cell), the approach to it and the lift from it; or nullopt with a note.
std::optional<std::pair<IkResult, IkResult>> judge_pick(SiteQuery& s, const GripSite& site, const Pose& X_W_pick,
                                                        const Pose& X_W_place) {
  const Manipulator& m = s.m;
  const std::string& piece = s.request.object->name();
  const auto note = [&s](const std::string& r) { s.note(r); };
  IkResult pick = m.reach->solve(s.X_BW * X_W_pick, s.q_now, m.X_FT);
  if (pick.ok() && s.share > 1 && s.request.guard && !s.busy_with) {
    // Carried together, the piece's line keeps each holder's arm configuration from the grip.
    std::string blocking;
    const auto q = transfer_configuration(*s.request.guard, m, s.X_BW * X_W_pick, s.X_BW * X_W_pick * s.back,
                                          s.X_BW * s.up * X_W_pick, s.X_BW * s.up * X_W_place, s.X_BW * X_W_place,
                                          s.q_now, &blocking);
    if (!q) {
      s.note(internal::cat("no arm configuration carries ", piece, " at ", site.frame, " clear of the cell",
                           blocking.empty() ? "" : ": ", blocking));
      return std::nullopt;
    }
    pick.q = *q;
  }
  if (!pick.ok()) {
    s.note(internal::cat("cannot reach ", piece, " at ", site.frame, " where it is"));
    return std::nullopt;
  }
  const IkResult approach = m.reach->solve(s.X_BW * X_W_pick * s.back, pick.q, m.X_FT);
  if (!approach.ok()) {
    s.note(internal::cat("cannot reach the approach to ", piece, " at ", site.frame));
    return std::nullopt;
  }
  if (!m.reach->solve(s.X_BW * s.up * X_W_pick, pick.q, m.X_FT).ok()) {
    s.note(internal::cat("cannot lift ", piece, " at ", site.frame));
    return std::nullopt;
  }
  if (s.request.guard) {
    const PickPiece taken = s.taken_at(site);
    const AssumedState lifted = taken.before.holding(*taken.piece, m.gripper->object(), taken.X_TP);
    if (!free_at(*s.request.guard, m,
                 {{s.X_BW * X_W_pick * s.back, "the approach to "},
                  {s.X_BW * X_W_pick, ""},
                  {s.X_BW * s.up * X_W_pick, "the lift of ", &lifted}},
                 pick.q, taken.before, site.frame, piece, note))
      return std::nullopt;
  }
  return std::pair{pick, approach};
}

// The place with the piece taken at the site: its configuration, above it and the retreat from
// it; or nullopt with a note.
std::optional<IkResult> judge_place(SiteQuery& s, const GripSite& site, const Pose& X_W_place, const JointVector& q_pick) {
  const Manipulator& m = s.m;
  const std::string& piece = s.request.object->name();
  const auto note = [&s](const std::string& r) { s.note(r); };
  const IkResult place = m.reach->solve(s.X_BW * X_W_place, q_pick, m.X_FT);
  if (!place.ok()) {
    s.note(internal::cat("cannot reach ", piece, " at ", site.frame, " at the place pose"));
    return std::nullopt;
  }
  if (!m.reach->solve(s.X_BW * s.up * X_W_place, place.q, m.X_FT).ok()) {
    s.note(internal::cat("cannot reach above the place pose of ", piece, " at ", site.frame));
    return std::nullopt;
  }
  if (!m.reach->solve(s.X_BW * X_W_place * s.back, place.q, m.X_FT).ok()) {
    s.note(internal::cat("cannot reach the retreat from ", piece, " at ", site.frame, " at the place pose"));
    return std::nullopt;
  }
  if (s.request.guard && s.share == 1) {
    const PickPiece taken = s.taken_at(site);
    const AssumedState held = taken.after.holding(*taken.piece, m.gripper->object(), taken.X_TP);
    const AssumedState placed = taken.after.placing(*taken.piece, taken.X_WP);
    if (!free_at(*s.request.guard, m,
                 {{s.X_BW * s.up * X_W_place, "above the place of ", &held},
                  {s.X_BW * X_W_place, "the place of ", &held},
                  {s.X_BW * X_W_place * s.back, "the retreat from ", &placed}},
                 place.q, taken.after, site.frame, piece, note))
      return std::nullopt;
  }
  return place;
}

// A grip site the tool fits, whose pick and place poses (and the approaches to them along the
// grip frame's -z) the robot reaches within its joint limits, ranked by the PTP time to it.
std::optional<Candidate> judge_site(SiteQuery& s, const GripSite& site) {
  const PhysicalObject& piece = *s.request.object;
  std::string unfit;
  if (!s.m.gripper->fits(piece, site, &unfit, s.share)) {
    s.note(unfit);
    return std::nullopt;
  }
  const Pose X_W_pick = s.frames.world_pose(piece.frame(site.frame));
  const Pose X_W_place = s.request.X_W_place * s.frames.lookup(piece.base(), piece.frame(site.frame));
  const auto pick = judge_pick(s, site, X_W_pick, X_W_place);
  if (!pick) return std::nullopt;
  const auto place = judge_place(s, site, X_W_place, pick->first.q);
  if (!place) return std::nullopt;
  if (s.request.cell && s.share == 1) {
    const PickLines lines{.approach = s.X_BW * X_W_pick * s.back,
                          .pick = s.X_BW * X_W_pick,
                          .lift = s.X_BW * s.up * X_W_pick,
                          .above_place = s.X_BW * s.up * X_W_place,
                          .place = s.X_BW * X_W_place,
                          .retreat = s.X_BW * X_W_place * s.back,
                          .q_start = s.q_now,
                          .arm_near = pick->second.q,
                          .up_B = s.X_BW.rotation() * Eigen::Vector3d::UnitZ(),
                          .start_known = !s.busy_with || s.continues};
    const Cell& cell = *s.request.cell;
    const LineFollowing how{cell.cartesian_limits(*s.m.robot), s.request.speed, cell.control().cycle(), s.request.guard};
    if (auto why = unplannable_pick(s.m, lines, s.taken_at(site), how, internal::cat(piece.name(), " at ", site.frame))) {
      s.note(*why);
      return std::nullopt;
    }
  }
  const auto limits = joint_limits(s.m.robot->model());
  Candidate c;
  c.manipulator = s.m;
  c.site = site.frame;
  c.q_pick = pick->first.q;
  c.q_approach = pick->second.q;
  c.q_place = place->q;
  try {
    const std::vector<std::string> names = joint_names(s.m.robot->model());
    c.estimated_s =
        plan_ptp(s.q_now, c.q_pick, limits, names).duration() + plan_ptp(c.q_pick, c.q_place, limits, names).duration();
  } catch (const Error& e) {
    s.note(internal::cat("no joint motion to ", site.frame, ": ", e.what()));
    return std::nullopt;
  }
  return c;
}

// The site with the approach and lift asked for, else with shorter ones (halved, for a piece
// carried alone; the lift down to a quarter, for a tall piece near the edge of the reach): the
// pick's own stand-off motions must not rule out a site another length makes work (every
// variant is checked whole, as the first).
std::optional<Candidate> judge_site_shortened(SiteQuery& s, const GripSite& site) {
  const double approach = s.request.approach, lift = s.request.lift;
  const std::pair<double, double> variants[] = {{approach, lift},           {0.5 * approach, lift},
                                                {approach, 0.5 * lift},     {0.5 * approach, 0.5 * lift},
                                                {approach, 0.25 * lift},    {0.5 * approach, 0.25 * lift}};
  for (const auto& [a, l] : variants) {
    s.back = Pose::from_translation(0, 0, -a);
    s.up = Pose::from_translation(0, 0, l);
    if (auto c = judge_site(s, site)) {
      c->approach = a;
      c->lift = l;
      return c;
    }
    if (s.share > 1) break;  // a shared piece's steps take the asked-for lengths
  }
  return std::nullopt;
}

}  // namespace

std::optional<Candidate> ServiceDirectory::judge(const Manipulator& m, const PickRequest& request, Rejection* why,
                                                 int share, const std::string& taken, const std::string& only) const {
  const PhysicalObject& piece = *request.object;
  // What rules it out for good comes first: a busy manipulator that could never do it is not
  // worth waiting for.
  if (!request.hint.empty() && m.robot->name() != request.hint) {
    why->reason = internal::cat("not the robot asked for (with: ", request.hint, ")");
    return std::nullopt;
  }
  // A robot its control reports faulted (a drive fault, a controller that went silent) is out
  // of service until the fault clears: nothing is planned from joints that may be stale.
  const RobotState state = control_->state(*m.robot);
  if (!state.fault.empty()) {
    why->reason = internal::cat("out of service: ", state.fault);
    return std::nullopt;
  }
  // What rests on the piece is lifted with it.
  const double carried = world_->carried_mass(piece), mass = carried / share;
  if (mass > m.payload()) {
    const double own = piece.description().mass.mass;
    why->reason = internal::cat("payload ", kg(m.payload()), " < ", kg(mass),
                                carried > own ? internal::cat(" (", piece.name(), " with what rests on it)") : "");
    return std::nullopt;
  }
  const PhysicalObject* busy_with = nullptr;
  std::optional<Pose> busy_place;
  std::vector<AssumedPlace> set_down;
  {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < manipulators_.size(); ++i) {
      if (!reserved_[i]) continue;
      if (manipulators_[i].robot == m.robot) {
        busy_with = reserved_[i];
        busy_place = places_[i];
      } else if (places_[i]) {
        set_down.push_back({reserved_[i], *places_[i]});
      }
    }
  }
  if (!busy_with && m.gripper->holding()) {
    why->reason = internal::cat(m.gripper->name(), " holds ", m.gripper->held()->name());
    return std::nullopt;
  }
  // A busy manipulator is judged as it will be once free: without the piece it is busy with and
  // the other robots (they will be elsewhere), against what stays (its own arm, the piece it
  // would hold, the pieces at rest). One that could not take the piece even then is not worth
  // waiting for, so the piece is refused now, before the others of its block have moved.
  const PickRequest& asked = request;
  const FrameGraph& frames = world_->frames();
  const Pose X_WB = frames.world_pose(m.robot->base());
  const bool continues = busy_with && share == 1 && request.continues == m.robot;
  SiteQuery query{m,
                  asked,
                  frames,
                  manipulators_,
                  share,
                  X_WB.inverse(),
                  continues ? request.q_continued : state.q,
                  Pose::from_translation(0, 0, -request.approach),
                  Pose::from_translation(0, 0, request.lift),
                  busy_with,
                  busy_place,
                  continues,
                  std::move(set_down),
                  {}};
  for (const GripSite* site : task_detail::grip_order(piece, frames, request.X_W_place, X_WB.translation())) {
    if (site->frame == taken || (!only.empty() && site->frame != only)) continue;
    auto c = judge_site_shortened(query, *site);
    if (!c) continue;
    if (!busy_with || continues) return c;
    why->reason = internal::cat("busy with ", busy_with->name());
    why->busy = true;
    return std::nullopt;
  }
  const std::string reasons = query.reasons.empty() ? internal::cat(piece.name(), " has no grip sites") : query.reasons;
  why->reason = busy_with ? internal::cat("busy with ", busy_with->name(), ", and free it could not take it either: ", reasons)
                          : reasons;
  return std::nullopt;
}

bool ServiceDirectory::reserve(const Manipulator& manipulator, const PhysicalObject& object,
                               std::optional<Pose> X_W_place) {
  std::lock_guard lock(mutex_);
  std::size_t mine = manipulators_.size();
  for (std::size_t i = 0; i < manipulators_.size(); ++i) {
    if (reserved_[i] == &object) return false;  // another manipulator has it (or this one already)
    if (manipulators_[i].robot == manipulator.robot && reserved_[i]) return false;  // the robot is busy
    if (manipulators_[i].robot == manipulator.robot && manipulators_[i].gripper == manipulator.gripper) mine = i;
  }
  if (mine == manipulators_.size())
    throw InvalidArgument(internal::cat("service directory: '", manipulator.name(), "' is not registered"));
  reserved_[mine] = &object;
  places_[mine] = X_W_place;
  return true;
}

bool ServiceDirectory::reserve_team(const std::vector<Manipulator>& team, const PhysicalObject& object) {
  std::lock_guard lock(mutex_);
  std::vector<std::size_t> slots;
  for (const Manipulator& member : team) {
    std::size_t mine = manipulators_.size();
    for (std::size_t i = 0; i < manipulators_.size(); ++i) {
      if (reserved_[i] == &object) return false;
      if (manipulators_[i].robot == member.robot && reserved_[i]) return false;
      if (manipulators_[i].robot == member.robot && manipulators_[i].gripper == member.gripper) mine = i;
    }
    if (mine == manipulators_.size())
      throw InvalidArgument(internal::cat("service directory: '", member.name(), "' is not registered"));
    slots.push_back(mine);
  }
  for (std::size_t i : slots) reserved_[i] = &object;
  return true;
}

bool ServiceDirectory::release_if_for(const Manipulator& manipulator, const PhysicalObject& object, bool wake) {
  return free(manipulator, wake, &object);
}

bool ServiceDirectory::pass_on(const Manipulator& manipulator, const PhysicalObject& object,
                               std::optional<Pose> X_W_place) {
  std::lock_guard lock(mutex_);
  std::size_t mine = manipulators_.size();
  for (std::size_t i = 0; i < manipulators_.size(); ++i) {
    if (reserved_[i] == &object) return false;
    const bool same_robot = manipulators_[i].robot == manipulator.robot;
    if (same_robot && manipulators_[i].gripper == manipulator.gripper) mine = i;
    else if (same_robot && reserved_[i]) return false;
  }
  if (mine == manipulators_.size() || !reserved_[mine]) return false;
  reserved_[mine] = &object;
  places_[mine] = X_W_place;
  return true;
}

void ServiceDirectory::release(const Manipulator& manipulator, bool wake) { (void)free(manipulator, wake, nullptr); }

bool ServiceDirectory::free(const Manipulator& manipulator, bool wake, const PhysicalObject* only_for) {
  std::vector<std::pair<int, std::function<void()>>> waiters;
  {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < manipulators_.size(); ++i)
      if (manipulators_[i].robot == manipulator.robot && manipulators_[i].gripper == manipulator.gripper) {
        if (only_for && reserved_[i] != only_for) return false;
        reserved_[i] = nullptr;
        places_[i].reset();
      }
    if (wake) {
      ++releases_;
      waiters.swap(waiters_);
    }
  }
  for (auto& [id, waiter] : waiters) waiter();
  return true;
}

std::uint64_t ServiceDirectory::releases() const {
  std::lock_guard lock(mutex_);
  return releases_;
}

int ServiceDirectory::when_released(std::uint64_t seen, std::function<void()> waiter) {
  {
    std::lock_guard lock(mutex_);
    if (releases_ == seen) {
      waiters_.emplace_back(next_waiter_, std::move(waiter));
      return next_waiter_++;
    }
  }
  waiter();
  return -1;
}

void ServiceDirectory::forget(int id) {
  std::lock_guard lock(mutex_);
  std::erase_if(waiters_, [id](const auto& w) { return w.first == id; });
}

std::string ServiceDirectory::reserved_by(const PhysicalObject& object) const {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < manipulators_.size(); ++i)
    if (reserved_[i] == &object) return manipulators_[i].name();
  return "";
}

}  // namespace centric
