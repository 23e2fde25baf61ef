// The task of a scene as commands: each step becomes the command a C++ program would build
// (MotionCommand, GripCommand, ReleaseCommand, WaitCommand, Sequence, Parallel), addressed to
// the objects and frames the step names.
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/world/frame_errors.hpp"
#include "centric/world/object_errors.hpp"
#include "internal/concat.hpp"
#include "scene/scene_problems.hpp"
#include "world/closest_name.hpp"

#include <algorithm>
#include <cstdio>
#include <type_traits>
#include <variant>

namespace centric::scene {
namespace {

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// " + offset (x, y, z) m, rpy (r, p, y) rad" for a goal offset from its target, "" for none.
std::string offset_text(const Pose& X) {
  if (X == Pose::identity()) return "";
  const auto& p = X.translation();
  const Eigen::Vector3d rpy = X.rpy();
  char buf[128];
  std::snprintf(buf, sizeof buf, " + offset (%g, %g, %g) m", p.x(), p.y(), p.z());
  std::string s = buf;
  if (!rpy.isZero(0.0)) {
    std::snprintf(buf, sizeof buf, ", rpy (%g, %g, %g) rad", rpy.x(), rpy.y(), rpy.z());
    s += buf;
  }
  return s;
}

const char* motion_name(MotionKindName k) {
  switch (k) {
    case MotionKindName::lin: return "lin";
    case MotionKindName::ptp: return "ptp";
    case MotionKindName::circ: return "circ";
  }
  return "?";
}

class TaskBuilder {
 public:
  TaskBuilder(SceneCell& scene, Problems& problems) : scene_(scene), problems_(problems) {}

  /// The command of `step` (null if it names something unknown) and its entries.
  CommandPtr build(const TaskStep& step, int depth, int parent, std::vector<TaskEntry>& entries) {
    const std::size_t me = entries.size();
    entries.push_back({nullptr, {}, step.where, depth, parent, false, {}});
    CommandPtr command = std::visit([&](const auto& s) { return make(s, entries, me); }, step.step);
    entries[me].command = command;
    return command;
  }

 private:
  // A handle on a frame by name: an object's own name addresses the object, "obj/frame" a frame.
  std::optional<CommandableObject> handle(const std::string& name, const SourceLocation& where) {
    Cell& cell = scene_.cell();
    try {
      if (name.find('/') == std::string::npos && scene_.world().find_object(name)) return cell.object(name);
      return cell.frame(name);
    } catch (const Error& e) {
      problems_.add(where, e.what());
      return std::nullopt;
    }
  }

  std::optional<CommandableObject> object_of_role(const std::string& name, const SourceLocation& where,
                                                  bool gripper) {
    const PhysicalObject* o = scene_.world().find_object(name);
    std::vector<std::string_view> candidates;
    for (const auto& e : scene_.objects())
      if ((e.role == SceneObjectRole::gripper) == gripper && (gripper || e.role == SceneObjectRole::workpiece))
        candidates.push_back(e.name);
    const bool is_gripper = o && scene_.cell().gripper(*o) != nullptr;
    if (!o || is_gripper != gripper || (!gripper && o->kind() != ObjectKind::Workpiece)) {
      problems_.add(where, internal::cat("'", name, "' is not a ", gripper ? "gripper" : "workpiece",
                                         " of this scene", internal::did_you_mean(name, candidates)));
      return std::nullopt;
    }
    return scene_.cell().object(*o);
  }

  CommandPtr make(const MoveStep& m, std::vector<TaskEntry>& entries, std::size_t me) {
    entries[me].text = internal::cat("move ", m.frame, " onto ", m.target, offset_text(m.offset),
                                     m.via.empty() ? "" : " via ", m.via, " (", motion_name(m.motion), ")");
    entries[me].with = m.with;
    if (!m.with.empty()) {
      bool known = false;
      std::vector<std::string_view> names;
      for (const auto& r : scene_.robots()) {
        known = known || r->name() == m.with;
        names.push_back(r->name());
      }
      if (!known)
        problems_.add(m.with_where, internal::cat("'with: ", m.with, "' names no robot of this scene",
                                                  internal::did_you_mean(m.with, names)));
    }
    const auto point = handle(m.frame, m.frame_where);
    const auto target = handle(m.target, m.target_where);
    std::optional<CommandableObject> via;
    if (m.motion == MotionKindName::circ) via = handle(m.via, m.via_where);
    if (!point || !target || (m.motion == MotionKindName::circ && !via)) return nullptr;
    MotionGoal goal = m.motion == MotionKindName::lin   ? lin(*target, m.offset)
                      : m.motion == MotionKindName::ptp ? ptp(*target, m.offset)
                                                        : circ(*via, *target, m.offset);
    const double blend = m.blend.value_or(scene_.description().control.blend);
    return MotionCommand::make(*point, goal.with_speed(m.speed).with_blend(blend).with_robot(m.with));
  }

  CommandPtr make(const GripStep& g, std::vector<TaskEntry>& entries, std::size_t me) {
    entries[me].text = g.gripper.empty() ? internal::cat("grip ", g.object)
                                         : internal::cat(g.gripper, " grips ", g.object.empty() ? "what is at its tcp" : g.object);
    if (!g.site.empty()) entries[me].text += internal::cat(" at ", g.site);
    if (!g.gripper.empty()) {
      const auto gripper = object_of_role(g.gripper, g.gripper_where, true);
      if (!g.object.empty() && !object_of_role(g.object, g.object_where, false)) return nullptr;
      if (!gripper) return nullptr;
      return GripCommand::make(*gripper, g.object, g.site);
    }
    const auto object = object_of_role(g.object, g.object_where, false);
    if (!object) return nullptr;
    return GripCommand::make(*object, {}, g.site);
  }

