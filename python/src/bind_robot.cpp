// Robot models (built in, URDF), robots and grippers. A robot or gripper keeps its Python world
// alive: its frames live in that world's frame graph.
#include "bindings.hpp"

#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/robot/urdf_import.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <map>
#include <string>

namespace centric::python {

namespace {

using Ref = py::return_value_policy;

void bind_model(py::module_& m) {
  py::class_<RobotModel>(m, "RobotModel")
      .def_static("builtin", &RobotModel::builtin, py::arg("name"), "A model of models/ (\"ur10e\", \"kr6_r900\", ...).")
      .def_static("builtin_names", &RobotModel::builtin_names)
      .def_static("load", &RobotModel::load, py::arg("path"), "A model file (YAML) or a URDF file.")
      .def_static("from_urdf", [](const std::string& path, std::string tip_link, std::string name, double payload,
                                  std::map<std::string, std::string> package_paths) {
        UrdfImportOptions options;
        options.tip_link = std::move(tip_link);
        options.name = std::move(name);
        options.payload = payload;
        options.package_paths = std::move(package_paths);
        return import_urdf_file(path, options);
      }, py::arg("path"), py::arg("tip_link") = "", py::arg("name") = "", py::arg("payload") = 0.0,
         py::arg("package_paths") = std::map<std::string, std::string>{},
         "A URDF file (tip_link: the link at the end of the arm; package_paths: package -> folder for "
         "package:// meshes); missing acceleration and jerk limits are filled by defaults.")
      .def_readonly("name", &RobotModel::name)
      .def_readonly("payload", &RobotModel::payload)
      .def_readonly("reach", &RobotModel::reach)
      .def_property_readonly("dof", &RobotModel::dof);
}

void bind_robot_class(py::module_& m) {
  py::class_<Robot>(m, "Robot", "A manipulator placed in a World.")
      .def(py::init<World&, std::string, RobotModel, const Pose&>(), py::arg("world"), py::arg("name"),
           py::arg("model"), py::arg("X_WB") = Pose::identity(), py::keep_alive<1, 2>())
      .def(py::init<World&, std::string, RobotModel, FrameId, const Pose&>(), py::arg("world"), py::arg("name"),
           py::arg("model"), py::arg("parent"), py::arg("X_PB"), py::keep_alive<1, 2>())
      .def_property_readonly("name", &Robot::name)
      .def_property_readonly("dof", &Robot::dof)
      .def_property_readonly("model", &Robot::model, Ref::reference_internal)
      .def_property_readonly("object", &Robot::object, Ref::reference_internal)
      .def_property_readonly("base", &Robot::base)
      .def_property_readonly("flange", &Robot::flange)
      .def("link", &Robot::link, py::arg("i"))
      .def_property("joint_positions", &Robot::joint_positions, &Robot::set_joint_positions,
                    "Joint values [rad, m]; setting them moves the links (not while a control runs it).")
      .def("set_joint_positions", &Robot::set_joint_positions, py::arg("q"))
      .def("home", &Robot::home)
      .def("flange_pose", &Robot::flange_pose);
}

GripperSpec make_spec(std::string name, GripperKind kind, const Pose& X_BT, const MassProperties& mass,
                      double stroke, double grip_force, double max_payload, double actuation_time) {
  GripperSpec s;
  s.name = std::move(name);
  s.kind = kind;
  s.X_BT = X_BT;
  s.mass = mass;
  s.stroke = stroke;
  s.grip_force = grip_force;
  s.max_payload = max_payload;
  s.actuation_time = actuation_time;
  return s;
}

void bind_spec(py::module_& m) {
  py::enum_<GripperKind>(m, "GripperKind").value("Vacuum", GripperKind::Vacuum).value("ParallelJaw", GripperKind::ParallelJaw);
  py::class_<GripperSpec>(m, "GripperSpec")
      .def(py::init(&make_spec), py::arg("name") = "", py::arg("kind") = GripperKind::Vacuum,
           py::arg("X_BT") = Pose::identity(), py::arg("mass") = MassProperties{}, py::arg("stroke") = 0.0,
           py::arg("grip_force") = 0.0, py::arg("max_payload") = 0.0, py::arg("actuation_time") = -1.0)
      .def_readwrite("name", &GripperSpec::name)
      .def_readwrite("kind", &GripperSpec::kind)
      .def_readwrite("X_BT", &GripperSpec::X_BT)
      .def_readwrite("mass", &GripperSpec::mass)
      .def_readwrite("stroke", &GripperSpec::stroke)
      .def_readwrite("grip_force", &GripperSpec::grip_force)
      .def_readwrite("max_payload", &GripperSpec::max_payload)
      .def_readwrite("position_tolerance", &GripperSpec::position_tolerance)
      .def_readwrite("orientation_tolerance", &GripperSpec::orientation_tolerance)
      .def_readwrite("actuation_time", &GripperSpec::actuation_time);
}

void bind_gripper(py::module_& m) {
  py::class_<Gripper>(m, "Gripper", "A tool mounted on a flange, with a TCP frame.")
      .def(py::init<World&, GripperSpec, FrameId, const Pose&>(), py::arg("world"), py::arg("spec"),
           py::arg("mount"), py::arg("X_MB") = Pose::identity(), py::keep_alive<1, 2>())
      .def_property_readonly("name", &Gripper::name)
      .def_property_readonly("kind", &Gripper::kind)
      .def_property_readonly("spec", &Gripper::spec)
      .def_property_readonly("object", &Gripper::object, Ref::reference_internal)
      .def_property_readonly("tcp", &Gripper::tcp)
      .def_property_readonly("holding", &Gripper::holding)
      .def_property_readonly("held", &Gripper::held, Ref::reference_internal, "The held object, or None.")
      .def_property_readonly("held_site", &Gripper::held_site)
      .def("grip", &Gripper::grip, py::arg("object"), py::arg("site"))
      .def("release", &Gripper::release, py::arg("frame") = FrameId{});
}

}  // namespace

void bind_robot(py::module_& m) {
  bind_model(m);
  bind_robot_class(m);
  bind_spec(m);
  bind_gripper(m);
}

}  // namespace centric::python
