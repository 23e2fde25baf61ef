#include "centric/planning/collision_policy.hpp"

namespace centric {

const char* to_string(CollisionPolicy policy) {
  switch (policy) {
    case CollisionPolicy::off: return "off";
    case CollisionPolicy::check: return "check";
    case CollisionPolicy::plan: return "plan";
  }
  return "?";
}

}  // namespace centric
