// what() of the SceneError that parsing `text` as "t.yaml" throws; a test failure when it parses.
#pragma once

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

}  // namespace centric::test
