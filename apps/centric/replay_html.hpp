// replay.html: one self-contained page (three.js and the run inlined, nothing fetched) that
// replays a Recording in 3D: the cell's bodies moving, with play/pause, speed and a scrub bar.
#pragma once

#include <string>

#include "centric/recording.hpp"

namespace centric::app {

/// The recording as the page reads it: the fields of Recording under their own names, enums as
/// strings, non-finite numbers (unbounded joint limits) as null, doubles printed to round-trip.
std::string replay_json(const Recording& recording);

/// Writes the page to `path`. Throws centric::Error naming `path` when it cannot be written.
void write_replay_html(const Recording& recording, const std::string& path);

/// `text` made safe inside an HTML <script> element whose content a page reads back with
/// unescape_script_text (in replay.js): a backslash goes in after every "<" that starts
/// "</" or "<!" (after any backslashes already there), so "</script" and "<!--" never occur
/// and the original is recovered by taking one back out.
std::string escape_script_text(const std::string& text);

}  // namespace centric::app
