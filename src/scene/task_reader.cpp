#include "scene/task_reader.hpp"

#include "scene/scene_pose_reader.hpp"

#include "internal/concat.hpp"
#include "centric/name_text.hpp"

#include <optional>

namespace centric::scene::detail {

using internal::cat;

namespace {

const std::vector<std::string_view> kStepKinds = {"move", "grip", "release", "wait", "sequence", "parallel"};

class TaskReader {
 public:
  explicit TaskReader(Diagnostics& d) : d_(d) {}

  // The items of a step list at `path` ("task", "task[2].sequence") at nesting `depth` (1: top).
  std::vector<TaskStep> steps(const YAML::Node& list, const std::string& path, int depth) {
    std::vector<TaskStep> out;
    std::size_t i = 0;
    for (const YAML::Node& item : list) {
      if (++count_ > kMaxTaskSteps) {
        d_.error(d_.at(item), cat("the task has more than ", std::to_string(kMaxTaskSteps), " steps"));
        throw TooManyErrors{};  // the rest would only repeat this
      }
      if (auto s = step(item, cat(path, "[", std::to_string(i++), "]"), depth)) out.push_back(std::move(*s));
    }
    return out;
  }

 private:
  std::optional<TaskStep> step(const YAML::Node& node, const std::string& path, int depth) {
    const SourceLocation where = d_.at(node);
    if (!node.IsMap() || node.size() != 1) {
      std::string got = describe(node);
      if (node.IsMap()) {
        got = node.size() == 0 ? std::string("no key") : cat(std::to_string(node.size()), " keys");
      }
      d_.error(where, cat("task step ", path, " must be a mapping with exactly one key (one of: ", join(kStepKinds),
                          "), got ", got));
      return std::nullopt;
    }
    const auto kv = *node.begin();
    const YAML::Node& key = kv.first;
    const YAML::Node& value = kv.second;
    const SourceLocation value_where = d_.at(value.IsNull() ? key : value);
    const std::string kind = key.IsScalar() ? key.Scalar() : std::string();
    TaskStep t;
    t.where = where;
    if (kind == "move") {
      t.step = move(MapReader(d_, value, value_where, cat("move at ", path),
                              {"frame", "onto", "to", "motion", "via", "offset", "speed", "blend", "with"}));
    } else if (kind == "grip") {
      t.step = grip(value, value_where, path);
    } else if (kind == "release") {
      t.step = release(value, value_where, path);
    } else if (kind == "wait") {
      t.step = WaitStep{read_number(d_, value, value_where, cat("'wait' at ", path), Range::duration).value_or(0)};
    } else if (kind == "sequence" || kind == "parallel") {
      std::vector<TaskStep> children = nested(value, value_where, cat(path, ".", kind), depth);
      if (kind == "sequence")
        t.step = SequenceStep{std::move(children)};
      else
        t.step = ParallelStep{std::move(children)};
    } else {
      d_.error(d_.at(key), cat("unknown task step ", key.IsScalar() ? quoted(kind) : describe(key), " at ", path,
                               " (expected one of: ", join(kStepKinds), ")"));
      return std::nullopt;
    }
    return t;
  }

  std::vector<TaskStep> nested(const YAML::Node& value, const SourceLocation& where, const std::string& path,
                               int depth) {
    if (!value.IsSequence()) {
      d_.error(where, cat(quoted(path), " must be a list of steps, got ", describe(value)));
      return {};
    }
    if (value.size() == 0) {
      d_.error(where, cat(quoted(path), " must not be empty"));
      return {};
    }
    if (depth >= kMaxTaskDepth) {
      d_.error(where,
               cat("task steps at ", path, " are nested deeper than ", std::to_string(kMaxTaskDepth), " levels"));
      return {};
    }
    return steps(value, path, depth + 1);
  }

