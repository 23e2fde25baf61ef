// Whether a release onto an object is a rest: the piece must touch the object it is released
// onto, or the world model would say it rests there while it hangs in the air (the relation
// the release makes is all later steps know of it). Internal to src/command.
#pragma once

#include "centric/world/frame_id.hpp"

#include <optional>
#include <string>

namespace centric {

class PhysicalObject;
class World;

/// Why `piece` cannot be released onto frame `onto`: the shapes of the two are farther apart
/// than CollisionOptions' contact tolerance ("box1 does not touch box2, onto which it is
/// released: they are 0.523 m apart (touching: within 0.0001 m)..."). nullopt when they touch,
/// and when there is nothing to touch: `onto` invalid (the world), or its object has no shapes
/// (a frame of the cell) or is the piece itself.
std::optional<std::string> release_contact_problem(const World& world, const PhysicalObject& piece, FrameId onto);

}  // namespace centric
