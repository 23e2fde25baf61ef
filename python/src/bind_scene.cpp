// Scenes: Scene.load(path) builds the scene's cell (world, control, cell, its task as a
// command); Scene.run() runs the file as `centric run` does (a fresh cell, the outputs written
// to a folder) and returns what the package's RunResult reads back.
#include "bindings.hpp"

#include "centric/run_scene.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include <pybind11/stl.h>

#include <memory>
#include <sstream>
#include <string>

namespace centric::python {

namespace {

using Ref = py::return_value_policy;

struct PyScene {
  std::string path;
  std::unique_ptr<scene::SceneCell> cell;
};

PyScene load(const std::string& path) {
  py::gil_scoped_release release;  // parsing and building plan nothing, but load meshes
  return PyScene{path, std::make_unique<scene::SceneCell>(scene::load_scene(path))};
}

py::dict run(const PyScene& s, const std::string& out, bool physics, int trace_every, double replay_hz) {
  app::RunOptions options;
  options.scene = s.path;
  options.out = out.empty() ? "out/" + s.cell->description().name : out;
  options.quiet = true;
  options.physics = physics;
  options.trace_every = trace_every;
  options.replay_hz = replay_hz;
  std::ostringstream log, errors;
  app::RunReport report;
  int code = 0;
  {
    py::gil_scoped_release release;
    code = app::run_scene(options, log, errors, &report);
  }
  py::dict d;
  d["exit_code"] = code;
  d["succeeded"] = code == app::exit_ok && report.succeeded;
  d["error"] = report.error.empty() ? errors.str() : report.error;
  d["out"] = options.out;
  d["log"] = log.str();
  d["sim_duration_s"] = report.sim_duration_s;
  d["wall_s"] = report.wall_s;
  return d;
}

py::list robot_names(const PyScene& s) {
  py::list names;
  for (const auto& r : s.cell->robots()) names.append(r->name());
  return names;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<PyScene, HolderWithoutGil<PyScene>>(m, "_Scene")
      .def_static("load", &load, py::arg("path"), "Parses the scene file and builds its cell; SceneError lists every problem.")
      .def_readonly("path", &PyScene::path)
      .def_property_readonly("name", [](const PyScene& s) { return s.cell->description().name; })
      .def_property_readonly("world", [](PyScene& s) -> World& { return s.cell->world(); }, Ref::reference_internal)
      .def_property_readonly("cell", [](PyScene& s) -> Cell& { return s.cell->cell(); }, Ref::reference_internal)
      .def_property_readonly("control", [](PyScene& s) -> SimControl& { return s.cell->control(); },
                             Ref::reference_internal)
      .def_property_readonly("robot_names", &robot_names)
      .def("task", [](const py::object& self) {
        return PyCommand(self.cast<PyScene&>().cell->make_task().root, {self});
      }, "The scene's task as a new Sequence (not yet executed), on this scene's cell.")
      .def("_run", &run, py::arg("out"), py::arg("physics"), py::arg("trace_every"), py::arg("replay_hz"));
}

}  // namespace centric::python
