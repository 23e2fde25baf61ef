#include "centric/robot/robot_model.hpp"

#include "centric/error.hpp"
#include "centric/robot/robot_errors.hpp"
#include "model_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <set>
#include <sstream>

namespace centric {
namespace {

std::string number(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

void RobotModel::validate() const {
  const std::string who = "robot model '" + name + "'";
  if (joints.empty()) throw ModelError(who + " has no joints");
  if (joints.size() > 10) throw ModelError(who + " has " + std::to_string(joints.size()) + " joints; at most 10 are supported");
  if (links.size() != joints.size() + 1)
    throw ModelError(who + ": " + std::to_string(links.size()) + " links for " + std::to_string(joints.size()) +
                     " joints, expected " + std::to_string(joints.size() + 1));
  std::set<std::string> names;
  for (const JointModel& j : joints) {
    const std::string where = who + " joint '" + j.name + "'";
    if (j.name.empty()) throw ModelError(who + ": a joint has no name");
    if (!names.insert(j.name).second) throw ModelError(where + " is defined twice");
    if (!j.axis.allFinite() || std::abs(j.axis.norm() - 1.0) > 1e-9)
      throw ModelError(where + ": axis must be a unit vector, its norm is " + number(j.axis.norm()));
    const JointLimits& l = j.limits;
    if (std::isnan(l.lower) || std::isnan(l.upper) || !(l.lower <= l.upper))
      throw ModelError(where + ": lower limit " + number(l.lower) + " is not <= upper limit " + number(l.upper));
    for (const auto& [value, what] : {std::pair{l.velocity, "velocity"}, std::pair{l.acceleration, "acceleration"},
                                      std::pair{l.jerk, "jerk"}, std::pair{l.effort, "effort"}})
      if (!(std::isfinite(value) && value >= 0.0))
        throw ModelError(where + ": " + what + " limit must be finite and >= 0 (0: not given), is " + number(value));
  }
  std::set<std::string> link_names;
  for (const LinkModel& l : links) {
    if (l.name.empty()) throw ModelError(who + ": a link has no name");
    if (!link_names.insert(l.name).second) throw ModelError(who + " link '" + l.name + "' is defined twice");
    for (std::size_t g = 0; g < l.collision.size(); ++g)
      centric::validate(l.collision[g].shape, who + " link '" + l.name + "' collision geometry " + std::to_string(g));
    if (l.mass) l.mass->validate(who + " link '" + l.name + "'");
  }
  if (!(std::isfinite(payload) && payload >= 0.0)) throw ModelError(who + ": payload must be >= 0 kg, is " + number(payload));
  if (!(std::isfinite(reach) && reach >= 0.0)) throw ModelError(who + ": reach must be >= 0 m, is " + number(reach));
  if ((opw || ur) && (joints.size() != 6))
    throw ModelError(who + ": analytic (OPW/UR) parameters need 6 joints, it has " + std::to_string(joints.size()));
}

std::string RobotModel::models_directory() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("CENTRIC_MODELS_DIR"); env && *env) return env;
  for (const char* dir : {CENTRIC_INSTALLED_MODELS_DIR, CENTRIC_SOURCE_MODELS_DIR}) {
    std::error_code ec;
    if (fs::is_directory(dir, ec)) return dir;
  }
  return CENTRIC_SOURCE_MODELS_DIR;
}

std::vector<std::string> RobotModel::builtin_names() {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(models_directory(), ec))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

RobotModel RobotModel::builtin(std::string_view id) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(models_directory()) / (std::string(id) + ".yaml");
  std::error_code ec;
  if (id.empty() || id.find('/') != std::string_view::npos || !fs::is_regular_file(file, ec)) {
    std::string known;
    for (const std::string& n : builtin_names()) known += (known.empty() ? "" : ", ") + n;
    throw ModelError("no built-in robot model '" + std::string(id) + "' in " + models_directory() + " (known: " +
                     (known.empty() ? "none" : known) + ")");
  }
  return load(file.string());
}

RobotModel RobotModel::load(const std::string& path) { return internal::load_model_file(path); }

Geometry capsule_between(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius) {
  const Eigen::Vector3d axis = to - from;
  const double length = axis.norm();
  // The capsule's z along the segment, centred on it.
  const Eigen::Quaterniond q = length > 0.0 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis)
                                            : Eigen::Quaterniond::Identity();
  return Geometry{Capsule{radius, length}, Pose(q, 0.5 * (from + to))};
}

void cover_links_with_capsules(RobotModel& model, const std::vector<double>& radii) {
  if (radii.size() != model.links.size())
    throw InvalidArgument("cover_links_with_capsules: " + std::to_string(radii.size()) + " radii for " +
                          std::to_string(model.links.size()) + " links of '" + model.name + "'");
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Eigen::Vector3d to =
        i < model.joints.size() ? model.joints[i].X_PJ.translation() : model.X_LF.translation();
    model.links[i].collision = {capsule_between(Eigen::Vector3d::Zero(), to, radii[i])};
  }
}

}  // namespace centric
