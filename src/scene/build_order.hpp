// BuildOrder: the things a scene places, each built once the object it hangs from is. A
// reference to something undefined or a cycle of placements is reported once, at the reference,
// and what depends on a thing that failed is skipped (its own problem is that one).
#pragma once

#include "scene/scene_problems.hpp"

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace centric::scene::detail {

class BuildOrder {
 public:
  explicit BuildOrder(Problems& problems) : problems_(&problems) {}

  /// `name` is built by `build` after `depends_on` (an object's name; empty: the world). `where`
  /// is the reference to depends_on, where its problems are reported.
  void add(std::string name, std::string depends_on, SourceLocation where, std::function<void()> build);

  /// Builds everything in dependency order; an Error thrown by a build is a problem at its place.
  void run();

 private:
  struct Node {
    std::string name;
    std::string depends_on;
    SourceLocation where;
    std::function<void()> build;
    enum class State { unvisited, visiting, done } state = State::unvisited;
    bool built = false;
  };
  bool visit(std::size_t i);
  void report_cycle(std::size_t i);

  Problems* problems_;
  std::vector<Node> nodes_;
  std::map<std::string, std::size_t, std::less<>> index_;  // object name -> node
  std::vector<std::size_t> path_;                          // the nodes being visited
};

}  // namespace centric::scene::detail
