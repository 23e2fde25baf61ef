// Argument checks and duration errors shared by the to-rest planner and the stop profiles: the
// InvalidArgument names the function, the quantity and the value.
#pragma once

#include "jerk_kinematics.hpp"

#include "centric/robot/joint_limits.hpp"

namespace centric::profile_detail {

/// InvalidArgument unless `value` is finite.
void check_value(const char* who, const char* which, double value);
/// The limits as Kin, after checking them and the start state.
Kin checked_kin(const char* who, double p0, double v0, double a0, const JointLimits& l);
/// InvalidArgument "who: T = ... s what bound s" (or the open interval (bound, bound2)).
[[noreturn]] void fail_duration(const char* who, const char* what, double T, double bound, double bound2 = kInf);

}  // namespace centric::profile_detail
