#include "centric/check_scene.hpp"

#include "centric/run_scene.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"

#include <memory>

namespace centric::app {
namespace {

std::unique_ptr<scene::SceneCell> build(const std::string& path, std::ostream& err) {
  try {
    return std::make_unique<scene::SceneCell>(scene::load_scene(path));
  } catch (const scene::SceneError& e) {
    err << e.what() << '\n';
  } catch (const Error& e) {
    err << path << ": error: " << e.what() << '\n';
  }
  return nullptr;
}

}  // namespace

int check_scene(const std::string& path, std::ostream& out, std::ostream& err) {
  const auto scene = build(path, err);
  if (!scene) return exit_bad_scene;
  const auto& d = scene->description();
  out << path << ": ok: scene '" << d.name << "', " << d.robots.size() << " robot(s), " << d.grippers.size()
      << " gripper(s), " << d.workpieces.size() << " workpiece(s), " << d.fixtures.size() << " fixture(s) and obstacle(s), "
      << d.frames.size() << " frame(s), " << scene->make_task().steps.size() << " task step(s)\n";
  // What the cell relies on that its files do not say (a URDF's missing limits, say).
  for (const std::string& line : scene->defaults_used()) out << path << ": default: " << line << '\n';
  return exit_ok;
}

int print_frames(const std::string& path, bool dot, std::ostream& out, std::ostream& err) {
  const auto scene = build(path, err);
  if (!scene) return exit_bad_scene;
  out << (dot ? scene->world().frames().to_dot() : scene->world().frames().to_text());
  return exit_ok;
}

}  // namespace centric::app
