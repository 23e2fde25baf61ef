#include "robot/urdf_xml_check.hpp"

#include "centric/robot/robot_errors.hpp"
#include "centric/robot/urdf_limits.hpp"
#include "centric/name_text.hpp"
#include "robot/urdf_joint_tree.hpp"
#include "robot/urdf_values.hpp"

#include <tinyxml2.h>

namespace centric::detail {

namespace {

static_assert(kMaxUrdfElementDepth == TINYXML2_MAX_ELEMENT_DEPTH, "the documented depth is tinyxml2's");

// What a tinyxml2 error means, in words.
std::string reason(tinyxml2::XMLError e) {
  using namespace tinyxml2;
  switch (e) {
    case XML_ELEMENT_DEPTH_EXCEEDED:
      return "elements are nested more than " + std::to_string(kMaxUrdfElementDepth) + " deep (the limit)";
    case XML_ERROR_EMPTY_DOCUMENT: return "the file has no XML element";
    case XML_ERROR_MISMATCHED_ELEMENT: return "an end tag does not match the element it closes";
    case XML_ERROR_PARSING_ELEMENT: return "an element is malformed or not closed";
    case XML_ERROR_PARSING_ATTRIBUTE: return "an attribute is malformed or given twice";
    case XML_ERROR_PARSING_TEXT: return "text outside the root element, or malformed text";
    case XML_ERROR_PARSING_COMMENT: return "a comment is not closed";
    case XML_ERROR_PARSING_CDATA: return "a CDATA section is not closed";
    case XML_ERROR_PARSING_DECLARATION: return "a declaration (<?...?>) is malformed or not at the start of the file";
    case XML_ERROR_PARSING_UNKNOWN: return "a <!...> section is malformed";
    default: return "the text is not well-formed (" + std::string(XMLDocument::ErrorIDToName(e)) + ")";
  }
}

// The one <robot> at the top level, or ModelError.
const tinyxml2::XMLElement& only_robot(const tinyxml2::XMLDocument& doc, const std::string& source) {
  const tinyxml2::XMLElement* root = doc.FirstChildElement();
  if (!root) throw ModelError(source + ": not a valid URDF: the file has no XML element");
  const std::string at = source + ":" + std::to_string(root->GetLineNum());
  if (std::string(root->Name()) != "robot")
    throw ModelError(at + ": not a valid URDF: the top-level element is <" + std::string(root->Name()) + ">, not <robot>");
  if (const tinyxml2::XMLElement* second = root->NextSiblingElement())
    throw ModelError(source + ":" + std::to_string(second->GetLineNum()) + ": not a valid URDF: a second top-level element <" +
                     second->Name() + "> after the <robot> of line " + std::to_string(root->GetLineNum()) +
                     "; a URDF describes one robot");
  return *root;
}

// "source:line: <element> name \"..\" contains ...": the names of the robot, its links and
// joints, and the links a joint names, are printable text (centric/name_text.hpp).
void check_name(const tinyxml2::XMLElement& e, const char* key, const std::string& source) {
  const char* name = e.Attribute(key);
  if (!name) return;
  if (auto why = name_text_problem(name))
    throw ModelError(source + ":" + std::to_string(e.GetLineNum()) + ": <" + e.Name() + "> " + key + " \"" +
                     printable(name) + "\" " + *why);
}

void check_names(const tinyxml2::XMLElement& robot, const std::string& source) {
  check_name(robot, "name", source);
  for (auto* link = robot.FirstChildElement("link"); link; link = link->NextSiblingElement("link")) check_name(*link, "name", source);
  for (auto* joint = robot.FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
    check_name(*joint, "name", source);
    for (const char* end : {"parent", "child"})
      if (const tinyxml2::XMLElement* e = joint->FirstChildElement(end)) check_name(*e, "link", source);
  }
}

}  // namespace

void check_urdf_xml(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (const tinyxml2::XMLError e = doc.Parse(xml.data(), xml.size()); e != tinyxml2::XML_SUCCESS) {
    const std::string line = doc.ErrorLineNum() > 0 ? ":" + std::to_string(doc.ErrorLineNum()) : "";
    throw ModelError(source + line + ": not a valid URDF: " + reason(e));
  }
  const tinyxml2::XMLElement& robot = only_robot(doc, source);
  check_names(robot, source);
  check_joint_tree(robot, source);
  check_urdf_values(robot, source);
}

}  // namespace centric::detail
