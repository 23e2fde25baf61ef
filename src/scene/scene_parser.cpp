// parse_scene: YAML text to a SceneDescription, every problem reported at once.
#include "centric/scene/scene_parser.hpp"

#include "centric/scene/scene_error.hpp"
#include "internal/concat.hpp"
#include "scene/scene_element_readers.hpp"
#include "scene/scene_pose_reader.hpp"
#include "scene/task_reader.hpp"
#include "scene/yaml_document.hpp"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace centric::scene {

using detail::Diagnostics;
using detail::MapReader;
using detail::Range;
using detail::describe;
using internal::cat;

namespace {

const std::vector<std::string_view> kTopLevelKeys = {"scene",      "description", "control",   "robots", "grippers",
                                                     "workpieces", "fixtures",    "obstacles", "frames", "task",
                                                     "task_file", "collisions", "timeline"};

void read_control(const MapReader& top, ControlDescription& control) {
  const YAML::Node* node = top.find("control");
  if (!node || node->IsNull()) return;
  const MapReader m(top.diagnostics(), *node, top.value_where("control"), "'control'",
                    {"cycle", "following_error_limit", "blend"});
  control.cycle = m.number("cycle", Range::cycle).value_or(control.cycle);
  control.following_error_limit =
      m.number("following_error_limit", Range::following_error).value_or(control.following_error_limit);
  control.blend = m.number("blend", Range::distance).value_or(control.blend);
}

void read_collisions(const MapReader& top, CollisionsDescription& collisions) {
  const YAML::Node* node = top.find("collisions");
  collisions.where = top.value_where("collisions");
  if (!node || node->IsNull()) return;
  Diagnostics& d = top.diagnostics();
  const MapReader m(d, *node, collisions.where, "'collisions'",
                    {"policy", "line_detours", "detour_approach", "max_move", "planning_time", "planning_checks",
                     "clearance"});
  if (auto policy = m.string("policy")) {
    if (*policy == "off")
      collisions.policy = CollisionPolicy::off;
    else if (*policy == "check")
      collisions.policy = CollisionPolicy::check;
    else if (*policy == "plan")
      collisions.policy = CollisionPolicy::plan;
    else
      d.error(m.value_where("policy"), cat("'policy' of 'collisions' must be one of: off, check, plan, got ",
                                            describe(*m.find("policy"))));
  }
  if (auto detours = m.string("line_detours")) {
    if (*detours == "true" || *detours == "false")
      collisions.line_detours = *detours == "true";
    else
      d.error(m.value_where("line_detours"),
              cat("'line_detours' of 'collisions' must be true or false, got ", describe(*m.find("line_detours"))));
  }
  collisions.detour_approach = m.number("detour_approach", Range::length).value_or(collisions.detour_approach);
  collisions.max_move = m.number("max_move", Range::max_move).value_or(collisions.max_move);
  collisions.planning_time = m.number("planning_time", Range::planning_time).value_or(collisions.planning_time);
  if (auto checks = m.number("planning_checks", Range::positive)) {
    if (*checks != std::floor(*checks) || *checks > 1e12)
      d.error(m.value_where("planning_checks"),
              cat("'planning_checks' of 'collisions' must be a whole number, got ", describe(*m.find("planning_checks"))));
    else
      collisions.planning_checks = static_cast<long>(*checks);
  }
  collisions.clearance = m.number("clearance", Range::distance).value_or(collisions.clearance);
}

TimelineEvent read_event(detail::ElementContext& c, const YAML::Node& node, std::size_t index) {
  TimelineEvent e;
  Diagnostics& d = c.diagnostics;
  e.where = d.at(node);
  const MapReader m(d, node, e.where, cat("timeline entry ", std::to_string(index + 1)),
                    {"at", "add_obstacle", "move_obstacle", "remove_obstacle"});
  if (!m.is_map()) return e;
  if (m.require("at")) e.at = m.number("at", Range::duration).value_or(0.0);
  const std::vector<std::string_view> kinds{"add_obstacle", "move_obstacle", "remove_obstacle"};
  int given = 0;
  for (std::string_view k : kinds) given += m.has(k) ? 1 : 0;
  if (given != 1) {
    d.error(e.where, cat(m.what(), " needs exactly one of ", detail::join(kinds)));
    return e;
  }
  if (const YAML::Node* add = m.find("add_obstacle")) {
    e.kind = TimelineEvent::Kind::add_obstacle;
    e.obstacle = read_fixture(c, *add, index, true);
    e.name = e.obstacle.name;
    e.name_where = e.obstacle.where;
  } else if (const YAML::Node* move = m.find("move_obstacle")) {
    e.kind = TimelineEvent::Kind::move_obstacle;
    const MapReader mm(d, *move, m.value_where("move_obstacle"), cat("'move_obstacle' of ", m.what()), {"name", "pose"});
    if (mm.require("name")) e.name = mm.string("name").value_or("");
    e.name_where = mm.value_where("name");
    if (mm.require("pose")) {
      if (auto pose = detail::read_placement(mm, "pose")) e.pose = *pose;
    }
  } else {
    e.kind = TimelineEvent::Kind::remove_obstacle;
    e.name = m.string("remove_obstacle").value_or("");
    e.name_where = m.value_where("remove_obstacle");
  }
  return e;
}

// Calls read(item, index) for each item of the list `key`.
template <class Read>
void for_each_item(const MapReader& top, std::string_view key, Read read) {
  const auto items = top.list(key);
  if (!items) return;
  for (std::size_t i = 0; i < items->size(); ++i) read((*items)[i], i);
}

void read_top_level(const MapReader& top, const std::string& file, SceneDescription& scene) {
  Diagnostics& d = top.diagnostics();
  detail::NameRegistry names("name", "", {"world"}, "the world frame");
  detail::ElementContext c{d, names, std::filesystem::path(file).parent_path().string()};
  // Sections in file order, so that "first defined at" points up the file.
  for (std::string_view key : top.keys()) {
    if (key == "scene") {
      if (auto name = top.string("scene")) {
        // It names the default output folder (out/<scene>): a name, not a path.
        const bool control = std::any_of(name->begin(), name->end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20; });
        if (name->empty() || *name == "." || *name == ".." || name->find('/') != std::string::npos || control)
          d.error(top.value_where("scene"),
                  cat("'scene' must be a name (it names the output folder out/<scene>): not empty, not '.' or '..', "
                      "without '/' or control characters, got ", detail::quoted(*name)));
        else
          scene.name = *name;
      }
    } else if (key == "description") {
      if (auto text = top.string("description")) scene.description = *text;
    } else if (key == "control") {
      read_control(top, scene.control);
    } else if (key == "collisions") {
      read_collisions(top, scene.collisions);
    } else if (key == "robots") {
      for_each_item(top, key, [&](const YAML::Node& n, std::size_t i) { scene.robots.push_back(read_robot(c, n, i)); });
    } else if (key == "grippers") {
      for_each_item(top, key,
                    [&](const YAML::Node& n, std::size_t i) { scene.grippers.push_back(read_gripper(c, n, i)); });
    } else if (key == "workpieces") {
      for_each_item(top, key,
                    [&](const YAML::Node& n, std::size_t i) { scene.workpieces.push_back(read_workpiece(c, n, i)); });
    } else if (key == "fixtures" || key == "obstacles") {
      const bool obstacle = key == "obstacles";
      for_each_item(top, key, [&](const YAML::Node& n, std::size_t i) {
        scene.fixtures.push_back(read_fixture(c, n, i, obstacle));
      });
    } else if (key == "timeline") {
      for_each_item(top, key, [&](const YAML::Node& n, std::size_t i) { scene.timeline.push_back(read_event(c, n, i)); });
    } else if (key == "frames") {
      for_each_item(top, key, [&](const YAML::Node& n, std::size_t i) { scene.frames.push_back(read_frame(c, n, i)); });
    } else if (key == "task") {
      top.exclusive("task", "task_file");
      scene.task = detail::read_task(d, *top.find("task"), top.value_where("task"));
    } else if (key == "task_file") {
      if (auto path = top.string("task_file"); path && path->empty()) {
        d.error(top.value_where("task_file"), "'task_file' of the scene must not be empty");
      } else if (path) {
        scene.task_file = *path;
        scene.task_file_where = top.value_where("task_file");
        const std::filesystem::path p(*path);
        scene.task_file_resolved = p.is_absolute() ? p.string() : (std::filesystem::path(c.scene_directory) / p).string();
      }
    }
  }
}

