// The C++ side of python/bench/overhead.py: the same work as the Python side, timed in C++ in
// the same process, so the difference is what the bindings cost.
#include "bindings.hpp"

#include "centric/command/device_commands.hpp"
#include "centric/command/motion_command.hpp"

#include "paper_cell.hpp"  // examples/: the paper's cell, as Listing 4's Python test builds it

#include <chrono>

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
  paper::Cell c;
  c.cell.object("box1").frame("bottom").move(lin(c.cell.object("box2").frame("top")));
  return seconds_since(start);
}

}  // namespace

void bind_bench(py::module_& m) {
  py::module_ b = m.def_submodule("_bench", "C++ timings for python/bench/overhead.py");
  b.def("wait_commands", &wait_commands, py::arg("cell"), py::arg("n"), py::call_guard<py::gil_scoped_release>());
  b.def("listing4", &listing4, py::call_guard<py::gil_scoped_release>());
}

}  // namespace centric::python
