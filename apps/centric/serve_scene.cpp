#include "centric/serve_scene.hpp"

#include "centric/dds/controller_host.hpp"
#include "centric/run_scene.hpp"
#include "centric/scene/physics_factory.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace centric::app {
namespace {

// The scene's robots named (all if none), or the first name it lacks.
std::vector<const Robot*> pick_robots(const scene::SceneCell& cell, const std::vector<std::string>& names,
                                      std::string& unknown) {
  std::vector<const Robot*> out;
  for (const auto& r : cell.robots())
    if (names.empty() || std::find(names.begin(), names.end(), r->name()) != names.end()) out.push_back(r.get());
  for (const std::string& n : names)
    if (std::none_of(out.begin(), out.end(), [&](const Robot* r) { return r->name() == n; })) unknown = n;
  return out;
}

std::string join_names(const std::vector<const Robot*>& robots) {
  std::string s;
  for (const Robot* r : robots) s += (s.empty() ? "'" : ", '") + r->name() + "'";
  return s;
}

// What physics saw while serving, on one line, then each failure.
std::string physics_summary(const PhysicsReport& r) {
  std::ostringstream s;
  s << "physics: " << r.simulated_time << " s simulated, tracking error at most " << r.max_tracking_error << " rad"
    << (r.worst_axis.empty() ? "" : " (" + r.worst_axis + ")") << ", torque at most "
    << std::lround(100.0 * r.max_torque_ratio) << " % of the efforts, " << r.failures.size() << " failure(s)";
  for (const std::string& f : r.failures) s << "\nphysics failure: " << f;
  return s.str();
}

}  // namespace

int serve_scene(const ServeOptions& options, std::ostream& out, std::ostream& err) {
  PhysicsControl* physics = nullptr;
  std::unique_ptr<scene::SceneCell> cell;
  try {
    cell = std::make_unique<scene::SceneCell>(scene::load_scene(options.scene), Pacing::wall_time,
                                              options.physics ? scene::physics_factory(physics) : scene::ControlFactory{});
  } catch (const scene::SceneError& e) {
    err << e.what() << '\n';
    return exit_bad_scene;
  } catch (const Error& e) {
    err << options.scene << ": error: " << e.what() << '\n';
    return exit_bad_scene;
  }
  std::string unknown;
  const std::vector<const Robot*> robots = pick_robots(*cell, options.robots, unknown);
  if (!unknown.empty()) {
    err << "centric serve: " << options.scene << " has no robot '" << unknown << "'\n";
    return exit_bad_scene;
  }
  std::vector<Gripper*> grippers;
  for (const auto& g : cell->grippers())
    for (const Robot* r : robots)
      if (cell->world().parent_object(g->object()) == &r->object()) grippers.push_back(g.get());

  std::mutex log_mutex;
  dds::HostOptions host_options{options.domain, options.joint_state_rate, options.commander_timeout,
                                [&](const std::string& text) {
                                  const std::lock_guard lock(log_mutex);
                                  err << "centric serve: " << text << std::endl;
                                }};
  for (const Robot* r : robots)
    if (!cell->joint_names(*r).empty()) host_options.joint_names[r->name()] = cell->joint_names(*r);
  try {
    const dds::ControllerHost host(cell->world(), cell->control(), cell->robot_control(), robots, grippers,
                                   host_options);
    if (!options.quiet)
      out << "serving " << join_names(robots) << " of " << options.scene << " on DDS domain " << options.domain
          << (physics ? " under physics" : "") << std::endl;
    while (!options.interrupt || options.interrupt->load() == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (physics && !options.quiet) out << physics_summary(physics->report()) << std::endl;
  } catch (const Error& e) {
    err << "centric serve: " << e.what() << '\n';
    return exit_io;
  }
  return exit_ok;
}

}  // namespace centric::app
