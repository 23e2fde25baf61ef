// replay.html: one self-contained page (three.js and the run inlined, nothing fetched) that
// replays a Recording in 3D: the cell's bodies moving, with play/pause, speed and a scrub bar.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "centric/recording.hpp"

namespace centric::app {

/// Where the samples of a recording are when it holds only their layout (a long run's, kept out
/// of memory): each track with its samples, asked for one at a time as the page is written.
class ReplayTracks {
 public:
  virtual ~ReplayTracks() = default;
  virtual std::vector<double> times() const = 0;
  virtual std::vector<int> command_at() const = 0;
  /// Joint j of robot r of the layout with its samples.
  virtual JointTrack joint(std::size_t r, std::size_t j) const = 0;
  /// Body b of the layout with its poses (and `at`, `present`).
  virtual BodyTrack body(std::size_t b) const = 0;
};

/// The recording as the page reads it: the fields of Recording under their own names, enums as
/// strings, non-finite numbers (unbounded joint limits) as null, doubles printed to round-trip.
std::string replay_json(const Recording& recording);

/// Writes the page to `path`. Throws centric::Error naming `path` when it cannot be written.
void write_replay_html(const Recording& recording, const std::string& path);
/// The same for `layout` whose samples `tracks` holds.
void write_replay_html(const Recording& layout, const ReplayTracks& tracks, const std::string& path);

/// `text` made safe inside an HTML <script> element whose content a page reads back with
/// unescape_script_text (in replay.js): a backslash goes in after every "<" that starts
/// "</" or "<!" (after any backslashes already there), so "</script" and "<!--" never occur
/// and the original is recovered by taking one back out.
std::string escape_script_text(const std::string& text);

}  // namespace centric::app
