// Python callables called from C++ threads (command observers, cycle observers) and what they
// raise: a Python exception becomes a PythonError a command can fail with, and the same
// exception object is raised again wherever that command's error reaches Python.
#pragma once

#include "centric/error.hpp"

#include <pybind11/pybind11.h>

#include <exception>
#include <memory>
#include <string>

namespace centric::python {

namespace py = pybind11;

/// A Python callable held by C++ (an observer), which may be destroyed on a thread without the
/// GIL: the reference is dropped with the GIL taken.
struct GilFunction {
  py::function f;
  ~GilFunction() {
    py::gil_scoped_acquire gil;
    f = py::function();
  }
};

/// What a Python callback raised. The message ("a Python observer raised ValueError: ..."
/// and the traceback) is formatted while the GIL is held, so what() needs no GIL; the
/// exception object is kept (and dropped with the GIL) to be raised again.
class PythonError : public Error {
 public:
  PythonError(const std::string& message, std::shared_ptr<py::object> exception)
      : Error(message), exception_(std::move(exception)) {}
  const py::object& exception() const { return *exception_; }

 private:
  std::shared_ptr<py::object> exception_;
};

/// The exception being handled, as a PythonError naming `who` raised it. Needs the GIL.
std::exception_ptr python_error(py::error_already_set& e, const std::string& who);

/// Raises a PythonError's exception object again when it reaches Python.
void register_python_error(py::module_& m);

}  // namespace centric::python
