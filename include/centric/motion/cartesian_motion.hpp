// Cartesian motions: a frame rigidly attached to a robot's flange (X_FT: the TCP, a held box's
// bottom) follows a CartesianPath, with the path parameter s(t) a jerk-limited rest-to-rest
// profile (AxisProfile from 0 to 1) whose limits come from CartesianLimits. LIN (lin.hpp), CIRC
// (circ.hpp) and the synchronized motion of an object held by several robots (synchronize.hpp)
// are built on follow_paths() here.
//
// How a motion is planned:
//  1. s(t): the time-optimal profile within the path-parameter limits, its duration rounded up
//     to a whole number of control cycles (so the knots fall on the controller's cycles);
//  2. a knot every cycle: IK by Newton steps from the previous knot's Taylor prediction
//     (configuration continuity: the joint path never switches branch; min-norm steps for
//     redundant arms) to `tolerance`; qd = J^+ xdot; qdd = d/dt (J^+(q) xdot) + J^+ xddot (exact
//     up to a central difference along qd), so the task-space position, velocity and acceleration
//     are those of the path at every knot;
//  3. every knot's joint velocities, accelerations and knot-to-knot jerks against the joint
//     limits, and a knot-to-knot step larger than 1.05 x velocity limit x cycle (a jump) as a
//     velocity demand; then validate() of the whole trajectory;
//  4. if a joint limit is exceeded (near a singularity), the whole motion is slowed down: the
//     speed factor f scales the profile's limits by f, f^2, f^3, which plays the same profile
//     1/f slower and scales joint velocities by f, accelerations by f^2 and jerks by f^3, so the
//     needed factor follows from the worst ratio; re-planned at most max_replans times;
//  5. refused with a MotionError naming robot, fraction of the path, joint and value when the
//     factor would drop below min_speed_factor, the replans are used up, the Jacobian is singular,
//     Newton does not converge, or a joint would leave its range.
// Joints are numbered from 1 in messages (as on a teach pendant), from 0 in MotionFailure.
#pragma once

#include "centric/motion/axis_profile.hpp"
#include "centric/motion/cartesian_limits.hpp"
#include "centric/motion/cartesian_path.hpp"
#include "centric/motion/trajectory.hpp"
#include "centric/robot/kinematics.hpp"

#include <span>
#include <string>
#include <vector>

namespace centric {

class IkSolver;  // robot/ik_solver.hpp

struct CartesianOptions {
  double cycle = 1e-3;             // [s] knot spacing and validate()'s control cycle
  int max_replans = 4;             // slow-downs tried after the first plan
  double min_speed_factor = 0.05;  // refuse rather than slow down below this
  double tolerance = 1e-10;        // [m] and [rad]: pose error allowed at every knot
  int max_newton_steps = 10;       // per knot
};

/// One robot's part of a Cartesian motion.
struct CartesianTask {
  const Kinematics* kinematics = nullptr;  // must outlive the call
  const IkSolver* ik = nullptr;            // the robot's (Robot::ik()); null: one made when needed
  JointVector q0;                          // where the robot is; path.start() must be its pose
  Pose X_FT;                               // the moving frame on the flange
  CartesianPath path;                      // of that frame, in the robot's base frame
  std::string name;                        // for messages; "" = the model's name
};

/// A planned motion of one robot.
struct CartesianMotion {
  Trajectory trajectory;          // SampledTrajectory, one knot per cycle, at rest at both ends
  AxisProfile profile;            // s(t), 0 to 1: path.at(s(t)) is where the frame should be
  double duration = 0.0;          // [s]
  double optimal_duration = 0.0;  // [s] the Cartesian limits' optimum (speed factor 1, unrounded)
  double speed_factor = 1.0;      // the slow-down applied (1: none)
  int replans = 0;                // how many times it was slowed down
};

/// Several robots moving along their paths with one s(t).
struct SynchronizedCartesianMotion {
  std::vector<Trajectory> trajectories;  // in the order of the tasks
  AxisProfile profile;
  double duration = 0.0;
  double optimal_duration = 0.0;
  double speed_factor = 1.0;
  int replans = 0;
};

/// Plans all tasks with one path parameter s(t) whose limits are s_limits (velocity,
/// acceleration, jerk of s; see path_parameter_limits), slowed down for the slowest robot. Every
/// path must start at its robot's frame pose at q0 (within 1e-9 m and rad, else MotionError
/// inconsistent). `motion` names the motion in messages ("LIN", "CIRC").
/// InvalidArgument: no tasks, a null kinematics, fewer than 6 axes, q0 of the wrong size, joint
/// velocity/acceleration/jerk limits not > 0, bad options. MotionError: see above.
SynchronizedCartesianMotion follow_paths(std::span<const CartesianTask> tasks, const JointLimits& s_limits,
                                         const CartesianOptions& options = {}, const char* motion = "motion");

/// One robot (follow_paths of one task).
CartesianMotion follow_path(const CartesianTask& task, const JointLimits& s_limits,
                            const CartesianOptions& options = {}, const char* motion = "motion");

}  // namespace centric
