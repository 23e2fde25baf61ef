#include "scene/build_order.hpp"

#include "centric/error.hpp"
#include "internal/concat.hpp"
#include "world/closest_name.hpp"

namespace centric::scene::detail {

void BuildOrder::add(std::string name, std::string depends_on, SourceLocation where, std::function<void()> build) {
  index_.emplace(name, nodes_.size());
  nodes_.push_back({std::move(name), std::move(depends_on), std::move(where), std::move(build)});
}

void BuildOrder::run() {
  for (std::size_t i = 0; i < nodes_.size(); ++i) visit(i);
}

void BuildOrder::report_cycle(std::size_t i) {
  std::string cycle;
  bool on = false;
  for (std::size_t p : path_) {
    on = on || p == i;
    if (on) cycle += nodes_[p].name + " -> ";
  }
  cycle += nodes_[i].name;
  problems_->add(nodes_[i].where, internal::cat("placements form a cycle: ", cycle));
}

bool BuildOrder::visit(std::size_t i) {
  Node& n = nodes_[i];
  if (n.state == Node::State::done) return n.built;
  if (n.state == Node::State::visiting) {
    report_cycle(i);
    return false;
  }
  n.state = Node::State::visiting;
  path_.push_back(i);
  bool ready = true;
  if (!n.depends_on.empty()) {
    if (const auto it = index_.find(n.depends_on); it != index_.end()) {
      ready = visit(it->second);
    } else {
      std::vector<std::string_view> names;
      for (const Node& other : nodes_) names.push_back(other.name);
      problems_->add(n.where, internal::cat("'", n.name, "' refers to '", n.depends_on, "', which is not defined",
                                            internal::did_you_mean(n.depends_on, names)));
      ready = false;
    }
  }
  path_.pop_back();
  if (n.state == Node::State::done) return n.built;  // finished while reporting a cycle through it
  n.state = Node::State::done;
  if (!ready) return false;
  const std::size_t before = problems_->size();
  try {
    n.build();
  } catch (const Error& e) {
    problems_->add(n.where, e.what());
  }
  n.built = problems_->size() == before;
  return n.built;
}

}  // namespace centric::scene::detail
