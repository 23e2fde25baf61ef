// Known-value and behaviour tests of centric::FrameGraph: fixed chains, joints, sampled and
// time-function relations, the clock, reparenting, removal, names, separate trees, non-throwing
// lookups, edit validation and the dumps.
#include "centric/world/frame_graph.hpp"

#include "centric/world/frame_errors.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace centric {
namespace {

using namespace test_support;

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-9;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double deg(double d) { return d * kPi / 180.0; }

Pose xyz_rpy(double x, double y, double z, double roll, double pitch, double yaw) {
  return Pose::from_xyz_rpy(x, y, z, roll, pitch, yaw);
}
Pose xyz(double x, double y, double z) { return Pose::from_translation(x, y, z); }

bool contains(std::string_view haystack, std::string_view needle) {
  return haystack.find(needle) != std::string_view::npos;
}

std::size_t count_occurrences(std::string_view haystack, std::string_view needle) {
  std::size_t n = 0;
  for (std::size_t pos = haystack.find(needle); pos != std::string_view::npos; pos = haystack.find(needle, pos + 1))
    ++n;
  return n;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);) out.push_back(line);
  return out;
}

// An arbitrary pose that no lookup here produces, to see that failed lookups leave it alone.
const Pose kSentinel = Pose::from_xyz_rpy(123, 456, 789, 0.1, 0.2, 0.3);

// ---------------------------------------------------------------------------------------------
// Fixed chains

