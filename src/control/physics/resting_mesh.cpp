#include "control/physics/resting_mesh.hpp"

#include "control/physics/mjcf_text.hpp"
#include "planning/convex_hull.hpp"

#include "centric/world/triangle_mesh.hpp"

#include <algorithm>

namespace centric::physics_detail {

using internal::cat;

const MeshAssets::Asset& MeshAssets::of(const Mesh& mesh) {
  const auto key = std::make_pair(mesh.path, std::vector<double>{mesh.scale.x(), mesh.scale.y(), mesh.scale.z()});
  const auto found = assets_.find(key);
  if (found != assets_.end()) return found->second;
  Asset a;
  a.name = cat("mesh", std::to_string(assets_.size()));
  a.corners = collision_detail::convex_hull(load_mesh(mesh).vertices, "mesh '" + mesh.path + "'").vertices;
  const Asset& added = assets_.emplace(key, std::move(a)).first->second;
  order_.push_back(&added);
  return added;
}

std::string MeshAssets::xml() const {
  if (order_.empty()) return "";
  std::string out = "<asset>\n";
  for (const Asset* a : order_) {
    out += cat("<mesh name=\"", a->name, "\" vertex=\"");
    for (std::size_t i = 0; i < a->corners.size(); ++i) out += cat(i == 0 ? "" : " ", vec(a->corners[i]));
    out += "\"/>\n";
  }
  return out + "</asset>\n";
}

double corner_sphere_radius(const Eigen::Vector3d& size) { return 0.1 * size.minCoeff(); }

std::string resting_mesh(const Geometry& g, double density, MeshAssets& assets, const std::string& name,
                         std::size_t& touching) {
  const MeshAssets::Asset& a = assets.of(std::get<Mesh>(g.shape));
  std::string out = cat("<geom type=\"mesh\" mesh=\"", a.name, "\"", placement(g.X_BG),
                        " contype=\"0\" conaffinity=\"0\" group=\"1\"",
                        density >= 0.0 ? cat(" density=\"", num(density), "\"") : std::string(), "/>\n");
  Eigen::Vector3d lo = a.corners.front(), hi = lo, middle = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& c : a.corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
    middle += c;
  }
  middle /= static_cast<double>(a.corners.size());
  const double r = corner_sphere_radius(hi - lo);
  int k = 0;
  for (const Eigen::Vector3d& c : a.corners) {
    Eigen::Vector3d in = c;
    for (int i = 0; i < 3; ++i) in[i] += middle[i] > c[i] ? r : (middle[i] < c[i] ? -r : 0.0);
    out += cat("<geom name=\"", xml_escaped(cat(name, "_", std::to_string(k++))), "\" type=\"sphere\" size=\"", num(r),
               "\"", placement(g.X_BG * Pose::from_translation(in)), " density=\"0\"/>\n");
    ++touching;
  }
  return out;
}

std::string static_mesh(const Geometry& g, MeshAssets& assets, const std::string& name, double& lowest) {
  const MeshAssets::Asset& a = assets.of(std::get<Mesh>(g.shape));
  for (const Eigen::Vector3d& c : a.corners) lowest = std::min(lowest, (g.X_BG * c).z());
  return cat("<geom name=\"", xml_escaped(name), "\" type=\"mesh\" mesh=\"", a.name, "\"", placement(g.X_BG), "/>\n");
}

}  // namespace centric::physics_detail
