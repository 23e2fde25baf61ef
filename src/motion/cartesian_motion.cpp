#include "centric/motion/cartesian_motion.hpp"

#include "centric/error.hpp"
#include "centric/motion/cartesian_error.hpp"
#include "centric/robot/ik_solver.hpp"
#include "centric/robot/model_limits.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

namespace centric {

namespace {

using Reason = MotionFailure::Reason;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kJumpFactor = 1.05;  // a knot-to-knot step above 1.05 v h is a jump
constexpr double kMargin = 0.99;      // applied to a computed slow-down

// Minimum-norm solutions of J x = b for a 6 x n Jacobian (n >= 6), factored once per
// configuration: LU of J for 6 axes, Cholesky of J J^T for redundant arms.
class JacobianSolver {
 public:
  bool factor(const Jacobian& J) {
    n_ = static_cast<int>(J.cols());
    if (n_ == 6) {
      lu_.compute(J.leftCols<6>());
      // Singular when a pivot vanishes against the largest: a bound of the condition number
      // that costs no solves (rcond() would cost several, at every knot).
      const auto pivots = lu_.matrixLU().diagonal().cwiseAbs();
      return pivots.minCoeff() > 1e-12 * pivots.maxCoeff();
    }
    Jt_ = J.transpose();
    llt_.compute(J * Jt_);
    return llt_.info() == Eigen::Success && llt_.rcond() > 1e-14;
  }
  void solve(const Twist& b, JointVector& x) const {
    if (n_ == 6) {
      x = lu_.solve(b);
    } else {
      x = Jt_ * llt_.solve(b);
    }
  }

 private:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  int n_ = 0;
  Eigen::PartialPivLU<Matrix6> lu_;
  Eigen::LLT<Matrix6> llt_;
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, kMaxDof, 6> Jt_;
};

// Position error and rotation vector (base frame) taking `actual` to `target`.
Twist pose_error(const Pose& target, const Pose& actual) {
  Twist e;
  e.head<3>() = target.translation() - actual.translation();
  Eigen::Quaterniond d = target.rotation() * actual.rotation().conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  const double n = d.vec().norm();
  e.tail<3>() = n > 0.0 ? Eigen::Vector3d(d.vec() * (2.0 * std::atan2(n, d.w()) / n)) : Eigen::Vector3d::Zero();
  return e;
}

double error_norm(const Twist& e) { return std::max(e.head<3>().norm(), e.tail<3>().norm()); }

// The tightest joint-limit demand seen: the speed factor it allows and where.
struct Demand {
  double factor = kInf;
  MotionFailure failure;
  JointVector q;
  int task = 0;
  void offer(double f, Reason reason, int joint, double value, double limit, double s, const JointVector& at) {
    if (!(f < factor)) return;
    factor = f;
    failure.reason = reason;
    failure.joint = joint;
    failure.value = value;
    failure.limit = limit;
    failure.path_fraction = s;
    q = at;
  }
};

// A failure slowing down cannot help.
struct Fatal {
  bool failed = false;
  MotionFailure failure;
  JointVector q;
  double residual = 0.0;
  int steps = 0;
};

struct FollowResult {
  SampledTrajectory knots;
  Demand demand;
  Fatal fatal;
};

JointLimits scaled(const JointLimits& l, double f) {
  JointLimits s = l;
  s.velocity *= f;
  s.acceleration *= f * f;
  s.jerk *= f * f * f;
  return s;
}

// Follows one task's path along the profile, one knot after the other (see the header, steps 2
// and 3); knot() returns false once a failure slowing down cannot help is recorded.
class PathFollower {
 public:
  PathFollower(const CartesianTask& task, const AxisProfile& profile, int n, const CartesianOptions& o)
      : task_(task),
        kin_(*task.kinematics),
        profile_(profile),
        o_(o),
        n_(n),
        dof_(kin_.dof()),
        T_(profile.duration()),
        h_(T_ / n),
        r_{SampledTrajectory(dof_, h_), {}, {}},
        J_(6, dof_),
        Jp_(6, dof_),
        Jm_(6, dof_),
        q_(task.q0),
        qd_(JointVector::Zero(dof_)),
        qdd_(JointVector::Zero(dof_)),
        q_prev_(q_),
        qd_prev_(qd_),
        qdd_prev_(qdd_),
        tmp_(dof_),
        gp_(dof_),
        gm_(dof_) {}

