#include "centric/robot/analytic_ik.hpp"

#include "centric/robot/robot_errors.hpp"
#include "opw_ik.hpp"
#include "ur_ik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace centric {
namespace {

using internal::Joints6;
using internal::RawSolutions;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// A joint value this far outside a limit (from rounding) still counts as within it, and is
// clamped onto it.
constexpr double kLimitTolerance = 1e-10;
// The parametrisation must reproduce the model's flange pose this well [m and rad].
constexpr double kAgreement = 1e-9;

// The value q + 2 pi k inside [lo, hi] nearest to `toward`; false when no whole turn fits.
inline bool wrap_near(double q, double lo, double hi, double toward, double& out) {
  constexpr double kInvTwoPi = 1.0 / kTwoPi;
  const double v = q + std::round((toward - q) * kInvTwoPi) * kTwoPi;  // the unconstrained nearest
  if (v >= lo && v <= hi) {
    out = v;
    return true;
  }
  const double k_min = std::ceil((lo - kLimitTolerance - q) / kTwoPi);
  const double k_max = std::floor((hi + kLimitTolerance - q) / kTwoPi);
  if (!(k_min <= k_max)) return false;  // also false for NaN
  const double k = std::clamp(std::round((toward - q) / kTwoPi), k_min, k_max);
  out = std::clamp(q + k * kTwoPi, lo, hi);
  return true;
}

inline bool finite(const Pose& X) { return X.translation().allFinite() && X.rotation().coeffs().allFinite(); }

std::string format(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// Why the closed form cannot be used for the model, or empty when it can.
std::string inapplicable(const RobotModel& m) {
  if (!m.opw && !m.ur) return "it has neither OPW nor UR parameters";
  if (m.dof() != 6) return "analytic IK needs 6 joints, it has " + std::to_string(m.dof());
  for (const JointModel& j : m.joints)
    if (j.type != JointType::Revolute) {
      std::string why = "joint '";
      why += j.name;
      why += "' is not revolute";
      return why;
    }
  return {};
}

// Fixed, generic joint vectors for checking the parametrisation against the model's chain.
constexpr double kCheckVectors[][6] = {
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.3, -0.7, 1.1, -0.4, 0.9, 2.1},
    {-1.9, 0.5, -2.3, 2.7, -1.3, -0.6},
    {2.5, 1.7, 0.4, -2.2, 2.9, 1.0},
    {-0.8, -2.6, 2.8, 1.4, -0.2, -2.9},
    {1.2, 2.2, -1.6, 0.6, 1.8, -1.7},
};

}  // namespace

struct AnalyticIk::Impl {
  bool is_opw = false;
  UrParameters ur;
  internal::Joints6 sign{1, 1, 1, 1, 1, 1}, offset{};  // OPW: theta = sign * q - offset
  OpwParameters opw;
  double theta4_free = 0.0;  // OPW wrist singularity: the theta4 giving q4 = 0
  Pose X_FP;                 // the parametrisation's flange in the model's flange frame: C^-1
  Joints6 lower{}, upper{};

  // Flange of the parametrisation in the model's base frame at the model's joint values q.
  Pose forward(const Joints6& q) const {
    if (!is_opw) return internal::ur_forward(ur, q);
    Joints6 theta;
    for (std::size_t i = 0; i < 6; ++i) theta[i] = sign[i] * q[i] - offset[i];
    return internal::opw_forward(opw, theta);
  }

  // Every solution in the model's joint values, unwrapped and unlimited.
  int raw(const Pose& X_BF, RawSolutions& out) const {
    if (!finite(X_BF)) return 0;
    const Pose X = X_BF * X_FP;
    const Eigen::Matrix3d R = X.rotation_matrix();
    if (!is_opw) return internal::ur_inverse(ur, R, X.translation(), out);
    const int n = internal::opw_inverse(opw, theta4_free, R, X.translation(), out);
    for (int s = 0; s < n; ++s)
      for (std::size_t i = 0; i < 6; ++i) {
        double& v = out[static_cast<std::size_t>(s)][i];
        v = sign[i] * (v + offset[i]);
      }
    return n;
  }
};

