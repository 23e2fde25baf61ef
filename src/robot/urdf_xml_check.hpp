// What is checked in a URDF's text before urdfdom reads it. urdfdom parses with TinyXML, which
// recurses once per nested element (a file nested 50,000 deep overflows the stack), accepts
// text after the root element and a second <robot>, and drops an element whose number it cannot
// read ("nan") with only a log line. tinyxml2 reads the text first, with a bounded depth and
// each element's line, so that such text is refused naming the file and line.
#pragma once

#include <string>

namespace centric::detail {

/// ModelError "source:line: ..." for text that is not well-formed XML (or nested deeper than
/// kMaxUrdfElementDepth), a file whose top level is not one <robot>, joints that do not form a
/// tree (urdf_joint_tree.hpp), or a number out of its range (urdf_values.hpp).
void check_urdf_xml(const std::string& xml, const std::string& source);

}  // namespace centric::detail
