// joints.svg: for every robot, its joints' position, velocity and acceleration over time in
// three plots, one line per joint, the joints' limits as dashed lines in the joint's colour.
// Self-contained (no scripts, no external fonts). Lines of long runs are thinned to at most
// kJointsSvgPointBudget points, keeping each stretch's minimum and maximum so that peaks
// (a limit touched) stay visible.
#pragma once

#include "centric/recording.hpp"

#include <cstddef>
#include <string>

namespace centric::app {

inline constexpr std::size_t kJointsSvgPointBudget = 2000;

/// The SVG document. Throws centric::Error naming a joint track whose sample counts do not
/// match Recording::t.
std::string joints_svg(const Recording& recording);

/// Writes joints_svg(recording) to the file `path`; centric::Error naming the path when it
/// cannot be written.
void write_joints_svg(const Recording& recording, const std::string& path);

}  // namespace centric::app