// world
// └── table   fixed xyz(1, 0, 0)
//     └── box fixed xyz(0, 0, 0.5) yaw 90°
// X_WB = xyz(1, 0, 0.5) yaw 90°;  X_BW = xyz(0, 1, -0.5) yaw -90°;  X_TB = xyz(0, 0, 0.5) yaw 90°
TEST(FrameGraphFixed, ChainKnownValues) {
  FrameGraph g;
  const FrameId table = g.add_frame("table", g.world(), xyz(1, 0, 0));
  const FrameId box = g.add_frame("box", table, xyz_rpy(0, 0, 0.5, 0, 0, deg(90)));
  EXPECT_TRUE(poses_near(g.lookup(g.world(), box), xyz_rpy(1, 0, 0.5, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.lookup(box, g.world()), xyz_rpy(0, 1, -0.5, 0, 0, deg(-90))));
  EXPECT_TRUE(poses_near(g.lookup(table, box), xyz_rpy(0, 0, 0.5, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.world_pose(box), xyz_rpy(1, 0, 0.5, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.lookup(box, box), Pose::identity(), 1e-15));
  // By name, and at an explicit time (fixed relations hold at every time).
  EXPECT_TRUE(poses_near(g.lookup("world", "box"), xyz_rpy(1, 0, 0.5, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.lookup("box", "world", -1e6), xyz_rpy(0, 1, -0.5, 0, 0, deg(-90))));
  EXPECT_TRUE(poses_near(g.lookup(g.world(), box, 1e6), xyz_rpy(1, 0, 0.5, 0, 0, deg(90))));
}

// world
// ├── table             fixed xyz(1, 0, 0)
// │   ├── box1          fixed xyz(0, 0.5, 0) yaw 90°
// │   └── box2          fixed xyz(0, -0.5, 0)
// └── robot/base        fixed xyz(0, 2, 0) yaw 180°
//     └── robot/flange  fixed xyz(0.5, 0, 1)
// X_{box1,box2}: box2 is 1 m along table -y from box1; box1's x is table y, so xyz(-1, 0, 0) yaw -90°.
// robot/flange in the world: (0, 2, 0) + Rz(180)(0.5, 0, 1) = (-0.5, 2, 1), yaw 180°.
// X_{box2,flange} = xyz(-1.5, 2.5, 1) yaw 180° (box2 is at (1, -0.5, 0), unrotated).
TEST(FrameGraphFixed, LookupBetweenBranchesGoesThroughTheCommonAncestor) {
  FrameGraph g;
  const FrameId table = g.add_frame("table", g.world(), xyz(1, 0, 0));
  const FrameId box1 = g.add_frame("box1", table, xyz_rpy(0, 0.5, 0, 0, 0, deg(90)));
  const FrameId box2 = g.add_frame("box2", table, xyz(0, -0.5, 0));
  const FrameId base = g.add_frame("robot/base", g.world(), xyz_rpy(0, 2, 0, 0, 0, deg(180)));
  const FrameId flange = g.add_frame("robot/flange", base, xyz(0.5, 0, 1));

  EXPECT_TRUE(poses_near(g.lookup(box1, box2), xyz_rpy(-1, 0, 0, 0, 0, deg(-90))));
  EXPECT_TRUE(poses_near(g.lookup(box2, box1), xyz_rpy(0, 1, 0, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.world_pose(flange), xyz_rpy(-0.5, 2, 1, 0, 0, deg(180))));
  EXPECT_TRUE(poses_near(g.lookup(box2, flange), xyz_rpy(-1.5, 2.5, 1, 0, 0, deg(180))));
  // By name gives the very same numbers as by id.
  EXPECT_EQ(g.lookup("box2", "robot/flange"), g.lookup(box2, flange));
  EXPECT_EQ(g.lookup("box1", "box2", 3.0), g.lookup(box1, box2, 3.0));
  // X_AB * X_BC == X_AC across the branches.
  EXPECT_TRUE(poses_near(g.lookup(box1, table) * g.lookup(table, flange), g.lookup(box1, flange)));
}

TEST(FrameGraphFixed, StructureQueries) {
  FrameGraph g;
  EXPECT_EQ(g.size(), 1u);
  EXPECT_EQ(g.name(g.world()), "world");
  EXPECT_FALSE(g.parent(g.world()).valid());
  EXPECT_EQ(g.root(g.world()), g.world());
  const FrameId a = g.add_frame("a", g.world(), xyz(1, 0, 0));
  const FrameId b = g.add_frame("b", a, xyz(0, 1, 0));
  const FrameId c = g.add_frame("c", a, xyz(0, 0, 1));
  EXPECT_EQ(g.size(), 4u);
  EXPECT_EQ(g.parent(b), a);
  EXPECT_EQ(g.children(a), (std::vector<FrameId>{b, c}));
  EXPECT_EQ(g.root(c), g.world());
  EXPECT_EQ(g.id("b"), b);
  EXPECT_EQ(g.find("c"), c);
  EXPECT_FALSE(g.find("d").has_value());
  EXPECT_EQ(g.frames(), (std::vector<FrameId>{g.world(), a, b, c}));
  EXPECT_EQ(g.relation_kind(b), RelationKind::Fixed);
  EXPECT_TRUE(poses_near(std::get<FixedRelation>(g.relation(b)).X_PF, xyz(0, 1, 0), 0.0));
}

// world -> a (xyz(1, 0, 0)) -> b (xyz(0, 1, 0)): moving a moves b, the cached pose is refreshed.
TEST(FrameGraphFixed, SetFixedPoseMovesTheSubtree) {
  FrameGraph g;
  const FrameId a = g.add_frame("a", g.world(), xyz(1, 0, 0));
  const FrameId b = g.add_frame("b", a, xyz(0, 1, 0));
  ASSERT_TRUE(poses_near(g.world_pose(b), xyz(1, 1, 0)));
  g.set_fixed_pose(a, xyz_rpy(0, 0, 2, 0, 0, deg(90)));
  // b at Rz(90)(0, 1, 0) + (0, 0, 2) = (-1, 0, 2), yaw 90°
  EXPECT_TRUE(poses_near(g.world_pose(b), xyz_rpy(-1, 0, 2, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.lookup(b, a), xyz(0, -1, 0)));
}

// world -> a (fixed) -> b (fixed xyz(0, 0, 1)); a switches to x(t) = 2t and back to fixed.
TEST(FrameGraphFixed, SetRelationSwitchesKinds) {
  FrameGraph g;
  const FrameId a = g.add_frame("a", g.world(), xyz(1, 0, 0));
  const FrameId b = g.add_frame("b", a, xyz(0, 0, 1));
  g.set_relation(a, function_of_time([](double t) { return xyz(2 * t, 0, 0); }));
  EXPECT_EQ(g.relation_kind(a), RelationKind::TimeFunction);
  EXPECT_TRUE(poses_near(g.lookup(g.world(), b, 1.5), xyz(3, 0, 1)));
  EXPECT_TRUE(poses_near(g.lookup(g.world(), b, 0.0), xyz(0, 0, 1)));
  g.set_relation(a, fixed(xyz(0, 5, 0)));
  EXPECT_EQ(g.relation_kind(a), RelationKind::Fixed);
  EXPECT_TRUE(poses_near(g.lookup(g.world(), b, 1.5), xyz(0, 5, 1)));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.set_relation(g.world(), fixed(xyz(1, 0, 0))); }, {"'world'"}));
}

// ---------------------------------------------------------------------------------------------
// Joints

// world
// └── base       fixed xyz(0, 0, 1)
//     └── link1  revolute about z, X_PJ = xyz(0, 0, 0.5), q
//         └── tool fixed xyz(1, 0, 0)
// q = 0:    tool at (1, 0, 1.5)
// q = 90°:  tool at (0, 1, 1.5), yaw 90°
// q = 180°: tool at (-1, 0, 1.5), yaw 180°
TEST(FrameGraphJoint, RevoluteKnownValues) {
  FrameGraph g;
  const FrameId base = g.add_frame("base", g.world(), xyz(0, 0, 1));
  const FrameId link1 = g.add_frame("link1", base, revolute(Eigen::Vector3d::UnitZ(), xyz(0, 0, 0.5)));
  const FrameId tool = g.add_frame("tool", link1, xyz(1, 0, 0));
  EXPECT_EQ(g.relation_kind(link1), RelationKind::Joint);
  EXPECT_TRUE(poses_near(g.world_pose(tool), xyz(1, 0, 1.5)));
  g.set_joint_value(link1, deg(90));
  EXPECT_TRUE(poses_near(g.world_pose(tool), xyz_rpy(0, 1, 1.5, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.lookup(base, link1), xyz_rpy(0, 0, 0.5, 0, 0, deg(90))));
  g.set_joint_value(link1, deg(180));
  EXPECT_TRUE(poses_near(g.world_pose(tool), xyz_rpy(-1, 0, 1.5, 0, 0, deg(180))));
  EXPECT_TRUE(poses_near(g.lookup(tool, base), xyz_rpy(-1, 0, -0.5, 0, 0, deg(180))));
  // The relation reports the value that was set.
  const auto joint = std::get<JointRelation>(g.relation(link1));
  EXPECT_EQ(joint.value, deg(180));
  EXPECT_EQ(joint.type, JointType::Revolute);
  EXPECT_TRUE(poses_near(joint.pose(), xyz_rpy(0, 0, 0.5, 0, 0, deg(180))));
}

// world
// └── rail     fixed xyz(0, 0, 0.5) yaw 90°
//     └── slider prismatic along J's x (world y after the yaw), X_PJ = xyz(1, 0, 0), q [m]
// q = 0.25: slider at rail(1.25, 0, 0) = world (0, 1.25, 0.5), yaw 90°
TEST(FrameGraphJoint, PrismaticKnownValues) {
  FrameGraph g;
  const FrameId rail = g.add_frame("rail", g.world(), xyz_rpy(0, 0, 0.5, 0, 0, deg(90)));
  const FrameId slider = g.add_frame("slider", rail, prismatic(Eigen::Vector3d::UnitX(), xyz(1, 0, 0), 0.1));
  EXPECT_TRUE(poses_near(g.world_pose(slider), xyz_rpy(0, 1.1, 0.5, 0, 0, deg(90))));
  g.set_joint_value(slider, 0.25);
  EXPECT_TRUE(poses_near(g.world_pose(slider), xyz_rpy(0, 1.25, 0.5, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.lookup(rail, slider), xyz(1.25, 0, 0)));
  g.set_joint_value(slider, -2.0);
  EXPECT_TRUE(poses_near(g.world_pose(slider), xyz_rpy(0, -1, 0.5, 0, 0, deg(90))));
  EXPECT_EQ(std::get<JointRelation>(g.relation(slider)).type, JointType::Prismatic);
}

// A recorder skips what rests while the revision stays: joint values move frames without
// changing it; every edit of the tree changes it.
TEST(FrameGraphJoint, StructureRevisionChangesWithEveryEditButJointValues) {
  FrameGraph g;
  const FrameId arm = g.add_frame("arm", g.world(), revolute(Eigen::Vector3d::UnitZ()));
  const FrameId tool = g.add_frame("tool", arm, xyz(1, 0, 0));
  const FrameId box = g.add_frame("box", g.world(), xyz(0, 2, 0));
  std::uint64_t last = g.structure_revision();
  const auto changed = [&] {
    const std::uint64_t now = g.structure_revision();
    const bool up = now > last;
    last = now;
    return up;
  };
  g.set_joint_value(arm, deg(90));
  g.set_joint_values(std::vector<FrameId>{arm}, std::vector<double>{deg(45)});
  EXPECT_FALSE(changed());
  EXPECT_TRUE(poses_near(g.world_pose(box), xyz(0, 2, 0)));  // the box rests
  g.reparent(box, tool);
  EXPECT_TRUE(changed());
  g.reparent(box, g.world(), fixed(xyz(0, 3, 0)));
  EXPECT_TRUE(changed());
  g.set_fixed_pose(box, xyz(0, 4, 0));
  EXPECT_TRUE(changed());
  g.set_relation(box, fixed(xyz(0, 5, 0)));
  EXPECT_TRUE(changed());
  const FrameId extra = g.add_frame("extra", box, xyz(0, 0, 1));
  EXPECT_TRUE(changed());
  g.remove(extra);
  EXPECT_TRUE(changed());
  EXPECT_TRUE(poses_near(g.world_pose(tool), xyz_rpy(std::sqrt(0.5), std::sqrt(0.5), 0, 0, 0, deg(45))));
  EXPECT_FALSE(changed());  // lookups change nothing
}

// world
// └── j1  revolute z, q1
//     └── j2  revolute z, X_PJ = xyz(1, 0, 0), q2
//         └── j3 prismatic z, X_PJ = xyz(1, 0, 0), q3
// q = (90°, -90°, 0.5): j2 at Rz(90°)(1, 0, 0) = (0, 1, 0), yaw 90° - 90° = 0;
//                      j3 at (0, 1, 0) + (1, 0, 0.5) = (1, 1, 0.5), yaw 0
TEST(FrameGraphJoint, SetJointValuesAppliesTheBatch) {
  FrameGraph g;
  const FrameId j1 = g.add_frame("j1", g.world(), revolute(Eigen::Vector3d::UnitZ()));
  const FrameId j2 = g.add_frame("j2", j1, revolute(Eigen::Vector3d::UnitZ(), xyz(1, 0, 0)));
  const FrameId j3 = g.add_frame("j3", j2, prismatic(Eigen::Vector3d::UnitZ(), xyz(1, 0, 0)));
  const std::vector<FrameId> joints{j3, j1, j2};  // any order
  const std::vector<double> values{0.5, deg(90), deg(-90)};
  g.set_joint_values(joints, values);
  EXPECT_TRUE(poses_near(g.world_pose(j2), xyz(0, 1, 0)));
  EXPECT_TRUE(poses_near(g.lookup(j1, j2), xyz_rpy(1, 0, 0, 0, 0, deg(-90))));
  EXPECT_TRUE(poses_near(g.world_pose(j3), xyz(1, 1, 0.5)));
  EXPECT_EQ(std::get<JointRelation>(g.relation(j1)).value, deg(90));
  EXPECT_EQ(std::get<JointRelation>(g.relation(j2)).value, deg(-90));
  EXPECT_EQ(std::get<JointRelation>(g.relation(j3)).value, 0.5);
}

// The same tree; every bad batch is refused and leaves all three joints as they were.
TEST(FrameGraphJoint, BadBatchChangesNothing) {
  FrameGraph g;
  const FrameId j1 = g.add_frame("j1", g.world(), revolute(Eigen::Vector3d::UnitZ()));
  const FrameId j2 = g.add_frame("j2", j1, revolute(Eigen::Vector3d::UnitZ(), xyz(1, 0, 0)));
  const FrameId fixed_frame = g.add_frame("plate", j2, xyz(1, 0, 0));
  g.set_joint_values(std::vector<FrameId>{j1, j2}, std::vector<double>{0.1, 0.2});
  const Pose before = g.world_pose(fixed_frame);

  auto unchanged = [&] {
    EXPECT_EQ(std::get<JointRelation>(g.relation(j1)).value, 0.1);
    EXPECT_EQ(std::get<JointRelation>(g.relation(j2)).value, 0.2);
    EXPECT_EQ(g.world_pose(fixed_frame), before);
  };
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] { g.set_joint_values(std::vector<FrameId>{j1, j2}, std::vector<double>{1.0}); }, {"2 frames but 1 values"}));
  unchanged();
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] { g.set_joint_values(std::vector<FrameId>{j1, j2}, std::vector<double>{1.0, kNaN}); },
      {"'j2'", "not finite"}));
  unchanged();
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] {
        g.set_joint_values(std::vector<FrameId>{j1, j2},
                           std::vector<double>{1.0, std::numeric_limits<double>::infinity()});
      },
      {"not finite"}));
  unchanged();
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] { g.set_joint_values(std::vector<FrameId>{j1, fixed_frame}, std::vector<double>{1.0, 2.0}); },
      {"'plate'", "fixed"}));
  unchanged();
  EXPECT_TRUE(throws<UnknownFrame>(
      [&] { g.set_joint_values(std::vector<FrameId>{j1, FrameId{}}, std::vector<double>{1.0, 2.0}); }));
  unchanged();
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.set_joint_value(j1, kNaN); }, {"'j1'"}));
  unchanged();
}

