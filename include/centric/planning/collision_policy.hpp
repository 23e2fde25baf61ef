// CollisionPolicy: what the cell does with a robot trajectory before it runs.
#pragma once

namespace centric {

/// off: trajectories go unchecked; check: a collision fails the command; plan: a PTP move that
/// collides is planned around what blocks it (a line still fails unless detours are allowed).
enum class CollisionPolicy { off, check, plan };
const char* to_string(CollisionPolicy policy);

}  // namespace centric
