#include "robot/urdf_joint_tree.hpp"

#include "centric/robot/robot_errors.hpp"

#include <tinyxml2.h>

#include <map>
#include <set>
#include <vector>

namespace centric::detail {

namespace {

struct JointLinks {
  std::string name, parent, child;
  int line = 0;
};

std::string attribute(const tinyxml2::XMLElement* e, const char* child, const char* key) {
  const tinyxml2::XMLElement* c = e->FirstChildElement(child);
  const char* value = c ? c->Attribute(key) : nullptr;
  return value ? value : "";
}

std::vector<JointLinks> joints_of(const tinyxml2::XMLElement& robot) {
  std::vector<JointLinks> joints;
  for (auto* j = robot.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    joints.push_back({name ? name : "", attribute(j, "parent", "link"), attribute(j, "child", "link"), j->GetLineNum()});
  }
  return joints;
}

std::string at(const std::string& source, const JointLinks& j) {
  return source + ":" + std::to_string(j.line) + ": joint '" + j.name + "'";
}

// From `j`'s parent up through the joints above it (each link's parent joint):
// the links passed, ending in j's child if the chain comes back to it.
std::vector<std::string> links_above(const JointLinks& j, const std::map<std::string, const JointLinks*>& parent_joint) {
  std::vector<std::string> path{j.child, j.parent};
  std::set<std::string> seen{j.parent};
  for (std::string link = j.parent;;) {
    const auto up = parent_joint.find(link);
    if (up == parent_joint.end()) return {};
    link = up->second->parent;
    path.push_back(link);
    if (link == j.child) return path;
    if (!seen.insert(link).second) return {};  // a loop above j that j is not part of
  }
}

}  // namespace

void check_joint_tree(const tinyxml2::XMLElement& robot, const std::string& source) {
  const std::vector<JointLinks> joints = joints_of(robot);
  std::map<std::string, const JointLinks*> parent_joint;  // link -> the joint it is the child of
  for (const JointLinks& j : joints) {
    const auto [first, added] = parent_joint.emplace(j.child, &j);
    if (!added && !j.child.empty())
      throw ModelError(at(source, j) + ": link '" + j.child + "' is already the child of joint '" + first->second->name +
                       "' (line " + std::to_string(first->second->line) + "); a link has one parent joint");
  }
  for (const JointLinks& j : joints) {
    if (!j.parent.empty() && j.parent == j.child)
      throw ModelError(at(source, j) + " has link '" + j.child + "' as both its parent and its child");
    const std::vector<std::string> loop = links_above(j, parent_joint);
    if (loop.empty()) continue;
    std::string text;
    for (auto link = loop.rbegin(); link != loop.rend(); ++link) text += (text.empty() ? "" : " -> ") + *link;
    throw ModelError(at(source, j) + " closes a loop of links (" + text + "): a URDF's joints form a tree");
  }
}

}  // namespace centric::detail
