// trace.csv: the joint positions of every robot at every recorded sample, and the world pose of
// every moving body where it moved: one row per sample, written while the run goes on.
//
//   # centric trace of scene 'cell': every 10 control cycle(s) of 0.001 s
//   # fixed bodies (one pose each, not in the rows; x y z qw qx qy qz): table 0 0 0.7 1 0 0 0
//   # bodies that come and go (the timeline's): none
//   # a row per sample: t, every robot's joints, then body,x,y,z,qw,qx,qy,qz,present for ...
//   t,ur10e.shoulder_pan,...,ur10e.wrist_3,body,x,y,z,qw,qx,qy,qz,present
//   0,0,...,-1.57,gripper,0.8,0,0.9,0,1,0,0,1,box1,0.6,0.2,0.05,1,0,0,0,1
//   0.01,0.001,...,-1.57,gripper,0.8,0,0.89,0,1,0,0,1
//
// After the joints come groups of nine fields, one per body whose pose (or presence) changed
// since the row before, every moving body in the first row: a body missing from a row is where
// it was. read_trace_csv (trace_reader.hpp) expands the file into one column per value. Time in
// s, positions in rad (or m), poses in m and unit quaternions; 15 significant digits,
// locale-independent. Fields holding ',', '"' or a line break are quoted as RFC 4180 says.
#pragma once

#include "centric/recording.hpp"

#include <cstddef>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace centric::app {

/// Writes trace.csv row by row as samples come (on the control thread, during the run).
class TraceCsvWriter {
 public:
  /// Writes the comment lines and the header of `layout`'s robots and bodies (its samples and
  /// their counts are not read; fixed bodies' poses are), for a row every `every` cycles.
  TraceCsvWriter(const Recording& layout, int every, std::ostream& out);

  /// A row: every robot's joint positions in order, and per body of the layout (by index) its
  /// pose and presence (1: in the cell); only the bodies that changed are written.
  void row(double t, std::span<const double> joints, std::span<const PoseSample> poses,
           std::span<const char> present);

 private:
  struct Written {
    std::ptrdiff_t index;  // into the layout's bodies
    std::string name;      // as written (quoted if it must be)
  };
  std::ostream* out_;
  std::vector<Written> bodies_;
  std::vector<PoseSample> last_;
  std::vector<char> last_present_;
  std::string line_;
  std::size_t rows_ = 0;
};

/// Writes the trace to `out`. Throws centric::Error naming a track whose sample count does not
/// match Recording::t (before writing anything).
void write_trace_csv(const Recording& recording, std::ostream& out);

/// Writes the trace to the file `path`; centric::Error naming the path when it cannot be written.
void write_trace_csv(const Recording& recording, const std::string& path);

}  // namespace centric::app