TEST(FrameGraphJoint, EditsOfTheWrongKindAreRefused) {
  FrameGraph g;
  const FrameId joint = g.add_frame("joint", g.world(), revolute(Eigen::Vector3d::UnitX()));
  const FrameId plate = g.add_frame("plate", g.world(), xyz(1, 0, 0));
  const FrameId cam = g.add_frame("cam", g.world(), sampled({{0.0, xyz(0, 0, 1)}}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.set_fixed_pose(joint, xyz(1, 2, 3)); },
                                            {"set_fixed_pose", "'joint'", "joint relation"}));
  EXPECT_TRUE(poses_near(g.world_pose(joint), Pose::identity(), 0.0));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.set_fixed_pose(g.world(), xyz(1, 2, 3)); }, {"root"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.set_joint_value(plate, 1.0); }, {"'plate'", "fixed"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.set_joint_value(cam, 1.0); }, {"'cam'", "sampled"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.add_sample(plate, 1.0, xyz(0, 0, 0)); }, {"'plate'"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.add_sample(cam, kNaN, xyz(0, 0, 0)); }, {"'cam'", "not finite"}));
  EXPECT_TRUE(throws<UnknownFrame>([&] { g.set_fixed_pose(FrameId{}, xyz(0, 0, 0)); }));
}

// A six-joint arm whose axis is accepted (within 1e-6 of unit length) but not exactly unit:
// world -> j0 -> ... -> j5 -> tip, each joint revolute about (0.6, 0.8 (1 + 1e-9), 0) at
// X_PJ = xyz(1, 0, 0), q = 1 rad; tip fixed xyz(1, 0, 0). The reference uses the normalised axis.
TEST(FrameGraphJoint, NearlyUnitAxisIsNormalised) {
  FrameGraph g;
  const Eigen::Vector3d axis(0.6, 0.8 * (1 + 1e-9), 0);
  ASSERT_GT(axis.norm() - 1.0, 5e-10);
  FrameId parent = g.world();
  Pose expected;
  for (int k = 0; k < 6; ++k) {
    parent = g.add_frame(cat("j", std::to_string(k)), parent, revolute(axis, xyz(1, 0, 0), 1.0));
    expected = expected * xyz(1, 0, 0) * Pose::from_rotation(Eigen::Quaterniond(Eigen::AngleAxisd(1.0, axis.normalized())));
  }
  const FrameId tip = g.add_frame("tip", parent, xyz(1, 0, 0));
  expected = expected * xyz(1, 0, 0);
  EXPECT_NEAR(std::get<JointRelation>(g.relation(parent)).axis.norm(), 1.0, 1e-15);
  const Pose X = g.world_pose(tip);
  EXPECT_NEAR(X.rotation().norm(), 1.0, 1e-12);
  EXPECT_TRUE(poses_near(X, expected));
  g.set_joint_values(std::vector<FrameId>{parent}, std::vector<double>{-2.0});
  EXPECT_NEAR(g.world_pose(tip).rotation().norm(), 1.0, 1e-12);
  // An axis written with 8 decimals (off unit by 6e-9) is accepted too.
  const FrameId diagonal = g.add_frame("diagonal", g.world(), revolute(Eigen::Vector3d(0.70710678, 0.70710678, 0), xyz(0, 0, 0), 1.0));
  EXPECT_NEAR(std::get<JointRelation>(g.relation(diagonal)).axis.norm(), 1.0, 1e-15);
}

TEST(FrameGraphJoint, BadRelationsAreRefusedOnAdd) {
  FrameGraph g;
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] { g.add_frame("j", g.world(), revolute(Eigen::Vector3d(1, 1, 0))); }, {"'j'", "unit"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] { g.add_frame("j", g.world(), prismatic(Eigen::Vector3d(0, 0, kNaN))); }, {"'j'"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] { g.add_frame("j", g.world(), revolute(Eigen::Vector3d::UnitZ(), Pose::identity(), kNaN)); },
      {"'j'", "not finite"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.add_frame("s", g.world(), sampled({}, 0.0)); }, {"'s'", "history"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] { g.add_frame("s", g.world(), sampled({{kNaN, Pose::identity()}})); }, {"'s'", "not finite"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>(
      [&] { g.add_frame("f", g.world(), function_of_time(std::function<Pose(double)>{})); }, {"'f'", "empty"}));
  EXPECT_TRUE(throws<UnknownFrame>([&] { g.add_frame("x", FrameId{}, xyz(0, 0, 0)); }));
  EXPECT_EQ(g.size(), 1u);
  EXPECT_FALSE(g.find("j") || g.find("s") || g.find("f") || g.find("x"));
}

// ---------------------------------------------------------------------------------------------
// Sampled relations

// world
// └── cam       sampled: t = 0   xyz(0, 0, 0)
//     │                  t = 1   xyz(1, 0, 0) yaw 90°
//     │                  t = 3   xyz(1, 2, 0) yaw 90° roll 60°
//     ├── marker  fixed xyz(0.1, 0, 0)
//     └── lens    fixed xyz(0, 0, 0.05)
struct SampledFixture : ::testing::Test {
  FrameGraph g;
  const Pose s0 = xyz(0, 0, 0);
  const Pose s1 = xyz_rpy(1, 0, 0, 0, 0, deg(90));
  const Pose s3 = xyz_rpy(1, 2, 0, deg(60), 0, deg(90));
  // Samples given out of order: the relation sorts them.
  const FrameId cam = g.add_frame("cam", g.world(), sampled({{1.0, s1}, {0.0, s0}, {3.0, s3}}));
  const FrameId marker = g.add_frame("marker", cam, xyz(0.1, 0, 0));
  const FrameId lens = g.add_frame("lens", cam, xyz(0, 0, 0.05));
};

TEST_F(SampledFixture, HitsItsSamplesExactly) {
  EXPECT_EQ(g.lookup(g.world(), cam, 0.0), s0);
  EXPECT_EQ(g.lookup(g.world(), cam, 1.0), s1);
  EXPECT_EQ(g.lookup(g.world(), cam, 3.0), s3);
}

TEST_F(SampledFixture, InterpolatesLikeInterpolateBetweenSamples) {
  for (double t : {0.1, 0.25, 0.5, 0.999}) EXPECT_TRUE(poses_near(g.lookup(g.world(), cam, t), interpolate(s0, s1, t)));
  for (double t : {1.001, 1.5, 2.0, 2.75})
    EXPECT_TRUE(poses_near(g.lookup(g.world(), cam, t), interpolate(s1, s3, (t - 1.0) / 2.0)));
  // t = 0.5: translation halfway (0.5, 0, 0), yaw 45°.
  EXPECT_TRUE(poses_near(g.lookup(g.world(), cam, 0.5), xyz_rpy(0.5, 0, 0, 0, 0, deg(45))));
  // t = 2: halfway between yaw 90° and yaw 90° roll 60°, i.e. yaw 90° roll 30° at (1, 1, 0).
  EXPECT_TRUE(poses_near(g.lookup(g.world(), cam, 2.0), xyz_rpy(1, 1, 0, deg(30), 0, deg(90))));
  // The children follow: marker at cam(t = 0.5) * xyz(0.1, 0, 0).
  EXPECT_TRUE(poses_near(g.lookup(g.world(), marker, 0.5), xyz_rpy(0.5, 0, 0, 0, 0, deg(45)) * xyz(0.1, 0, 0)));
}

TEST_F(SampledFixture, OutOfSpanIsAnExtrapolationErrorNamingFrameAndSpan) {
  EXPECT_TRUE(throws<ExtrapolationError>([&] { (void)g.lookup(g.world(), cam, -0.5); },
                                         {"'cam'", "[0, 3]", "t = -0.5"}));
  EXPECT_TRUE(throws<ExtrapolationError>([&] { (void)g.lookup(g.world(), cam, 3.5); }, {"'cam'", "[0, 3]", "t = 3.5"}));
  // Through a child the error still names the sampled frame.
  EXPECT_TRUE(throws<ExtrapolationError>([&] { (void)g.lookup("marker", "world", 10.0); },
                                         {"'cam'", "'marker'", "[0, 3]"}));
  // At the default clock time 0 it is within the span.
  EXPECT_EQ(g.world_pose(cam), s0);
  Pose X = kSentinel;
  EXPECT_EQ(g.try_lookup(g.world(), marker, 4.0, X), LookupStatus::Extrapolation);
  EXPECT_EQ(X, kSentinel);
  std::string why;
  EXPECT_FALSE(g.can_lookup(g.world(), marker, 4.0, &why));
  EXPECT_TRUE(contains(why, "'cam'")) << why;
  EXPECT_TRUE(contains(why, "[0, 3]")) << why;
}

TEST_F(SampledFixture, EmptySampledRelationCannotBeLookedUp) {
  const FrameId empty = g.add_frame("empty", g.world(), sampled());
  EXPECT_TRUE(throws<ExtrapolationError>([&] { (void)g.lookup(g.world(), empty, 0.0); }, {"'empty'", "no samples"}));
}

// marker and lens sit below cam: cam's samples do not matter for the lookup between them.
// X_{marker,lens} = xyz(-0.1, 0, 0.05) at any time.
TEST_F(SampledFixture, LookupBelowTheSampledFrameWorksAtAnyTime) {
  for (double t : {-100.0, 0.5, 3.0, 1e9}) {
    EXPECT_TRUE(poses_near(g.lookup(marker, lens, t), xyz(-0.1, 0, 0.05)));
    EXPECT_TRUE(poses_near(g.lookup(cam, lens, t), xyz(0, 0, 0.05)));
    EXPECT_TRUE(poses_near(g.lookup(marker, cam, t), xyz(-0.1, 0, 0)));
    Pose X;
    EXPECT_EQ(g.try_lookup(lens, marker, t, X), LookupStatus::Ok);
    EXPECT_TRUE(g.can_lookup(marker, lens, t));
  }
}

