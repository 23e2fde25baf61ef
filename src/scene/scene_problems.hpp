// Problems: diagnostics collected while a scene is checked, thrown together as one SceneError.
#pragma once

#include "centric/scene/scene_error.hpp"

#include <string>
#include <vector>

namespace centric::scene {

class Problems {
 public:
  void add(const SourceLocation& where, std::string message) { list_.push_back({where, std::move(message)}); }
  std::size_t size() const { return list_.size(); }
  void throw_if_any() {
    if (!list_.empty()) throw SceneError(std::move(list_));
  }

 private:
  std::vector<Diagnostic> list_;
};

}  // namespace centric::scene
