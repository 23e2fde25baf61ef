// Pose: numpy in and out (4x4 matrices, xyz vectors, quaternions as w, x, y, z).
#include "bindings.hpp"

#include "centric/math/pose.hpp"

#include <pybind11/eigen.h>
#include <pybind11/operators.h>

namespace centric::python {

namespace {

// (w, x, y, z): Eigen's constructor order, the order the C++ API is read in.
Eigen::Quaterniond quaternion(const Eigen::Vector4d& wxyz) { return {wxyz[0], wxyz[1], wxyz[2], wxyz[3]}; }

Eigen::Vector4d wxyz(const Pose& X) {
  const Eigen::Quaterniond& q = X.rotation();
  return {q.w(), q.x(), q.y(), q.z()};
}

void bind_constructors(py::class_<Pose>& c) {
  c.def(py::init<>(), "The identity.")
      .def(py::init(&Pose::from_matrix), py::arg("matrix"), "From a homogeneous 4x4 matrix.")
      .def(py::init([](const Eigen::Vector3d& xyz, const Eigen::Vector4d& q) { return Pose(quaternion(q), xyz); }),
           py::arg("xyz"), py::arg("quaternion"), "From a translation [m] and a unit quaternion (w, x, y, z).")
      .def_static("identity", &Pose::identity)
      .def_static("from_matrix", &Pose::from_matrix, py::arg("matrix"))
      .def_static("from_translation", py::overload_cast<double, double, double>(&Pose::from_translation),
                  py::arg("x"), py::arg("y"), py::arg("z"))
      .def_static("from_translation", py::overload_cast<const Eigen::Vector3d&>(&Pose::from_translation),
                  py::arg("xyz"))
      .def_static("from_quaternion", [](const Eigen::Vector4d& q) { return Pose::from_rotation(quaternion(q)); },
                  py::arg("quaternion"))
      .def_static("from_rotation_matrix", &Pose::from_rotation_matrix, py::arg("rotation"),
                  py::arg("xyz") = Eigen::Vector3d::Zero())
      .def_static("from_xyz_rpy", &Pose::from_xyz_rpy, py::arg("x"), py::arg("y"), py::arg("z"),
                  py::arg("roll"), py::arg("pitch"), py::arg("yaw"))
      .def_static("from_dh", &Pose::from_dh, py::arg("a"), py::arg("alpha"), py::arg("d"), py::arg("theta"));
}

void bind_accessors(py::class_<Pose>& c) {
  c.def_property_readonly("translation", [](const Pose& X) -> Eigen::Vector3d { return X.translation(); })
      .def_property_readonly("quaternion", &wxyz, "The rotation as a unit quaternion (w, x, y, z).")
      .def_property_readonly("rotation_matrix", &Pose::rotation_matrix)
      .def("matrix", &Pose::matrix, "The homogeneous 4x4 matrix.")
      .def("rpy", &Pose::rpy, "Fixed-axis roll, pitch, yaw [rad] (inverse of from_xyz_rpy).")
      .def("inverse", &Pose::inverse)
      .def("inverse_times", &Pose::inverse_times, py::arg("other"))
      .def("is_approx", &Pose::is_approx, py::arg("other"), py::arg("tol_m") = 1e-9, py::arg("tol_rad") = 1e-9)
      // np.asarray(pose) is its matrix; numpy passes the requested dtype, which is ignored.
      .def("__array__", [](const Pose& X, const py::args&) { return Eigen::Matrix4d(X.matrix()); })
      .def("__repr__", [](const Pose& X) { return "Pose(" + X.to_string() + ")"; })
      .def("__str__", &Pose::to_string);
}

void bind_operators(py::class_<Pose>& c) {
  c.def(py::self * py::self)
      .def("__mul__", [](const Pose& X, const Eigen::Vector3d& p) -> Eigen::Vector3d { return X * p; },
           py::is_operator())
      .def(py::self == py::self)
      .def(py::pickle([](const Pose& X) { return py::make_tuple(Eigen::Vector3d(X.translation()), wxyz(X)); },
                      [](const py::tuple& t) {
                        return Pose(quaternion(t[1].cast<Eigen::Vector4d>()), t[0].cast<Eigen::Vector3d>());
                      }));
}

}  // namespace

void bind_pose(py::module_& m) {
  py::class_<Pose> c(m, "Pose", "A rigid transform X_AB: the pose of frame B in frame A.");
  bind_constructors(c);
  bind_accessors(c);
  bind_operators(c);
  m.def("interpolate", &interpolate, py::arg("a"), py::arg("b"), py::arg("s"));
  m.def("translation_distance", &translation_distance, py::arg("a"), py::arg("b"));
  m.def("angular_distance", &angular_distance, py::arg("a"), py::arg("b"));
}

}  // namespace centric::python