TEST_F(SampledFixture, AddSampleExtendsTheSpanAndReplacesAtTheSameTime) {
  const Pose s5 = xyz(3, 3, 3);
  g.add_sample(cam, 5.0, s5);
  EXPECT_TRUE(poses_near(g.lookup(g.world(), cam, 4.0), interpolate(s3, s5, 0.5)));
  const Pose s5b = xyz(-3, 0, 0);
  g.add_sample(cam, 5.0, s5b);
  EXPECT_EQ(g.lookup(g.world(), cam, 5.0), s5b);
  // A sample inside the span splits the interval.
  const Pose s2 = xyz(0, 0, 9);
  g.add_sample(cam, 2.0, s2);
  EXPECT_EQ(g.lookup(g.world(), cam, 2.0), s2);
  EXPECT_TRUE(poses_near(g.lookup(g.world(), cam, 1.5), interpolate(s1, s2, 0.5)));
  EXPECT_TRUE(poses_near(g.lookup(g.world(), cam, 2.5), interpolate(s2, s3, 0.5)));
  const auto rel = std::get<SampledRelation>(g.relation(cam));
  ASSERT_EQ(rel.samples.size(), 5u);
  const std::vector<double> times{0, 1, 2, 3, 5};
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_EQ(rel.samples[i].t, times[i]);
  EXPECT_EQ(rel.samples[4].X_PF, s5b);
}

// world -> gyro: sampled yaw 170° at t = 0, yaw -170° at t = 1. The two quaternions have a
// negative dot product (and, flipped, a positive one): either way halfway is yaw 180°, not yaw 0°
// (the long way round), and t = 0.25 is yaw 175°.
TEST(FrameGraphSampled, InterpolatesOnTheShortArc) {
  const Pose a = xyz_rpy(0, 0, 0, 0, 0, deg(170));
  const Pose b = xyz_rpy(0, 0, 0, 0, 0, deg(-170));
  const Pose b_flipped(Eigen::Quaterniond(-b.rotation().coeffs()), b.translation());
  ASSERT_LT(a.rotation().coeffs().dot(b.rotation().coeffs()), 0.0);
  ASSERT_GT(a.rotation().coeffs().dot(b_flipped.rotation().coeffs()), 0.0);
  for (const Pose& end : {b, b_flipped}) {
    FrameGraph g;
    const FrameId gyro = g.add_frame("gyro", g.world(), sampled({{0.0, a}, {1.0, end}}));
    EXPECT_TRUE(poses_near(g.lookup(g.world(), gyro, 0.5), xyz_rpy(0, 0, 0, 0, 0, deg(180))));
    EXPECT_TRUE(poses_near(g.lookup(g.world(), gyro, 0.25), xyz_rpy(0, 0, 0, 0, 0, deg(175))));
    EXPECT_TRUE(poses_near(g.lookup(g.world(), gyro, 0.25), interpolate(a, end, 0.25)));
    EXPECT_TRUE(poses_near(g.lookup(g.world(), gyro, 0.8), interpolate(a, end, 0.8)));
    EXPECT_EQ(g.lookup(g.world(), gyro, 1.0), end);
  }
}

// Nearly equal rotations (below the slerp threshold) still interpolate like interpolate().
TEST(FrameGraphSampled, TinyRotationsInterpolate) {
  FrameGraph g;
  const Pose a = xyz_rpy(0, 0, 0, 0.3, 0, 0);
  const Pose b = xyz_rpy(1, 0, 0, 0.3 + 1e-7, 0, 0);
  const FrameId f = g.add_frame("f", g.world(), sampled({{0.0, a}, {2.0, b}}));
  for (double t : {0.2, 1.0, 1.9}) EXPECT_TRUE(poses_near(g.lookup(g.world(), f, t), interpolate(a, b, t / 2), 1e-12));
}

// world
// ├── camA  sampled over [0, 5]
// │   └── tagA fixed
// └── camB  sampled over [1, 3]
// lookup_latest(tagA, camB) uses t = 3, the newest time both have data for.
TEST(FrameGraphSampled, LookupLatestUsesTheNewestCommonTime) {
  auto clock = std::make_shared<SimulatedClock>(7.0);
  FrameGraph g(clock);
  const FrameId camA = g.add_frame("camA", g.world(), sampled({{0.0, xyz(0, 0, 0)}, {5.0, xyz(5, 0, 0)}}));
  const FrameId tagA = g.add_frame("tagA", camA, xyz(0, 0, 1));
  const FrameId camB = g.add_frame("camB", g.world(),
                                   sampled({{1.0, xyz(0, 1, 0)}, {3.0, xyz_rpy(0, 3, 0, 0, 0, deg(90))}}));
  const FrameId plate = g.add_frame("plate", g.world(), xyz(0, 0, -1));

  double t_used = -1;
  const Pose X = g.lookup_latest(tagA, camB, &t_used);
  EXPECT_EQ(t_used, 3.0);
  EXPECT_EQ(X, g.lookup(tagA, camB, 3.0));
  // camA at t = 3 is (3, 0, 0), tagA (3, 0, 1); camB at (0, 3, 0) yaw 90°.
  EXPECT_TRUE(poses_near(X, xyz_rpy(-3, 3, -1, 0, 0, deg(90))));

  // One sampled frame on the chain: its last sample time.
  EXPECT_TRUE(poses_near(g.lookup_latest(plate, tagA, &t_used), xyz(5, 0, 2)));
  EXPECT_EQ(t_used, 5.0);
  // No sampled frame on the chain (tagA and camA are below camA): the clock's time.
  EXPECT_TRUE(poses_near(g.lookup_latest(camA, tagA, &t_used), xyz(0, 0, 1)));
  EXPECT_EQ(t_used, 7.0);
  EXPECT_TRUE(poses_near(g.lookup_latest(g.world(), plate, &t_used), xyz(0, 0, -1)));
  EXPECT_EQ(t_used, 7.0);
  // A plain lookup now (t = 7) is past both spans.
  EXPECT_TRUE(throws<ExtrapolationError>([&] { (void)g.lookup(tagA, camB); }, {"t = 7"}));
}

// world -> imu: sampled, history 1 s; samples every 0.5 s from 0 to 10 keep [9, 10] only.
TEST(FrameGraphSampled, HistoryWindowDropsOldSamples) {
  FrameGraph g;
  const FrameId imu = g.add_frame("imu", g.world(), sampled({}, 1.0));
  for (int k = 0; k <= 20; ++k) g.add_sample(imu, 0.5 * k, xyz(k, 0, 0));
  const auto rel = std::get<SampledRelation>(g.relation(imu));
  EXPECT_EQ(rel.history, 1.0);
  ASSERT_EQ(rel.samples.size(), 3u);
  EXPECT_EQ(rel.samples.front().t, 9.0);
  EXPECT_EQ(rel.samples.back().t, 10.0);
  EXPECT_TRUE(throws<ExtrapolationError>([&] { (void)g.lookup(g.world(), imu, 8.75); }, {"[9, 10]"}));
  EXPECT_EQ(g.lookup(g.world(), imu, 9.0), xyz(18, 0, 0));
  EXPECT_TRUE(poses_near(g.lookup(g.world(), imu, 9.25), xyz(18.5, 0, 0)));
}

// A long stream (the buffer compacts its dropped prefix): samples every 0.125 s, history 1 s.
// sample k: xyz(0.01 k, 0, 0) yaw 0.001 k
TEST(FrameGraphSampled, LongStreamKeepsOnlyTheWindowAndStillInterpolates) {
  FrameGraph g;
  const FrameId imu = g.add_frame("imu", g.world(), sampled({}, 1.0));
  auto sample = [](int k) { return xyz_rpy(0.01 * k, 0, 0, 0, 0, 0.001 * k); };
  for (int k = 0; k <= 1000; ++k) {
    g.add_sample(imu, 0.125 * k, sample(k));
    if (k % 97 == 0 && k > 0) {
      const double t = 0.125 * (k - 1) + 0.0625;
      ASSERT_TRUE(poses_near(g.lookup(g.world(), imu, t), interpolate(sample(k - 1), sample(k), 0.5))) << k;
    }
  }
  const auto rel = std::get<SampledRelation>(g.relation(imu));
  ASSERT_EQ(rel.samples.size(), 9u);  // 124, 124.125, ..., 125
  EXPECT_EQ(rel.samples.front().t, 124.0);
  EXPECT_EQ(rel.samples.front().X_PF, sample(992));
  EXPECT_TRUE(poses_near(g.lookup(g.world(), imu, 124.0625), interpolate(sample(992), sample(993), 0.5)));
  EXPECT_TRUE(throws<ExtrapolationError>([&] { (void)g.lookup(g.world(), imu, 123.9); }, {"[124, 125]"}));
  // A late sample older than the window is dropped at once.
  g.add_sample(imu, 10.0, xyz(0, 0, 0));
  EXPECT_EQ(std::get<SampledRelation>(g.relation(imu)).samples.size(), 9u);
}

