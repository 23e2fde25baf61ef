// what() of the SceneError that building the cell of `text` (parsed as "t.yaml") throws: the
// problems found only with the models (files, frames, shapes); a test failure when it builds.
#pragma once

#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"

#include <gtest/gtest.h>

#include <string>

namespace centric::test {

inline std::string build_errors_of(const std::string& text) {
  try {
    scene::SceneCell cell(scene::parse_scene(text, "t.yaml"));
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "built without error:\n" << text;
  return {};
}

}  // namespace centric::test