bool AnalyticIk::applies(const RobotModel& model) { return inapplicable(model).empty(); }

AnalyticIk::AnalyticIk(const Kinematics& kinematics) : kinematics_(&kinematics) {
  const RobotModel& m = kinematics.model();
  std::string who = "robot '";
  who += m.name;
  who += "'";
  if (const std::string why = inapplicable(m); !why.empty()) throw ModelError(who + ": no closed-form IK: " + why);

  auto impl = std::make_shared<Impl>();
  impl->is_opw = m.opw.has_value();  // explicit OPW parameters win over a detected UR layout
  if (impl->is_opw) {
    const OpwParameters& p = *m.opw;
    impl->opw = p;
    for (std::size_t i = 0; i < 6; ++i) {
      if (p.sign_corrections[i] != 1.0 && p.sign_corrections[i] != -1.0)
        throw ModelError(who + ": OPW sign corrections must be 1 or -1, joint " + std::to_string(i + 1) + " has " +
                         format(p.sign_corrections[i]));
      impl->sign[i] = p.sign_corrections[i];
      impl->offset[i] = p.offsets[i];
    }
    if (!(p.c2 > 0.0) || !(std::hypot(p.a2, p.c3) > 0.0))
      throw ModelError(who + ": OPW parameters need c2 > 0 and (a2, c3) != 0, c2 is " + format(p.c2));
    impl->theta4_free = -impl->offset[3];  // theta4 = sign4 * 0 - offset4
  } else {
    impl->ur = *m.ur;
    if (impl->ur.a2 == 0.0 || impl->ur.a3 == 0.0)
      throw ModelError(who + ": UR parameters need a2 != 0 and a3 != 0");
  }
  for (std::size_t i = 0; i < 6; ++i) {
    impl->lower[i] = m.joints[i].limits.lower;
    impl->upper[i] = m.joints[i].limits.upper;
  }

  // X_model(q) = X_param(q) * C for one constant C, or the parameters are not this robot's.
  JointVector q(6);
  Joints6 qa{};
  const auto load = [&](const double (&v)[6]) {
    for (std::size_t i = 0; i < 6; ++i) qa[i] = v[i], q[static_cast<Eigen::Index>(i)] = v[i];
  };
  load(kCheckVectors[0]);
  const Pose C = impl->forward(qa).inverse_times(kinematics.flange_pose(q));
  double max_m = 0.0, max_rad = 0.0;
  for (const auto& v : kCheckVectors) {
    load(v);
    const Pose X_model = kinematics.flange_pose(q);
    const Pose X_param = impl->forward(qa) * C;
    max_m = std::max(max_m, translation_distance(X_model, X_param));
    max_rad = std::max(max_rad, angular_distance(X_model, X_param));
  }
  if (!(max_m <= kAgreement && max_rad <= kAgreement)) {
    std::ostringstream os;
    os << who << ": its " << (impl->is_opw ? "OPW" : "UR")
       << " parameters disagree with its kinematic chain: max deviation " << format(max_m) << " m, "
       << format(max_rad) << " rad (beyond a constant flange transform; tolerance " << kAgreement << ")";
    if (impl->is_opw) os << "; OPW joint map: theta_i = sign_corrections_i * q_i - offsets_i";
    throw ModelError(os.str());
  }
  impl->X_FP = C.inverse();
  impl_ = std::move(impl);
}