// ---------------------------------------------------------------------------------------------
// Time functions and the clock

// world
// └── conveyor  time function xyz(0.5 t, 0, 0)
//     └── part  fixed xyz(0, 0, 0.1)
// t = 2: part at (1, 0, 0.1); t = 4: (2, 0, 0.1)
TEST(FrameGraphTime, TimeFunctionRelation) {
  FrameGraph g;
  const FrameId conveyor =
      g.add_frame("conveyor", g.world(), function_of_time([](double t) { return xyz(0.5 * t, 0, 0); }));
  const FrameId part = g.add_frame("part", conveyor, xyz(0, 0, 0.1));
  EXPECT_EQ(g.relation_kind(conveyor), RelationKind::TimeFunction);
  EXPECT_TRUE(poses_near(g.lookup(g.world(), part, 2.0), xyz(1, 0, 0.1)));
  EXPECT_TRUE(poses_near(g.lookup(part, g.world(), 4.0), xyz(-2, 0, -0.1)));
  EXPECT_TRUE(poses_near(g.lookup(conveyor, part, 123.0), xyz(0, 0, 0.1)));
  const auto fn = std::get<TimeFunctionRelation>(g.relation(conveyor)).X_PF;
  ASSERT_TRUE(fn);
  EXPECT_TRUE(poses_near(fn(6.0), xyz(3, 0, 0)));
}

// world -> turntable: time function that throws for t > 1 ("encoder offline").
TEST(FrameGraphTime, ThrowingTimeFunctionIsReported) {
  FrameGraph g;
  const FrameId turntable = g.add_frame("turntable", g.world(), function_of_time([](double t) {
                                          if (t > 1.0) throw std::runtime_error("encoder offline");
                                          return xyz_rpy(0, 0, 0, 0, 0, t);
                                        }));
  const FrameId pin = g.add_frame("pin", turntable, xyz(1, 0, 0));
  EXPECT_TRUE(poses_near(g.lookup(g.world(), pin, 0.5), xyz_rpy(std::cos(0.5), std::sin(0.5), 0, 0, 0, 0.5)));
  EXPECT_TRUE(throws<FrameError>([&] { (void)g.lookup(g.world(), pin, 2.0); },
                                 {"'turntable'", "encoder offline", "t = 2"}));
  Pose X = kSentinel;
  EXPECT_EQ(g.try_lookup(g.world(), pin, 2.0, X), LookupStatus::RelationFailed);
  EXPECT_EQ(X, kSentinel);
  std::string why;
  EXPECT_FALSE(g.can_lookup(pin, g.world(), 2.0, &why));
  EXPECT_TRUE(contains(why, "encoder offline")) << why;
  // A function that throws something that is no std::exception.
  const FrameId bad = g.add_frame("bad", g.world(), function_of_time([](double) -> Pose { throw 42; }));
  EXPECT_EQ(g.try_lookup(g.world(), bad, 0.0, X), LookupStatus::RelationFailed);
  EXPECT_TRUE(throws<FrameError>([&] { (void)g.lookup(g.world(), bad, 0.0); }, {"'bad'"}));
}

// world -> conveyor (xyz(0.5 t, 0, 0)) -> part (xyz(0, 0, 0.1)); the clock drives "now".
TEST(FrameGraphTime, CurrentTimeComesFromTheClockGivenToTheConstructor) {
  auto clock = std::make_shared<SimulatedClock>(2.0);
  FrameGraph g(clock);
  EXPECT_EQ(&g.clock(), clock.get());
  const FrameId conveyor =
      g.add_frame("conveyor", g.world(), function_of_time([](double t) { return xyz(0.5 * t, 0, 0); }));
  const FrameId part = g.add_frame("part", conveyor, xyz(0, 0, 0.1));
  EXPECT_TRUE(poses_near(g.lookup(g.world(), part), xyz(1, 0, 0.1)));
  clock->set(4.0);
  EXPECT_EQ(g.clock().now(), 4.0);
  EXPECT_TRUE(poses_near(g.lookup(g.world(), part), xyz(2, 0, 0.1)));
  EXPECT_TRUE(poses_near(g.lookup("part", "world"), xyz(-2, 0, -0.1)));
  clock->advance(2.0);
  EXPECT_TRUE(poses_near(g.world_pose(part), xyz(3, 0, 0.1)));
}

TEST(FrameGraphTime, DefaultClockIsASimulatedClockAtZero) {
  FrameGraph g;
  EXPECT_EQ(g.clock().now(), 0.0);
  const FrameId cam = g.add_frame("cam", g.world(), sampled({{0.0, xyz(1, 0, 0)}, {1.0, xyz(2, 0, 0)}}));
  EXPECT_EQ(g.lookup(g.world(), cam), xyz(1, 0, 0));
}

// ---------------------------------------------------------------------------------------------
// Reparenting

// world
// ├── table         fixed xyz(1, 0, 0)
// │   └── box       fixed xyz(0, 0, 0.5) yaw 90°
// │       └── box/lid fixed xyz(0, 0, 0.1)
// └── robot         fixed xyz(0, 2, 0) yaw 180°
//     └── gripper   revolute z, X_PJ = xyz(0, 0, 1), q = 30°
// Grasp: reparent(box, gripper) keeps X_W,box = xyz(1, 0, 0.5) yaw 90° and X_W,lid = xyz(1, 0, 0.6) yaw 90°.
struct ReparentFixture : ::testing::Test {
  FrameGraph g;
  const FrameId table = g.add_frame("table", g.world(), xyz(1, 0, 0));
  const FrameId box = g.add_frame("box", table, xyz_rpy(0, 0, 0.5, 0, 0, deg(90)));
  const FrameId lid = g.add_frame("box/lid", box, xyz(0, 0, 0.1));
  const FrameId robot = g.add_frame("robot", g.world(), xyz_rpy(0, 2, 0, 0, 0, deg(180)));
  const FrameId gripper =
      g.add_frame("gripper", robot, revolute(Eigen::Vector3d::UnitZ(), xyz(0, 0, 1), deg(30)));
};

TEST_F(ReparentFixture, KeepsTheWorldPoseAndTheNewRelationIsFixed) {
  const Pose X_WB = g.world_pose(box);
  const Pose X_WL = g.world_pose(lid);
  ASSERT_TRUE(poses_near(X_WB, xyz_rpy(1, 0, 0.5, 0, 0, deg(90))));
  g.reparent(box, gripper);
  EXPECT_TRUE(poses_near(g.world_pose(box), X_WB, 1e-12));
  EXPECT_TRUE(poses_near(g.world_pose(lid), X_WL, 1e-12));
  EXPECT_EQ(g.parent(box), gripper);
  EXPECT_EQ(g.children(gripper), std::vector<FrameId>{box});
  EXPECT_TRUE(g.children(table).empty());
  EXPECT_EQ(g.relation_kind(box), RelationKind::Fixed);
  // X_gripper,box = X_W,gripper^-1 X_W,box. Gripper at (0, 2, 1), yaw 210°.
  const Pose X_WG = xyz_rpy(0, 2, 1, 0, 0, deg(210));
  EXPECT_TRUE(poses_near(std::get<FixedRelation>(g.relation(box)).X_PF, X_WG.inverse() * X_WB));
  // The box now moves with the gripper: q = 120° turns it by another 90° about the gripper's z.
  g.set_joint_value(gripper, deg(120));
  const Pose X_WG2 = xyz_rpy(0, 2, 1, 0, 0, deg(300));
  EXPECT_TRUE(poses_near(g.world_pose(box), X_WG2 * X_WG.inverse() * X_WB));
  EXPECT_TRUE(poses_near(g.lookup(gripper, lid), X_WG.inverse() * X_WL));
  // Put it back on the table: the pose in the table is where the gripper left it.
  const Pose X_W_now = g.world_pose(box);
  g.reparent(box, table);
  EXPECT_TRUE(poses_near(g.world_pose(box), X_W_now, 1e-12));
  EXPECT_TRUE(poses_near(g.lookup(table, box), xyz(-1, 0, 0) * X_W_now, 1e-12));
}

TEST_F(ReparentFixture, KeepsThePoseAtTheCurrentTimeOfTimeDependentChains) {
  auto clock = std::make_shared<SimulatedClock>(2.0);
  FrameGraph h(clock);
  const FrameId conveyor =
      h.add_frame("conveyor", h.world(), function_of_time([](double t) { return xyz(0.5 * t, 0, 0); }));
  const FrameId part = h.add_frame("part", h.world(), xyz(3, 0, 0));
  h.reparent(part, conveyor);  // at t = 2 the conveyor is at x = 1: part at conveyor(2, 0, 0)
  EXPECT_TRUE(poses_near(h.world_pose(part), xyz(3, 0, 0), 1e-12));
  EXPECT_TRUE(poses_near(h.lookup(conveyor, part), xyz(2, 0, 0)));
  clock->set(4.0);  // now it rides along
  EXPECT_TRUE(poses_near(h.world_pose(part), xyz(4, 0, 0)));
}

