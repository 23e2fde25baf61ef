#include "pick_lines.hpp"

#include "centric/command/line_detour.hpp"
#include "centric/command/motion_guard.hpp"
#include "centric/error.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/robot/robot.hpp"
#include "internal/concat.hpp"

namespace centric {

namespace {

// One pick's motions, made and checked one after the other from where the last one ended (q).
struct PickCheck {
  const Manipulator& m;
  const LineFollowing& how;
  AssumedState lifted, held, placed, now;
  JointVector q;
  Eigen::Vector3d up_B;

  MotionGuard& guard() const {
    static MotionGuard unguarded;  // policy off: the nearest configuration, no checks
    return how.guard ? *how.guard : unguarded;
  }

  // The line of the TCP to `to`, followed (MotionError where it cannot be) and checked with the
  // world as `assumed`; blocked, the detour the robot would drive instead (line_detour.hpp), or
  // why there is none.
  std::optional<std::string> line(const Pose& to, double speed, const AssumedState& assumed) {
    const Robot& robot = *m.robot;
    const PathFollowing following{&robot, m.X_FT, how.limits, speed, how.cycle};
    const CartesianPath path = CartesianPath::line(robot.kinematics().flange_pose(q) * m.X_FT, to);
    if (path.length() <= 1e-12 && path.angle() <= 1e-12) return std::nullopt;
    const Trajectory t = follow_path(following, q, path);
    if (how.guard) {
      if (const auto hit = how.guard->find_collision(robot, t, "the line", assumed)) {
        if (how.guard->options().policy != CollisionPolicy::plan) return hit->what();
        try {
          q = line_detour(*how.guard, following, q, to, up_B, joint_limits(robot.model(), speed), "the line", assumed)
                  .goal();
        } catch (const Error& e) {  // PathPlanningError, CollisionError, MotionError of its last stretch
          return internal::cat("blocked, and no detour: ", e.what());
        }
        return std::nullopt;
      }
    }
    q = t.goal();
    return std::nullopt;
  }

  // The joint move to `to` from q, where the robot strategy takes it: the goal the guard
  // chooses from `seed`; blocked on the way, a path around what blocks it (from a start not
  // known yet, only the goal).
  std::optional<std::string> joint_move(const Pose& to, const JointVector& seed, const AssumedState& assumed,
                                        bool from_known_start = true) {
    const Robot& robot = *m.robot;
    const FreeConfiguration found = guard().free_configuration(robot, to, seed, m.X_FT, assumed);
    if (!found.goal()) return "cannot reach it";
    if (!found.q)
      return internal::cat("the arm collides there in every configuration", found.blocking.empty() ? "" : ": ",
                           found.blocking.empty() ? "" : found.blocking.front().describe());
    const JointVector goal = *found.q;
    if (how.guard && from_known_start) {
      const std::vector<JointLimits> limits = joint_limits(robot.model(), how.speed);
      const Trajectory direct(plan_ptp(q, goal, limits, joint_names(robot.model())));
      if (const auto hit = how.guard->find_collision(robot, direct, "the joint move", assumed)) {
        if (how.guard->options().policy != CollisionPolicy::plan) return hit->what();
        try {
          how.guard->path(robot, q, goal, limits, "no path around what blocks it", assumed);
        } catch (const PathPlanningError& e) {
          return e.what();
        }
      }
    }
    q = goal;
    return std::nullopt;
  }
};

}  // namespace

std::optional<std::string> unplannable_pick(const Manipulator& m, const PickLines& lines, const PickPiece& piece,
                                            const LineFollowing& how, const std::string& what) {
  const PhysicalObject& tool = m.gripper->object();
  PickCheck check{m,
                  how,
                  piece.before.holding(*piece.piece, tool, piece.X_TP),
                  piece.after.holding(*piece.piece, tool, piece.X_TP),
                  piece.after.placing(*piece.piece, piece.X_WP),
                  piece.before,
                  lines.q_start,
                  lines.up_B};
  // The approach's goal as the robot strategy takes it: a closed-form arm's free solution
  // nearest where it is, a numeric arm's near the configuration the selection judged.
  const JointVector& near = m.robot->ik().closed_form() ? lines.q_start : lines.arm_near;
  const char* motion = "the move to the approach to ";
  try {
    std::optional<std::string> why = check.joint_move(lines.approach, near, check.now, lines.start_known);
    if (!why) {
      motion = "the line onto ";
      why = check.line(lines.pick, 1.0, check.now);
    }
    if (!why) {
      motion = "the lift of ";
      why = check.line(lines.lift, 1.0, check.lifted);
    }
    if (!why) {
      motion = "the move above the place of ";
      why = check.joint_move(lines.above_place, check.q, check.held);
    }
    if (!why) {
      motion = "the line down onto the place of ";
      why = check.line(lines.place, how.speed, check.held);
    }
    if (!why) {
      motion = "the retreat from ";
      why = check.line(lines.retreat, 1.0, check.placed);
    }
    if (why) return internal::cat(motion, what, ": ", *why);
  } catch (const Error& e) {  // MotionError; InvalidArgument for an arm that follows no lines
    return internal::cat(motion, what, ": ", e.what());
  }
  return std::nullopt;
}

}  // namespace centric
