// Robots, grippers and scene frames.
#include "scene/scene_element_readers.hpp"
#include "scene/scene_pose_reader.hpp"

#include "centric/name_text.hpp"
#include "internal/concat.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace centric::scene::detail {

using internal::cat;

std::string resolve_relative_to(const std::string& directory, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || directory.empty()) return path;
  return (std::filesystem::path(directory) / p).string();
}

namespace {

// `urdf: FILE` or `urdf: {file, base_link, tip_link, package_paths: {package: folder}}`.
std::optional<UrdfDescription> read_urdf(ElementContext& c, const MapReader& robot) {
  const YAML::Node* node = robot.find("urdf");
  if (!node) return std::nullopt;
  UrdfDescription u;
  if (node->IsScalar()) {
    u.file = robot.string("urdf").value_or("");
    // `urdf: ""` names nothing: said so, rather than looked up as a built-in model named ''.
    if (u.file.empty()) c.diagnostics.error(robot.value_where("urdf"), cat("'urdf' of ", robot.what(), " must not be empty"));
  } else {
    const MapReader m(c.diagnostics, *node, robot.value_where("urdf"), cat("'urdf' of ", robot.what()),
                      {"file", "base_link", "tip_link", "package_paths"});
    if (!m.is_map()) return std::nullopt;
    if (m.require("file")) u.file = m.string("file").value_or("");
    if (m.has("file") && m.find("file")->IsScalar() && u.file.empty())
      c.diagnostics.error(m.value_where("file"), cat("'file' of ", m.what(), " must not be empty"));
    u.base_link = m.string("base_link").value_or("");
    u.tip_link = m.string("tip_link").value_or("");
    // Left out means the root or the only leaf; an empty name given is a mistake, said at its key.
    for (const char* key : {"base_link", "tip_link"})
      if (m.has(key) && m.find(key)->IsScalar() && m.find(key)->Scalar().empty())
        c.diagnostics.error(m.value_where(key), cat("'", key, "' of ", m.what(), " must not be empty (leave it out for the ",
                                                    std::string_view(key) == "base_link" ? "URDF's root link" : "only leaf", ")"));
    if (const YAML::Node* packages = m.find("package_paths")) {
      const MapReader p(c.diagnostics, *packages, m.value_where("package_paths"), cat("'package_paths' of ", robot.what()),
                          MapReader::AnyKeys{});
      for (std::string_view package : p.keys())
        if (auto folder = p.string(package)) u.package_paths[std::string(package)] = resolve_relative_to(c.scene_directory, *folder);
    }
  }
  if (u.file.empty()) return std::nullopt;
  u.file_resolved = resolve_relative_to(c.scene_directory, u.file);
  return u;
}

// One number in `range` for every joint, or a list of them (one per joint; the count is checked
// against the model when the cell is built).
std::vector<double> read_per_joint(const MapReader& m, std::string_view key, Range range) {
  const YAML::Node* node = m.find(key);
  if (!node) return {};
  if (node->IsScalar()) {
    const auto v = m.number(key, range);
    return v ? std::vector<double>{*v} : std::vector<double>{};
  }
  return m.numbers(key, range).value_or(std::vector<double>{});
}

LimitOverrides read_limits(ElementContext& c, const MapReader& robot) {
  LimitOverrides l;
  const YAML::Node* node = robot.find("limits");
  if (!node) return l;
  const MapReader m(c.diagnostics, *node, robot.value_where("limits"), cat("'limits' of ", robot.what()),
                    {"velocity", "acceleration", "jerk"});
  if (!m.is_map()) return l;
  l.velocity = read_per_joint(m, "velocity", Range::joint_velocity);
  l.acceleration = read_per_joint(m, "acceleration", Range::joint_acceleration);
  l.jerk = read_per_joint(m, "jerk", Range::joint_jerk);
  return l;
}

// `joint_names: [a, b, ...]`: names a driver gives the joints, as they go on the wire. Each
// printable text without spaces (ROS names are letters, digits, '_' and '/'), none twice; their
// count is the model's, checked when the robot is built.
std::vector<std::string> read_joint_names(ElementContext& c, const MapReader& m) {
  std::vector<std::string> names;
  const auto items = m.list("joint_names");
  if (!items) return names;
  for (const YAML::Node& item : *items) {
    const SourceLocation where = c.diagnostics.at(item);
    if (!item.IsScalar() || item.Scalar().empty()) {
      c.diagnostics.error(where, cat("each of 'joint_names' of ", m.what(), " must be a non-empty name"));
      continue;
    }
    const std::string& name = item.Scalar();
    if (const auto problem = name_text_problem(name)) {
      c.diagnostics.error(where, cat("joint name of ", m.what(), " ", *problem, " (names are printable text)"));
      continue;
    }
    if (name.find(' ') != std::string::npos) {
      c.diagnostics.error(where, cat("joint name '", name, "' of ", m.what(), " holds a space (ROS names have none)"));
      continue;
    }
    if (std::find(names.begin(), names.end(), name) != names.end())
      c.diagnostics.error(where, cat("joint name '", name, "' of ", m.what(), " is given twice"));
    names.push_back(name);
  }
  return names;
}

}  // namespace

