// Mesh workpieces: mass properties of the enclosed solid against the closed form (a box-shaped
// file to 1e-12 of Workpiece::box's, and the shipped flanged part's), frames from the bounding
// box, grip sites where the surface makes them obvious (workpiece.hpp), and what is refused.
// assimp reads coordinates as 32-bit floats: the made-up meshes have sizes exact in binary, the
// shipped part's 60 mm is read as 0.0599999987 m, so its figures hold to float precision.
#include "centric/error.hpp"
#include "centric/world/mesh_grips.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include "support/mesh_files.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace centric {
namespace {

using namespace test_support;
using Eigen::Vector3d;

const Pose& fixed(const ObjectDescription& d, const std::string& frame) {
  for (const NamedFrame& f : d.frames)
    if (f.name == frame) return std::get<FixedRelation>(f.relation).X_PF;
  ADD_FAILURE() << "no frame " << frame;
  static const Pose none;
  return none;
}

bool has_frame(const ObjectDescription& d, const std::string& frame) {
  for (const NamedFrame& f : d.frames)
    if (f.name == frame) return true;
  return false;
}

const std::string kPart = std::string(CENTRIC_SOURCE_DIR) + "/models/parts/flanged_hex.obj";

TEST(MeshWorkpiece, ABoxShapedFileIsTheBoxWorkpiece) {
  TempDir dir;
  const Vector3d size(0.25, 0.125, 0.0625);
  write_obj(dir.file("box.obj"), box_mesh(size));
  const ObjectDescription mesh = Workpiece::mesh("m", Mesh{dir.file("box.obj")}, 2.5);
  const ObjectDescription box = Workpiece::box("b", size, 2.5);
  EXPECT_EQ(mesh.kind, ObjectKind::Workpiece);
  EXPECT_EQ(mesh.mass.mass, 2.5);
  EXPECT_LE(mesh.mass.p_BCom.norm(), 1e-12);
  EXPECT_LE((mesh.mass.I_Com - box.mass.I_Com).cwiseAbs().maxCoeff(), 1e-9) << mesh.mass.I_Com;
  // m (0.125^2 + 0.0625^2) / 12 about x, the box's closed form.
  EXPECT_NEAR(mesh.mass.I_Com(0, 0), 2.5 * (0.015625 + 0.00390625) / 12, 1e-12);
  // The same frames, the same grip sites in the same order.
  ASSERT_EQ(mesh.frames.size(), box.frames.size());
  for (std::size_t i = 0; i < box.frames.size(); ++i) {
    EXPECT_EQ(mesh.frames[i].name, box.frames[i].name);
    EXPECT_TRUE(poses_near(fixed(mesh, box.frames[i].name), fixed(box, box.frames[i].name), 1e-12)) << box.frames[i].name;
  }
  ASSERT_EQ(mesh.grip_sites.size(), box.grip_sites.size());
  for (std::size_t i = 0; i < box.grip_sites.size(); ++i) {
    EXPECT_EQ(mesh.grip_sites[i].frame, box.grip_sites[i].frame);
    EXPECT_EQ(mesh.grip_sites[i].tools, box.grip_sites[i].tools) << box.grip_sites[i].frame;
    EXPECT_NEAR(mesh.grip_sites[i].jaw_width, box.grip_sites[i].jaw_width, 1e-12) << box.grip_sites[i].frame;
  }
  ASSERT_EQ(mesh.geometry.size(), 1u);
  EXPECT_EQ(std::get<Mesh>(mesh.geometry[0].shape).path, dir.file("box.obj"));
  EXPECT_NO_THROW(mesh.validate());
}

TEST(MeshWorkpiece, TheBaseIsTheFilesOriginAndTheFramesFollowTheBoundingBox) {
  // A box with a corner at the file's origin, scaled by 2 along x.
  TempDir dir;
  TriangleMesh m = box_mesh({0.125, 0.25, 0.0625});
  for (Vector3d& v : m.vertices) v += Vector3d(0.0625, 0.125, 0.03125);
  write_stl_binary(dir.file("corner.stl"), m);
  const ObjectDescription d = Workpiece::mesh("c", Mesh{dir.file("corner.stl"), {2, 1, 1}}, 1.0);
  EXPECT_LE((d.mass.p_BCom - Vector3d(0.125, 0.125, 0.03125)).norm(), 1e-12);
  EXPECT_NEAR(d.mass.I_Com(2, 2), (0.0625 + 0.0625) / 12, 1e-12);  // a 0.25 x 0.25 x 0.0625 box of 1 kg
  EXPECT_TRUE(poses_near(fixed(d, "center"), Pose::from_translation(0.125, 0.125, 0.03125), 1e-12));
  EXPECT_TRUE(poses_near(fixed(d, "top"), Pose::from_translation(0.125, 0.125, 0.0625), 1e-12));
  EXPECT_TRUE(poses_near(fixed(d, "bottom"), Pose::from_translation(0.125, 0.125, 0.0), 1e-12));
  EXPECT_TRUE(
      poses_near(fixed(d, "grip_top"), Pose::from_xyz_rpy(0.125, 0.125, 0.0625, std::numbers::pi, 0, 0), 1e-12));
  EXPECT_TRUE(has_frame(d, "grip_nx"));
}

// The shipped part: a square flange 60 x 60 x 10 mm with a hexagonal boss of circumradius 22 mm
// up to 40 mm, its origin under the middle of the flange.
TEST(MeshWorkpiece, TheFlangedPartsMassPropertiesAreTheClosedForms) {
  const double m = 0.2, a = 0.06, t = 0.01, r = 0.022, hb = 0.03;
  const double vf = a * a * t, vh = 1.5 * std::sqrt(3.0) * r * r * hb, v = vf + vh;
  const double zc = (vf * 0.5 * t + vh * (t + 0.5 * hb)) / v;
  const double rho = m / v;
  // About the axis: a square's a^2 / 6, a regular hexagon's 5 r^2 / 12 (per unit mass).
  const double izz = rho * (vf * a * a / 6 + vh * 5 * r * r / 12);
  const double ixx = rho * (vf * ((a * a + t * t) / 12 + std::pow(0.5 * t - zc, 2)) +
                            vh * (5 * r * r / 24 + hb * hb / 12 + std::pow(t + 0.5 * hb - zc, 2)));
  const ObjectDescription d = Workpiece::mesh("part", Mesh{kPart}, m);
  EXPECT_EQ(d.mass.mass, m);
  EXPECT_NEAR(zc, 0.0152339, 1e-7);  // 15.2 mm up: 5.2 mm above the flange
  EXPECT_LE((d.mass.p_BCom - Vector3d(0, 0, zc)).norm(), 1e-6 * zc) << d.mass.p_BCom.transpose();
  EXPECT_NEAR(d.mass.I_Com(2, 2), izz, 1e-6 * izz);
  EXPECT_NEAR(d.mass.I_Com(0, 0), ixx, 1e-6 * ixx);
  EXPECT_NEAR(d.mass.I_Com(1, 1), ixx, 1e-6 * ixx);  // a hexagon's second moment is the same about any axis
  EXPECT_LE(std::abs(d.mass.I_Com(0, 1)) + std::abs(d.mass.I_Com(0, 2)) + std::abs(d.mass.I_Com(1, 2)), 1e-6 * izz);
  EXPECT_NEAR(volume(Mesh{kPart}), v, 1e-6 * v);
  EXPECT_NEAR(v, 7.37241e-5, 1e-10);  // 73.7 cm^3: 0.2 kg is aluminium's 2713 kg/m^3
}

TEST(MeshWorkpiece, TheFlangedPartIsTakenFromTheTopOfItsBossOnly) {
  const ObjectDescription d = Workpiece::mesh("part", Mesh{kPart}, 0.2);
  EXPECT_TRUE(poses_near(fixed(d, "center"), Pose::from_translation(0, 0, 0.02), 1e-9));
  EXPECT_TRUE(poses_near(fixed(d, "top"), Pose::from_translation(0, 0, 0.04), 1e-9));
  EXPECT_TRUE(poses_near(fixed(d, "bottom"), Pose::identity(), 1e-9));
  // The boss's top is flat above the centre of mass: a cup fits, and jaws across the flange's
  // 60 mm. Its sides are not where the bounding box's are (the flange is): no side sites.
  ASSERT_EQ(d.grip_sites.size(), 1u);
  EXPECT_EQ(d.grip_sites[0].frame, "grip_top");
  EXPECT_EQ(d.grip_sites[0].tools, ToolKinds::Vacuum | ToolKinds::ParallelJaw);
  EXPECT_NEAR(d.grip_sites[0].jaw_width, 0.06, 1e-8);
  EXPECT_TRUE(poses_near(fixed(d, "grip_top"), Pose::from_xyz_rpy(0, 0, 0.04, std::numbers::pi, 0, 0), 1e-9));
  for (const char* side : {"grip_px", "grip_nx", "grip_py", "grip_ny"}) EXPECT_FALSE(has_frame(d, side)) << side;
}

TEST(MeshWorkpiece, APyramidsApexTakesNoCup) {
  // A square pyramid: the line up through its centre of mass meets the apex, where no face is
  // flat; its slanted sides are inside its bounding box's.
  TriangleMesh p;
  p.vertices = {{-0.0625, -0.0625, 0}, {0.0625, -0.0625, 0}, {0.0625, 0.0625, 0}, {-0.0625, 0.0625, 0}, {0, 0, 0.125}};
  p.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  TempDir dir;
  write_obj(dir.file("pyramid.obj"), p);
  const ObjectDescription d = Workpiece::mesh("p", Mesh{dir.file("pyramid.obj")}, 1.0);
  EXPECT_LE((d.mass.p_BCom - Vector3d(0, 0, 0.03125)).norm(), 1e-12);  // a quarter of the height
  ASSERT_EQ(d.grip_sites.size(), 1u);
  EXPECT_EQ(d.grip_sites[0].tools, ToolKinds::ParallelJaw);
  EXPECT_NEAR(d.grip_sites[0].jaw_width, 0.125, 1e-12);
  const auto hit = outermost_hit(p, {0, 0, 0.03125}, 2, +1);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->coordinate, 0.125, 1e-12);
  EXPECT_GT(std::acos(hit->normal.z()), 0.5);  // a slanted face's normal
}

