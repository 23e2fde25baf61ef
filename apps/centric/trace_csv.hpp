// trace.csv: the joint positions of every robot and the world pose of every moving body at
// every recorded sample, one row per sample.
//
//   # centric trace of scene 'cell': every 10 control cycle(s) of 0.001 s
//   # fixed bodies (one pose each, not in the columns; x y z qw qx qy qz): table 0 0 0.7 1 0 0 0
//   t,ur10e.shoulder_pan,...,box1.x,box1.y,box1.z,box1.qw,box1.qx,box1.qy,box1.qz
//   0,0,...
//
// Time in s, positions in rad (or m), poses in m and unit quaternions; 15 significant digits,
// locale-independent. Fields holding ',', '"' or a line break are quoted as RFC 4180 says.
#pragma once

#include "centric/recording.hpp"

#include <ostream>
#include <string>

namespace centric::app {

/// Writes the trace to `out`. Throws centric::Error naming a track whose sample count does not
/// match Recording::t (before writing anything).
void write_trace_csv(const Recording& recording, std::ostream& out);

/// Writes the trace to the file `path`; centric::Error naming the path when it cannot be written.
void write_trace_csv(const Recording& recording, const std::string& path);

}  // namespace centric::app
