// load_scene: a scene file and the task files it names, each read only if it is a regular file
// of a bounded size, task files followed to a bounded depth and a cycle among them named.
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_limits.hpp"
#include "centric/scene/scene_parser.hpp"
#include "internal/concat.hpp"
#include "scene/scene_files.hpp"

#include <algorithm>
#include <filesystem>

namespace centric::scene {

using internal::cat;

namespace {

namespace fs = std::filesystem;

// The files being loaded, the scene first, each as one canonical path.
using Chain = std::vector<fs::path>;

fs::path identity(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(path, ec);
  return ec ? fs::path(path).lexically_normal() : p;
}

// "a.yaml -> b.yaml -> a.yaml", relative to the scene's folder.
std::string chain_text(const Chain& chain) {
  const fs::path base = chain.front().parent_path();
  std::string s;
  for (const fs::path& p : chain) s += cat(s.empty() ? "" : " -> ", p.lexically_proximate(base).string());
  return s;
}

SceneError error_at(const SourceLocation& where, std::string message) {
  std::vector<Diagnostic> diagnostics(1);
  diagnostics[0].where = where;
  diagnostics[0].message = std::move(message);
  return SceneError(std::move(diagnostics));
}

SceneDescription load_file(const std::string& path, const Chain& chain);

// The task of `scene.task_file`: a file of the scene format that holds only a task (itself
// perhaps as a task_file).
std::vector<TaskStep> load_task_file(const SceneDescription& scene, const Chain& chain) {
  const std::string named = cat("task_file '", scene.task_file, "'");
  Chain next = chain;
  next.push_back(identity(scene.task_file_resolved));
  if (std::find(chain.begin(), chain.end(), next.back()) != chain.end())
    throw error_at(scene.task_file_where, cat(named, " makes a cycle: ", chain_text(next)));
  if (static_cast<int>(chain.size()) > kMaxTaskFileDepth)
    throw error_at(scene.task_file_where, cat(named, " nests too deeply: task files nest at most ",
                                              std::to_string(kMaxTaskFileDepth), " below the scene (",
                                              chain_text(next), ")"));
  SceneDescription tasks;
  try {
    tasks = load_file(scene.task_file_resolved, next);
  } catch (const SceneError& e) {
    // Say which scene asked for it when the file itself cannot be read.
    std::vector<Diagnostic> diagnostics = e.diagnostics();
    if (diagnostics.size() == 1 && diagnostics[0].where.line == 0)
      diagnostics[0] = {scene.task_file_where, cat(named, ": ", diagnostics[0].message)};
    throw SceneError(std::move(diagnostics));
  }
  // Anything else would be dropped without a word: the cell and its settings are the scene's.
  std::vector<Diagnostic> extra;
  for (const auto& [key, where] : tasks.top_level_keys)
    if (key != "task" && key != "task_file" && key != "description")
      extra.push_back({where, cat("'", key, "' in a task file (", named, " of ", scene.file,
                                  "): a task file holds only 'task' or 'task_file' (and 'description'); '", key,
                                  "' belongs in the scene")});
  if (!extra.empty()) throw SceneError(std::move(extra));
  return tasks.task;
}

SceneDescription load_text(std::string_view text, const std::string& path, const Chain& chain) {
  SceneDescription scene = parse_scene(text, path);
  Problems problems;
  detail::check_named_files(scene, problems);
  problems.throw_if_any();
  if (!scene.task_file.empty()) scene.task = load_task_file(scene, chain);
  return scene;
}

SceneDescription load_file(const std::string& path, const Chain& chain) {
  std::string why;
  const std::optional<std::string> text = detail::read_bounded_file(path, kMaxSceneFileBytes, why);
  if (!text) throw error_at(SourceLocation{path, 0, 0}, cat("cannot read scene file: ", why));
  return load_text(*text, path, chain);
}

}  // namespace

SceneDescription load_scene(const std::string& path) { return load_file(path, Chain{identity(path)}); }

SceneDescription load_scene_text(std::string_view text, const std::string& file) {
  if (text.size() > kMaxSceneFileBytes)
    throw error_at(SourceLocation{file, 0, 0}, cat("scene text larger than the limit of ",
                                                   std::to_string(kMaxSceneFileBytes), " bytes"));
  return load_text(text, file, Chain{identity(file)});
}

}  // namespace centric::scene