TEST(MeshWorkpiece, GripFramesFollowThePartInTheWorld) {
  World world;
  const PhysicalObject& part = world.add_object(Workpiece::mesh("part", Mesh{kPart}, 0.2),
                                                Pose::from_xyz_rpy(1, 2, 0.5, 0, 0, std::numbers::pi / 2));
  EXPECT_LE((world.frames().world_pose(part.frame("grip_top")).translation() - Vector3d(1, 2, 0.54)).norm(), 1e-9);
  EXPECT_LE((world.frames().world_pose(part.frame("bottom")).translation() - Vector3d(1, 2, 0.5)).norm(), 1e-9);
}

TEST(MeshWorkpiece, UnusableFilesAndBadMassesAreRefusedNamingThem) {
  TempDir dir;
  EXPECT_TRUE(throws<MeshFileError>([&] { Workpiece::mesh("gone", Mesh{dir.file("missing.obj")}, 1.0); },
                                    {"missing.obj"}));
  TriangleMesh open = box_mesh({0.1, 0.1, 0.1});
  open.triangles.pop_back();
  write_obj(dir.file("open.obj"), open);
  EXPECT_TRUE(throws<InvalidArgument>([&] { Workpiece::mesh("lid", Mesh{dir.file("open.obj")}, 1.0); },
                                      {"workpiece 'lid' mesh '", "open.obj", "not a closed surface"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { Workpiece::mesh("p", Mesh{kPart, {1, 0, 1}}, 1.0); }, {"scale"}));
  World world;
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.add_object(Workpiece::mesh("air", Mesh{kPart}, -1.0), Pose::identity()); },
                                      {"air", "mass", "-1"}));
  EXPECT_EQ(world.objects().size(), 0u);
}

}  // namespace
}  // namespace centric
