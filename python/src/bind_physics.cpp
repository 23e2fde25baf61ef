// PhysicsControl, the MuJoCo-backed control, built as in C++ around a SimControl that stays the
// controller: PhysicsControl(world, sim, robots, grippers, options). It keeps the SimControl
// (and through it the world, robots and grippers) alive; it is freed without the GIL, since
// its physics runs in one of the SimControl's cycle observers.
#include "bindings.hpp"

#include "centric/control/physics_control.hpp"

#include <pybind11/stl.h>

#include <vector>

namespace centric::python {

namespace {

void bind_options(py::module_& m) {
  py::class_<PhysicsOptions> o(m, "PhysicsOptions", "How the plant is simulated and how strictly it judges (docs in C++).");
  const PhysicsOptions d;
  o.def(py::init([](double timestep, double servo_frequency, double tracking_error_limit, double settle_time,
                    double position_tolerance, double orientation_tolerance, double slip_tolerance, double link_density) {
         return PhysicsOptions{.timestep = timestep, .servo_frequency = servo_frequency,
                               .tracking_error_limit = tracking_error_limit, .settle_time = settle_time,
                               .position_tolerance = position_tolerance, .orientation_tolerance = orientation_tolerance,
                               .slip_tolerance = slip_tolerance, .link_density = link_density};
       }),
       py::arg("timestep") = d.timestep, py::arg("servo_frequency") = d.servo_frequency,
       py::arg("tracking_error_limit") = d.tracking_error_limit, py::arg("settle_time") = d.settle_time,
       py::arg("position_tolerance") = d.position_tolerance, py::arg("orientation_tolerance") = d.orientation_tolerance,
       py::arg("slip_tolerance") = d.slip_tolerance, py::arg("link_density") = d.link_density);
  o.def_readwrite("timestep", &PhysicsOptions::timestep)
      .def_readwrite("servo_frequency", &PhysicsOptions::servo_frequency)
      .def_readwrite("tracking_error_limit", &PhysicsOptions::tracking_error_limit)
      .def_readwrite("settle_time", &PhysicsOptions::settle_time)
      .def_readwrite("position_tolerance", &PhysicsOptions::position_tolerance)
      .def_readwrite("orientation_tolerance", &PhysicsOptions::orientation_tolerance)
      .def_readwrite("slip_tolerance", &PhysicsOptions::slip_tolerance)
      .def_readwrite("link_density", &PhysicsOptions::link_density);
}

void bind_report(py::module_& m) {
  py::class_<PhysicsObjectReport>(m, "PhysicsObjectReport", "What physics found for one workpiece [m, rad].")
      .def_readonly("name", &PhysicsObjectReport::name)
      .def_readonly("position_error", &PhysicsObjectReport::position_error)
      .def_readonly("orientation_error", &PhysicsObjectReport::orientation_error)
      .def_readonly("max_slip", &PhysicsObjectReport::max_slip)
      .def_readonly("placements", &PhysicsObjectReport::placements);
  py::class_<PhysicsReport>(m, "PhysicsReport", "What physics found so far.")
      .def_readonly("max_tracking_error", &PhysicsReport::max_tracking_error)
      .def_readonly("worst_axis", &PhysicsReport::worst_axis)
      .def_readonly("max_torque_ratio", &PhysicsReport::max_torque_ratio)
      .def_readonly("simulated_time", &PhysicsReport::simulated_time)
      .def_readonly("wall_time", &PhysicsReport::wall_time)
      .def_readonly("objects", &PhysicsReport::objects)
      .def_readonly("failures", &PhysicsReport::failures);
}

}  // namespace

void bind_physics(py::module_& m) {
  bind_options(m);
  bind_report(m);
  py::class_<PhysicsControl, RobotControl, HolderWithoutGil<PhysicsControl>>(
      m, "PhysicsControl", "A RobotControl that checks with MuJoCo what the program claims; SimControl stays the controller.")
      .def(py::init<World&, SimControl&, std::vector<const Robot*>, std::vector<Gripper*>, PhysicsOptions>(),
           py::arg("world"), py::arg("controller"), py::arg("robots"), py::arg("grippers"),
           py::arg("options") = PhysicsOptions{}, py::keep_alive<1, 2>(), py::keep_alive<1, 3>(),
           "Builds the MuJoCo model from the world as it is now; robots and grippers must be added to controller.")
      .def("report", &PhysicsControl::report)
      .def("physics_pose", &PhysicsControl::physics_pose, py::arg("workpiece"),
           "Pose of a workpiece's base in MuJoCo's world now.")
      .def_property_readonly("model_xml", &PhysicsControl::model_xml, "The MJCF the model was compiled from.")
      .def_property_readonly("options", &PhysicsControl::options);
}

}  // namespace centric::python
