// libFuzzer target: parse_scene on arbitrary bytes either returns or throws SceneError with at
// least one diagnostic. Anything else escaping (another exception, a crash, a sanitizer report,
// a hang) is a bug, so nothing else is caught.
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)centric::scene::parse_scene(text, "fuzz.yaml");
  } catch (const centric::scene::SceneError& e) {
    if (e.diagnostics().empty()) __builtin_trap();  // an error must say what is wrong
  }
  return 0;
}
