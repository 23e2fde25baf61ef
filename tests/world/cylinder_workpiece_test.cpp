// Cylinder workpieces: frames and grip sites derived from the shape (the convention of
// workpiece.hpp), mass properties against the closed form, and what is refused.
#include "centric/error.hpp"
#include "centric/world/grip_sites.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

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

// A can of radius 4 cm and height 12 cm, 0.4 kg.
constexpr double kR = 0.04, kH = 0.12, kM = 0.4;

TEST(CylinderWorkpiece, HasCentreTopAndBottomLikeABox) {
  const ObjectDescription d = Workpiece::cylinder("can", kR, kH, kM);
  EXPECT_EQ(d.kind, ObjectKind::Workpiece);
  EXPECT_TRUE(poses_near(fixed(d, "center"), Pose::identity()));
  EXPECT_TRUE(poses_near(fixed(d, "top"), Pose::from_translation(0, 0, 0.06)));
  EXPECT_TRUE(poses_near(fixed(d, "bottom"), Pose::from_translation(0, 0, -0.06)));
  ASSERT_EQ(d.geometry.size(), 1u);
  const auto* c = std::get_if<Cylinder>(&d.geometry[0].shape);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->radius, kR);
  EXPECT_EQ(c->length, kH);
  EXPECT_NO_THROW(d.validate());
}

TEST(CylinderWorkpiece, InertiaIsTheSolidCylindersClosedForm) {
  const ObjectDescription d = Workpiece::cylinder("can", kR, kH, kM);
  // I_xx = I_yy = m (3 r^2 + h^2) / 12 = 0.4 (0.0048 + 0.0144) / 12; I_zz = m r^2 / 2.
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected(0, 0) = expected(1, 1) = 6.4e-4;
  expected(2, 2) = 3.2e-4;
  EXPECT_EQ(d.mass.mass, kM);
  EXPECT_LE((d.mass.I_Com - expected).cwiseAbs().maxCoeff(), 1e-9) << d.mass.I_Com;
  EXPECT_LE(d.mass.p_BCom.norm(), 1e-9);
}

TEST(CylinderWorkpiece, TwelveSideGripsForJawsThenTheTop) {
  const ObjectDescription d = Workpiece::cylinder("can", kR, kH, kM);
  ASSERT_EQ(d.grip_sites.size(), 13u);
  for (int k = 0; k < kCylinderSideGrips; ++k) {
    const int deg = 30 * k;
    const GripSite& s = d.grip_sites[static_cast<std::size_t>(k)];
    ASSERT_EQ(s.frame, "grip_side_" + std::to_string(deg));
    EXPECT_EQ(s.tools, ToolKinds::ParallelJaw);
    EXPECT_NEAR(s.jaw_width, 0.08, 1e-12);  // the diameter
    // On the side at half height, z toward the axis, x up, y tangential (jaws across the diameter).
    const double a = deg * std::numbers::pi / 180.0;
    const Vector3d out(std::cos(a), std::sin(a), 0.0);
    const Pose& X = fixed(d, s.frame);
    EXPECT_LE((X.translation() - kR * out).norm(), 1e-9) << s.frame;
    const Eigen::Matrix3d R = X.rotation().toRotationMatrix();
    EXPECT_LE((R.col(2) + out).norm(), 1e-9) << s.frame;
    EXPECT_LE((R.col(0) - Vector3d::UnitZ()).norm(), 1e-9) << s.frame;
    EXPECT_LE((R.col(1) - Vector3d(-std::sin(a), std::cos(a), 0)).norm(), 1e-9) << s.frame;
  }
  // grip_side_0 exactly, and the top: at the top face's centre, z down, x along the base's x.
  EXPECT_TRUE(poses_near(fixed(d, "grip_side_0"),
                         Pose::from_rotation_matrix((Eigen::Matrix3d() << 0, 0, -1, 0, 1, 0, 1, 0, 0).finished(),
                                                    Vector3d(kR, 0, 0))));
  const GripSite& top = d.grip_sites.back();
  EXPECT_EQ(top.frame, "grip_top");
  EXPECT_EQ(top.tools, ToolKinds::Vacuum | ToolKinds::ParallelJaw);
  EXPECT_NEAR(top.jaw_width, 0.08, 1e-12);
  EXPECT_TRUE(poses_near(fixed(d, "grip_top"), Pose::from_xyz_rpy(0, 0, 0.06, std::numbers::pi, 0, 0)));
}

TEST(CylinderWorkpiece, GripFramesFollowTheCanInTheWorld) {
  World world;
  // Standing on the floor at (1, 2), turned by 90 degrees: its grip_side_0 faces the world's +y.
  const PhysicalObject& can =
      world.add_object(Workpiece::cylinder("can", kR, kH, kM), Pose::from_xyz_rpy(1, 2, 0.06, 0, 0, std::numbers::pi / 2));
  const Pose X_W = world.frames().world_pose(can.frame("grip_side_0"));
  EXPECT_LE((X_W.translation() - Vector3d(1, 2.04, 0.06)).norm(), 1e-9);
  EXPECT_LE((X_W.rotation() * Vector3d::UnitZ() - Vector3d(0, -1, 0)).norm(), 1e-9);
  EXPECT_LE((world.frames().world_pose(can.frame("bottom")).translation() - Vector3d(1, 2, 0)).norm(), 1e-9);
}

TEST(CylinderWorkpiece, BadDimensionsAndOtherShapesAreRefused) {
  World world;
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.add_object(Workpiece::cylinder("thin", -0.01, kH, kM), Pose::identity()); },
                                      {"thin", "cylinder radius", "-0.01"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.add_object(Workpiece::cylinder("flat", kR, 0.0, kM), Pose::identity()); },
                                      {"flat", "cylinder length", "0"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.add_object(Workpiece::cylinder("air", kR, kH, -1.0), Pose::identity()); },
                                      {"air", "mass", "-1"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { Workpiece::solid("ball", Sphere{0.1}, 1.0); },
                                      {"a workpiece is a box, a cylinder or a mesh, not a sphere r 0.1"}));
  EXPECT_EQ(world.objects().size(), 0u);
}

TEST(CylinderWorkpiece, ResizeBoxRefusesACylinderNamingItsShape) {
  World world;
  const PhysicalObject& can = world.add_object(Workpiece::cylinder("can", kR, kH, kM), Pose::from_translation(0, 0, 0.06));
  const std::size_t frames = world.frames().size();
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.resize_box(can, {0.1, 0.1, 0.1}); },
                                      {"resize_box: 'can'", "cylinder r 0.04 l 0.12", "box workpieces only"}));
  EXPECT_EQ(world.frames().size(), frames);
  EXPECT_EQ(std::get<Cylinder>(can.geometry()[0].shape).radius, kR);
}

TEST(CylinderWorkpiece, ABoxStillHasItsFiveGripsInOrder) {
  const ObjectDescription d = Workpiece::box("box", {0.4, 0.3, 0.2}, 2.0);
  ASSERT_EQ(d.grip_sites.size(), 5u);
  EXPECT_EQ(d.grip_sites[0].frame, "grip_top");
  EXPECT_EQ(d.grip_sites[0].jaw_width, 0.3);
  EXPECT_EQ(d.grip_sites[4].frame, "grip_ny");
  EXPECT_TRUE(poses_near(fixed(d, "grip_top"), Pose::from_xyz_rpy(0, 0, 0.1, std::numbers::pi, 0, 0)));
}

}  // namespace
}  // namespace centric
