// centric's exception classes as Python exceptions with the same names, bases and messages.
// pybind11 tries translators from the last registered to the first, so every base is
// registered before its subclasses: the most derived class matches first.
#include "bindings.hpp"
#include "callbacks.hpp"

#include "centric/command/command_errors.hpp"
#include "centric/control/robot_control.hpp"
#include "centric/error.hpp"
#include "centric/motion/cartesian_error.hpp"
#include "centric/planning/collision_error.hpp"
#include "centric/planning/joint_path_planner.hpp"
#include "centric/robot/robot_errors.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/world/frame_errors.hpp"
#include "centric/world/object_errors.hpp"
#include "centric/world/triangle_mesh.hpp"

namespace centric::python {

namespace {

template <class E>
py::handle add(py::module_& m, const char* name, py::handle base) {
  return py::register_exception<E>(m, name, base).ptr();
}

// MotionError also carries what failed (the reason's name, the joint, the value and its limit).
void register_motion_error(py::module_& m, py::handle base) {
  static py::handle type = py::exception<MotionError>(m, "MotionError", base).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const MotionError& e) {
      py::object error = py::reinterpret_borrow<py::object>(type)(e.what());
      const MotionFailure& f = e.failure();
      error.attr("failure_reason") = to_string(f.reason);
      error.attr("robot") = f.robot;
      error.attr("path_fraction") = f.path_fraction;
      error.attr("joint") = f.joint;
      error.attr("value") = f.value;
      error.attr("limit") = f.limit;
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });
}

// An exception_ptr as the Python exception it becomes (through every registered translator).
py::object as_python(const std::exception_ptr& p) {
  try {
    py::cpp_function([p] { std::rethrow_exception(p); })();
  } catch (py::error_already_set& e) {
    return e.value();
  }
  return py::none();
}

// CommandFailed carries the child's own error as `cause` (and __cause__, so that a traceback
// shows both): a NoHandlerError, a MotionError, what a Python observer raised.
void register_command_failed(py::module_& m, py::handle base) {
  static py::handle type = py::exception<CommandFailed>(m, "CommandFailed", base).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CommandFailed& e) {
      py::object error = py::reinterpret_borrow<py::object>(type)(e.what());
      const py::object cause = e.cause() ? as_python(e.cause()) : py::none();
      error.attr("cause") = cause;
      if (!cause.is_none()) error.attr("__cause__") = cause;
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });
}

}  // namespace

void bind_errors(py::module_& m) {
  const py::handle error = add<Error>(m, "Error", PyExc_RuntimeError);
  add<InvalidArgument>(m, "InvalidArgument", error);
  const py::handle invalid_state = add<InvalidState>(m, "InvalidState", error);
  add<InternalError>(m, "InternalError", error);
  add<CommandStateError>(m, "CommandStateError", invalid_state);
  add<NoHandlerError>(m, "NoHandlerError", error);
  add<CommandCancelled>(m, "CommandCancelled", error);
  add<ExecutionFailed>(m, "ExecutionFailed", error);
  register_command_failed(m, error);
  add<ControlError>(m, "ControlError", error);
  add<CollisionError>(m, "CollisionError", error);
  add<PathPlanningError>(m, "PathPlanningError", error);
  add<ModelError>(m, "ModelError", error);
  add<scene::SceneError>(m, "SceneError", error);
  add<UnknownObject>(m, "UnknownObject", error);
  add<InvalidObject>(m, "InvalidObject", error);
  add<MeshFileError>(m, "MeshFileError", error);
  const py::handle frame_error = add<FrameError>(m, "FrameError", error);
  add<UnknownFrame>(m, "UnknownFrame", frame_error);
  add<NotConnected>(m, "NotConnected", frame_error);
  add<CycleError>(m, "CycleError", frame_error);
  add<ExtrapolationError>(m, "ExtrapolationError", frame_error);
  add<InvalidFrameOperation>(m, "InvalidFrameOperation", frame_error);
  register_motion_error(m, error);
  register_python_error(m);
}

}  // namespace centric::python
