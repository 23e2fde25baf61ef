// `centric check` and `centric frames`: a scene validated and built, not run.
#pragma once

#include <ostream>
#include <string>

namespace centric::app {

/// Validates the scene (file, frames, models, task); prints "ok" and what it holds, or every
/// error with file:line:col. Returns an ExitCode.
int check_scene(const std::string& path, std::ostream& out, std::ostream& err);

/// Prints the frame tree of the built scene (text, or Graphviz DOT).
int print_frames(const std::string& path, bool dot, std::ostream& out, std::ostream& err);

}  // namespace centric::app
