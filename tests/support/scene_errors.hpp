// what() of the SceneError that parsing (or building the cell of) `text` as "t.yaml" throws; a
// test failure when it parses (builds).
#pragma once

#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace centric::test {

inline std::string errors_of(std::string_view text) {
  try {
    scene::parse_scene(text, "t.yaml");
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "parsed without error:\n" << text;
  return {};
}

inline std::string build_errors_of(std::string_view text) {
  try {
    const scene::SceneCell cell(scene::parse_scene(text, "t.yaml"));
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "built without error:\n" << text;
  return {};
}

}  // namespace centric::test
