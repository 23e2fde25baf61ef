// The numbers of a URDF, checked against their documented ranges (urdf_limits.hpp) before
// urdfdom reads them: urdfdom drops an element whose number it cannot read ("nan") with only a
// log line (a link then silently has no collision geometry), and takes 1e300 as it is.
#pragma once

#include <string>

namespace tinyxml2 {
class XMLElement;
}

namespace centric::detail {

/// ModelError "source:line: link 'l' <cylinder> radius is nan; ..." for a number of an origin,
/// a shape, a mass or inertia, a joint's axis or limit that is not a number or lies outside
/// its range, and for a revolute or prismatic joint whose lower limit is above its upper.
/// `robot` is the URDF's <robot> element.
void check_urdf_values(const tinyxml2::XMLElement& robot, const std::string& source);

}  // namespace centric::detail
