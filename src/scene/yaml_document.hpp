// Loading the one YAML document of a scene file. Not YAML::LoadAll: yaml-cpp 0.7's LoadAll
// loops forever, allocating, when a document does not consume its first token (a stray ','
// at the top level, "{a: 1}, b"; found by fuzz/scene_parser_fuzz). Instead the first document
// is loaded with YAML::Load and a second pass, stopped after two documents, counts them.
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <string>

namespace centric::scene::detail {

struct YamlDocument {
  YAML::Node root;    // the first document (null when there is none)
  int documents = 0;  // 0, 1 or 2 (2: two or more)
  YAML::Mark second;  // where the second one starts
};

/// Throws yaml-cpp's ParserException (DeepRecursion on too deep nesting) on bad YAML.
YamlDocument load_yaml_document(const std::string& text);

}  // namespace centric::scene::detail
