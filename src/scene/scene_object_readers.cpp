// Workpieces, fixtures and obstacles, with their shapes and extra frames.
#include "scene/scene_element_readers.hpp"
#include "scene/scene_grip_reader.hpp"
#include "scene/scene_pose_reader.hpp"

#include "internal/concat.hpp"

#include <optional>

namespace centric::scene::detail {

using internal::cat;

// The file relative to the scene's; scale one factor or one per axis.
std::optional<MeshFileDescription> read_mesh_keys(ElementContext& c, const MapReader& m) {
  Diagnostics& d = m.diagnostics();
  const MapReader k(d, *m.find("mesh"), m.value_where("mesh"), cat("'mesh' of ", m.what()), {"file", "scale"});
  if (!k.is_map()) return std::nullopt;
  MeshFileDescription out;
  out.where = k.value_where("file");
  if (k.require("file")) out.file = k.string("file").value_or("");
  if (out.file.empty() && k.has("file")) d.error(out.where, cat("'file' of ", k.what(), " must not be empty"));
  out.resolved = resolve_relative_to(c.scene_directory, out.file);
  if (const YAML::Node* scale = k.find("scale")) {
    if (scale->IsScalar()) {
      if (auto f = k.number("scale", Range::scale)) out.scale = Eigen::Vector3d::Constant(*f);
    } else {
      out.scale = k.vector3("scale", Range::scale).value_or(out.scale);
    }
  }
  return out;
}

namespace {

// `frames:` of an object; `local` holds the object's own frame names (built-ins reserved).
std::vector<ObjectFrameDescription> read_object_frames(const MapReader& object, NameRegistry& local) {
  std::vector<ObjectFrameDescription> frames;
  const auto items = object.list("frames");
  if (!items) return frames;
  Diagnostics& d = object.diagnostics();
  for (std::size_t i = 0; i < items->size(); ++i) {
    const YAML::Node& node = (*items)[i];
    ObjectFrameDescription f;
    f.where = d.at(node);
    const MapReader m(d, node, f.where, cat(element_label(node, "frame", i), " of ", object.what()),
                      {"name", "parent", kPoseKeys[0], kPoseKeys[1], kPoseKeys[2]});
    if (!m.is_map()) continue;
    SourceLocation name_where;
    if (auto name = read_name(m, name_where)) {
      f.name = *name;
      local.add(d, f.name, name_where);
    }
    f.parent = m.string("parent").value_or("");
    f.pose = read_pose_keys(m);
    frames.push_back(std::move(f));
  }
  return frames;
}

// box: [sx, sy, sz] | cylinder: {radius, length} | sphere: {radius} | mesh: {file, scale}, plus
// the shape's pose.
ShapeDescription read_shape(ElementContext& context, const MapReader& object, const YAML::Node& node, std::size_t index) {
  Diagnostics& d = object.diagnostics();
  ShapeDescription s;
  s.where = d.at(node);
  const MapReader m(d, node, s.where, cat("shape at index ", std::to_string(index), " of ", object.what()),
                    {"box", "cylinder", "sphere", "mesh", kPoseKeys[0], kPoseKeys[1], kPoseKeys[2]});
  if (!m.is_map()) return s;
  const int kinds = int{m.has("box")} + int{m.has("cylinder")} + int{m.has("sphere")} + int{m.has("mesh")};
  if (kinds != 1) {
    d.error(m.where(), cat(m.what(), kinds == 0 ? " has no shape" : " has more than one shape",
                           " (give exactly one of: box, cylinder, sphere, mesh)"));
  }
  if (m.has("box")) {
    s.type = ShapeDescription::Type::box;
    s.size = m.vector3("box", Range::length).value_or(s.size);
  } else if (m.has("cylinder")) {
    s.type = ShapeDescription::Type::cylinder;
    const MapReader c(d, *m.find("cylinder"), m.value_where("cylinder"), cat("'cylinder' of ", m.what()),
                      {"radius", "length"});
    if (c.require("radius")) s.radius = c.number("radius", Range::length).value_or(s.radius);
    if (c.require("length")) s.length = c.number("length", Range::length).value_or(s.length);
  } else if (m.has("sphere")) {
    s.type = ShapeDescription::Type::sphere;
    const MapReader c(d, *m.find("sphere"), m.value_where("sphere"), cat("'sphere' of ", m.what()), {"radius"});
    if (c.require("radius")) s.radius = c.number("radius", Range::length).value_or(s.radius);
  } else if (m.has("mesh")) {
    s.type = ShapeDescription::Type::mesh;
    if (auto k = read_mesh_keys(context, m)) s.mesh = *k;
  }
  s.pose = read_pose_keys(m);
  return s;
}

void read_workpiece_mesh(ElementContext& c, const MapReader& m, WorkpieceDescription& w) {
  w.shape = WorkpieceDescription::Shape::mesh;
  if (auto k = read_mesh_keys(c, m)) w.mesh = *k;
}

// The workpiece's shape: `size: [sx, sy, sz]` (a box), `cylinder: {radius, length}` or
// `mesh: {file, scale}`. True when a box's or cylinder's values were read without error (what
// declared grips are checked against; a mesh's surface is known only once its file is read).
bool read_workpiece_shape(ElementContext& context, const MapReader& m, WorkpieceDescription& w) {
  Diagnostics& d = m.diagnostics();
  const int kinds = int{m.has("size")} + int{m.has("cylinder")} + int{m.has("mesh")};
  if (kinds == 0)
    d.error(m.where(), cat(m.what(), " has no shape (give 'size' for a box, 'cylinder' for a cylinder or 'mesh' for a "
                                     "mesh file)"));
  if (!m.exclusive("size", "cylinder") || !m.exclusive("size", "mesh") || !m.exclusive("cylinder", "mesh"))
    return false;
  if (m.has("mesh")) {
    read_workpiece_mesh(context, m, w);
    return false;
  }
  if (m.has("size")) {
    w.shape = WorkpieceDescription::Shape::box;
    const auto size = m.vector3("size", Range::length);
    w.size = size.value_or(w.size);
    return size.has_value();
  }
  if (!m.has("cylinder")) return false;
  w.shape = WorkpieceDescription::Shape::cylinder;
  const MapReader c(d, *m.find("cylinder"), m.value_where("cylinder"), cat("'cylinder' of ", m.what()),
                    {"radius", "length"});
  if (!c.is_map()) return false;
  std::optional<double> radius, length;
  if (c.require("radius")) radius = c.number("radius", Range::length);
  if (c.require("length")) length = c.number("length", Range::length);
  w.radius = radius.value_or(w.radius);
  w.length = length.value_or(w.length);
  return radius && length;
}

}  // namespace

WorkpieceDescription read_workpiece(ElementContext& c, const YAML::Node& node, std::size_t index) {
  WorkpieceDescription w;
  w.where = c.diagnostics.at(node);
  const MapReader m(c.diagnostics, node, w.where, element_label(node, "workpiece", index),
                    {"name", "size", "cylinder", "mesh", "mass", "pose", "held_by", "frames", "grips", "derived_grips"});
  if (!m.is_map()) return w;
  read_and_register_name(m, c.names, w.name);
  const bool shape_known = read_workpiece_shape(c, m, w);
  if (m.require("mass")) w.mass = m.number("mass", Range::mass).value_or(w.mass);
  if (!m.has("pose") && !m.has("held_by"))
    c.diagnostics.error(m.where(), cat(m.what(), " has neither 'pose' nor 'held_by' (give one)"));
  if (m.exclusive("pose", "held_by")) {
    w.pose = read_placement(m, "pose");
    if (const YAML::Node* held = m.find("held_by")) {
      const MapReader h(c.diagnostics, *held, m.value_where("held_by"), cat("'held_by' of ", m.what()),
                        {"gripper", "site"});
      if (h.is_map()) {
        HeldBy by;
        if (h.require("gripper")) by.gripper = h.string("gripper").value_or("");
        by.site = h.string("site").value_or("");
        by.where = h.value_where("gripper");
        w.held_by = by;
      }
    }
  }
  const auto& builtin = workpiece_builtin_frames(w.shape);
  const char* shape = w.shape == WorkpieceDescription::Shape::cylinder ? "cylinder"
                      : w.shape == WorkpieceDescription::Shape::mesh   ? "mesh workpiece"
                                                                       : "workpiece";
  const char* where = w.shape == WorkpieceDescription::Shape::mesh ? " (its grip frames where the mesh has them)" : "";
  NameRegistry local("frame", cat(" in ", m.what()), builtin,
                     cat("built-in frames of a ", shape, ": ", join(builtin), where));
  w.frames = read_object_frames(m, local);
  read_workpiece_grips(m, local, w, shape_known);
  return w;
}

FixtureDescription read_fixture(ElementContext& c, const YAML::Node& node, std::size_t index, bool obstacle) {
  FixtureDescription f;
  f.obstacle = obstacle;
  f.where = c.diagnostics.at(node);
  const MapReader m(c.diagnostics, node, f.where, element_label(node, obstacle ? "obstacle" : "fixture", index),
                    {"name", "pose", "shapes", "frames"});
  if (!m.is_map()) return f;
  read_and_register_name(m, c.names, f.name);
  if (auto pose = read_placement(m, "pose"))
    f.pose = *pose;
  else
    f.pose.where = f.where;
  if (const auto shapes = m.list("shapes")) {
    for (std::size_t i = 0; i < shapes->size(); ++i) f.shapes.push_back(read_shape(c, m, (*shapes)[i], i));
  }
  NameRegistry local("frame", cat(" in ", m.what()), {"base"}, "the object's base frame");
  f.frames = read_object_frames(m, local);
  return f;
}

}  // namespace centric::scene::detail
