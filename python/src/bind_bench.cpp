// The C++ side of python/bench/overhead.py: the same work as the Python side, timed in C++ in
// the same process, so the difference is what the bindings cost.
#include "bindings.hpp"

#include "centric/command/device_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/run_scene.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include "paper_cell.hpp"  // examples/: the paper's cell, as Listing 4's Python test builds it

#include <chrono>
#include <sstream>
#include <string>

namespace centric::python {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// n WaitCommands of 0 s, each executed and waited for: a command's fixed cost.
double wait_commands(Cell& cell, int n) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) WaitCommand::make(cell, 0.0)->execute().get();
  return seconds_since(start);
}

// Listing 4 on a fresh paper cell, building the cell included.
double listing4() {
  const auto start = std::chrono::steady_clock::now();
  {
    paper::Cell c;
    c.cell.object("box1").frame("bottom").move(lin(c.cell.object("box2").frame("top")));
  }  // freed inside the timing, as Python frees its cell
  return seconds_since(start);
}

// What Scene.load(path).run(out) does from Python: the scene loaded (its cell built), then run
// as `centric run` runs it (a fresh cell, the outputs written).
double scene_run(const std::string& path, const std::string& out) {
  const auto start = std::chrono::steady_clock::now();
  {
    const scene::SceneCell loaded(scene::load_scene(path));
    app::RunOptions options;
    options.scene = path;
    options.out = out;
    options.quiet = true;
    std::ostringstream log, errors;
    app::RunReport report;
    if (app::run_scene(options, log, errors, &report) != app::exit_ok || !report.succeeded)
      throw InternalError("bench: " + path + " did not succeed: " + report.error + errors.str());
  }
  return seconds_since(start);
}

// What Scene.load(path).task() executed and waited for does: the scene's task on its cell.
double scene_task(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  {
    scene::SceneCell loaded(scene::load_scene(path));
    const scene::Task task = loaded.make_task();
    task.root->execute().get();
  }
  return seconds_since(start);
}

}  // namespace

void bind_bench(py::module_& m) {
  py::module_ b = m.def_submodule("_bench", "C++ timings for python/bench/overhead.py");
  b.def("wait_commands", &wait_commands, py::arg("cell"), py::arg("n"), py::call_guard<py::gil_scoped_release>());
  b.def("listing4", &listing4, py::call_guard<py::gil_scoped_release>());
  b.def("scene_run", &scene_run, py::arg("path"), py::arg("out"), py::call_guard<py::gil_scoped_release>());
  b.def("scene_task", &scene_task, py::arg("path"), py::call_guard<py::gil_scoped_release>());
}

}  // namespace centric::python
