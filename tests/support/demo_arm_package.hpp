// models/demo_arm_description, a robot description package written the way public ones are: a
// `world` root link, `base`, `ee_link` and `tool0` frames beside the chain, a hand with two
// prismatic fingers (one mimics the other) below tool0, `package://` meshes (binary STL),
// efforts and inertials, and no acceleration or jerk limits. Its kinematics are the UR5's
// published ones. Tests copy it where they need it (package lookup, files taken away).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace centric::test_support {

inline std::filesystem::path demo_arm_package() {
  return std::filesystem::path(CENTRIC_SOURCE_DIR) / "models" / "demo_arm_description";
}

/// The package's URDF text.
inline std::string demo_arm_urdf() {
  std::ifstream in(demo_arm_package() / "urdf" / "demo_arm.urdf");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Copies `demo_arm_description/` under `root`; returns the copy's URDF path.
inline std::filesystem::path write_demo_arm_package(const std::filesystem::path& root) {
  const std::filesystem::path package = root / "demo_arm_description";
  std::filesystem::create_directories(root);
  std::filesystem::copy(demo_arm_package(), package, std::filesystem::copy_options::recursive);
  return package / "urdf" / "demo_arm.urdf";
}

}  // namespace centric::test_support
