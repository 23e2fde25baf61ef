// libFuzzer target: scene text read from memory and built into a cell with its task
// (load_scene_text, SceneCell, make_task): names, frames, placements, grips, robots, task
// references. Building either succeeds or throws SceneError with at least one diagnostic (every
// refusal names its place in the file). Anything else escaping (another exception, a crash, a
// sanitizer report, a hang) is a bug, so nothing else is caught.
//
// The text is read as if it were CENTRIC_FUZZ_SCENE_FILE (in the source tree's scenes/), so the
// shipped scenes, the seeds, find their task files, URDFs and meshes.
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    centric::scene::SceneCell cell(centric::scene::load_scene_text(text, CENTRIC_FUZZ_SCENE_FILE));
    (void)cell.make_task();
  } catch (const centric::scene::SceneError& e) {
    if (e.diagnostics().empty()) __builtin_trap();  // an error must say what is wrong
  }
  return 0;
}
