// World, frames, objects and workpieces. Objects belong to their world: every reference handed
// to Python keeps the Python world alive (keep_alive), so no object outlives the memory it is in.
#include "bindings.hpp"

#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <string>

namespace centric::python {

namespace {

using Ref = py::return_value_policy;

void bind_frame_id(py::module_& m) {
  py::class_<FrameId>(m, "FrameId", "A frame's handle in its world's frame graph.")
      .def(py::init<>())
      .def_property_readonly("valid", &FrameId::valid)
      .def(py::self == py::self)
      .def("__hash__", [](const FrameId& f) { return std::hash<FrameId>{}(f); })
      .def("__repr__", [](const FrameId& f) {
        return "FrameId(" + std::to_string(f.index) + ", " + std::to_string(f.generation) + ")";
      });
}

void bind_descriptions(py::module_& m) {
  py::class_<MassProperties>(m, "MassProperties")
      .def_static("solid_box", &MassProperties::solid_box, py::arg("mass"), py::arg("size"))
      .def_static("solid_cylinder", &MassProperties::solid_cylinder, py::arg("mass"), py::arg("radius"),
                  py::arg("length"))
      .def_property_readonly("mass", [](const MassProperties& p) { return p.mass; });
  py::class_<ObjectDescription>(m, "ObjectDescription", "What an object is, before it is placed in a world.")
      .def_readwrite("name", &ObjectDescription::name);
  py::class_<Workpiece>(m, "Workpiece")
      .def_static("box", &Workpiece::box, py::arg("name"), py::arg("size"), py::arg("mass"),
                  "A solid box of edge lengths size [m] and mass [kg], base frame at its centre.")
      .def_static("cylinder", &Workpiece::cylinder, py::arg("name"), py::arg("radius"), py::arg("height"),
                  py::arg("mass"));
}

void bind_object(py::module_& m) {
  py::class_<PhysicalObject, std::unique_ptr<PhysicalObject, py::nodelete>>(m, "PhysicalObject")
      .def_property_readonly("name", &PhysicalObject::name)
      .def_property_readonly("base", &PhysicalObject::base)
      .def("frame", &PhysicalObject::frame, py::arg("name"), "A named frame (\"bottom\"); UnknownFrame otherwise.")
      .def_property_readonly("frame_names", &PhysicalObject::frame_names)
      .def_property_readonly("mass", [](const PhysicalObject& o) { return o.mass().mass; })
      .def("__repr__", [](const PhysicalObject& o) { return "PhysicalObject('" + o.name() + "')"; });
}

// Frames by name or by id: both spellings of the C++ API.
void bind_frames(py::class_<World>& c) {
  c.def("frame", [](const World& w, const std::string& name) { return w.frames().id(name); }, py::arg("name"))
      .def("frame_name", [](const World& w, FrameId f) { return w.frames().name(f); }, py::arg("frame"))
      .def_property_readonly("world_frame", [](const World& w) { return w.frames().world(); })
      .def("lookup", [](const World& w, const std::string& a, const std::string& b) { return w.frames().lookup(a, b); },
           py::arg("a"), py::arg("b"), "X_AB now: the pose of frame b in frame a.")
      .def("lookup", [](const World& w, FrameId a, FrameId b) { return w.frames().lookup(a, b); }, py::arg("a"),
           py::arg("b"))
      .def("world_pose", [](const World& w, const std::string& f) { return w.frames().world_pose(w.frames().id(f)); },
           py::arg("frame"))
      .def("world_pose", [](const World& w, FrameId f) { return w.frames().world_pose(f); }, py::arg("frame"))
      .def("frames_text", [](const World& w) { return w.frames().to_text(); }, "The frame tree, one frame a line.");
}

void bind_objects(py::class_<World>& c) {
  c.def("add_object", py::overload_cast<ObjectDescription, const Pose&>(&World::add_object), py::arg("description"),
        py::arg("X_WB") = Pose::identity(), Ref::reference_internal)
      .def("add_object", py::overload_cast<ObjectDescription, FrameId, const Pose&>(&World::add_object),
           py::arg("description"), py::arg("parent"), py::arg("X_PB") = Pose::identity(), Ref::reference_internal)
      .def("object", py::overload_cast<std::string_view>(&World::object), py::arg("name"), Ref::reference_internal)
      .def_property_readonly("object_names", [](const World& w) {
        std::vector<std::string> names;
        for (const PhysicalObject* o : w.objects()) names.push_back(o->name());
        return names;
      })
      .def("place", &World::place, py::arg("object"), py::arg("frame"), py::arg("X_FB"))
      .def("attach", &World::attach, py::arg("object"), py::arg("frame"))
      .def("pose", &World::pose, py::arg("object"), "Pose of the object's base in the world now.")
      .def("remove_object", &World::remove_object, py::arg("name"))
      .def_property_readonly("time", [](const World& w) { return w.clock().now(); }, "The world clock [s].");
}

}  // namespace

void bind_world(py::module_& m) {
  bind_frame_id(m);
  bind_descriptions(m);
  bind_object(m);
  py::class_<World> c(m, "World", "One robot cell: clock, frame graph and physical objects.");
  c.def(py::init<>());
  bind_frames(c);
  bind_objects(c);
}

}  // namespace centric::python
