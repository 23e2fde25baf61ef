#include "callbacks.hpp"

namespace centric::python {

std::exception_ptr python_error(py::error_already_set& e, const std::string& who) {
  const py::object lines = py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
  std::string text = py::str("").attr("join")(lines).cast<std::string>();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const std::string type = py::str(e.type().attr("__name__")).cast<std::string>();
  const std::string message = py::str(e.value()).cast<std::string>();
  auto exception = std::shared_ptr<py::object>(new py::object(e.value()), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  return std::make_exception_ptr(PythonError(who + " raised " + type + ": " + message + "\n" + text, std::move(exception)));
}

void register_python_error(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const PythonError& e) {
      const py::object& raised = e.exception();
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(raised.ptr())), raised.ptr());
    }
  });
}

}  // namespace centric::python
