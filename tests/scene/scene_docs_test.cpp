// docs/scene-format.md stays true: every YAML scene it shows (a ```yaml block with a `scene:` key
// or a top-level list) parses and builds into a cell, and the complete example's task runs.
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace centric::scene {
namespace {

std::vector<std::string> yaml_blocks(const std::string& markdown) {
  std::vector<std::string> blocks;
  std::size_t at = 0;
  while ((at = markdown.find("```yaml\n", at)) != std::string::npos) {
    const std::size_t begin = at + 8;
    const std::size_t end = markdown.find("```", begin);
    if (end == std::string::npos) break;
    blocks.push_back(markdown.substr(begin, end - begin));
    at = end + 3;
  }
  return blocks;
}

TEST(SceneDocs, EveryExampleInTheFormatPageBuildsAndTheCompleteOneRuns) {
  std::ifstream in(std::string(CENTRIC_SOURCE_DIR) + "/docs/scene-format.md");
  ASSERT_TRUE(in) << "docs/scene-format.md";
  std::stringstream text;
  text << in.rdbuf();
  const auto blocks = yaml_blocks(text.str());
  ASSERT_GE(blocks.size(), 1u);
  int ran = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const std::string name = "scene-format.md block " + std::to_string(i + 1);
    SceneCell cell(parse_scene(blocks[i], name));
    Task task = cell.make_task();
    if (task.steps.empty()) continue;
    task.root->execute();
    ASSERT_EQ(task.root->wait(), CommandStatus::succeeded) << name << ": " << task.root->reason();
    ++ran;
  }
  EXPECT_GE(ran, 1);
}

TEST(SceneDocs, ConceptsPageShowsTheStackingTask) {
  std::ifstream in(std::string(CENTRIC_SOURCE_DIR) + "/docs/concepts.md");
  std::stringstream text;
  text << in.rdbuf();
  const auto blocks = yaml_blocks(text.str());
  ASSERT_EQ(blocks.size(), 1u);
  // The concepts page quotes the stacking task's first step; the task file must still say it.
  std::ifstream scene(std::string(CENTRIC_SOURCE_DIR) + "/scenes/tasks/stacking.yaml");
  std::stringstream scene_text;
  scene_text << scene.rdbuf();
  EXPECT_NE(scene_text.str().find("- move: {frame: box1/bottom, onto: box2/top}"), std::string::npos);
  EXPECT_NE(blocks[0].find("- move: {frame: box1/bottom, onto: box2/top}"), std::string::npos);
}

}  // namespace
}  // namespace centric::scene
