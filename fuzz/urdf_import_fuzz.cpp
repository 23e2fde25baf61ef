// libFuzzer target: centric's URDF importer (import_urdf) on arbitrary bytes either returns a
// model or throws a centric::Error saying what is wrong. Anything else escaping (another
// exception, a crash, a sanitizer report, a hang) is a bug, so nothing else is caught.
#include "centric/error.hpp"
#include "centric/robot/urdf_import.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)centric::import_urdf(text, {}, "fuzz.urdf");
  } catch (const centric::Error& e) {
    if (std::string(e.what()).empty()) __builtin_trap();  // an error must say what is wrong
  }
  return 0;
}
