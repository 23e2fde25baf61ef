// Quantities in messages, with their unit and three significant digits: "170 kg", "2.35 s".
#pragma once

#include <cstdio>
#include <string>

namespace centric::internal {

inline std::string kg(double mass) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g kg", mass);
  return buf;
}

inline std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

}  // namespace centric::internal
