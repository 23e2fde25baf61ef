// Commands built without executing them (for Sequence, Parallel, CommandHistory, or to run
// asynchronously): MotionCommand, GripCommand, ReleaseCommand, WaitCommand, Sequence, Parallel.
// Each returns a Command that keeps its addressee, goal or children alive.
#include "bindings.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"

#include <pybind11/stl.h>

#include <string>

namespace centric::python {

namespace {

using Handle = CommandableObject;

// The children's C++ commands; the macro keeps their Python commands (and what they keep).
std::vector<CommandPtr> children_of(const py::list& children) {
  std::vector<CommandPtr> out;
  for (const py::handle& child : children) out.push_back(child.cast<const PyCommand&>().command());
  return out;
}

// onto: a frame handle, a FrameId or None (the world).
FrameId frame_of(const py::object& onto) {
  if (onto.is_none()) return {};
  if (py::isinstance<Handle>(onto)) return onto.cast<const Handle&>().frame_id();
  return onto.cast<FrameId>();
}

void bind_object_commands(py::module_& m) {
  m.def("MotionCommand", [](const py::object& point, const py::object& goal) {
    return PyCommand(MotionCommand::make(point.cast<const Handle&>(), goal.cast<MotionGoal>()), {point, goal});
  }, py::arg("point"), py::arg("goal"), "A motion of the frame `point` to `goal`, not yet executed.");
  m.def("GripCommand", [](const py::object& target, std::string object, std::string site) {
    return PyCommand(GripCommand::make(target.cast<const Handle&>(), std::move(object), std::move(site)), {target});
  }, py::arg("target"), py::arg("object") = "", py::arg("site") = "");
  m.def("ReleaseCommand", [](const py::object& target, const py::object& onto) {
    return PyCommand(ReleaseCommand::make(target.cast<const Handle&>(), frame_of(onto)), {target, onto});
  }, py::arg("target"), py::arg("onto") = py::none(), "Release; the piece then hangs from `onto` (None: the world).");
  m.def("WaitCommand", [](const py::object& cell, double seconds) {
    return PyCommand(WaitCommand::make(cell.cast<Cell&>(), seconds), {cell});
  }, py::arg("cell"), py::arg("seconds"));
}

void bind_macros(py::module_& m) {
  m.def("Sequence", [](const py::list& children) {
    return PyCommand(Sequence::make(children_of(children)), {py::list(children)});
  }, py::arg("children"), "Children one after the other, as one atomic step.");
  m.def("Parallel", [](const py::list& children) {
    return PyCommand(Parallel::make(children_of(children)), {py::list(children)});
  }, py::arg("children"), "Children all at once, as one atomic step.");
}

}  // namespace

void bind_command_builders(py::module_& m) {
  bind_object_commands(m);
  bind_macros(m);
}

}  // namespace centric::python
