// SimControl, the embedded kinematic control. The GIL is released while Python waits for it;
// a control keeps its world and every robot and gripper added to it alive (its thread reads
// them every cycle).
#include "bindings.hpp"

#include "centric/control/sim_control.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"

#include <pybind11/eigen.h>

namespace centric::python {

namespace {

void bind_options(py::module_& m) {
  py::enum_<Pacing>(m, "Pacing")
      .value("as_fast_as_possible", Pacing::as_fast_as_possible)
      .value("wall_time", Pacing::wall_time);
  py::class_<SimControlOptions>(m, "SimControlOptions")
      .def(py::init([](double cycle, Pacing pacing, double following_error_limit) {
             return SimControlOptions{.cycle = cycle, .pacing = pacing, .following_error_limit = following_error_limit};
           }),
           py::arg("cycle") = 1e-3, py::arg("pacing") = Pacing::as_fast_as_possible,
           py::arg("following_error_limit") = 0.01)
      .def_readwrite("cycle", &SimControlOptions::cycle)
      .def_readwrite("pacing", &SimControlOptions::pacing)
      .def_readwrite("following_error_limit", &SimControlOptions::following_error_limit);
}

void bind_faults(py::class_<SimControl, RobotControl, HolderWithoutGil<SimControl>>& c) {
  c.def("inject_drive_fault", &SimControl::inject_drive_fault, py::arg("robot"), py::arg("t"), py::arg("axis") = -1,
        "Tests: a drive fault of the robot at the first cycle at or after control time t [s].")
      .def("inject_emergency_stop", &SimControl::inject_emergency_stop, py::arg("t"))
      .def("reset_faults", &SimControl::reset_faults);
}

}  // namespace

void bind_control(py::module_& m) {
  bind_options(m);
  py::class_<RobotControl>(m, "RobotControl", "What executes motions: a SimControl, a physics backend.")
      .def_property_readonly("now", &RobotControl::now, "Control time [s].")
      .def_property_readonly("cycle", &RobotControl::cycle, "Control cycle [s].");
  py::class_<SimControl, RobotControl, HolderWithoutGil<SimControl>> c(m, "SimControl", "The embedded kinematic control (1 kHz by default).");
  c.def(py::init<World&, SimControlOptions>(), py::arg("world"), py::arg("options") = SimControlOptions{},
        py::keep_alive<1, 2>())
      .def("add", py::overload_cast<const Robot&>(&SimControl::add), py::arg("robot"), py::keep_alive<1, 2>())
      .def("add", py::overload_cast<Gripper&>(&SimControl::add), py::arg("gripper"), py::keep_alive<1, 2>())
      .def("wait_idle", &SimControl::wait_idle, py::call_guard<py::gil_scoped_release>(),
           "Blocks until nothing is pending or running.")
      .def_property_readonly("idle", &SimControl::idle)
      .def("joint_positions", [](const SimControl& s, const Robot& r) { return s.state(r).q; }, py::arg("robot"));
  bind_faults(c);
}

}  // namespace centric::python
