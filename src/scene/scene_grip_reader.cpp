#include "scene/scene_grip_reader.hpp"
#include "scene/scene_pose_reader.hpp"

#include "centric/world/grip_frame_check.hpp"
#include "centric/world/workpiece.hpp"
#include "internal/concat.hpp"

#include <algorithm>
#include <map>
#include <optional>

namespace centric::scene::detail {

using internal::cat;

namespace {

// `tools: vacuum`, `tools: parallel_jaw` or a list of both.
std::vector<GripperKindName> read_tools(const MapReader& m) {
  Diagnostics& d = m.diagnostics();
  std::vector<GripperKindName> tools;
  if (!m.require("tools")) return tools;
  const YAML::Node& value = *m.find("tools");
  std::vector<YAML::Node> items;
  if (value.IsSequence())
    for (std::size_t i = 0; i < value.size(); ++i) items.push_back(value[i]);
  else
    items.push_back(value);
  const auto bad = [&](const YAML::Node& n) {
    d.error(n.IsNull() ? m.value_where("tools") : d.at(n),
            cat("'tools' of ", m.what(), " must be vacuum, parallel_jaw or a list of them, got ", describe(n)));
  };
  if (items.empty()) bad(value);
  for (const YAML::Node& n : items) {
    const std::string word = n.IsScalar() ? n.Scalar() : std::string();
    GripperKindName kind;
    if (word == "vacuum")
      kind = GripperKindName::vacuum;
    else if (word == "parallel_jaw")
      kind = GripperKindName::parallel_jaw;
    else {
      bad(n);
      continue;
    }
    if (std::find(tools.begin(), tools.end(), kind) != tools.end())
      d.error(d.at(n), cat("'tools' of ", m.what(), " names ", word, " twice"));
    else
      tools.push_back(kind);
  }
  return tools;
}

// `jaw_width`: required where parallel jaws may take the site, meaningless elsewhere.
void read_jaw_width(const MapReader& m, GripDescription& g) {
  const bool jaws = std::find(g.tools.begin(), g.tools.end(), GripperKindName::parallel_jaw) != g.tools.end();
  if (jaws) {
    if (!m.has("jaw_width"))
      m.diagnostics().error(m.where(), cat(m.what(), " takes parallel jaws but has no 'jaw_width' (the width they "
                                                     "close over along the grip frame's y [m])"));
    g.jaw_width = m.number("jaw_width", Range::positive).value_or(0.0);
  } else if (m.has("jaw_width") && !g.tools.empty()) {
    m.diagnostics().error(m.value_where("jaw_width"),
                          cat("'jaw_width' of ", m.what(), " is for parallel jaws, and its tools are vacuum only"));
  }
}

std::optional<Shape> shape_of(const WorkpieceDescription& w) {
  if (w.shape == WorkpieceDescription::Shape::box) return Box{w.size};
  if (w.shape == WorkpieceDescription::Shape::cylinder) return Cylinder{w.radius, w.length};
  return std::nullopt;
}

// The piece's frames placed in its base frame, as far as they can be: the built-in ones and the
// `frames:` whose parents are known by then (the others are reported when the cell is built).
std::map<std::string, Pose, std::less<>> frames_in_base(const WorkpieceDescription& w, const Shape& shape) {
  std::map<std::string, Pose, std::less<>> frames{{"base", Pose::identity()}};
  for (const NamedFrame& f : Workpiece::solid(w.name.empty() ? "w" : w.name, shape, 1.0).frames)
    frames.emplace(f.name, std::get<FixedRelation>(f.relation).X_PF);
  for (const ObjectFrameDescription& f : w.frames) {
    const auto parent = frames.find(f.parent.empty() ? "base" : f.parent);
    if (parent != frames.end()) frames.emplace(f.name, parent->second * f.pose);
  }
  return frames;
}

// The grip's parent names a frame of the piece, and the grip frame is one (grip_frame_check.hpp).
void check_placement(Diagnostics& d, const MapReader& m, const WorkpieceDescription& w, const GripDescription& g,
                     std::map<std::string, Pose, std::less<>>& frames, const std::optional<Shape>& shape) {
  const std::string parent = g.parent.empty() ? "base" : g.parent;
  const auto it = frames.find(parent);
  if (it == frames.end()) {
    const bool listed = std::any_of(w.frames.begin(), w.frames.end(), [&](const auto& f) { return f.name == parent; }) ||
                        std::any_of(w.grips.begin(), w.grips.end(), [&](const auto& o) { return o.name == parent; });
    if (!listed)
      d.error(m.value_where("parent"), cat("'parent' of ", m.what(), " is ", quoted(parent),
                                           ", which is not a frame of workpiece ", quoted(w.name)));
    return;  // a frame whose own parent is unknown: reported where the cell is built
  }
  const Pose X_B_grip = it->second * g.pose;
  if (shape) {
    if (const std::string why = grip_frame_problem(*shape, X_B_grip); !why.empty())
      d.error(m.where(), cat(m.what(), " is no grip frame: ", why));
  }
  frames.emplace(g.name, X_B_grip);
}

}  // namespace

void read_workpiece_grips(const MapReader& object, NameRegistry& local, WorkpieceDescription& w, bool shape_known) {
  Diagnostics& d = object.diagnostics();
  if (auto derived = object.string("derived_grips")) {
    if (*derived == "true" || *derived == "false")
      w.derived_grips = *derived == "true";
    else
      d.error(object.value_where("derived_grips"), cat("'derived_grips' of ", object.what(),
                                                       " must be true or false, got ",
                                                       describe(*object.find("derived_grips"))));
  }
  const auto items = object.list("grips");
  if (!w.derived_grips && (!items || items->empty()))
    d.error(object.value_where("derived_grips"), cat(object.what(), " has 'derived_grips: false' and no 'grips': ",
                                                     "nothing could take it"));
  if (!items) return;
  const std::optional<Shape> shape = shape_known ? shape_of(w) : std::nullopt;
  auto frames = shape ? frames_in_base(w, *shape) : std::map<std::string, Pose, std::less<>>{};
  for (std::size_t i = 0; i < items->size(); ++i) {
    const YAML::Node& node = (*items)[i];
    GripDescription g;
    g.where = d.at(node);
    const MapReader m(d, node, g.where, cat(element_label(node, "grip", i), " of ", object.what()),
                      {"name", "parent", kPoseKeys[0], kPoseKeys[1], kPoseKeys[2], "tools", "jaw_width"});
    if (!m.is_map()) continue;
    SourceLocation name_where;
    bool named = false;
    if (auto name = read_name(m, name_where)) {
      g.name = *name;
      named = local.add(d, g.name, name_where);
    }
    g.parent = m.string("parent").value_or("");
    if (g.parent == "base") g.parent.clear();
    g.pose = read_pose_keys(m);
    g.tools = read_tools(m);
    read_jaw_width(m, g);
    if (named && shape) check_placement(d, m, w, g, frames, shape);
    w.grips.push_back(std::move(g));
  }
}

}  // namespace centric::scene::detail
