// SimControl, the embedded kinematic control. The GIL is released while Python waits for it;
// a control keeps its world and every robot and gripper added to it alive (its thread reads
// them every cycle).
#include "bindings.hpp"
#include "callbacks.hpp"

#include "centric/control/sim_control.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"

#include <pybind11/eigen.h>

#include <atomic>
#include <memory>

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

// A Python cycle observer: callback(t) on the control thread after every cycle, with the GIL.
// Tied to a command it is called only while that command runs and removed at the first cycle
// after it ended (so that what the callback holds is dropped once the command is final); what
// it raises fails the command (Command::abort, the traceback in the reason). Untied, what it
// raises goes to sys.unraisablehook. An observer that raised is not called again.
struct CycleObserver {
  SimControl* control = nullptr;
  std::shared_ptr<GilFunction> fn;
  bool tied = false;
  std::weak_ptr<Command> command;
  std::atomic<int> id{-1};
  std::atomic<bool> removed{false};
  std::atomic<bool> raised{false};

  // On the control thread, or by on_cycle when the cycle came first.
  void remove() {
    removed = true;
    if (const int i = id.load(); i >= 0) control->remove_cycle_observer(i);
  }

  void operator()(double t) {
    if (removed) return;
    CommandPtr c;
    if (tied) {
      c = command.lock();
      if (!c || c->done()) return remove();
      if (c->status() != CommandStatus::running) return;
    }
    if (raised) return;
    py::gil_scoped_acquire gil;
    try {
      fn->f(t);
    } catch (py::error_already_set& e) {
      raised = true;
      if (c) c->abort(python_error(e, "a Python cycle observer of '" + c->text() + "'"));
      else e.discard_as_unraisable("a centric cycle observer");
    }
  }
};

int on_cycle(SimControl& control, py::function callback, const PyCommand* command) {
  auto o = std::make_shared<CycleObserver>();
  o->control = &control;
  o->fn = std::make_shared<GilFunction>();
  o->fn->f = std::move(callback);
  if (command) {
    o->tied = true;
    o->command = command->command();
  }
  const int id = control.on_cycle([o](double t) { (*o)(t); });
  o->id = id;
  if (o->removed) {  // its command was gone at a cycle before the id was known
    py::gil_scoped_release release;  // the removal waits for the cycle's observers
    control.remove_cycle_observer(id);
  }
  return id;
}

void bind_cycles(py::class_<SimControl, RobotControl, HolderWithoutGil<SimControl>>& c) {
  c.def("on_cycle", &on_cycle, py::arg("callback"), py::arg("command") = nullptr,
        "Calls callback(t) after every control cycle (control time t [s]) on the control thread, with the GIL; "
        "returns an id for remove_cycle_observer. With a command: only while it runs, and what the callback "
        "raises fails that command with the traceback as its reason.")
      .def("remove_cycle_observer", &SimControl::remove_cycle_observer, py::arg("id"),
           py::call_guard<py::gil_scoped_release>(), "Once this returns the observer is not called again.");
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
  bind_cycles(c);
}

}  // namespace centric::python
