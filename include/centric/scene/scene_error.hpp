// SceneError: what is wrong with a scene file, as a list of diagnostics (several at once where
// the checks can go on), each with file, line and column and what was expected. what() holds
// them one per line, compiler style: "scenes/x.yaml:12:7: error: unknown key 'sise' in
// workpiece 'box1' (expected one of: name, size, mass, pose, held_by, frames)".
#pragma once

#include "centric/error.hpp"
#include "centric/scene/scene_description.hpp"

#include <string>
#include <vector>

namespace centric::scene {

struct Diagnostic {
  SourceLocation where;
  std::string message;
  /// "file:line:col: error: message".
  std::string to_string() const;
};

class SceneError : public Error {
 public:
  explicit SceneError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace centric::scene
