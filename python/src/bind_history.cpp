// CommandHistory: execute, undo, redo, each waiting (without the GIL) and raising the
// command's error. The history keeps the Python commands it executed, and the commands undo
// and redo return keep the history, so the cell stays alive as long as any of them.
#include "bindings.hpp"

#include "centric/command/command_history.hpp"

namespace centric::python {

namespace {

struct PyHistory {
  CommandHistory history;
  std::vector<py::object> executed;
};

PyCommand run(const py::object& self, CommandPtr (CommandHistory::*step)()) {
  PyHistory& h = self.cast<PyHistory&>();
  CommandPtr command;
  {
    py::gil_scoped_release release;
    command = (h.history.*step)();
  }
  return PyCommand(std::move(command), {self});
}

}  // namespace

void bind_history(py::module_& m) {
  py::class_<PyHistory>(m, "CommandHistory", "Runs commands and remembers those that succeeded, for undo and redo.")
      .def(py::init<>())
      .def("execute", [](PyHistory& h, const py::object& command) {
        const CommandPtr& c = command.cast<const PyCommand&>().command();
        h.executed.push_back(command);
        py::gil_scoped_release release;
        h.history.execute(c);
      }, py::arg("command"), "Executes, waits, raises its error; on success it can be undone.")
      .def("undo", [](const py::object& self) { return run(self, &CommandHistory::undo); },
           "Undoes the newest entry; returns the undo command. CommandStateError if there is none.")
      .def("redo", [](const py::object& self) { return run(self, &CommandHistory::redo); },
           "Executes again the newest undone command; returns the new copy.")
      .def_property_readonly("can_undo", [](const PyHistory& h) { return h.history.can_undo(); })
      .def_property_readonly("can_redo", [](const PyHistory& h) { return h.history.can_redo(); })
      .def_property_readonly("size", [](const PyHistory& h) { return h.history.done().size(); });
}

}  // namespace centric::python