  bool knot(int k);
  FollowResult take() { return std::move(r_); }

 private:
  void fail(Reason reason, double s) {
    r_.fatal.failed = true;
    r_.fatal.failure.reason = reason;
    r_.fatal.failure.path_fraction = s;
    r_.fatal.q = q_;
  }
  void newton(int k, const Pose& target, const JointVector& from);
  bool solve_ik(int k, const Pose& target, double s);
  bool joint_rates(double s, double sd, const Twist& xd, const Twist& xdd);
  bool check_joints(int k, double s);

  const CartesianTask& task_;
  const Kinematics& kin_;
  const AxisProfile& profile_;
  const CartesianOptions& o_;
  const int n_, dof_;
  const double T_, h_;
  FollowResult r_;
  JacobianSolver solver_;
  Jacobian J_, Jp_, Jm_;
  JointVector q_, qd_, qdd_;
  JointVector q_prev_, qd_prev_, qdd_prev_, tmp_, gp_, gm_;
  Twist d1_, d2_;
  // Newton's outcome at the current knot.
  int steps_ = 0;
  double err_ = 0.0;
  bool singular_ = false;
};

bool PathFollower::knot(int k) {
  const double t = k == n_ ? T_ : k * h_;
  double s = 0.0, sd = 0.0, sdd = 0.0;
  profile_.at(t, s, sd, sdd);
  if (k == n_) s = 1.0;
  const Pose target = task_.path.at(s);
  task_.path.derivatives(s, d1_, d2_);
  const Twist xd = d1_ * sd;
  const Twist xdd = d2_ * (sd * sd) + d1_ * sdd;
  if (!solve_ik(k, target, s) || !joint_rates(s, sd, xd, xdd) || !check_joints(k, s)) return false;
  r_.knots.append(q_, qd_, qdd_);
  q_prev_ = q_;
  qd_prev_ = qd_;
  qdd_prev_ = qdd_;
  return true;
}

// Newton steps from `from` toward the target (none at the first knot); leaves J at the final q.
void PathFollower::newton(int k, const Pose& target, const JointVector& from) {
  q_ = from;
  steps_ = 0;
  singular_ = false;
  for (;;) {
    // X_BT (pose_and_jacobian returns the pose of the frame at X_FT, not the flange).
    const Pose X = kin_.pose_and_jacobian(q_, task_.X_FT, J_);
    const Twist e = pose_error(target, X);
    err_ = error_norm(e);
    if (k == 0 || err_ <= 1e-2 * o_.tolerance || steps_ == o_.max_newton_steps) return;
    if (!solver_.factor(J_)) {
      singular_ = true;
      return;
    }
    solver_.solve(e, tmp_);
    q_ += tmp_;
    ++steps_;
  }
}

// Newton from the Taylor prediction, else (near a singularity the prediction can overshoot)
// from the previous knot; the start is q0 itself. Leaves J at the final q.
bool PathFollower::solve_ik(int k, const Pose& target, double s) {
  newton(k, target, k == 0 ? task_.q0 : JointVector(q_prev_ + h_ * qd_prev_ + (0.5 * h_ * h_) * qdd_prev_));
  if (k > 0 && (singular_ || err_ > o_.tolerance)) newton(k, target, q_prev_);
  if (singular_) {
    fail(Reason::singular, s);
    return false;
  }
  if (k > 0 && err_ > o_.tolerance) {
    r_.fatal.residual = err_;
    r_.fatal.steps = steps_;
    fail(Reason::ik_failed, s);
    return false;
  }
  return true;
}

// qd = J^+ xd and qdd = d/dt (J^+(q) xd) + J^+ xdd at q, with J at q on entry.
bool PathFollower::joint_rates(double s, double sd, const Twist& xd, const Twist& xdd) {
  if (!solver_.factor(J_)) {
    fail(Reason::singular, s);
    return false;
  }
  solver_.solve(xd, qd_);
  constexpr double eps = 1e-6;  // central differences along qd: exact to ~1e-9 relative
  if (sd != 0.0 && dof_ == 6) {
    // qdd = J^-1 (xdd - Jdot qd), with Jdot qd from the Jacobians either side of q along qd:
    // the factorization at q serves both solves.
    kin_.jacobian(q_ + eps * qd_, Jp_, task_.X_FT);
    kin_.jacobian(q_ - eps * qd_, Jm_, task_.X_FT);
    const Twist bias = (Jp_ - Jm_) * qd_ / (2.0 * eps);
    solver_.solve(xdd - bias, qdd_);
  } else {
    solver_.solve(xdd, qdd_);
  }
  if (sd != 0.0 && dof_ != 6) {
    // d/dt (J^+(q) xd) along qd (the pseudo-inverse's own change included).
    kin_.jacobian(q_ + eps * qd_, J_, task_.X_FT);
    if (!solver_.factor(J_)) {
      fail(Reason::singular, s);
      return false;
    }
    solver_.solve(xd, gp_);
    kin_.jacobian(q_ - eps * qd_, J_, task_.X_FT);
    if (!solver_.factor(J_)) {
      fail(Reason::singular, s);
      return false;
    }
    solver_.solve(xd, gm_);
    qdd_ += (gp_ - gm_) / (2.0 * eps);
  }
  return true;
}

// The joint range (fatal) and the velocity, acceleration, jump and jerk demands at the knot.
bool PathFollower::check_joints(int k, double s) {
  const auto& joints = kin_.model().joints;
  for (int i = 0; i < dof_; ++i) {
    const JointLimits& l = joints[static_cast<std::size_t>(i)].limits;
    if (q_[i] < l.lower || q_[i] > l.upper) {
      fail(Reason::position, s);
      r_.fatal.failure.joint = i;
      r_.fatal.failure.value = q_[i];
      r_.fatal.failure.limit = q_[i] < l.lower ? l.lower : l.upper;
      return false;
    }
    const double v = std::abs(qd_[i]), a = std::abs(qdd_[i]);
    if (v > 0.0) r_.demand.offer(l.velocity / v, Reason::velocity, i, v, l.velocity, s, q_);
    if (a > 0.0) r_.demand.offer(std::sqrt(l.acceleration / a), Reason::acceleration, i, a, l.acceleration, s, q_);
    if (k == 0) continue;
    const double step = std::abs(q_[i] - q_prev_[i]) / h_;
    if (step > kJumpFactor * l.velocity)
      r_.demand.offer(l.velocity / step, Reason::velocity, i, step, l.velocity, s, q_);
    const double j = std::abs(qdd_[i] - qdd_prev_[i]) / h_;
    if (j > 0.0) r_.demand.offer(std::cbrt(l.jerk / j), Reason::jerk, i, j, l.jerk, s, q_);
  }
  return true;
}

// The knots of one task at n + 1 times along the profile (see the header, steps 2 and 3).
FollowResult follow(const CartesianTask& task, const AxisProfile& profile, int n, const CartesianOptions& o) {
  PathFollower f(task, profile, n, o);
  for (int k = 0; k <= n; ++k)
    if (!f.knot(k)) break;
  return f.take();
}

// Concatenation without operator+ chains (GCC 12 reports a false -Wrestrict on those).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(std::string_view(parts)), ...);
  return out;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

const char* unit(const JointModel& j, Reason reason) {
  const bool prismatic = j.type == JointType::Prismatic;
  switch (reason) {
    case Reason::velocity:
      return prismatic ? " m/s" : " rad/s";
    case Reason::acceleration:
      return prismatic ? " m/s^2" : " rad/s^2";
    case Reason::jerk:
      return prismatic ? " m/s^3" : " rad/s^3";
    default:
      return prismatic ? " m" : " rad";
  }
}

std::string robot_name(const CartesianTask& task) {
  return task.name.empty() ? task.kinematics->model().name : task.name;
}

// What is near q, for the message: a wrist singularity (the axes of the last joint and of the
// third from last aligned within 10 deg, as at q5 = 0 of a UR or A6 = 0 of an iiwa), another
// singularity (Jacobian condition number above 30; about 5-10 away from singularities), or nothing.
std::string singularity_note(const CartesianTask& task, const JointVector& q) {
  const Kinematics& kin = *task.kinematics;
  const int dof = kin.dof();
  Jacobian J(6, dof);
  kin.jacobian(q, J, task.X_FT);
  const auto& joints = kin.model().joints;
  const int a = dof - 3, b = dof - 1;
  if (joints[static_cast<std::size_t>(a)].type == JointType::Revolute &&
      joints[static_cast<std::size_t>(b)].type == JointType::Revolute) {
    const Eigen::Vector3d za = J.col(a).tail<3>(), zb = J.col(b).tail<3>();
    if (std::abs(za.normalized().dot(zb.normalized())) > std::cos(10.0 * 3.14159265358979 / 180.0))
      return ": near a wrist singularity";
  }
  // On the fixed-capacity Jacobian type: no heap, and not the JacobiSVD<MatrixXd> that shared
  // libraries built with other Eigen settings (Orocos KDL) instantiate too.
  const Eigen::JacobiSVD<Jacobian> svd(J);
  const auto& sv = svd.singularValues();
  const double cond = sv[sv.size() - 1] > 0.0 ? sv[0] / sv[sv.size() - 1] : kInf;
  if (cond > 30.0) return cat(": near a singularity (Jacobian condition number ", fmt("%.3g", cond), ")");
  return "";
}

// Whether `target` has any joint configuration within the limits (closed-form IK where the arm
// has it, numeric IK with restarts otherwise).
bool reachable(const CartesianTask& task, const Pose& target, const JointVector& seed) {
  std::optional<IkSolver> own;
  const IkSolver& ik = task.ik != nullptr ? *task.ik : own.emplace(*task.kinematics);
  IkOptions opt;
  opt.time_budget = 20e-3;
  return ik.nearest(target, seed, task.X_FT, opt).ok();
}

[[noreturn]] void refuse(const char* motion, std::span<const CartesianTask> tasks, int which, MotionFailure f,
                         const JointVector& q, double speed_factor, const CartesianOptions& o, double residual,
                         int steps) {
  const CartesianTask& task = tasks[static_cast<std::size_t>(which)];
  f.robot = robot_name(task);
  std::string head = motion;
  head += " for ";
  head += f.robot;
  if (tasks.size() > 1) {
    head += " (robot ";
    head += std::to_string(which + 1);
    head += " of ";
    head += std::to_string(tasks.size());
    head += ")";
  }
  head += ": ";
  const std::string where = cat(fmt("%.0f", 100.0 * f.path_fraction), "% of the path");
  const auto& joints = task.kinematics->model().joints;
  const auto joint_name = [&](int i) {
    std::string s = "joint ";
    s += std::to_string(i + 1);
    s += " (";
    s += joints[static_cast<std::size_t>(i)].name;
    s += ")";
    return s;
  };
  std::string detail;
  switch (f.reason) {
    case Reason::singular:
      detail += cat("the Jacobian is singular at ", where, " (no joint velocities follow the path there)");
      break;
    case Reason::ik_failed:
      detail += cat("the joint path cannot be continued at ", where, " (pose error ", fmt("%.3g", residual), " after ",
                    std::to_string(steps), " Newton steps from the previous knot)");
      break;
    case Reason::position: {
      const JointModel& j = joints[static_cast<std::size_t>(f.joint)];
      detail += cat(joint_name(f.joint), " would leave its range at ", where, ": ", fmt("%.4g", f.value),
                    unit(j, f.reason), " (limit ", fmt("%.4g", f.limit), ")");
      break;
    }
    default: {
      const JointModel& j = joints[static_cast<std::size_t>(f.joint)];
      detail += cat(joint_name(f.joint), " would need ", fmt("%.3g", f.value), unit(j, f.reason), " at ", where,
                    " (limit ", fmt("%.3g", f.limit), ") at ", fmt("%.3g", 100.0 * speed_factor),
                    "% speed; slowing down below ", fmt("%.3g", 100.0 * o.min_speed_factor), "% or more than ",
                    std::to_string(o.max_replans), " times is not allowed");
      break;
    }
  }
  // Whatever went wrong on the way, an unreachable target is the clearest reason.
  if (!reachable(task, task.path.end(), q)) {
    std::string why = head;
    why += "the target ";
    why += task.path.end().to_string();
    why += " is out of reach (no joint configuration within the limits found there; on the way: ";
    why += detail;
    why += ")";
    f.reason = Reason::unreachable;
    f.path_fraction = 1.0;
    f.joint = -1;
    throw MotionError(why, f);
  }
  std::string msg = head;
  msg += detail;
  msg += singularity_note(task, q);
  throw MotionError(msg, f);
}

void check_inputs(std::span<const CartesianTask> tasks, const JointLimits& s, const CartesianOptions& o) {
  const auto bad = [](const std::string& msg) { throw InvalidArgument(msg); };
  if (tasks.empty()) bad("follow_paths: no tasks");
  if (!(o.cycle > 0.0) || !std::isfinite(o.cycle))
    bad(cat("follow_paths: cycle must be finite and > 0, got ", std::to_string(o.cycle)));
  if (!(o.min_speed_factor > 0.0) || !(o.min_speed_factor <= 1.0) || o.max_replans < 0 || !(o.tolerance > 0.0) ||
      o.max_newton_steps < 1)
    bad("follow_paths: options out of range (min_speed_factor in (0, 1], max_replans >= 0, tolerance > 0, "
        "max_newton_steps >= 1)");
  if (!(s.velocity > 0.0) || !(s.acceleration > 0.0) || !(s.jerk > 0.0))
    bad(cat("follow_paths: the path-parameter limits must be > 0, got velocity ", std::to_string(s.velocity),
            ", acceleration ", std::to_string(s.acceleration), ", jerk ", std::to_string(s.jerk)));
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const CartesianTask& task = tasks[t];
    if (task.kinematics == nullptr) bad(cat("follow_paths: task ", std::to_string(t), " has no kinematics"));
    const Kinematics& kin = *task.kinematics;
    if (kin.dof() < 6)
      bad(cat("follow_paths: ", kin.model().name, " has ", std::to_string(kin.dof()),
              " axes, a Cartesian path needs at least 6"));
    if (task.q0.size() != kin.dof())
      bad(cat("follow_paths: q0 of ", kin.model().name, " has ", std::to_string(task.q0.size()), " values, the robot ",
              std::to_string(kin.dof()), " axes"));
    for (int i = 0; i < kin.dof(); ++i) {
      const JointLimits& l = kin.model().joints[static_cast<std::size_t>(i)].limits;
      if (!(l.velocity > 0.0) || !(l.acceleration > 0.0) || !(l.jerk > 0.0))
        bad(cat("follow_paths: joint ", std::to_string(i + 1), " ('", kin.model().joints[static_cast<std::size_t>(i)].name,
                "') of ", kin.model().name, " has no velocity, acceleration or jerk limit"));
    }
  }
}

}  // namespace

