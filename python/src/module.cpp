// The _centric extension module; the package centric (python/centric/__init__.py) re-exports it.
#include "bindings.hpp"

PYBIND11_MODULE(_centric, m) {
  m.doc() = "centric: object-centric robot programming (C++ bindings)";
  // Errors first: the other areas' default arguments may already throw centric errors.
  centric::python::bind_errors(m);
  centric::python::bind_pose(m);
  centric::python::bind_world(m);
  centric::python::bind_robot(m);
  centric::python::bind_control(m);
  centric::python::bind_physics(m);
  centric::python::bind_cell(m);
  centric::python::bind_command(m);
  centric::python::bind_command_builders(m);
  centric::python::bind_history(m);
  centric::python::bind_scene(m);
  centric::python::bind_bench(m);
}
