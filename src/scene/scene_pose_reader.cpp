#include "scene/scene_pose_reader.hpp"

#include "centric/error.hpp"
#include "internal/concat.hpp"

#include <numbers>

namespace centric::scene::detail {

using internal::cat;

Pose read_pose_keys(const MapReader& m) {
  const Eigen::Vector3d xyz = m.vector3("xyz", Range::position).value_or(Eigen::Vector3d::Zero());
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (m.exclusive("rpy", "rpy_deg")) {
    if (const auto rad = m.vector3("rpy", Range::angle)) rpy = *rad;
    if (const auto deg = m.vector3("rpy_deg", Range::angle_deg)) rpy = *deg * (std::numbers::pi / 180.0);
  }
  try {
    return Pose::from_xyz_rpy(xyz.x(), xyz.y(), xyz.z(), rpy.x(), rpy.y(), rpy.z());
  } catch (const Error& e) {  // finite inputs make a valid pose; this is a safety net
    m.diagnostics().error(m.where(), cat("bad pose in ", m.what(), ": ", e.what()));
    return Pose::identity();
  }
}

std::optional<Pose> read_pose(const MapReader& m, std::string_view key) {
  const YAML::Node* node = m.find(key);
  if (!node) return std::nullopt;
  const MapReader pose(m.diagnostics(), *node, m.value_where(key), cat(quoted(key), " of ", m.what()),
                       {kPoseKeys[0], kPoseKeys[1], kPoseKeys[2]});
  if (!pose.is_map()) return std::nullopt;
  return read_pose_keys(pose);
}

std::optional<Placement> read_placement(const MapReader& m, std::string_view key) {
  const YAML::Node* node = m.find(key);
  if (!node) return std::nullopt;
  const MapReader pose(m.diagnostics(), *node, m.value_where(key), cat(quoted(key), " of ", m.what()),
                       {"parent", kPoseKeys[0], kPoseKeys[1], kPoseKeys[2]});
  if (!pose.is_map()) return std::nullopt;
  Placement p;
  p.parent = pose.string("parent").value_or("");
  p.pose = read_pose_keys(pose);
  p.where = pose.value_where("parent");  // the mapping's location when there is no parent
  return p;
}

}  // namespace centric::scene::detail
