// Writes replay.html for the synthetic recording, for the headless-browser check (making the
// page's folder if needed):
//   write_synthetic_replay <path/replay.html>
#include <exception>
#include <filesystem>
#include <iostream>

#include "app/browser/synthetic_recording.hpp"
#include "centric/replay_html.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_synthetic_replay <replay.html>\n";
    return 2;
  }
  try {
    const std::filesystem::path page(argv[1]);
    if (page.has_parent_path()) std::filesystem::create_directories(page.parent_path());
    centric::app::write_replay_html(centric::app::testing::synthetic_recording(), argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "write_synthetic_replay: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
