// The brake that brings a moving start into the limits (see moving_profile.hpp) before a to-rest
// or stop profile.
#pragma once

#include "jerk_kinematics.hpp"

namespace centric::profile_detail {

// Brings (v, a) into the limits (see moving_profile.hpp): at most two phases, appended to d/j.
struct Brake {
  int n = 0;
  double d[2] = {0.0, 0.0};
  double j[2] = {0.0, 0.0};
  double time() const { return d[0] + d[1]; }
};

Brake brake_into_limits(double v, double a, const Kin& k);

// The state after the brake.
inline void after_brake(const Brake& b, double& p, double& v, double& a) {
  for (int i = 0; i < b.n; ++i) advance(p, v, a, b.d[i], b.j[i]);
}

}  // namespace centric::profile_detail