  MoveStep move(const MapReader& m) {
    MoveStep s;
    if (!m.is_map()) return s;
    if (m.require("frame")) s.frame = m.string("frame").value_or("");
    s.frame_where = m.value_where("frame");
    if (m.exclusive("onto", "to") && !m.has("onto") && !m.has("to"))
      d_.error(m.where(), cat(m.what(), " has neither 'onto' nor 'to' (give one)"));
    const char* target_key = m.has("to") ? "to" : "onto";
    s.target = m.string(target_key).value_or("");
    s.target_where = m.value_where(target_key);
    bool motion_known = !m.has("motion");  // an unknown motion says nothing about `via`
    if (auto motion = m.string("motion")) {
      motion_known = true;
      if (*motion == "lin")
        s.motion = MotionKindName::lin;
      else if (*motion == "ptp")
        s.motion = MotionKindName::ptp;
      else if (*motion == "circ")
        s.motion = MotionKindName::circ;
      else {
        motion_known = false;
        d_.error(m.value_where("motion"),
                 cat("'motion' of ", m.what(), " must be one of: lin, ptp, circ, got ", describe(*m.find("motion"))));
      }
    }
    const bool circ = s.motion == MotionKindName::circ;
    if (motion_known && circ && !m.has("via")) d_.error(m.where(), cat(m.what(), " is a circ motion but has no 'via'"));
    if (motion_known && !circ && m.has("via"))
      d_.error(m.value_where("via"), cat("'via' of ", m.what(), " needs 'motion: circ'"));
    s.via = m.string("via").value_or("");
    s.via_where = m.value_where("via");
    s.offset = read_pose(m, "offset").value_or(s.offset);
    s.speed = m.number("speed", Range::speed).value_or(s.speed);
    s.blend = m.number("blend", Range::distance);
    s.with = m.string("with").value_or("");
    s.with_where = m.value_where("with");
    return s;
  }

  // A step's object given as the value itself: a name, printable text as MapReader's strings.
  std::string scalar_name(const YAML::Node& value, const SourceLocation& where, const std::string& what) {
    if (auto why = name_text_problem(value.Scalar())) {
      d_.error(where, cat(what, " ", quoted(value.Scalar()), " ", *why));
      return {};
    }
    return value.Scalar();
  }

  GripStep grip(const YAML::Node& value, const SourceLocation& where, const std::string& path) {
    GripStep s;
    if (value.IsScalar()) {  // grip: box1
      s.object = scalar_name(value, where, cat("'grip' at ", path));
      s.object_where = where;
      return s;
    }
    const MapReader m(d_, value, where, cat("grip at ", path), {"object", "gripper", "site"});
    if (!m.is_map()) return s;
    if (!m.has("object") && !m.has("gripper"))
      d_.error(m.where(), cat(m.what(), " has neither 'object' nor 'gripper' (give at least one)"));
    s.object = m.string("object").value_or("");
    s.gripper = m.string("gripper").value_or("");
    s.site = m.string("site").value_or("");
    s.object_where = m.value_where("object");
    s.gripper_where = m.value_where("gripper");
    return s;
  }

  ReleaseStep release(const YAML::Node& value, const SourceLocation& where, const std::string& path) {
    ReleaseStep s;
    if (value.IsScalar()) {  // release: box1
      s.object = scalar_name(value, where, cat("'release' at ", path));
      s.object_where = where;
      return s;
    }
    const MapReader m(d_, value, where, cat("release at ", path), {"object", "gripper", "onto"});
    if (!m.is_map()) return s;
    if (!m.has("object") && !m.has("gripper"))
      d_.error(m.where(), cat(m.what(), " has neither 'object' nor 'gripper' (give at least one)"));
    s.object = m.string("object").value_or("");
    s.gripper = m.string("gripper").value_or("");
    s.onto = m.string("onto").value_or("");
    s.object_where = m.value_where("object");
    s.gripper_where = m.value_where("gripper");
    s.onto_where = m.value_where("onto");
    return s;
  }

  Diagnostics& d_;
  std::size_t count_ = 0;
};

}  // namespace

std::vector<TaskStep> read_task(Diagnostics& diagnostics, const YAML::Node& node, const SourceLocation& where) {
  if (node.IsNull()) return {};
  if (!node.IsSequence()) {
    diagnostics.error(where, cat("'task' must be a list of steps, got ", describe(node)));
    return {};
  }
  return TaskReader(diagnostics).steps(node, "task", 1);
}

}  // namespace centric::scene::detail
