// Cell, CommandableObject handles and motion goals. A handle keeps its cell alive, a goal its
// target handles, a command its addressee and goal: whatever Python drops first, what a
// command uses stays in memory until the command is gone.
#include "bindings.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"

#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <string>

namespace centric::python {

namespace {

using Ref = py::return_value_policy;
using Handle = CommandableObject;

// Runs a program statement (build, execute, wait, rethrow) without the GIL; the command then
// keeps the handle and the goal alive.
template <class Statement>
PyCommand statement(const py::object& self, std::vector<py::object> keep, Statement run) {
  const Handle& h = self.cast<const Handle&>();
  CommandPtr command;
  {
    py::gil_scoped_release release;
    command = run(h);
  }
  keep.insert(keep.begin(), self);
  return PyCommand(std::move(command), std::move(keep));
}

void bind_goal(py::module_& m) {
  py::enum_<MotionKind>(m, "MotionKind").value("lin", MotionKind::lin).value("ptp", MotionKind::ptp).value("circ", MotionKind::circ);
  py::class_<MotionGoal>(m, "MotionGoal", "Where to go and how: made by lin(), ptp(), circ().")
      .def_readonly("kind", &MotionGoal::kind)
      .def_readonly("offset", &MotionGoal::offset)
      .def_readonly("speed", &MotionGoal::speed)
      .def_readonly("robot_hint", &MotionGoal::robot_hint)
      .def_readonly("blend", &MotionGoal::blend)
      .def_property_readonly("target", [](const MotionGoal& g) { return g.target; }, py::keep_alive<0, 1>())
      .def("with_speed", &MotionGoal::with_speed, py::arg("fraction"), py::keep_alive<0, 1>())
      .def("with_blend", &MotionGoal::with_blend, py::arg("radius"), py::keep_alive<0, 1>(),
           "Approximate positioning: within radius [m] of the goal the robot passes on to its next motion.")
      .def("with_offset", &MotionGoal::with_offset, py::arg("X_target_goal"), py::keep_alive<0, 1>())
      .def("with_robot", &MotionGoal::with_robot, py::arg("robot"), py::keep_alive<0, 1>())
      .def("with_arm_near", &MotionGoal::with_arm_near, py::arg("q"), py::keep_alive<0, 1>());
  m.def("lin", &lin, py::arg("target"), py::arg("offset") = Pose::identity(), py::keep_alive<0, 1>(),
        "A straight line of the moved point to target * offset.");
  m.def("ptp", &ptp, py::arg("target"), py::arg("offset") = Pose::identity(), py::keep_alive<0, 1>(),
        "A joint-interpolated motion to target * offset.");
  m.def("circ", &circ, py::arg("via"), py::arg("target"), py::arg("offset") = Pose::identity(),
        py::keep_alive<0, 1>(), py::keep_alive<0, 2>(), "An arc through via's origin to target * offset.");
}

void bind_statements(py::class_<Handle>& c) {
  c.def("move", [](const py::object& self, const py::object& goal) {
      const MotionGoal& g = goal.cast<const MotionGoal&>();
      return statement(self, {goal}, [&g](const Handle& h) { return h.move(g); });
    }, py::arg("goal"), "Moves this frame or object to the goal; waits, raises the command's error.")
      .def("grip", [](const py::object& self) {
        return statement(self, {}, [](const Handle& h) { return h.grip(); });
      }, "Grips this workpiece (or, addressed to a gripper, what is at its TCP); waits.")
      .def("release", [](const py::object& self) {
        return statement(self, {}, [](const Handle& h) { return h.release(); });
      }, "Releases this workpiece (or what this gripper holds); waits.");
}

void bind_handle(py::module_& m) {
  py::class_<Handle> c(m, "CommandableObject", "A handle on an object of a cell, or on one of its frames.");
  c.def_property_readonly("name", &Handle::name)
      .def_property_readonly("is_object", &Handle::is_object)
      .def_property_readonly("frame_id", &Handle::frame_id)
      .def("frame", &Handle::frame, py::arg("name"), py::keep_alive<0, 1>(), "A named frame (\"bottom\").")
      .def("owner", &Handle::owner, py::keep_alive<0, 1>())
      .def("pose", &Handle::pose, "Pose in the world now.")
      .def(py::self == py::self)
      .def("__repr__", [](const Handle& h) { return "CommandableObject('" + h.name() + "')"; });
  bind_statements(c);
}

void bind_cell_class(py::module_& m) {
  py::class_<Cell>(m, "Cell", "A work cell: world, control, robots, grippers and every object's strategy.")
      .def(py::init<World&, RobotControl&>(), py::arg("world"), py::arg("control"), py::keep_alive<1, 2>(),
           py::keep_alive<1, 3>())
      .def("add", py::overload_cast<Robot&>(&Cell::add), py::arg("robot"), py::keep_alive<1, 2>())
      .def("add", py::overload_cast<Gripper&>(&Cell::add), py::arg("gripper"), py::keep_alive<1, 2>())
      .def("object", py::overload_cast<std::string_view>(&Cell::object), py::arg("name"), py::keep_alive<0, 1>())
      .def("frame", py::overload_cast<std::string_view>(&Cell::frame), py::arg("name"), py::keep_alive<0, 1>())
      .def_property_readonly("world", &Cell::world, Ref::reference_internal)
      .def_property_readonly("control", &Cell::control, Ref::reference_internal)
      .def_property_readonly("planning_wall_s", [](const Cell& cell) { return cell.planning().wall_s; });
}

}  // namespace

void bind_cell(py::module_& m) {
  bind_cell_class(m);
  bind_handle(m);
  bind_goal(m);
}

}  // namespace centric::python
