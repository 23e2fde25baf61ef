// Names in scene files. Robots, grippers, objects and scene frames share one namespace (they all
// become frames of one frame graph); extra frames of an object share the object's namespace with
// its built-in frames. Names become parts of frame-graph names "<object>/<frame>", hence no '/'.
#pragma once

#include "centric/scene/scene_description.hpp"
#include "scene/yaml_reader.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace centric::scene::detail {

/// "base" and the frames every workpiece of that shape has (Workpiece::solid), in its order; a
/// mesh's are a box's (its grip frames where the mesh has them).
const std::vector<std::string_view>& workpiece_builtin_frames(WorkpieceDescription::Shape shape);

class NameRegistry {
 public:
  /// `noun` and `scope` phrase the messages: "duplicate <noun> 'x'<scope> (first defined at ..)";
  /// `reserved` names are refused with `reserved_note` as the reason.
  NameRegistry(std::string noun, std::string scope, std::vector<std::string_view> reserved, std::string reserved_note);
  /// Reports a duplicate or reserved name; false then.
  bool add(Diagnostics& diagnostics, const std::string& name, const SourceLocation& where);

 private:
  std::string noun_, scope_;
  std::vector<std::string_view> reserved_;
  std::string reserved_note_;
  std::map<std::string, SourceLocation, std::less<>> first_;
};

/// The required `name` of `m`: non-empty, without '/'. `where` gets the value's location.
std::optional<std::string> read_name(const MapReader& m, SourceLocation& where);
/// read_name, then adds it to `names`; `name` is left as is when there is none.
void read_and_register_name(const MapReader& m, NameRegistry& names, std::string& name);

}  // namespace centric::scene::detail
