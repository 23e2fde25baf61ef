// The C++ side of python/bench/overhead.py: the same work as the Python side, timed in C++ in
// the same process, so the difference is what the bindings cost. Each returns (wall time, CPU
// time of the process, all threads) [s]: on a loaded machine the CPU time is the steadier one.
#include "bindings.hpp"

#include "centric/command/device_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/run_scene.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include "paper_cell.hpp"  // examples/: the paper's cell, as Listing 4's Python test builds it

#include <pybind11/stl.h>

#include <chrono>
#include <ctime>
#include <sstream>
#include <string>
#include <utility>

namespace centric::python {

namespace {

using Times = std::pair<double, double>;  // wall, CPU [s]

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);  // what Python's time.process_time() reads
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Stopwatch {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = process_cpu_s();
  Times elapsed() const {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(), process_cpu_s() - cpu};
  }
};

// n WaitCommands of 0 s, each executed and waited for: a command's fixed cost.
Times wait_commands(Cell& cell, int n) {
  const Stopwatch watch;
  for (int i = 0; i < n; ++i) WaitCommand::make(cell, 0.0)->execute().get();
  return watch.elapsed();
}

// Listing 4 on a fresh paper cell, building the cell included.
Times listing4() {
  const Stopwatch watch;
  {
    paper::Cell c;
    c.cell.object("box1").frame("bottom").move(lin(c.cell.object("box2").frame("top")));
  }  // freed inside the timing, as Python frees its cell
  return watch.elapsed();
}

// What Scene.load(path).run(out) does from Python: the scene loaded (its cell built), then run
// as `centric run` runs it (a fresh cell, the outputs written).
Times scene_run(const std::string& path, const std::string& out) {
  const Stopwatch watch;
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
  return watch.elapsed();
}

// What Scene.load(path).task() executed and waited for does: the scene's task on its cell.
Times scene_task(const std::string& path) {
  const Stopwatch watch;
  {
    scene::SceneCell loaded(scene::load_scene(path));
    const scene::Task task = loaded.make_task();
    task.root->execute().get();
  }
  return watch.elapsed();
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
