#include "robot/urdf_shape_line.hpp"

#include <tinyxml2.h>

#include <cstring>

namespace centric::detail {

int urdf_shape_line(const std::string& xml, const std::string& link, const char* kind, std::size_t index) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) return 0;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (auto* l = robot ? robot->FirstChildElement("link") : nullptr; l; l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (!name || link != name) continue;
    std::size_t i = 0;
    for (auto* e = l->FirstChildElement(kind); e; e = e->NextSiblingElement(kind), ++i) {
      if (i != index) continue;
      const tinyxml2::XMLElement* geometry = e->FirstChildElement("geometry");
      const tinyxml2::XMLElement* shape = geometry ? geometry->FirstChildElement() : nullptr;
      return shape ? shape->GetLineNum() : e->GetLineNum();
    }
  }
  return 0;
}

}  // namespace centric::detail
