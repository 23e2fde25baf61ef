// Checks of the command line's numbers: CLI11's own range checks let NaN through (every
// comparison with it is false) and print their bounds with all 300 digits of DBL_MAX.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace centric::app {

/// A finite number in [lo, hi] (`what`: how the range reads, "0.1 to 1000").
inline CLI::Validator finite_in(double lo, double hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
          return "must be a number " + what + ", got " + text;
        return {};
      },
      what);
}

/// A finite number > 0 and at most hi.
inline CLI::Validator positive_up_to(double hi, const std::string& what) {
  return CLI::Validator(
      [hi, what](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || !(v > 0.0) || v > hi)
          return "must be a number " + what + ", got " + text;
        return {};
      },
      what);
}

}  // namespace centric::app