RobotDescription read_robot(ElementContext& c, const YAML::Node& node, std::size_t index) {
  RobotDescription r;
  r.where = c.diagnostics.at(node);
  const MapReader m(c.diagnostics, node, r.where, element_label(node, "robot", index),
                    {"name", "model", "urdf", "base", "joints", "limits", "payload", "joint_names"});
  if (!m.is_map()) return r;
  read_and_register_name(m, c.names, r.name);
  if (m.exclusive("model", "urdf") && !m.has("model") && !m.has("urdf"))
    c.diagnostics.error(m.where(), cat(m.what(), " has neither 'model' nor 'urdf' (give one)"));
  r.model = m.string("model").value_or("");
  r.urdf = read_urdf(c, m);
  r.model_where = m.value_where(m.has("urdf") ? "urdf" : "model");
  if (auto base = read_placement(m, "base"))
    r.base = *base;
  else
    r.base.where = r.where;
  r.joints = m.numbers("joints");
  r.joints_where = m.value_where("joints");
  r.limits = read_limits(c, m);
  r.limits_where = m.value_where("limits");
  r.payload = m.number("payload", Range::mass);  // > 0: a robot that carries nothing picks nothing
  r.payload_where = m.value_where("payload");
  r.joint_names = read_joint_names(c, m);
  r.joint_names_where = m.value_where("joint_names");
  return r;
}

namespace {

// A digital channel: a whole number in Range::io_channel.
std::optional<int> read_channel(const MapReader& m, std::string_view key) {
  const std::optional<double> v = m.number(key, Range::io_channel);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v)) {
    char got[32];
    std::snprintf(got, sizeof got, "%.6g", *v);
    m.diagnostics().error(m.value_where(key), cat("'", key, "' of ", m.what(), " must be a whole number, got ", got));
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

GripperDescription::Io read_gripper_io(ElementContext& c, const MapReader& gripper) {
  GripperDescription::Io io;
  io.where = gripper.value_where("io");
  const MapReader m(c.diagnostics, *gripper.find("io"), io.where, cat("'io' of ", gripper.what()), {"output", "input"});
  if (!m.is_map()) return io;
  if (m.require("output")) io.output = read_channel(m, "output").value_or(0);
  if (m.has("input")) io.input = read_channel(m, "input");
  return io;
}

}  // namespace

GripperDescription read_gripper(ElementContext& c, const YAML::Node& node, std::size_t index) {
  GripperDescription g;
  g.where = c.diagnostics.at(node);
  const MapReader m(c.diagnostics, node, g.where, element_label(node, "gripper", index),
                    {"name", "kind", "mount", "mount_pose", "tcp", "mass", "size", "mesh", "max_payload", "grip_force",
                     "stroke", "actuation_time", "io"});
  if (!m.is_map()) return g;
  read_and_register_name(m, c.names, g.name);
  if (auto kind = m.string("kind")) {
    if (*kind == "vacuum")
      g.kind = GripperKindName::vacuum;
    else if (*kind == "parallel_jaw")
      g.kind = GripperKindName::parallel_jaw;
    else
      c.diagnostics.error(
          m.value_where("kind"),
          cat("'kind' of ", m.what(), " must be one of: vacuum, parallel_jaw, got ", describe(*m.find("kind"))));
  }
  if (m.require("mount")) g.mount = m.string("mount").value_or("");
  g.mount_where = m.value_where("mount");
  g.mount_pose = read_pose(m, "mount_pose").value_or(g.mount_pose);
  g.tcp = read_pose(m, "tcp").value_or(g.tcp);
  g.mass = m.number("mass", Range::mass).value_or(g.mass);
  // The body: a box of `size`, or a mesh file in the gripper's base frame (one, not both).
  if (m.exclusive("size", "mesh")) {
    g.size = m.vector3("size", Range::length).value_or(g.size);
    if (m.has("mesh")) {
      if (auto k = read_mesh_keys(c, m)) g.mesh = *k;
    }
  }
  g.max_payload = m.number("max_payload", Range::load).value_or(g.max_payload);
  g.grip_force = m.number("grip_force", Range::force).value_or(g.grip_force);
  g.stroke = m.number("stroke", Range::distance).value_or(g.stroke);
  g.actuation_time = m.number("actuation_time", Range::duration).value_or(g.actuation_time);
  if (m.has("io")) g.io = read_gripper_io(c, m);
  return g;
}

FrameDescription read_frame(ElementContext& c, const YAML::Node& node, std::size_t index) {
  FrameDescription f;
  f.where = c.diagnostics.at(node);
  const MapReader m(c.diagnostics, node, f.where, element_label(node, "frame", index),
                    {"name", "parent", kPoseKeys[0], kPoseKeys[1], kPoseKeys[2]});
  if (!m.is_map()) return f;
  read_and_register_name(m, c.names, f.name);
  f.pose.parent = m.string("parent").value_or("");
  f.pose.pose = read_pose_keys(m);
  f.pose.where = m.value_where("parent");
  return f;
}

}  // namespace centric::scene::detail
