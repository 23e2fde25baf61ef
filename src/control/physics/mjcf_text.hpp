// Numbers, vectors, placements and names written into MJCF text, shared by the writers of the
// physics model. Internal to src/control/physics.
#pragma once

#include "centric/math/pose.hpp"
#include "internal/concat.hpp"

#include <cstdio>
#include <string>

namespace centric::physics_detail {

/// Every digit of a double (MuJoCo reads what centric computed, not a rounding of it).
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string vec(const Eigen::Vector3d& v) { return internal::cat(num(v.x()), " ", num(v.y()), " ", num(v.z())); }

/// ` pos="..." quat="..."` of a body or geom placed at X in its parent.
inline std::string placement(const Pose& X) {
  const Eigen::Quaterniond& q = X.rotation();
  return internal::cat(" pos=\"", vec(X.translation()), "\" quat=\"", num(q.w()), " ", num(q.x()), " ", num(q.y()), " ",
                       num(q.z()), "\"");
}

inline std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace centric::physics_detail
