// URDF import: a serial chain of any URDF robot description as a RobotModel.
// Fixed joints are folded into their neighbours; branches off the chain (a hand's fingers, a
// `base` or `tool0` frame) are frozen at their joints' zero (or the limit nearest to it) and
// move with the link they hang from. Link collision geometry is kept; mesh files are resolved
// (`package://`, `file://`, relative to the URDF's folder: resource_path.hpp) and must exist.
// URDF has no acceleration or jerk limits and no rated payload: limits not given in the options
// are filled with the documented defaults (limit_defaults.hpp, listed in RobotModel::defaults);
// the payload stays as given (payload_estimate.hpp estimates one).
#pragma once

#include "centric/robot/robot_model.hpp"

#include <cstdint>
#include <map>
#include <string>

namespace centric {

struct UrdfImportOptions {
  std::string base_link;  // empty: the URDF's root link
  std::string tip_link;   // empty: the only leaf below the base (an error listing them if there are several)
  std::string name;       // model id; empty: the URDF robot name
  double payload = 0.0;   // [kg]
  /// Per joint name: acceleration and jerk limits (other fields are ignored).
  std::map<std::string, JointLimits> derivative_limits;
  /// Package name -> its folder, for `package://<package>/...` meshes.
  std::map<std::string, std::string> package_paths;
  /// Fill acceleration and jerk limits the URDF and derivative_limits leave out (limit_defaults.hpp).
  bool default_limits = true;
};

/// The largest URDF file import_urdf_file reads.
inline constexpr std::uintmax_t kMaxUrdfFileBytes = std::uintmax_t{16} << 20;

/// Throws ModelError naming the file, the element (joint, link) and, where it can be found,
/// the line: for text that is not well-formed XML or nested deeper than kMaxUrdfElementDepth, a
/// number outside its range (urdf_limits.hpp), a file that is not a regular one (a device would
/// be read for ever, a symlink loop) or is larger than kMaxUrdfFileBytes.
RobotModel import_urdf_file(const std::string& path, const UrdfImportOptions& options = {});
/// From URDF text; `source` names it in messages.
RobotModel import_urdf(const std::string& xml, const UrdfImportOptions& options = {},
                       const std::string& source = "<urdf string>");

}  // namespace centric
