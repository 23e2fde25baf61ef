#include "scene/scene_names.hpp"

#include "centric/world/workpiece.hpp"
#include "internal/concat.hpp"

namespace centric::scene::detail {

using internal::cat;

namespace {

std::vector<std::string> frame_names_of(const ObjectDescription& d) {
  std::vector<std::string> names{"base"};
  for (const NamedFrame& f : d.frames) names.push_back(f.name);
  return names;
}

std::vector<std::string_view> views_of(const std::vector<std::string>& names) {
  return {names.begin(), names.end()};
}

}  // namespace

const std::vector<std::string_view>& workpiece_builtin_frames(WorkpieceDescription::Shape shape) {
  // The names do not depend on the dimensions; views into storage that lives as long as the program.
  static const std::vector<std::string> box_names = frame_names_of(Workpiece::box("b", {1, 1, 1}, 1));
  static const std::vector<std::string> cylinder_names = frame_names_of(Workpiece::cylinder("c", 1, 1, 1));
  static const std::vector<std::string_view> box = views_of(box_names);
  static const std::vector<std::string_view> cylinder = views_of(cylinder_names);
  // A mesh's are a box's: which grip frames it has depends on the file, its reserved names do not.
  return shape == WorkpieceDescription::Shape::cylinder ? cylinder : box;
}

NameRegistry::NameRegistry(std::string noun, std::string scope, std::vector<std::string_view> reserved,
                           std::string reserved_note)
    : noun_(std::move(noun)),
      scope_(std::move(scope)),
      reserved_(std::move(reserved)),
      reserved_note_(std::move(reserved_note)) {}

bool NameRegistry::add(Diagnostics& diagnostics, const std::string& name, const SourceLocation& where) {
  for (std::string_view r : reserved_) {
    if (r == name) {
      diagnostics.error(where, cat(noun_, " ", quoted(name), scope_, " is reserved (", reserved_note_, ")"));
      return false;
    }
  }
  const auto [it, inserted] = first_.emplace(name, where);
  if (inserted) return true;
  diagnostics.error(
      where, cat("duplicate ", noun_, " ", quoted(name), scope_, " (first defined at ", it->second.to_string(), ")"));
  return false;
}

std::optional<std::string> read_name(const MapReader& m, SourceLocation& where) {
  where = m.value_where("name");
  if (!m.require("name")) return std::nullopt;
  std::optional<std::string> name = m.string("name");
  if (!name) return std::nullopt;
  if (name->empty()) {
    m.diagnostics().error(where, cat("'name' of ", m.what(), " must not be empty"));
    return std::nullopt;
  }
  if (name->find('/') != std::string::npos) {
    m.diagnostics().error(
        where, cat("'name' of ", m.what(), " must not contain '/' (it separates object and frame in frame names)"));
    return std::nullopt;
  }
  return name;
}

void read_and_register_name(const MapReader& m, NameRegistry& names, std::string& name) {
  SourceLocation where;
  if (auto n = read_name(m, where)) {
    name = *n;
    names.add(m.diagnostics(), name, where);
  }
}

}  // namespace centric::scene::detail
