#include "centric/scene/scene_error.hpp"

namespace centric::scene {

std::string SourceLocation::to_string() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Diagnostic::to_string() const {
  std::string s = where.to_string();
  s += s.empty() ? "error: " : ": error: ";
  s += message;
  return s;
}

namespace {
std::string join(const std::vector<Diagnostic>& diagnostics) {
  std::string s;
  for (const auto& d : diagnostics) {
    if (!s.empty()) s += '\n';
    s += d.to_string();
  }
  return s.empty() ? std::string("scene error") : s;
}
}  // namespace

SceneError::SceneError(std::vector<Diagnostic> diagnostics)
    : Error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace centric::scene