void read_scene(Diagnostics& d, std::string_view text, const std::string& file, SceneDescription& scene) {
  detail::YamlDocument document;
  try {
    document = detail::load_yaml_document(std::string(text));
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp 0.7 bounds its own recursion (500 levels), so deep input needs no pre-scan here.
    d.error(d.at(e.mark), "YAML nested too deeply");
    return;
  } catch (const YAML::ParserException& e) {
    d.error(d.at(e.mark), cat("YAML syntax error: ", e.msg));
    return;
  }
  if (document.documents == 0) {
    d.error(d.whole_file(),
            cat("the scene file is empty (expected a mapping with keys: ", detail::join(kTopLevelKeys), ")"));
    return;
  }
  if (document.documents > 1) {
    d.error(d.at(document.second),
            "a second YAML document or stray text after the first (a scene file holds one document)");
  }
  const MapReader top(d, document.root, d.at(document.root), "the scene", kTopLevelKeys);
  if (!top.is_map()) return;
  for (std::string_view key : top.keys()) scene.top_level_keys.emplace_back(std::string(key), top.value_where(key));
  read_top_level(top, file, scene);
}

}  // namespace

SceneDescription parse_scene(std::string_view text, const std::string& file) {
  Diagnostics d(file);
  SceneDescription scene;
  scene.file = file;
  scene.name = std::filesystem::path(file).stem().string();
  try {
    read_scene(d, text, file, scene);
  } catch (const detail::TooManyErrors&) {
    // the diagnostics say why
  } catch (const YAML::Exception& e) {  // the readers use no throwing accessors; a safety net
    d.final_error(d.at(e.mark), cat("internal error reading YAML: ", e.msg));
  }
  if (d.any()) throw SceneError(d.take());
  return scene;
}

}  // namespace centric::scene
