#include "centric/motion/cartesian_error.hpp"

namespace centric {

const char* to_string(MotionFailure::Reason reason) {
  using R = MotionFailure::Reason;
  switch (reason) {
    case R::unreachable:
      return "unreachable";
    case R::singular:
      return "singular";
    case R::ik_failed:
      return "ik_failed";
    case R::position:
      return "position";
    case R::velocity:
      return "velocity";
    case R::acceleration:
      return "acceleration";
    case R::jerk:
      return "jerk";
    case R::degenerate:
      return "degenerate";
    case R::inconsistent:
      return "inconsistent";
    case R::too_long:
      return "too long";
  }
  return "unknown";
}

}  // namespace centric
