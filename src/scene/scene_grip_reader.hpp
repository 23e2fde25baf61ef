// `grips:` and `derived_grips:` of a workpiece: grip sites declared in the scene. Each is a frame
// of the piece (its name shares the namespace of the piece's frames, so it cannot clash with a
// built-in or derived one) that must sit on the surface with z into the piece, and the tools
// that may take it there.
#pragma once

#include "scene/scene_names.hpp"
#include "scene/yaml_reader.hpp"

namespace centric::scene::detail {

/// Reads them into `w` (whose shape and `frames:` are read already; `shape_known`: its shape's
/// values were read without error, so the grips can be checked against it).
void read_workpiece_grips(const MapReader& object, NameRegistry& local, WorkpieceDescription& w, bool shape_known);

}  // namespace centric::scene::detail