int AnalyticIk::solve(const Pose& X_BF, Solutions& out) const {
  RawSolutions raw;
  const int n = impl_->raw(X_BF, raw);
  int count = 0;
  for (int s = 0; s < n; ++s) {
    JointVector& q = out[static_cast<std::size_t>(count)];
    q.resize(6);
    bool fits = true;
    for (std::size_t i = 0; i < 6 && fits; ++i)
      fits = wrap_near(raw[static_cast<std::size_t>(s)][i], impl_->lower[i], impl_->upper[i], 0.0,
                       q[static_cast<Eigen::Index>(i)]);
    if (fits) ++count;
  }
  return count;
}

IkResult AnalyticIk::nearest(const Pose& X_BT, const JointVector& seed, const Pose& X_FT) const {
  IkResult result;
  result.iterations = 0;
  result.attempts = 1;
  result.q = seed;
  if (seed.size() != 6 || !seed.allFinite() || !finite(X_BT) || !finite(X_FT)) {
    result.status = IkStatus::InvalidInput;
    return result;
  }
  RawSolutions raw;
  const int n = impl_->raw(X_BT * X_FT.inverse(), raw);
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (n == 0) {
    result.status = IkStatus::Unreachable;
  } else {
    // Within limits: for each solution every joint's whole-turn equivalent nearest the seed
    // (joints are independent, so this is the nearest representative of the solution).
    double best = inf, best_outside = inf;
    JointVector q(6), outside(6);
    for (int s = 0; s < n; ++s) {
      const Joints6& r = raw[static_cast<std::size_t>(s)];
      bool fits = true;
      double d2 = 0.0;
      for (std::size_t i = 0; i < 6 && fits; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        fits = wrap_near(r[i], impl_->lower[i], impl_->upper[i], seed[k], q[k]);
        d2 += (q[k] - seed[k]) * (q[k] - seed[k]);
      }
      if (fits && d2 < best) {
        best = d2;
        result.q = q;
      }
      if (best == inf) {  // none inside yet: remember the nearest ignoring the limits
        double o2 = 0.0;
        for (std::size_t i = 0; i < 6; ++i) {
          const auto k = static_cast<Eigen::Index>(i);
          wrap_near(r[i], -inf, inf, seed[k], q[k]);
          o2 += (q[k] - seed[k]) * (q[k] - seed[k]);
        }
        if (o2 < best_outside) best_outside = o2, outside = q;
      }
    }
    if (best < inf) {
      result.status = IkStatus::Solved;
    } else {
      result.status = IkStatus::OutsideLimits;
      result.q = outside;
    }
  }
  const Pose X = kinematics_->flange_pose(result.q) * X_FT;
  result.position_error = (X.translation() - X_BT.translation()).norm();
  result.orientation_error = angular_distance(X, X_BT);
  return result;
}

int AnalyticIk::all_near(const Pose& X_BT, const JointVector& seed, Solutions& out, const Pose& X_FT) const {
  if (seed.size() != 6 || !seed.allFinite() || !finite(X_BT) || !finite(X_FT)) return 0;
  RawSolutions raw;
  const int n = impl_->raw(X_BT * X_FT.inverse(), raw);
  std::array<double, kMaxSolutions> distance{};
  int kept = 0;
  JointVector q(6);
  for (int s = 0; s < n; ++s) {
    const Joints6& r = raw[static_cast<std::size_t>(s)];
    bool fits = true;
    for (std::size_t i = 0; i < 6 && fits; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      fits = wrap_near(r[i], impl_->lower[i], impl_->upper[i], seed[k], q[k]);
    }
    if (!fits) continue;
    // Insertion by distance: at most eight.
    const double d = (q - seed).squaredNorm();
    int at = kept++;
    for (; at > 0 && distance[static_cast<std::size_t>(at - 1)] > d; --at) {
      distance[static_cast<std::size_t>(at)] = distance[static_cast<std::size_t>(at - 1)];
      out[static_cast<std::size_t>(at)] = out[static_cast<std::size_t>(at - 1)];
    }
    distance[static_cast<std::size_t>(at)] = d;
    out[static_cast<std::size_t>(at)] = q;
  }
  return kept;
}

}  // namespace centric
