// Volume, centre of mass and inertia of closed meshes, against the closed forms of a box and of
// a regular prism (a cylinder's stand-in), and the refusal of open surfaces.
#include "centric/world/geometry.hpp"
#include "centric/world/mesh_mass.hpp"
#include "support/mesh_files.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace centric {
namespace {

using test_support::throws;

TEST(MeshMass, ABoxMeshHasTheSolidBoxsMassProperties) {
  const Eigen::Vector3d size(0.4, 0.3, 0.2);
  const double density = 2700.0;
  TriangleMesh box = test_support::box_mesh(size);
  // Away from the origin and turned, so that the tetrahedra do not all meet at the centre.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d p(1.5, -2.0, 0.75);
  for (auto& v : box.vertices) v = R * v + p;
  EXPECT_NEAR(enclosed_volume(box, "box"), 0.024, 1e-15);
  const MassProperties got = solid_mesh(box, density, "box");
  const MassProperties want = MassProperties::solid_box(density * 0.024, size);
  EXPECT_NEAR(got.mass, 64.8, 1e-9);
  EXPECT_LT((got.p_BCom - p).norm(), 1e-9);
  EXPECT_LT((got.I_Com - R * want.I_Com * R.transpose()).norm(), 1e-9) << got.I_Com;
  got.validate("box");
}

TEST(MeshMass, APrismMatchesItsClosedFormAndApproachesTheCylinder) {
  const double r = 0.05, h = 0.12, density = 1000.0;
  for (const int n : {6, 64}) {
    SCOPED_TRACE(n);
    const TriangleMesh prism = test_support::prism_mesh(r, h, n);
    // Regular n-gon of circumradius r: area n r^2 sin(2 pi / n) / 2, polar moment per mass
    // r^2 (1 + 2 cos^2(pi / n)) / 6.
    const double area = 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n);
    const double polar = r * r * (1.0 + 2.0 * std::pow(std::cos(std::numbers::pi / n), 2)) / 6.0;
    const MassProperties m = solid_mesh(prism, density, "prism");
    EXPECT_NEAR(m.mass, density * area * h, 1e-12);
    EXPECT_LT(m.p_BCom.norm(), 1e-12);
    EXPECT_NEAR(m.I_Com(2, 2), m.mass * polar, 1e-12);
    EXPECT_NEAR(m.I_Com(0, 0), m.mass * (0.5 * polar + h * h / 12.0), 1e-12);
    EXPECT_NEAR(m.I_Com(1, 1), m.I_Com(0, 0), 1e-12);
    EXPECT_NEAR(m.I_Com(0, 1), 0.0, 1e-12);
    EXPECT_NEAR(m.I_Com(0, 2), 0.0, 1e-12);
  }
  // 256 sides: within 0.03 % of the cylinder (the polygon's area falls short by about 2 pi^2 / 3n^2).
  const MassProperties fine = solid_mesh(test_support::prism_mesh(r, h, 256), density, "prism");
  const MassProperties cylinder = MassProperties::solid_cylinder(density * std::numbers::pi * r * r * h, r, h);
  EXPECT_NEAR(fine.mass / cylinder.mass, 1.0, 3e-4);
  EXPECT_NEAR(fine.I_Com(2, 2) / cylinder.I_Com(2, 2), 1.0, 3e-4);
}

TEST(MeshMass, InwardFacingTrianglesEncloseTheSameSolid) {
  TriangleMesh box = test_support::box_mesh({1.0, 2.0, 3.0});
  for (auto& t : box.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(enclosed_volume(box, "box"), 6.0, 1e-12);
  EXPECT_NEAR(solid_mesh(box, 1.0, "box").I_Com(0, 0), 6.0 * (4.0 + 9.0) / 12.0, 1e-12);
}

TEST(MeshMass, OpenOrInconsistentSurfacesAndBadDensitiesAreRefused) {
  TriangleMesh open = test_support::box_mesh({1.0, 1.0, 1.0});
  open.triangles.pop_back();
  EXPECT_TRUE(throws<InvalidArgument>([&] { enclosed_volume(open, "part 'lid'"); }, {"part 'lid'", "not a closed surface"}));
  TriangleMesh flipped = test_support::box_mesh({1.0, 1.0, 1.0});
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_TRUE(throws<InvalidArgument>([&] { solid_mesh(flipped, 1.0, "part"); }, {"part", "opposite directions"}));
  const TriangleMesh box = test_support::box_mesh({1.0, 1.0, 1.0});
  EXPECT_TRUE(throws<InvalidArgument>([&] { solid_mesh(box, 0.0, "part"); }, {"part", "density", "0"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { solid_mesh(box, std::nan(""), "part"); }, {"density"}));
}

TEST(MeshMass, TheVolumeOfAMeshShapeComesFromItsFile) {
  test_support::TempDir dir;
  test_support::write_stl_binary(dir.file("plate.stl"), test_support::box_mesh({0.5, 0.25, 0.125}));
  EXPECT_NEAR(volume(Mesh{dir.file("plate.stl"), {2.0, 1.0, 1.0}}), 2.0 * 0.5 * 0.25 * 0.125, 1e-12);
  EXPECT_TRUE(throws<MeshFileError>([&] { volume(Mesh{dir.file("none.stl"), Eigen::Vector3d::Ones()}); }, {"none.stl"}));
}

}  // namespace
}  // namespace centric
