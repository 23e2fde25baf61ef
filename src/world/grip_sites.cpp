#include "centric/world/grip_sites.hpp"

#include "centric/error.hpp"
#include "centric/world/mesh_grips.hpp"
#include "centric/world/mesh_mass.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

namespace centric {
namespace {

constexpr std::string_view kSidePrefix = "grip_side_";

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();
const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();

ShapeGrips box_grips(const Box& box) {
  const Eigen::Vector3d h = 0.5 * box.size;
  ShapeGrips g;
  // From the top, x stays along the box's x, so y (the jaws' direction) is -y of the box.
  g.frames = {
      {"grip_top", grip_frame_from_axes({0, 0, h.z()}, -kUp, kX)},
      {"grip_px", grip_frame_from_axes({h.x(), 0, 0}, -kX, kUp)},
      {"grip_nx", grip_frame_from_axes({-h.x(), 0, 0}, kX, kUp)},
      {"grip_py", grip_frame_from_axes({0, h.y(), 0}, -kY, kUp)},
      {"grip_ny", grip_frame_from_axes({0, -h.y(), 0}, kY, kUp)},
  };
  g.sites = {
      {"grip_top", ToolKinds::Vacuum | ToolKinds::ParallelJaw, box.size.y()},
      {"grip_px", ToolKinds::Vacuum, 0.0},
      {"grip_nx", ToolKinds::Vacuum, 0.0},
      {"grip_py", ToolKinds::Vacuum, 0.0},
      {"grip_ny", ToolKinds::Vacuum, 0.0},
  };
  return g;
}

ShapeGrips cylinder_grips(const Cylinder& cylinder) {
  const double r = cylinder.radius;
  const double diameter = 2.0 * r;
  ShapeGrips g;
  // The sides first: selection takes the first site that works, and jaws hold a can best there.
  const int step = 360 / kCylinderSideGrips;
  for (int deg = 0; deg < 360; deg += step) {
    const double a = deg * std::numbers::pi / 180.0;
    const Eigen::Vector3d outward(std::cos(a), std::sin(a), 0.0);
    const std::string name = std::string(kSidePrefix) + std::to_string(deg);
    g.frames.emplace_back(name, grip_frame_from_axes(r * outward, -outward, kUp));
    g.sites.push_back({name, ToolKinds::ParallelJaw, diameter});
  }
  g.frames.emplace_back("grip_top", grip_frame_from_axes({0, 0, 0.5 * cylinder.length}, -kUp, kX));
  g.sites.push_back({"grip_top", ToolKinds::Vacuum | ToolKinds::ParallelJaw, diameter});
  return g;
}

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// clang before 17 deduces no aggregate's template arguments (the fuzzer is built with clang 14).
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

[[noreturn]] void no_workpiece_shape(const Shape& shape) {
  throw InvalidArgument("a workpiece is a box, a cylinder or a mesh, not a " + describe(shape));
}

}  // namespace

Pose grip_frame_from_axes(const Eigen::Vector3d& origin, const Eigen::Vector3d& z, const Eigen::Vector3d& x) {
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return Pose::from_rotation_matrix(R, origin);
}

ShapeGrips derive_grips(const Shape& shape) {
  return std::visit(Overloaded{
                        [](const Box& b) { return box_grips(b); },
                        [](const Cylinder& c) { return cylinder_grips(c); },
                        [](const Mesh& m) {
                          const TriangleMesh mesh = load_mesh(m);
                          return mesh_grips(mesh, solid_mesh(mesh, 1.0, "mesh '" + m.path + "'").p_BCom);
                        },
                        [&](const auto&) -> ShapeGrips { no_workpiece_shape(shape); },
                    },
                    shape);
}

bool is_side_grip(const GripSite& site) { return site.frame.starts_with(kSidePrefix); }

double half_height(const Shape& shape) {
  return std::visit(Overloaded{
                        [](const Box& b) { return 0.5 * b.size.z(); },
                        [](const Cylinder& c) { return 0.5 * c.length; },
                        [&](const auto&) -> double {
                          throw InvalidArgument("half_height: a box or a cylinder, not a " + describe(shape));
                        },
                    },
                    shape);
}

}  // namespace centric
