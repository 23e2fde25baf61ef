// Where a link's shape is in a URDF's text. urdfdom keeps no lines; the shape elements of a
// link's <visual> or <collision> elements are found again with tinyxml2, only when a message
// needs the line (a mesh that cannot be used).
#pragma once

#include <cstddef>
#include <string>

namespace centric::detail {

/// The line of the shape (<mesh>, <box>, ...) in the `index`-th `kind` element (<collision> or
/// <visual>) of link `link` in `xml`, as urdfdom numbers them (file order); 0 if not found.
int urdf_shape_line(const std::string& xml, const std::string& link, const char* kind, std::size_t index);

}  // namespace centric::detail
