#include "robot_hand_over.hpp"

#include "centric/command/motion_guard.hpp"
#include "centric/motion/blend.hpp"
#include "centric/motion/time_shift.hpp"
#include "centric/robot/model_limits.hpp"
#include "internal/concat.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace centric {

namespace {

// How far the moved point's start and end lie apart [m]: a blend radius beyond half of it would
// leave the motion before its middle, or at once, and pass its corner far off (KUKA's
// approximation distance is bounded the same way).
double straight_length(const Trajectory& trajectory, const Kinematics& kinematics, const Pose& X_FP) {
  return ((kinematics.flange_pose(trajectory.goal()) * X_FP).translation() -
          (kinematics.flange_pose(trajectory.start()) * X_FP).translation())
      .norm();
}

}  // namespace

void offer_running_motion(Cell& cell, const MotionCommand& motion, const Robot& robot, const Pose& X_FP,
                          const Execution& execution, const Trajectory& trajectory) {
  const std::shared_ptr<HandOver>& next = motion.hands_over_to();
  const double asked = motion.goal().blend;
  if (!next || !(asked > 0.0)) return;
  const double radius = std::min(asked, 0.5 * straight_length(trajectory, robot.kinematics(), X_FP));
  if (!(radius > 0.0)) return;  // a motion that does not move the point: its corner is exact
  RobotControl& control = cell.control();
  next->offer({&robot, execution, trajectory, X_FP, radius, asked});
  const double entry = radius_entry_time(trajectory, robot.kinematics(), X_FP, radius, control.cycle());
  // Started under the motion's hold: it ends at the cycle the point is within the radius.
  control.wait(entry).on_done([next](const Execution& e) {
    if (e.status() == ExecutionStatus::succeeded) next->entered();
  });
}

namespace {

// The blended motion from the corner's first motion into `second` (a PTP straight to its goal
// joints blends into the goal itself; anything else along its planned path).
BlendedMotion blended(const HandOver::Offer& offer, const PlannedMotion& second, const Kinematics& kinematics,
                      double radius, const BlendOptions& options) {
  if (second.direct_ptp)
    return blend_into_ptp(offer.trajectory, second.trajectory.goal(), kinematics, offer.X_FP, radius, options);
  return blend(offer.trajectory, second.trajectory, kinematics, offer.X_FP, radius, options);
}

// BlendTotals::max_deviation_share of one blend: the moved point's distance from the corner
// over the transition (t from `leave` on `trajectory`, the blend from the hand-over on), or only
// where it leaves for a PTP next.
double deviation_share(const Trajectory& trajectory, const BlendedMotion& b, double tau, bool into_ptp,
                       const HandOver::Offer& offer, const Kinematics& kinematics, double radius, double cycle) {
  const Eigen::Vector3d corner = (kinematics.flange_pose(offer.trajectory.goal()) * offer.X_FP).translation();
  const double leave = b.leave_time - tau, end = into_ptp ? leave : leave + b.transition;
  JointVector q, qd, qdd;
  double farthest = 0.0;
  for (double t = leave; t <= end + 1e-9; t += cycle) {
    trajectory.sample(t, q, qd, qdd);
    farthest = std::max(farthest, ((kinematics.flange_pose(q) * offer.X_FP).translation() - corner).norm());
  }
  return farthest / radius;
}

}  // namespace

std::optional<BlendedStart> blend_from_offer(const Cell& cell, const Robot& robot, const MotionCommand& motion,
                                             const HandOver::Offer& offer, const Pose& X_FP, const Pose& X_BG,
                                             std::span<const JointLimits> limits, std::string& why) {
  const RobotControl& control = cell.control();
  const double c = control.cycle();
  BlendedStart out;
  out.corner = offer.trajectory.goal();
  std::optional<PlannedMotion> second;
  try {
    second = motion.goal().kind == MotionKind::ptp
                 ? std::optional<PlannedMotion>(plan_ptp_motion(cell, robot, motion, out.corner, X_FP, X_BG, limits))
                 : plan_path_motion(cell, robot, motion, out.corner, X_FP, X_BG, limits);
  } catch (const Error& e) {
    why = internal::cat("no motion from the corner (", e.what(), ")");
    return std::nullopt;
  }
  if (!second) {
    why = "the point is at its goal at the corner already";
    return std::nullopt;
  }
  // From the next cycle on: the hand-over's time on the running trajectory.
  out.at = control.now() + c;
  const double tau = std::round((out.at - offer.execution.start_time()) / c) * c;
  BlendOptions options;
  options.cycle = c;
  options.earliest_leave = tau;
  const std::string what = internal::cat(second->how, " to ", motion.goal().target.name(), " blended at the corner");
  // At most half of the next motion too; a blend that would collide tries a smaller radius
  // (the path nearer the programmed corner) before the exact stop.
  const double largest = std::min(offer.radius, 0.5 * straight_length(second->trajectory, robot.kinematics(), X_FP));
  if (!(largest > 0.0)) {
    why = "the next motion does not move the point";
    return std::nullopt;
  }
  char reduced[96] = "";
  if (largest < offer.asked)
    std::snprintf(reduced, sizeof reduced, "; the radius asked, %.3g m, is more than half of a motion", offer.asked);
  for (const double share : {1.0, 0.5, 0.25}) {
    const double radius = share * largest;
    const BlendedMotion b = blended(offer, *second, robot.kinematics(), radius, options);
    if (!(b.transition > 0.0)) {
      if (why.empty()) why = "no transition within the radius keeps the limits";
      break;
    }
    Trajectory from_here = remaining(b.trajectory, tau, c);
    if (auto blocked = cell.motion_guard().find_collision(robot, from_here, what)) {
      char within[48];
      std::snprintf(within, sizeof within, "within %.3g m", radius);
      if (why.empty()) why = internal::cat("the blend would collide (", within, ": ", blocked->pair().describe(), ")");
      continue;
    }
    char note[112];
    std::snprintf(note, sizeof note, " blended from the motion before (within %.3g m of the corner, %.3f s saved", radius,
                  b.saved);
    out.deviation_share = deviation_share(from_here, b, tau, second->direct_ptp, offer, robot.kinematics(), radius, c);
    out.planned = {std::move(from_here), internal::cat(second->how, note, reduced, why.empty() ? "" : "; ", why, ")"), false,
                   second->intent};
    out.planned.intent.blended_within = radius;
    out.saved = b.saved;
    why.clear();
    return out;
  }
  return std::nullopt;
}

}  // namespace centric