  CommandPtr make(const ReleaseStep& r, std::vector<TaskEntry>& entries, std::size_t me) {
    entries[me].text = internal::cat("release ", r.gripper.empty() ? r.object : r.gripper);
    if (!r.onto.empty()) entries[me].text += internal::cat(" onto ", r.onto);
    FrameId onto{};
    if (!r.onto.empty()) {
      const auto f = handle(r.onto, r.onto_where);
      if (!f) return nullptr;
      onto = f->frame_id();
    }
    const auto target = r.gripper.empty() ? object_of_role(r.object, r.object_where, false)
                                          : object_of_role(r.gripper, r.gripper_where, true);
    if (!target) return nullptr;
    return ReleaseCommand::make(*target, onto);
  }

  CommandPtr make(const WaitStep& w, std::vector<TaskEntry>& entries, std::size_t me) {
    entries[me].text = internal::cat("wait ", seconds_text(w.seconds));
    return WaitCommand::make(scene_.cell(), w.seconds);
  }

  CommandPtr make(const SequenceStep& s, std::vector<TaskEntry>& entries, std::size_t me) {
    entries[me].is_block = true;
    entries[me].text = internal::cat("sequence of ", std::to_string(s.steps.size()));
    auto children = build_all(s.steps, entries, me);
    return children ? Sequence::make(std::move(*children)) : nullptr;
  }

  CommandPtr make(const ParallelStep& p, std::vector<TaskEntry>& entries, std::size_t me) {
    entries[me].is_block = true;
    entries[me].text = internal::cat("parallel of ", std::to_string(p.steps.size()));
    auto children = build_all(p.steps, entries, me);
    if (children && !check_pieces_apart(p)) return nullptr;
    return children ? Parallel::make(std::move(*children)) : nullptr;
  }

  // The workpieces a step names as what it moves, grips or releases (a block's: its steps').
  void pieces_named(const TaskStep& step, std::vector<std::string>& out) const {
    const auto add = [&](const std::string& name) {
      const std::string owner = name.substr(0, name.find('/'));
      const PhysicalObject* o = scene_.world().find_object(owner);
      if (o && o->kind() == ObjectKind::Workpiece && std::find(out.begin(), out.end(), owner) == out.end())
        out.push_back(owner);
    };
    std::visit(
        [&](const auto& s) {
          using S = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<S, MoveStep>) add(s.frame);
          if constexpr (std::is_same_v<S, GripStep> || std::is_same_v<S, ReleaseStep>) add(s.object);
          if constexpr (std::is_same_v<S, SequenceStep> || std::is_same_v<S, ParallelStep>)
            for (const TaskStep& inner : s.steps) pieces_named(inner, out);
        },
        step.step);
  }

  // Two steps of one parallel block that act on the same piece would run at once (a release
  // while a move carries it, two moves of it): refused at the later one, naming both.
  bool check_pieces_apart(const ParallelStep& p) {
    bool ok = true;
    std::vector<std::pair<std::string, const TaskStep*>> seen;
    for (const TaskStep& step : p.steps) {
      std::vector<std::string> names;
      pieces_named(step, names);
      for (const std::string& name : names) {
        const auto earlier = std::find_if(seen.begin(), seen.end(), [&](const auto& e) { return e.first == name; });
        if (earlier != seen.end()) {
          problems_.add(step.where, internal::cat("this step and the one at line ", std::to_string(earlier->second->where.line),
                                                  " of one parallel block both act on ", name,
                                                  ": they would run at once; put them in a sequence"));
          ok = false;
        } else {
          seen.emplace_back(name, &step);
        }
      }
    }
    return ok;
  }

  std::optional<std::vector<CommandPtr>> build_all(const std::vector<TaskStep>& steps, std::vector<TaskEntry>& entries,
                                                   std::size_t me) {
    std::vector<CommandPtr> children;
    bool ok = true;
    const int depth = entries[me].depth + 1;
    for (const TaskStep& s : steps) {
      CommandPtr c = build(s, depth, static_cast<int>(me), entries);
      ok = ok && c != nullptr;
      children.push_back(std::move(c));
    }
    if (!ok) return std::nullopt;
    return children;
  }

  SceneCell& scene_;
  Problems& problems_;
};

}  // namespace

Task SceneCell::make_task() {
  Problems problems;
  TaskBuilder builder(*this, problems);
  Task task;
  std::vector<CommandPtr> top;
  bool ok = true;
  for (const TaskStep& step : description_.task) {
    CommandPtr c = builder.build(step, 0, -1, task.steps);
    ok = ok && c != nullptr;
    top.push_back(std::move(c));
  }
  // Every step that could not be built said why; the check keeps that promise honest.
  if (!ok && problems.size() == 0) problems.add(SourceLocation{description_.file, 0, 0}, "the task could not be built");
  problems.throw_if_any();
  task.root = Sequence::make(std::move(top));
  return task;
}

}  // namespace centric::scene
