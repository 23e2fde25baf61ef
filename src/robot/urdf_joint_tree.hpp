// The links' tree as a URDF's joints make it, read before urdfdom builds the model: a joint whose
// parent is its own child, a link with two parent joints, or joints that close a loop are
// refused naming the joint and its line. (urdfdom builds a loop's graph of shared pointers and
// never frees it, and calls a second parent "two root links".)
#pragma once

#include <string>

namespace tinyxml2 {
class XMLElement;
}

namespace centric::detail {

/// ModelError "source:line: ..." for a joint that is its own parent, gives a link a second
/// parent or closes a loop of links.
/// `robot` is the URDF's <robot> element (urdf_xml_check.hpp reads the text).
void check_joint_tree(const tinyxml2::XMLElement& robot, const std::string& source);

}  // namespace centric::detail
