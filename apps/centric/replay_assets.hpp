// The viewer's files, embedded into the centric command at build time (replay.cmake generates
// one .cpp per file from viewer/ with embed_text.cmake).
#pragma once

#include <string>

namespace centric::app::detail {

std::string replay_template_html();  // viewer/src/replay.html, with @@...@@ placeholders
std::string replay_css();            // viewer/src/replay.css
std::string replay_js();             // viewer/src/replay.js (an ES module)
std::string three_module_js();       // three.js's one-file ES module build

}  // namespace centric::app::detail
