// Commands as Python objects (PyCommand): status, wait, cancel, reason, trace; the command
// builders; Sequence and Parallel; CommandHistory. Waiting releases the GIL.
#include "bindings.hpp"
#include "callbacks.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/command_history.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"

#include <pybind11/stl.h>

#include <optional>
#include <string>

namespace centric::python {

PyCommand::~PyCommand() {
  // Runs with the GIL held (the Python object is being freed); the control thread that
  // finishes the command never needs it, so waiting without it cannot deadlock.
  if (command_ && command_->started() && !command_->done()) {
    py::gil_scoped_release release;
    command_->cancel();
    command_->wait();
  }
}

namespace {

py::list trace_list(const Command& c) {
  py::list steps;
  for (const DelegationStep& s : c.trace().steps()) {
    py::dict d;
    d["object"] = s.object;
    d["strategy"] = s.strategy;
    d["action"] = s.action;
    d["command"] = s.command;
    steps.append(d);
  }
  return steps;
}

// Observers run on the thread that changed the status (the control's, for motions), with the
// GIL taken. They get the status and progress, not the command: a command held by its own
// observer would never be freed. What one raises before the end fails the command (the C++
// command aborts with it); told of the end, it can change nothing: sys.unraisablehook.
void observe(const PyCommand& p, py::function callback) {
  auto fn = std::make_shared<GilFunction>();
  fn->f = std::move(callback);
  py::gil_scoped_release release;  // a final command calls the observer at once, here
  p.command()->observe([fn](const Command& c) {
    const CommandStatus status = c.status();
    const double progress = c.progress();
    std::exception_ptr failure;
    {
      py::gil_scoped_acquire gil;
      try {
        fn->f(status, progress);
      } catch (py::error_already_set& e) {
        if (is_final(status)) e.discard_as_unraisable("a centric command observer told of the end");
        else failure = python_error(e, "a Python observer of '" + c.text() + "'");
      }
    }
    if (failure) std::rethrow_exception(failure);  // Command::notify aborts the command with it
  });
}

// How the manipulators of the pieces this command moved were chosen: the delegation steps of
// the selection ("box1: selected ur10e+gripper ... rejected: ur5e+cup: payload ..."), a
// macro's from its children in order.
void add_selection(const Command& c, py::list& log) {
  if (const auto* macro = dynamic_cast<const MacroCommand*>(&c)) {
    for (const CommandPtr& child : macro->children()) add_selection(*child, log);
    return;
  }
  for (const DelegationStep& s : c.trace().steps())
    if (s.strategy == "Pick" || s.strategy == "Selection") log.append(s.object + ": " + s.action);
}

py::list selection_log(const Command& c) {
  py::list log;
  add_selection(c, log);
  return log;
}

// A new Python command for a C++ one, keeping `owner` (and what it keeps) alive.
PyCommand wrap(CommandPtr command, const py::object& owner) { return PyCommand(std::move(command), {owner}); }

void bind_state(py::class_<PyCommand>& c) {
  c.def_property_readonly("status", [](const PyCommand& p) { return p.command()->status(); })
      .def_property_readonly("done", [](const PyCommand& p) { return p.command()->done(); })
      .def_property_readonly("started", [](const PyCommand& p) { return p.command()->started(); })
      .def_property_readonly("reason", [](const PyCommand& p) { return p.command()->reason(); },
                             "Why it failed or was cancelled (\"\" otherwise).")
      .def_property_readonly("progress", [](const PyCommand& p) { return p.command()->progress(); })
      .def_property_readonly("text", [](const PyCommand& p) { return p.command()->text(); })
      .def_property_readonly("trace", [](const PyCommand& p) { return trace_list(*p.command()); },
                             "The chain of responsibility: a dict per step (object, strategy, action, command).")
      .def_property_readonly("selection", [](const PyCommand& p) { return selection_log(*p.command()); },
                             "The service directory's selection log: a line per piece picked, who was chosen and why not the others.")
      .def_property_readonly("trace_text", [](const PyCommand& p) { return p.command()->trace().to_text(); })
      .def_property_readonly("planning_wall_s", [](const PyCommand& p) { return p.command()->planning_wall_s(); })
      .def("__repr__", [](const PyCommand& p) {
        return "Command('" + p.command()->text() + "', " + to_string(p.command()->status()) + ")";
      });
}

void bind_lifecycle(py::class_<PyCommand>& c) {
  c.def("execute", [](const py::object& self) {
      const CommandPtr& command = self.cast<const PyCommand&>().command();
      {
        py::gil_scoped_release release;
        command->execute();
      }
      return self;
    }, "Starts the command (it runs asynchronously) and returns it; CommandStateError if started before.")
      .def("wait", [](const PyCommand& p, std::optional<double> timeout) -> std::optional<CommandStatus> {
        py::gil_scoped_release release;
        if (!timeout) return p.command()->wait();
        if (!p.command()->wait_for(*timeout)) return std::nullopt;
        return p.command()->status();
      }, py::arg("timeout") = py::none(), "Blocks until final; returns the status (None on a timeout).")
      .def("get", [](const PyCommand& p) {
        py::gil_scoped_release release;
        p.command()->get();
      }, "Waits, then raises the command's error unless it succeeded.")
      .def("observe", &observe, py::arg("callback"),
           "Calls callback(status, progress) on every status change from now on (at once if final).")
      .def("cancel", [](const PyCommand& p) {
        py::gil_scoped_release release;
        p.command()->cancel();
      });
}

void bind_command_class(py::module_& m) {
  py::enum_<CommandStatus>(m, "CommandStatus")
      .value("created", CommandStatus::created)
      .value("running", CommandStatus::running)
      .value("succeeded", CommandStatus::succeeded)
      .value("failed", CommandStatus::failed)
      .value("cancelled", CommandStatus::cancelled);
  py::class_<PyCommand> c(m, "Command", "One task step: executed once, then final (succeeded, failed, cancelled).");
  bind_state(c);
  bind_lifecycle(c);
  c.def_property_readonly("children", [](const py::object& self) {
    py::list out;
    if (auto* macro = dynamic_cast<const MacroCommand*>(self.cast<const PyCommand&>().command().get()))
      for (const CommandPtr& child : macro->children()) out.append(wrap(child, self));
    return out;
  });
}

}  // namespace

void bind_command(py::module_& m) {
  bind_command_class(m);
}

}  // namespace centric::python