TEST_F(ReparentFixture, WithAnExplicitRelation) {
  g.reparent(box, gripper, revolute(Eigen::Vector3d::UnitX(), xyz(0, 0, 0.2), deg(90)));
  EXPECT_EQ(g.parent(box), gripper);
  EXPECT_EQ(g.relation_kind(box), RelationKind::Joint);
  const Pose X_WG = xyz_rpy(0, 2, 1, 0, 0, deg(210));
  EXPECT_TRUE(poses_near(g.world_pose(box), X_WG * xyz_rpy(0, 0, 0.2, deg(90), 0, 0)));
  EXPECT_TRUE(poses_near(g.world_pose(lid), X_WG * xyz_rpy(0, 0, 0.2, deg(90), 0, 0) * xyz(0, 0, 0.1)));
  g.set_joint_value(box, 0.0);
  EXPECT_TRUE(poses_near(g.world_pose(lid), X_WG * xyz(0, 0, 0.3)));
}

TEST_F(ReparentFixture, CyclesAreRefusedAndChangeNothing) {
  const Pose X_WT = g.world_pose(table);
  EXPECT_TRUE(throws<CycleError>([&] { g.reparent(table, lid); }, {"'table'", "'box/lid'", "below"}));
  EXPECT_TRUE(throws<CycleError>([&] { g.reparent(table, box); }, {"'table'", "'box'"}));
  EXPECT_TRUE(throws<CycleError>([&] { g.reparent(table, table); }, {"'table'", "own parent"}));
  EXPECT_TRUE(throws<CycleError>([&] { g.reparent(box, lid, fixed(xyz(0, 0, 0))); }, {"'box'", "'box/lid'"}));
  EXPECT_TRUE(throws<CycleError>([&] { g.reparent(box, box, fixed(xyz(0, 0, 0))); }, {"own parent"}));
  EXPECT_EQ(g.parent(table), g.world());
  EXPECT_EQ(g.parent(box), table);
  EXPECT_EQ(g.parent(lid), box);
  EXPECT_EQ(g.relation_kind(table), RelationKind::Fixed);
  EXPECT_EQ(g.world_pose(table), X_WT);
  EXPECT_TRUE(poses_near(g.world_pose(lid), xyz_rpy(1, 0, 0.6, 0, 0, deg(90))));
}

TEST_F(ReparentFixture, TheWorldCannotBeReparentedOrRemoved) {
  EXPECT_TRUE(throws<FrameError>([&] { g.reparent(g.world(), table); }));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.reparent(g.world(), table, fixed(xyz(0, 0, 0))); }, {"world"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.remove(g.world()); }, {"world"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.remove(g.world(), RemoveMode::WithSubtree); }, {"world"}));
  EXPECT_TRUE(g.contains(g.world()));
  EXPECT_FALSE(g.parent(g.world()).valid());
  EXPECT_EQ(g.size(), 6u);
}

TEST_F(ReparentFixture, UnknownFramesAreRefused) {
  EXPECT_TRUE(throws<UnknownFrame>([&] { g.reparent(box, FrameId{}); }));
  EXPECT_TRUE(throws<UnknownFrame>([&] { g.reparent(FrameId{}, box); }));
  EXPECT_EQ(g.parent(box), table);
}

// ---------------------------------------------------------------------------------------------
// Removal and ids

// world
// └── shelf
//     ├── shelf/a
//     │   └── shelf/a/x
//     └── shelf/b
TEST(FrameGraphRemove, FrameOnlyRefusesAFrameWithChildren) {
  FrameGraph g;
  const FrameId shelf = g.add_frame("shelf", g.world(), xyz(1, 0, 0));
  const FrameId a = g.add_frame("shelf/a", shelf, xyz(0, 1, 0));
  const FrameId x = g.add_frame("shelf/a/x", a, xyz(0, 0, 1));
  const FrameId b = g.add_frame("shelf/b", shelf, xyz(0, -1, 0));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.remove(shelf); }, {"'shelf'", "'shelf/a'", "'shelf/b'"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.remove(a, RemoveMode::FrameOnly); }, {"'shelf/a/x'"}));
  EXPECT_EQ(g.size(), 5u);
  EXPECT_TRUE(g.contains(shelf) && g.contains(a) && g.contains(x) && g.contains(b));
  // A leaf goes.
  g.remove(x);
  EXPECT_FALSE(g.contains(x));
  EXPECT_TRUE(g.children(a).empty());
  EXPECT_EQ(g.size(), 4u);
  EXPECT_TRUE(poses_near(g.world_pose(a), xyz(1, 1, 0)));
}

TEST(FrameGraphRemove, WithSubtreeRemovesAllOfThem) {
  FrameGraph g;
  const FrameId shelf = g.add_frame("shelf", g.world(), xyz(1, 0, 0));
  const FrameId a = g.add_frame("shelf/a", shelf, xyz(0, 1, 0));
  const FrameId x = g.add_frame("shelf/a/x", a, xyz(0, 0, 1));
  const FrameId b = g.add_frame("shelf/b", shelf, revolute(Eigen::Vector3d::UnitZ()));
  const FrameId other = g.add_frame("other", g.world(), xyz(0, 0, 3));
  g.remove(shelf, RemoveMode::WithSubtree);
  EXPECT_EQ(g.size(), 2u);
  for (FrameId f : {shelf, a, x, b}) {
    EXPECT_FALSE(g.contains(f));
    EXPECT_TRUE(throws<UnknownFrame>([&] { (void)g.lookup(g.world(), f); }, {"removed"}));
    EXPECT_TRUE(throws<UnknownFrame>([&] { (void)g.name(f); }));
    EXPECT_TRUE(throws<UnknownFrame>([&] { g.remove(f); }));
  }
  for (const char* n : {"shelf", "shelf/a", "shelf/a/x", "shelf/b"}) EXPECT_FALSE(g.find(n).has_value()) << n;
  EXPECT_EQ(g.children(g.world()), std::vector<FrameId>{other});
  EXPECT_EQ(g.frames(), (std::vector<FrameId>{g.world(), other}));
  EXPECT_TRUE(poses_near(g.world_pose(other), xyz(0, 0, 3)));
  // The names are free again.
  const FrameId shelf2 = g.add_frame("shelf", other, xyz(1, 0, 0));
  EXPECT_TRUE(poses_near(g.world_pose(shelf2), xyz(1, 0, 3)));
}

TEST(FrameGraphRemove, RemovedIdStaysUnknownAfterItsSlotIsReused) {
  FrameGraph g;
  const FrameId old_id = g.add_frame("old", g.world(), xyz(1, 0, 0));
  g.remove(old_id);
  // Add frames until one lands in the freed slot.
  FrameId reused;
  for (int k = 0; k < 8 && reused.index != old_id.index; ++k)
    reused = g.add_frame(cat("new", std::to_string(k)), g.world(), xyz(0, 0, k + 1.0));
  ASSERT_EQ(reused.index, old_id.index) << "the freed slot was never reused";
  EXPECT_NE(reused, old_id);
  EXPECT_TRUE(g.contains(reused));
  EXPECT_FALSE(g.contains(old_id));
  EXPECT_TRUE(throws<UnknownFrame>([&] { (void)g.lookup(g.world(), old_id); }));
  EXPECT_TRUE(throws<UnknownFrame>([&] { (void)g.world_pose(old_id); }));
  EXPECT_TRUE(throws<UnknownFrame>([&] { g.set_fixed_pose(old_id, xyz(0, 0, 0)); }));
  EXPECT_TRUE(throws<UnknownFrame>([&] { (void)g.add_frame("child", old_id, xyz(0, 0, 0)); }));
  Pose X = kSentinel;
  EXPECT_EQ(g.try_lookup(g.world(), old_id, 0.0, X), LookupStatus::UnknownFrame);
  EXPECT_EQ(X, kSentinel);
  // The new frame in the slot is itself.
  EXPECT_TRUE(poses_near(g.world_pose(reused), xyz(0, 0, static_cast<double>(g.size() - 1))));
  EXPECT_NE(g.name(reused), "old");
}

// ---------------------------------------------------------------------------------------------
// Names

TEST(FrameGraphNames, DuplicateNamesAreRefused) {
  FrameGraph g;
  const FrameId a = g.add_frame("box", g.world(), xyz(1, 0, 0));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.add_frame("box", g.world(), xyz(2, 0, 0)); },
                                            {"'box'", "exists already"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.add_frame("world", a, xyz(0, 0, 0)); }, {"'world'"}));
  EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.add_root("box"); }, {"'box'"}));
  EXPECT_EQ(g.size(), 2u);
  EXPECT_TRUE(poses_near(g.lookup("world", "box"), xyz(1, 0, 0)));
}

TEST(FrameGraphNames, MalformedNamesAreRefused) {
  FrameGraph g;
  for (const char* bad : {"", "two words", "tab\there", "new\nline", "/box", "box/", "box//bottom", "quo\"te",
                          "it's", "back\\slash", "\x7f"}) {
    EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.add_frame(bad, g.world(), xyz(0, 0, 0)); })) << bad;
    EXPECT_TRUE(throws<InvalidFrameOperation>([&] { g.add_root(bad); })) << bad;
  }
  EXPECT_EQ(g.size(), 1u);
  for (const char* good : {"box1/bottom", "robot/link_1", "a.b-c", "X", "ü"})
    EXPECT_NO_THROW(g.add_frame(good, g.world(), xyz(0, 0, 0))) << good;
  EXPECT_EQ(g.size(), 6u);
}