SynchronizedCartesianMotion follow_paths(std::span<const CartesianTask> tasks, const JointLimits& s_limits,
                                         const CartesianOptions& o, const char* motion) {
  check_inputs(tasks, s_limits, o);
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const CartesianTask& task = tasks[t];
    const Pose X = task.kinematics->flange_pose(task.q0) * task.X_FT;
    const double dp = translation_distance(X, task.path.start()), dr = angular_distance(X, task.path.start());
    if (dp > 1e-9 || dr > 1e-9) {
      MotionFailure f;
      f.reason = Reason::inconsistent;
      f.robot = robot_name(task);
      f.value = std::max(dp, dr);
      f.limit = 1e-9;
      std::string msg = motion;
      msg += " for ";
      msg += f.robot;
      msg += cat(": the path starts ", fmt("%.3g", dp), " m and ", fmt("%.3g", dr),
                 " rad away from the frame's pose at q0");
      throw MotionError(msg, f);
    }
  }
  SynchronizedCartesianMotion out;
  // Nothing to move (or limits that do not bound s): one knot at rest.
  if (!std::isfinite(s_limits.velocity)) {
    for (const CartesianTask& task : tasks) {
      SampledTrajectory knots(task.kinematics->dof(), o.cycle);
      const JointVector zero = JointVector::Zero(task.kinematics->dof());
      knots.append(task.q0, zero, zero);
      out.trajectories.emplace_back(std::move(knots));
    }
    out.profile = AxisProfile::hold(0.0);
    return out;
  }
  out.optimal_duration = time_optimal_duration(0.0, 1.0, s_limits);
  if (!(out.optimal_duration <= kLongestMotion)) {
    MotionFailure failure;
    failure.reason = MotionFailure::Reason::too_long;
    failure.value = out.optimal_duration;
    failure.limit = kLongestMotion;
    throw MotionError(std::string(motion) + ": it would take " + fmt("%.3g", out.optimal_duration) +
                          " s at its speed, more than the longest motion planned (86400 s, a day)",
                      failure);
  }
  double f = 1.0;
  for (int attempt = 0;; ++attempt) {
    const JointLimits sl = scaled(s_limits, f);
    const double T_opt = time_optimal_duration(0.0, 1.0, sl);
    const int n = std::max(1, static_cast<int>(std::ceil(T_opt / o.cycle - 1e-9)));
    const AxisProfile profile = rest_to_rest_with_duration(0.0, 1.0, sl, n * o.cycle);
    std::vector<Trajectory> trajectories;
    trajectories.reserve(tasks.size());
    Demand worst;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      FollowResult r = follow(tasks[t], profile, n, o);
      if (r.fatal.failed)
        refuse(motion, tasks, static_cast<int>(t), r.fatal.failure, r.fatal.q, f, o, r.fatal.residual, r.fatal.steps);
      if (r.demand.factor < worst.factor) {
        worst = r.demand;
        worst.task = static_cast<int>(t);
      }
      trajectories.emplace_back(std::move(r.knots));
    }
    if (worst.factor >= 1.0) {
      // The knots are the control cycles, so validate() should agree; it has the last word.
      for (std::size_t t = 0; t < tasks.size() && worst.factor >= 1.0; ++t) {
        const TrajectoryViolation v = validate(trajectories[t], joint_limits(tasks[t].kinematics->model()), o.cycle);
        if (v.ok()) continue;
        double s = 0.0, sd = 0.0, sdd = 0.0;  // where on the path
        profile.at(v.time, s, sd, sdd);
        JointVector q, qd, qdd;
        trajectories[t].sample(v.time, q, qd, qdd);
        MotionFailure fail;
        fail.joint = v.axis;
        fail.value = v.value;
        fail.limit = v.limit;
        fail.path_fraction = s;
        using K = TrajectoryViolation::Kind;
        if (v.kind == K::position) {
          fail.reason = Reason::position;
          refuse(motion, tasks, static_cast<int>(t), fail, q, f, o, 0.0, 0);
        }
        const double ratio = v.limit / v.value;
        const double need = v.kind == K::velocity       ? ratio
                            : v.kind == K::acceleration ? std::sqrt(ratio)
                                                        : std::cbrt(ratio);
        const Reason reason = v.kind == K::velocity       ? Reason::velocity
                              : v.kind == K::acceleration ? Reason::acceleration
                                                          : Reason::jerk;
        worst.offer(need, reason, v.axis, v.value, v.limit, s, q);
        worst.task = static_cast<int>(t);
      }
      if (worst.factor >= 1.0) {
        out.trajectories = std::move(trajectories);
        out.profile = profile;
        out.duration = profile.duration();
        out.speed_factor = f;
        out.replans = attempt;
        return out;
      }
    }
    const double next = f * worst.factor * kMargin;
    if (attempt == o.max_replans || next < o.min_speed_factor)
      refuse(motion, tasks, worst.task, worst.failure, worst.q, f, o, 0.0, 0);
    f = next;
  }
}

CartesianMotion follow_path(const CartesianTask& task, const JointLimits& s_limits, const CartesianOptions& options,
                            const char* motion) {
  SynchronizedCartesianMotion m = follow_paths(std::span<const CartesianTask>(&task, 1), s_limits, options, motion);
  CartesianMotion out;
  out.trajectory = std::move(m.trajectories.front());
  out.profile = m.profile;
  out.duration = m.duration;
  out.optimal_duration = m.optimal_duration;
  out.speed_factor = m.speed_factor;
  out.replans = m.replans;
  return out;
}

}  // namespace centric
