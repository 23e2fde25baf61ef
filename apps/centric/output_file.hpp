// Writing one output of a run so that it is complete or absent: written into "<path>.partial"
// and renamed once flushed; when writing fails (a full disk, say) neither the partial file nor
// an older file of the same name is left behind to pass for this run's.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace centric::app {

/// Calls write(stream) for `path`; throws Error "<what>: cannot write '<path>': <reason>" (the
/// system's reason: "No space left on device") when it cannot be written completely.
void write_output_file(const std::string& path, const std::string& what,
                       const std::function<void(std::ostream&)>& write);

}  // namespace centric::app