TEST(FrameGraphNames, UnknownNameSuggestsTheClosestName) {
  FrameGraph g;
  g.add_frame("table", g.world(), xyz(1, 0, 0));
  g.add_frame("robot/base", g.world(), xyz(0, 1, 0));
  g.add_frame("robot/flange", g.id("robot/base"), xyz(0, 0, 1));
  EXPECT_TRUE(throws<UnknownFrame>([&] { (void)g.id("tabel"); }, {"'tabel'", "did you mean 'table'?"}));
  EXPECT_TRUE(throws<UnknownFrame>([&] { (void)g.lookup("world", "robot/flang"); },
                                   {"'robot/flang'", "did you mean 'robot/flange'?"}));
  EXPECT_TRUE(throws<UnknownFrame>([&] { (void)g.lookup("wrld", "table"); }, {"did you mean 'world'?"}));
  // Nothing close: no suggestion.
  try {
    (void)g.id("completely_different_name");
    ADD_FAILURE() << "did not throw";
  } catch (const UnknownFrame& e) {
    EXPECT_TRUE(contains(e.what(), "'completely_different_name'")) << e.what();
    EXPECT_FALSE(contains(e.what(), "did you mean")) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Separate trees

// world                       fixture (root)
// └── table xyz(1, 0, 0)      └── fixture/clamp xyz(0, 0, 0.2)
//                                 └── fixture/jaw revolute z, X_PJ = xyz(0.1, 0, 0)
TEST(FrameGraphTrees, LookupsAcrossTreesAreNotConnected) {
  FrameGraph g;
  const FrameId table = g.add_frame("table", g.world(), xyz(1, 0, 0));
  const FrameId fixture = g.add_root("fixture");
  const FrameId clamp = g.add_frame("fixture/clamp", fixture, xyz(0, 0, 0.2));
  const FrameId jaw = g.add_frame("fixture/jaw", clamp, revolute(Eigen::Vector3d::UnitZ(), xyz(0.1, 0, 0)));
  EXPECT_EQ(g.size(), 5u);
  EXPECT_FALSE(g.parent(fixture).valid());
  EXPECT_EQ(g.root(jaw), fixture);
  EXPECT_EQ(g.root(table), g.world());

  EXPECT_TRUE(throws<NotConnected>([&] { (void)g.lookup(table, jaw); },
                                   {"'table'", "'fixture/jaw'", "'world'", "'fixture'"}));
  EXPECT_TRUE(throws<NotConnected>([&] { (void)g.lookup("fixture", "world"); }, {"'world'", "'fixture'"}));
  EXPECT_TRUE(throws<NotConnected>([&] { (void)g.lookup_latest(jaw, table); }));
  Pose X = kSentinel;
  EXPECT_EQ(g.try_lookup(g.world(), clamp, 0.0, X), LookupStatus::NotConnected);
  EXPECT_EQ(X, kSentinel);
  std::string why;
  EXPECT_FALSE(g.can_lookup(clamp, table, 0.0, &why));
  EXPECT_TRUE(contains(why, "not connected")) << why;

  // Within the tree everything works; world_pose is the pose in the tree's root.
  g.set_joint_value(jaw, deg(90));
  EXPECT_TRUE(poses_near(g.world_pose(jaw), xyz_rpy(0.1, 0, 0.2, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.lookup(clamp, jaw), xyz_rpy(0.1, 0, 0, 0, 0, deg(90))));
  // Keeping the pose across trees is impossible...
  EXPECT_TRUE(throws<NotConnected>([&] { g.reparent(clamp, table); }, {"'fixture/clamp'", "'table'"}));
  EXPECT_EQ(g.root(clamp), fixture);
  // ...but with an explicit relation the subtree moves into the world's tree.
  g.reparent(clamp, table, fixed(xyz(0, 0, 1)));
  EXPECT_EQ(g.root(jaw), g.world());
  EXPECT_TRUE(poses_near(g.world_pose(jaw), xyz_rpy(1.1, 0, 1, 0, 0, deg(90))));
  EXPECT_TRUE(poses_near(g.lookup(table, jaw), xyz_rpy(0.1, 0, 1, 0, 0, deg(90))));
  // The emptied root can be removed; a whole root tree as well.
  g.remove(fixture);
  EXPECT_FALSE(g.contains(fixture));
  const FrameId r2 = g.add_root("r2");
  const FrameId r2c = g.add_frame("r2/c", r2, xyz(1, 1, 1));
  g.remove(r2, RemoveMode::WithSubtree);
  EXPECT_FALSE(g.contains(r2) || g.contains(r2c));
  EXPECT_EQ(g.size(), 4u);
}

// A root placed under a frame of the world keeps its own subtree.
TEST(FrameGraphTrees, RootCanBeAttachedWithAnExplicitRelation) {
  FrameGraph g;
  const FrameId fixture = g.add_root("fixture");
  const FrameId clamp = g.add_frame("clamp", fixture, xyz(0, 0, 0.2));
  g.reparent(fixture, g.world(), fixed(xyz(5, 0, 0)));
  EXPECT_EQ(g.parent(fixture), g.world());
  EXPECT_EQ(g.root(clamp), g.world());
  EXPECT_TRUE(poses_near(g.world_pose(clamp), xyz(5, 0, 0.2)));
}

// ---------------------------------------------------------------------------------------------
// try_lookup and can_lookup

// world                                   other (root)
// ├── a    fixed xyz(1, 0, 0)
// │   └── b fixed xyz(0, 1, 0) yaw 90°     X_W,b = xyz(1, 1, 0) yaw 90°
// ├── cam  sampled z: 1 at t = 0, 2 at t = 1
// └── fn   time function xyz(t, 0, 0), throws for t < 0
// X_cam,fn at t = 0.5: (0.5, 0, 0) - (0, 0, 1.5) = xyz(0.5, 0, -1.5)
TEST(FrameGraphTryLookup, StatusesAndValues) {
  FrameGraph g;
  const FrameId a = g.add_frame("a", g.world(), xyz(1, 0, 0));
  const FrameId b = g.add_frame("b", a, xyz_rpy(0, 1, 0, 0, 0, deg(90)));
  const FrameId cam = g.add_frame("cam", g.world(), sampled({{0.0, xyz(0, 0, 1)}, {1.0, xyz(0, 0, 2)}}));
  const FrameId fn = g.add_frame("fn", g.world(), function_of_time([](double t) -> Pose {
                                   if (t < 0) throw std::runtime_error("negative time");
                                   return xyz(t, 0, 0);
                                 }));
  const FrameId other_root = g.add_root("other");

  Pose X = kSentinel;
  EXPECT_EQ(g.try_lookup(g.world(), b, 0.0, X), LookupStatus::Ok);
  EXPECT_TRUE(poses_near(X, xyz_rpy(1, 1, 0, 0, 0, deg(90))));
  EXPECT_EQ(X, g.lookup(g.world(), b, 0.0));
  EXPECT_EQ(g.try_lookup(b, cam, 0.5, X), LookupStatus::Ok);
  EXPECT_EQ(X, g.lookup(b, cam, 0.5));
  EXPECT_EQ(g.try_lookup(cam, fn, 0.5, X), LookupStatus::Ok);
  EXPECT_TRUE(poses_near(X, xyz(0.5, 0, -1.5)));

  const Pose last = X;
  EXPECT_EQ(g.try_lookup(g.world(), FrameId{}, 0.0, X), LookupStatus::UnknownFrame);
  EXPECT_EQ(g.try_lookup(FrameId{999, 0}, a, 0.0, X), LookupStatus::UnknownFrame);
  EXPECT_EQ(g.try_lookup(FrameId{a.index, a.generation + 1}, a, 0.0, X), LookupStatus::UnknownFrame);
  EXPECT_EQ(g.try_lookup(a, other_root, 0.0, X), LookupStatus::NotConnected);
  EXPECT_EQ(g.try_lookup(a, cam, 1.5, X), LookupStatus::Extrapolation);
  EXPECT_EQ(g.try_lookup(a, fn, -1.0, X), LookupStatus::RelationFailed);
  EXPECT_EQ(X, last);  // untouched by every failure

  EXPECT_STREQ(to_string(LookupStatus::Ok), "ok");
  EXPECT_STREQ(to_string(LookupStatus::Extrapolation), "extrapolation");
}

TEST(FrameGraphTryLookup, CanLookupGivesTheReason) {
  FrameGraph g;
  const FrameId a = g.add_frame("a", g.world(), xyz(1, 0, 0));
  const FrameId cam = g.add_frame("cam", g.world(), sampled({{0.0, xyz(0, 0, 1)}, {1.0, xyz(0, 0, 2)}}));
  std::string why = "unchanged";
  EXPECT_TRUE(g.can_lookup(a, cam, 0.5, &why));
  EXPECT_EQ(why, "unchanged");
  EXPECT_TRUE(g.can_lookup(a, cam, 0.5));
  EXPECT_FALSE(g.can_lookup(a, cam, 2.0, &why));
  EXPECT_TRUE(contains(why, "'cam'") && contains(why, "[0, 1]") && contains(why, "t = 2")) << why;
  EXPECT_FALSE(g.can_lookup(a, cam, 2.0));
  EXPECT_FALSE(g.can_lookup(a, FrameId{}, 0.0, &why));
  EXPECT_TRUE(contains(why, "unknown frame")) << why;
}

// ---------------------------------------------------------------------------------------------
// Dumps

// world
// ├── table       fixed xyz(1, 0, 0)
// │   └── box     fixed xyz(0, 0, 0.5) yaw 90°
// ├── arm/j1      revolute z, value 0.5
// │   └── arm/tool fixed
// ├── cam         sampled over [0, 2]
// └── conveyor    time function
// fixture (root)
// └── fixture/clamp fixed
struct DumpFixture : ::testing::Test {
  FrameGraph g;
  const FrameId table = g.add_frame("table", g.world(), xyz(1, 0, 0));
  const FrameId box = g.add_frame("box", table, xyz_rpy(0, 0, 0.5, 0, 0, deg(90)));
  const FrameId j1 = g.add_frame("arm/j1", g.world(), revolute(Eigen::Vector3d::UnitZ(), Pose::identity(), 0.5));
  const FrameId tool = g.add_frame("arm/tool", j1, xyz(0, 0, 0.3));
  const FrameId cam = g.add_frame("cam", g.world(), sampled({{0.0, xyz(0, 0, 1)}, {2.0, xyz(0, 0, 3)}}));
  const FrameId conveyor = g.add_frame("conveyor", g.world(), function_of_time([](double t) { return xyz(t, 0, 0); }));
  const FrameId fixture = g.add_root("fixture");
  const FrameId clamp = g.add_frame("fixture/clamp", fixture, xyz(0, 0, 0.2));
  const std::vector<std::pair<std::string, std::string>> parent_of{
      {"table", "world"}, {"box", "table"},   {"arm/j1", "world"},
      {"arm/tool", "arm/j1"}, {"cam", "world"}, {"conveyor", "world"}, {"fixture/clamp", "fixture"}};
};

TEST_F(DumpFixture, TextIsAnIndentedTree) {
  const std::string text = g.to_text();
  const auto lines = lines_of(text);
  ASSERT_EQ(lines.size(), g.size()) << text;
  EXPECT_EQ(lines[0], "world (root)");
  EXPECT_EQ(lines[1].rfind("  table  [fixed] xyz(1, 0, 0)", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("    box  [fixed] xyz(0, 0, 0.5)", 0), 0u) << lines[2];
  EXPECT_NE(lines[2].find(", 1.57079633)"), std::string::npos) << lines[2];  // yaw 90°
  EXPECT_EQ(lines[3].rfind("  arm/j1  [joint = 0.5]", 0), 0u) << lines[3];
  EXPECT_EQ(lines[4].rfind("    arm/tool  [fixed]", 0), 0u) << lines[4];
  EXPECT_EQ(lines[5].rfind("  cam  [sampled] xyz(0, 0, 1)", 0), 0u) << lines[5];
  EXPECT_EQ(lines[6].rfind("  conveyor  [time function] xyz(0, 0, 0)", 0), 0u) << lines[6];
  EXPECT_EQ(lines[7], "fixture (root)");
  EXPECT_EQ(lines[8].rfind("  fixture/clamp  [fixed] xyz(0, 0, 0.2)", 0), 0u) << lines[8];
}

TEST_F(DumpFixture, TextReportsRelationsThatCannotBeEvaluatedNow) {
  auto clock = std::make_shared<SimulatedClock>(5.0);
  FrameGraph h(clock);
  h.add_frame("cam", h.world(), sampled({{0.0, xyz(0, 0, 1)}}));
  h.add_frame("broken", h.world(), function_of_time([](double) -> Pose { throw std::runtime_error("no signal"); }));
  const std::string text = h.to_text();
  EXPECT_TRUE(contains(text, "cam  [sampled] no sample at t = 5")) << text;
  EXPECT_TRUE(contains(text, "broken  [time function] function failed: no signal")) << text;
}

TEST_F(DumpFixture, YamlListsEveryFrameWithItsParentAndRelation) {
  const std::string yaml = g.to_yaml();
  const auto lines = lines_of(yaml);
  EXPECT_EQ(lines.at(0), "time: 0");
  EXPECT_EQ(lines.at(1), "frames:");
  EXPECT_EQ(count_occurrences(yaml, "  - name: "), g.size());
  EXPECT_EQ(count_occurrences(yaml, "    parent: "), g.size() - 2);  // all but the two roots
  // Each frame's entry is followed by its parent line; parents come before their children.
  for (const auto& [child, parent] : parent_of) {
    const std::string entry = cat("  - name: \"", child, "\"\n    parent: \"", parent, "\"\n");
    const std::size_t at = yaml.find(entry);
    ASSERT_NE(at, std::string::npos) << "no entry for " << child << " in\n" << yaml;
    const std::size_t parent_at = yaml.find(cat("  - name: \"", parent, "\"\n"));
    ASSERT_NE(parent_at, std::string::npos) << parent;
    EXPECT_LT(parent_at, at) << child << " before its parent " << parent;
  }
  // Roots have no parent line.
  EXPECT_TRUE(contains(yaml, "  - name: \"world\"\n    relation: root\n")) << yaml;
  EXPECT_TRUE(contains(yaml, "  - name: \"fixture\"\n    relation: root\n")) << yaml;
  // Relation details.
  EXPECT_TRUE(contains(yaml, "    parent: \"table\"\n    relation: fixed\n    xyz: [0, 0, 0.5]\n    rpy: [0, 0, "))
      << yaml;
  EXPECT_TRUE(contains(yaml,
                       "    relation: joint\n    joint_type: revolute\n    axis: [0, 0, 1]\n    value: 0.5\n"))
      << yaml;
  EXPECT_TRUE(contains(yaml, "    relation: sampled\n    samples: 2\n    span: [0, 2]\n    xyz: [0, 0, 1]\n"))
      << yaml;
  EXPECT_TRUE(contains(yaml, "    relation: time function\n    xyz: [0, 0, 0]\n")) << yaml;
}

TEST_F(DumpFixture, YamlFollowsTheClockAndEdits) {
  g.set_joint_value(j1, -1.25);
  g.set_fixed_pose(table, xyz(2, 3, 4));
  const std::string yaml = g.to_yaml();
  EXPECT_TRUE(contains(yaml, "    value: -1.25\n")) << yaml;
  EXPECT_TRUE(contains(yaml, "  - name: \"table\"\n    parent: \"world\"\n    relation: fixed\n    xyz: [2, 3, 4]\n"))
      << yaml;
}

TEST_F(DumpFixture, DotHasOneEdgePerNonRootFrame) {
  const std::string dot = g.to_dot();
  EXPECT_EQ(dot.rfind("digraph frames {", 0), 0u) << dot;
  EXPECT_EQ(dot.substr(dot.size() - 2), "}\n");
  EXPECT_EQ(count_occurrences(dot, " -> "), g.size() - 2);
  for (const auto& [child, parent] : parent_of) {
    EXPECT_EQ(count_occurrences(dot, cat("\"", parent, "\" -> \"", child, "\" [label=")), 1u) << child << "\n" << dot;
    EXPECT_EQ(count_occurrences(dot, cat("  \"", child, "\";\n")), 1u) << child;
  }
  EXPECT_TRUE(contains(dot, "\"world\" -> \"arm/j1\" [label=\"joint\"];")) << dot;
  EXPECT_TRUE(contains(dot, "\"world\" -> \"cam\" [label=\"sampled\"];")) << dot;
  EXPECT_TRUE(contains(dot, "\"world\" -> \"conveyor\" [label=\"time function\"];")) << dot;
  EXPECT_TRUE(contains(dot, "  \"world\";\n") && contains(dot, "  \"fixture\";\n")) << dot;
  // After a removal the edge is gone.
  g.remove(box);
  EXPECT_EQ(count_occurrences(g.to_dot(), " -> "), g.size() - 2);
  EXPECT_FALSE(contains(g.to_dot(), "\"box\""));
}

// world -> a (revolute z) -> b (prismatic x); plate fixed.
TEST(FrameGraphJoint, JointValuesAreReadTogether) {
  FrameGraph g;
  const FrameId a = g.add_frame("a", g.world(), revolute(Eigen::Vector3d::UnitZ()));
  const FrameId b = g.add_frame("b", a, prismatic(Eigen::Vector3d::UnitX()));
  const FrameId plate = g.add_frame("plate", g.world(), Pose::identity());
  g.set_joint_values(std::vector<FrameId>{a, b}, std::vector<double>{0.25, -0.5});
  std::vector<double> out(2);
  g.joint_values(std::vector<FrameId>{b, a}, out);
  EXPECT_EQ(out, (std::vector<double>{-0.5, 0.25}));
  EXPECT_THROW(g.joint_values(std::vector<FrameId>{a, plate}, out), InvalidFrameOperation);
  std::vector<double> one(1);
  EXPECT_THROW(g.joint_values(std::vector<FrameId>{a, b}, one), InvalidFrameOperation);
}

}  // namespace
}  // namespace centric
