#include "centric/task/service_directory.hpp"
#include "grip_order.hpp"

#include "centric/planning/motion_guard.hpp"
#include "centric/robot/analytic_ik.hpp"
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
  m.reach = std::make_shared<Reach>(robot.kinematics());
  m.X_FT = world_->frames().lookup(robot.flange(), gripper.tcp());
  std::lock_guard lock(mutex_);
  manipulators_.push_back(std::move(m));
  reserved_.push_back(nullptr);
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

namespace {

// Some arm configuration reaches the approach to the site and the site itself with nothing in
// the way (a neighbouring box, another robot where it is now); else the note says what blocks.
template <class Note>
bool free_to_take(MotionGuard& guard, const Manipulator& m, const Pose& X_B_pick, const Pose& X_B_approach,
                  const JointVector& seed, const std::string& site, const std::string& piece, const Note& note) {
  for (const auto& [X, what] : {std::pair{&X_B_approach, "the approach to "}, std::pair{&X_B_pick, ""}}) {
    std::vector<CollisionPair> hits;
    if (guard.free_configuration(*m.robot, *X, seed, m.X_FT, &hits)) continue;
    note(internal::cat(what, piece, " at ", site, " is blocked", hits.empty() ? "" : ": ", hits.empty() ? "" : hits.front().describe()));
    return false;
  }
  return true;
}

// Whether a body of the pair belongs to another manipulator (its robot's links, its gripper):
// those move on before the piece gets to its place, so they do not block it now.
bool with_another_manipulator(const CollisionPair& pair, const Manipulator& m, const std::vector<Manipulator>& all) {
  for (const Manipulator& o : all) {
    if (o.robot == m.robot) continue;
    const std::string link = o.robot->name() + "/";
    for (const std::string* body : {&pair.a, &pair.b})
      if (body->starts_with(link) || *body == o.gripper->name()) return true;
  }
  return false;
}

// Some arm configuration reaches the place pose and the retreat from it with nothing static in
// the way (a side grip whose wrist would stand in a neighbour is not offered; other robots are
// left out, they move meanwhile); else the note says what blocks.
template <class Note>
bool free_to_place(MotionGuard& guard, const Manipulator& m, const std::vector<Manipulator>& all,
                   const Pose& X_B_place, const Pose& X_B_retreat, const JointVector& seed, const std::string& site,
                   const std::string& piece, const Note& note) {
  for (const auto& [X, what] : {std::pair{&X_B_place, "the place of "}, std::pair{&X_B_retreat, "the retreat from "}}) {
    std::vector<CollisionPair> hits;
    if (guard.free_configuration(*m.robot, *X, seed, m.X_FT, &hits)) continue;
    if (!hits.empty() && std::all_of(hits.begin(), hits.end(), [&](const CollisionPair& h) {
          return with_another_manipulator(h, m, all);
        }))
      continue;
    note(internal::cat(what, piece, " at ", site, " is blocked", hits.empty() ? "" : ": ", hits.empty() ? "" : hits.front().describe()));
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
  AnalyticIk::Solutions all;
  int n = 0;
  if (AnalyticIk::applies(robot.model())) {
    n = AnalyticIk(robot.kinematics()).all_near(X_B_pick, q_now, all, m.X_FT);
  } else if (const IkResult r = m.reach->solve(X_B_pick, q_now, m.X_FT); r.ok()) {
    all[0] = r.q;
    n = 1;
  }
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
    for (const JointVector& q : along) free = free && guard.first_free(robot, std::span<const JointVector>(&q, 1)) == 0;
    if (!free && blocking && blocking->empty()) {
      for (const JointVector& q : along)
        if (auto hits = guard.collisions_at(robot, q); !hits.empty() && blocking->empty()) *blocking = hits.front().describe();
    }
    if (free) return q_pick;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Candidate> ServiceDirectory::judge(const Manipulator& m, const PickRequest& request, Rejection* why,
                                                 int share, const std::string& taken) const {
  const PhysicalObject& piece = *request.object;
  // What rules it out for good comes first: a busy manipulator that could never do it is not
  // worth waiting for.
  if (!request.hint.empty() && m.robot->name() != request.hint) {
    why->reason = internal::cat("not the robot asked for (with: ", request.hint, ")");
    return std::nullopt;
  }
  const double mass = piece.description().mass.mass / share;
  if (mass > m.payload()) {
    why->reason = internal::cat("payload ", kg(m.payload()), " < ", kg(mass));
    return std::nullopt;
  }
  {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < manipulators_.size(); ++i)
      if (manipulators_[i].robot == m.robot && reserved_[i]) {
        why->reason = internal::cat("busy with ", reserved_[i]->name());
        why->busy = true;
        return std::nullopt;
      }
  }
  if (m.gripper->holding()) {
    why->reason = internal::cat(m.gripper->name(), " holds ", m.gripper->held()->name());
    return std::nullopt;
  }

  // A grip site the tool fits, whose pick and place poses (and the approaches to them along the
  // grip frame's -z) the robot reaches within its joint limits.
  const FrameGraph& frames = world_->frames();
  const Pose X_WB = frames.world_pose(m.robot->base());
  const Pose X_BW = X_WB.inverse();
  const JointVector q_now = control_->state(*m.robot).q;
  const Pose back = Pose::from_translation(0, 0, -request.approach);
  const Pose up = Pose::from_translation(0, 0, request.lift);  // in the world
  std::string reasons;
  const auto note = [&](const std::string& r) {
    if (reasons.find(r) != std::string::npos) return;  // the same for several sites
    if (!reasons.empty()) reasons += "; ";
    reasons += r;
  };
  for (const GripSite* candidate : task_detail::grip_order(piece, frames, request.X_W_place, X_WB.translation())) {
    const GripSite& site = *candidate;
    if (site.frame == taken) continue;
    std::string unfit;
    if (!m.gripper->fits(piece, site, &unfit, share)) {
      note(unfit);
      continue;
    }
    const Pose X_W_pick = frames.world_pose(piece.frame(site.frame));
    const Pose X_W_place = request.X_W_place * frames.lookup(piece.base(), piece.frame(site.frame));
    IkResult pick = m.reach->solve(X_BW * X_W_pick, q_now, m.X_FT);
    if (pick.ok() && share > 1 && request.guard) {
      // Carried together, the piece's line keeps each holder's arm configuration from the grip.
      std::string blocking;
      const auto q = transfer_configuration(*request.guard, m, X_BW * X_W_pick, X_BW * X_W_pick * back,
                                            X_BW * up * X_W_pick, X_BW * up * X_W_place, X_BW * X_W_place, q_now,
                                            &blocking);
      if (!q) {
        note(internal::cat("no arm configuration carries ", piece.name(), " at ", site.frame, " clear of the cell",
                           blocking.empty() ? "" : ": ", blocking));
        continue;
      }
      pick.q = *q;
    }
    if (!pick.ok()) {
      note(internal::cat("cannot reach ", piece.name(), " at ", site.frame, " where it is"));
      continue;
    }
    const IkResult approach = m.reach->solve(X_BW * X_W_pick * back, pick.q, m.X_FT);
    if (!approach.ok()) {
      note(internal::cat("cannot reach the approach to ", piece.name(), " at ", site.frame));
      continue;
    }
    if (!m.reach->solve(X_BW * up * X_W_pick, pick.q, m.X_FT).ok()) {
      note(internal::cat("cannot lift ", piece.name(), " at ", site.frame));
      continue;
    }
    if (request.guard && !free_to_take(*request.guard, m, X_BW * X_W_pick, X_BW * X_W_pick * back, pick.q, site.frame,
                                       piece.name(), note))
      continue;
    const IkResult place = m.reach->solve(X_BW * X_W_place, pick.q, m.X_FT);
    if (!place.ok()) {
      note(internal::cat("cannot reach ", piece.name(), " at ", site.frame, " at the place pose"));
      continue;
    }
    if (!m.reach->solve(X_BW * up * X_W_place, place.q, m.X_FT).ok()) {
      note(internal::cat("cannot reach above the place pose of ", piece.name(), " at ", site.frame));
      continue;
    }
    if (!m.reach->solve(X_BW * X_W_place * back, place.q, m.X_FT).ok()) {
      note(internal::cat("cannot reach the retreat from ", piece.name(), " at ", site.frame, " at the place pose"));
      continue;
    }
    if (request.guard && share == 1 &&
        !free_to_place(*request.guard, m, manipulators_, X_BW * X_W_place, X_BW * X_W_place * back, place.q,
                       site.frame, piece.name(), note))
      continue;
    const auto limits = joint_limits(m.robot->model());
    Candidate c;
    c.manipulator = m;
    c.site = site.frame;
    c.q_pick = pick.q;
    c.q_approach = approach.q;
    c.q_place = place.q;
    try {
      const std::vector<std::string> names = joint_names(m.robot->model());
      c.estimated_s =
          plan_ptp(q_now, pick.q, limits, names).duration() + plan_ptp(pick.q, place.q, limits, names).duration();
    } catch (const Error& e) {
      note(internal::cat("no joint motion to ", site.frame, ": ", e.what()));
      continue;
    }
    return c;
  }
  why->reason = reasons.empty() ? internal::cat(piece.name(), " has no grip sites") : reasons;
  return std::nullopt;
}

bool ServiceDirectory::reserve(const Manipulator& manipulator, const PhysicalObject& object) {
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

void ServiceDirectory::release(const Manipulator& manipulator, bool wake) {
  std::vector<std::pair<int, std::function<void()>>> waiters;
  {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < manipulators_.size(); ++i)
      if (manipulators_[i].robot == manipulator.robot && manipulators_[i].gripper == manipulator.gripper)
        reserved_[i] = nullptr;
    if (wake) {
      ++releases_;
      waiters.swap(waiters_);
    }
  }
  for (auto& [id, waiter] : waiters) waiter();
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
