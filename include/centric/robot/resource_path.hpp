// Where a robot description's resource (a mesh) lies on disk. URDFs name meshes as
// `package://<package>/<path>` (ROS), `file:///<absolute path>`, or plain paths relative to the
// URDF's folder. A package is looked up, in this order, in the paths given for it, among the
// URDF folder's ancestors (a folder named after the package, or one whose package.xml names it:
// a URDF usually lives in <package>/urdf/), then in $ROS_PACKAGE_PATH and $AMENT_PREFIX_PATH
// (<prefix>/share/<package>), as ROS itself finds packages.
#pragma once

#include "centric/robot/robot_errors.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace centric {

struct ResourceLookup {
  std::filesystem::path description_folder;               // the URDF's folder
  std::map<std::string, std::string> package_paths;       // package name -> its folder
};

/// The resource's path, resolved and found on disk as a regular file. ModelError when it is
/// found nowhere (the message lists every path tried), when what is there is not a regular file
/// (a folder, a FIFO, a symlink loop: said so), or when the name has an empty path or package.
std::string resolve_resource(const std::string& uri, const ResourceLookup& lookup);

/// Why `path` is not a regular file that can be read ("no such file", "a folder, not a regular
/// file", "a FIFO, ...", "a symlink loop ...", the system's reason), or empty when it is one.
std::string why_not_a_regular_file(const std::string& path);

/// Every path resolve_resource() would try for `uri`, in order (for messages).
std::vector<std::string> resource_candidates(const std::string& uri, const ResourceLookup& lookup);

}  // namespace centric
