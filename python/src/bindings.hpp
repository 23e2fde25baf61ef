// Shared declarations of the _centric extension: one bind_* function per area (each in its own
// translation unit, so that they compile in parallel and in reasonable time) and the Python
// side of a command.
#pragma once

#include "centric/command/command.hpp"

#include <pybind11/pybind11.h>

#include <memory>
#include <utility>
#include <vector>

namespace centric::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_pose(py::module_& m);
void bind_world(py::module_& m);
void bind_robot(py::module_& m);
void bind_control(py::module_& m);
void bind_physics(py::module_& m);
void bind_cell(py::module_& m);
void bind_command(py::module_& m);
void bind_command_builders(py::module_& m);
void bind_history(py::module_& m);
void bind_scene(py::module_& m);
void bind_bench(py::module_& m);

/// Deletes without the GIL: for objects whose destructor joins or waits for a control thread
/// that may be calling a Python observer (which takes the GIL).
struct DeleteWithoutGil {
  template <class T>
  void operator()(T* p) const {
    py::gil_scoped_release release;
    delete p;
  }
};
template <class T>
using HolderWithoutGil = std::unique_ptr<T, DeleteWithoutGil>;

/// A command as Python holds it: the C++ command plus the Python objects it refers to (the
/// handles, and through them the cell, control and world), so that none of those is freed
/// while the command exists. Dropping the last reference to a command that still runs cancels
/// it and waits for it first: the control never finishes a command whose cell is gone.
class PyCommand {
 public:
  PyCommand(CommandPtr command, std::vector<py::object> keep) : command_(std::move(command)), keep_(std::move(keep)) {}
  PyCommand(PyCommand&&) = default;  // returned by value to pybind11; moved-from is empty
  PyCommand(const PyCommand&) = delete;
  PyCommand& operator=(const PyCommand&) = delete;
  ~PyCommand();

  const CommandPtr& command() const { return command_; }
  const std::vector<py::object>& keep() const { return keep_; }

 private:
  CommandPtr command_;
  std::vector<py::object> keep_;
};

}  // namespace centric::python
