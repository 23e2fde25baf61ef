// URDF import: chains with fixed, revolute, continuous and prismatic joints, collision geometry,
// and the errors of malformed or ambiguous descriptions.
#include "centric/robot/kinematics.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/world.hpp"
#include "centric/robot/payload_estimate.hpp"
#include "centric/robot/robot_errors.hpp"
#include "centric/robot/urdf_import.hpp"

#include "support/mesh_files.hpp"
#include "support/test_support.hpp"
#include "support/urdf_writer.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <variant>

#include <unistd.h>

namespace centric {
namespace {

using namespace test_support;

const double kPi = std::numbers::pi;

//   base ──fixed (z 0.1)── mount ──j1 revolute z (z 0.2)── l1 ──j2 revolute y (x 0.5, rpy 0 0 90°)── l2
//        ──j3 prismatic x── l3 ──fixed (x 0.1)── tool
// At q = (0, 0, 0): tool at (0.5, 0.1, 0.3) with yaw 90° (x 0.1 of the tool joint turned by 90°).
const char* kSmallArm = R"(<?xml version="1.0"?>
<robot name="small_arm">
  <link name="base"><collision><geometry><box size="0.3 0.3 0.1"/></geometry></collision></link>
  <link name="mount"><collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
  <link name="l1"/>
  <link name="l2"><collision><geometry><mesh filename="meshes/l2.stl" scale="0.001 0.001 0.001"/></geometry></collision></link>
  <link name="l3"><inertial><origin xyz="0.1 0 0"/><mass value="2.5"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="tool"><collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="fix_mount" type="fixed"><parent link="base"/><child link="mount"/><origin xyz="0 0 0.1"/></joint>
  <joint name="j1" type="revolute"><parent link="mount"/><child link="l1"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="100"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 1 0"/><limit velocity="3" effort="50"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.4" velocity="0.5" effort="200"/></joint>
  <joint name="fix_tool" type="fixed"><parent link="l3"/><child link="tool"/><origin xyz="0.1 0 0"/></joint>
</robot>
)";

// kSmallArm as a file beside its mesh (meshes must exist to import), once per process.
struct TempFolder {
  std::filesystem::path path;
  explicit TempFolder(const std::string& name)
      : path(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempFolder() { std::filesystem::remove_all(path); }
};

const std::filesystem::path& small_arm_file() {
  static const TempFolder folder("centric_small_arm");
  static const std::filesystem::path file = [] {
    std::filesystem::create_directories(folder.path / "meshes");
    test_support::write_stl_ascii((folder.path / "meshes" / "l2.stl").string(), test_support::box_mesh({0.1, 0.1, 0.4}));
    std::ofstream(folder.path / "small_arm.urdf") << kSmallArm;
    return folder.path / "small_arm.urdf";
  }();
  return file;
}

TEST(UrdfImport, SmallArmKnownValues) {
  UrdfImportOptions options;
  options.payload = 3.0;
  options.derivative_limits["j1"] = JointLimits{.acceleration = 10, .jerk = 100};
  const RobotModel m = import_urdf_file(small_arm_file().string(), options);
  ASSERT_EQ(m.dof(), 3);
  EXPECT_EQ(m.name, "small_arm");
  EXPECT_EQ(m.joints[0].name, "j1");
  EXPECT_EQ(m.joints[2].type, JointType::Prismatic);
  EXPECT_EQ(m.joints[0].limits.lower, -3.0);
  EXPECT_EQ(m.joints[0].limits.acceleration, 10.0);
  EXPECT_EQ(m.joints[0].limits.jerk, 100.0);
  // Not given: the documented defaults, and said so.
  EXPECT_EQ(m.joints[1].limits.acceleration, 6.0);  // 2 x velocity
  EXPECT_EQ(m.joints[1].limits.jerk, 60.0);         // 10 x acceleration
  EXPECT_EQ(m.joints[2].limits.acceleration, 1.0);
  ASSERT_EQ(m.defaults.size(), 2u);
  EXPECT_EQ(m.defaults[0], "joint 'j2': acceleration 6 rad/s^2 (2 x velocity), jerk 60 rad/s^3 (10 x acceleration)");
  EXPECT_EQ(m.defaults[1], "joint 'j3': acceleration 1 m/s^2 (2 x velocity), jerk 10 m/s^3 (10 x acceleration)");
  EXPECT_TRUE(std::isinf(m.joints[1].limits.upper));
  EXPECT_EQ(m.joints[1].limits.velocity, 3.0);
  EXPECT_EQ(m.payload, 3.0);
  // Fixed joints are folded: j1 sits 0.1 + 0.2 above the base.
  EXPECT_TRUE(m.joints[0].X_PJ.is_approx(Pose::from_translation(0, 0, 0.3), 1e-15));
  EXPECT_TRUE(m.X_LF.is_approx(Pose::from_translation(0.1, 0, 0), 1e-15));

  // Links: base (with mount's geometry), l1, l2, l3.
  ASSERT_EQ(m.links.size(), 4u);
  EXPECT_EQ(m.links[0].name, "base");
  ASSERT_EQ(m.links[0].collision.size(), 2u);
  EXPECT_TRUE(m.links[0].collision[1].X_BG.is_approx(Pose::from_translation(0, 0, 0.15), 1e-15));
  const auto* mesh = std::get_if<Mesh>(&m.links[2].collision.at(0).shape);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(std::filesystem::path(mesh->path), small_arm_file().parent_path() / "meshes" / "l2.stl");
  EXPECT_DOUBLE_EQ(mesh->scale.x(), 0.001);
  ASSERT_TRUE(m.links[3].mass.has_value());
  EXPECT_DOUBLE_EQ(m.links[3].mass->mass, 2.5);
  EXPECT_TRUE(m.links[3].mass->p_BCom.isApprox(Eigen::Vector3d(0.1, 0, 0)));

  const Kinematics k(m);
  JointVector q(3);
  q << 0, 0, 0;
  EXPECT_TRUE(k.flange_pose(q).is_approx(Pose::from_xyz_rpy(0.5, 0.1, 0.3, 0, 0, kPi / 2), 1e-12)) << k.flange_pose(q);
  // j1 = 90°: the arm swings to +y; j3 = 0.2 slides the tool 0.2 further along l2's x (world -x).
  q << kPi / 2, 0, 0.2;
  EXPECT_TRUE(k.flange_pose(q).is_approx(Pose::from_xyz_rpy(-0.3, 0.5, 0.3, 0, 0, kPi), 1e-12)) << k.flange_pose(q);
  // j2 (about l2's y, which is world -x at j1 = 0) tips the tool down: tool x turns to -z.
  q << 0, kPi / 2, 0;
  EXPECT_TRUE(k.flange_pose(q).translation().isApprox(Eigen::Vector3d(0.5, 0, 0.2), 1e-12)) << k.flange_pose(q);
}

TEST(UrdfImport, BaseAndTipSelectASubChain) {
  UrdfImportOptions options;
  options.base_link = "l1";
  options.tip_link = "l3";
  const RobotModel m = import_urdf_file(small_arm_file().string(), options);
  ASSERT_EQ(m.dof(), 2);
  EXPECT_EQ(m.joints[0].name, "j2");
  EXPECT_EQ(m.links.front().name, "l1");
}

// Exporting a model as URDF (test_support::to_urdf: each joint origin split into a fixed joint and
// a moving joint, to exercise the folding) and importing it again gives the same forward kinematics.
TEST(UrdfImport, RoundTripOfBuiltinModelsKeepsForwardKinematics) {
  std::mt19937 rng(21);
  for (const char* name : {"ur5e", "iiwa14", "panda"}) {
    const Kinematics reference(RobotModel::builtin(name));
    const std::filesystem::path file = std::filesystem::temp_directory_path() / (std::string("centric_") + name + ".urdf");
    std::ofstream(file) << to_urdf(reference.model(), rng);
    const Kinematics imported(import_urdf_file(file.string()));
    std::filesystem::remove(file);
    ASSERT_EQ(imported.dof(), reference.dof());
    for (int n = 0; n < 500; ++n) {
      JointVector q(reference.dof());
      for (int i = 0; i < q.size(); ++i) q[i] = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
      ASSERT_TRUE(imported.flange_pose(q).is_approx(reference.flange_pose(q), 1e-9, 1e-9)) << name;
    }
  }
}

TEST(UrdfImport, ErrorsNameTheElement) {
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf("<robot name='x'><link name='a'/>", {}, "broken.urdf"); }, {"broken.urdf", "not a valid URDF"}));
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf_file("/nonexistent/arm.urdf"); }, {"/nonexistent/arm.urdf", "cannot read"}));
  // A device is refused unread (it would be read for ever), and so is a file over the limit.
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf_file("/dev/zero"); }, {"/dev/zero: cannot read the file: a character device, not a regular file"}));
  const auto big = std::filesystem::temp_directory_path() / "centric_urdf_import_test_big.urdf";
  std::ofstream(big) << "<robot/>";
  std::filesystem::resize_file(big, kMaxUrdfFileBytes + 1);  // sparse: nothing written
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf_file(big.string()); },
                                 {big.string(), "larger than the limit of 16777216 bytes"}));
  std::filesystem::remove(big);

  // Two leaves: the chain is ambiguous; naming one resolves it.
  const std::string branched = R"(<robot name="y">
<link name="base"/><link name="left"/><link name="right"/>
<joint name="jl" type="revolute"><parent link="base"/><child link="left"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
<joint name="jr" type="revolute"><parent link="base"/><child link="right"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>)";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(branched, {}, "y.urdf"); }, {"y.urdf:2", "branches into 2 leaves", "'left'", "'right'"}));
  UrdfImportOptions left;
  left.tip_link = "left";
  EXPECT_EQ(import_urdf(branched, left).joints.at(0).name, "jl");
  UrdfImportOptions missing;
  missing.tip_link = "hand";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(branched, missing, "y.urdf"); }, {"tip link 'hand'"}));
  UrdfImportOptions reversed;
  reversed.base_link = "left";
  reversed.tip_link = "right";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(branched, reversed, "y.urdf"); }, {"'right'", "not below", "'left'"}));

  const std::string floating = R"(<robot name="f">
<link name="base"/><link name="body"/>
<joint name="free" type="floating"><parent link="base"/><child link="body"/></joint>
</robot>)";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(floating, {}, "f.urdf"); }, {"f.urdf:3", "'free'", "floating"}));

  const std::string no_limit = R"(<robot name="n">
<link name="base"/><link name="l1"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
</robot>)";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(no_limit, {}, "n.urdf"); }, {"n.urdf"}));

  UrdfImportOptions typo;
  typo.derivative_limits["j9"] = JointLimits{.acceleration = 1, .jerk = 1};
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf_file(small_arm_file().string(), typo); }, {"'j9'", "not a moving joint"}));
}

// Joints whose links do not form a tree are refused at the joint's line, before urdfdom reads
// them (it calls a second parent "two root links" and keeps a loop's links allocated for ever).
TEST(UrdfImport, JointsThatDoNotFormATreeAreRefusedAtTheirLine) {
  const auto robot = [](const std::string& joints) {
    return "<robot name='t'>\n<link name='a'/><link name='b'/><link name='c'/>\n" + joints + "</robot>";
  };
  const auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name='" + name + "' type='fixed'><parent link='" + parent + "'/><child link='" + child + "'/></joint>\n";
  };
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(robot(joint("j1", "a", "b") + joint("self", "c", "c")), {}, "t.urdf"); },
                                 {"t.urdf:4: joint 'self'", "link 'c' as both its parent and its child"}));
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(robot(joint("j1", "a", "b") + joint("j2", "c", "b")), {}, "t.urdf"); },
                                 {"t.urdf:4: joint 'j2'", "link 'b' is already the child of joint 'j1' (line 3)"}));
  EXPECT_TRUE(throws<ModelError>(
      [&] { (void)import_urdf(robot(joint("j1", "a", "b") + joint("j2", "b", "c") + joint("j3", "c", "a")), {}, "t.urdf"); },
      {"t.urdf:3: joint 'j1'", "closes a loop of links (b -> c -> a -> b)"}));
  // A tree with the same links is read.
  const std::string tree = "<robot name='t'>\n<link name='a'/><link name='b'/><link name='c'/>\n" + joint("j1", "a", "b") +
                           "<joint name='j2' type='revolute'><parent link='b'/><child link='c'/><axis xyz='0 0 1'/>"
                           "<limit lower='-1' upper='1' velocity='1' effort='1'/></joint>\n</robot>";
  EXPECT_EQ(import_urdf(tree, {}, "t.urdf").joints.at(0).name, "j2");
}

// A hand below the tip: its fixed frame and two prismatic fingers (one mimics the other) are
// frozen at the fingers' zero and move with the last link.
TEST(UrdfImport, BranchesOffTheChainMoveWithTheLinkTheyHangFrom) {
  const std::string hand = R"(<robot name="h">
<link name="base"/><link name="arm"/><link name="flange"/>
<link name="palm"><collision><geometry><box size="0.1 0.1 0.02"/></geometry></collision></link>
<link name="finger_a"><collision><origin xyz="0 0 0.03"/><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>
<link name="finger_b"><collision><origin xyz="0 0 0.03"/><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>
<joint name="j" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
  <limit lower="-2" upper="2" velocity="1" effort="10"/></joint>
<joint name="to_flange" type="fixed"><parent link="arm"/><child link="flange"/><origin xyz="0.4 0 0"/></joint>
<joint name="to_palm" type="fixed"><parent link="flange"/><child link="palm"/><origin xyz="0 0 0.01" rpy="0 0 1.5707963267948966"/></joint>
<joint name="ja" type="prismatic"><parent link="palm"/><child link="finger_a"/><origin xyz="0 0.02 0"/><axis xyz="0 1 0"/>
  <limit lower="0.005" upper="0.04" velocity="0.1" effort="20"/></joint>
<joint name="jb" type="prismatic"><parent link="palm"/><child link="finger_b"/><origin xyz="0 -0.02 0"/><axis xyz="0 -1 0"/>
  <limit lower="0" upper="0.04" velocity="0.1" effort="20"/><mimic joint="ja"/></joint>
</robot>)";
  UrdfImportOptions options;
  options.tip_link = "flange";
  const RobotModel m = import_urdf(hand, options, "h.urdf");
  ASSERT_EQ(m.dof(), 1);
  EXPECT_TRUE(m.X_LF.is_approx(Pose::from_translation(0.4, 0, 0), 1e-15));
  const auto& shapes = m.links.back().collision;
  ASSERT_EQ(shapes.size(), 3u);
  const Pose X_palm = Pose::from_xyz_rpy(0.4, 0, 0.01, 0, 0, kPi / 2);
  EXPECT_TRUE(shapes[0].X_BG.is_approx(X_palm, 1e-12));
  // Finger a at its lower limit (0 is outside its range), finger b at 0; the palm is turned 90°.
  EXPECT_TRUE(shapes[1].X_BG.is_approx(X_palm * Pose::from_translation(0, 0.025, 0.03), 1e-12)) << shapes[1].X_BG;
  EXPECT_TRUE(shapes[2].X_BG.is_approx(X_palm * Pose::from_translation(0, -0.02, 0.03), 1e-12)) << shapes[2].X_BG;
}

// A branch joint off the chain with a zero axis would be frozen turned by NaN: refused, as a chain
// joint is, naming the joint and its line.
TEST(UrdfImport, ABranchJointWithAZeroAxisIsRefusedNamingIt) {
  const std::string hand = R"(<robot name="z">
<link name="base"/><link name="arm"/>
<link name="finger"><collision><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>
<joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
  <limit lower="-2" upper="2" velocity="1" effort="10"/></joint>
<joint name="finger_joint" type="revolute"><parent link="arm"/><child link="finger"/><axis xyz="0 0 0"/>
  <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
</robot>)";
  UrdfImportOptions options;
  options.tip_link = "arm";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(hand, options, "z.urdf"); },
                                 {"z.urdf:6", "joint 'finger_joint'", "off the chain", "zero axis"}));
  // The same joint, fixed: its axis is no matter.
  std::string fixed = hand;
  fixed.replace(fixed.find("type=\"revolute\"><parent link=\"arm\""), 15, "type=\"fixed\"");
  const RobotModel m = import_urdf(fixed, options, "z.urdf");
  ASSERT_EQ(m.links.back().collision.size(), 1u);
  EXPECT_TRUE(m.links.back().collision[0].X_BG.is_approx(Pose::identity(), 1e-15));
}

// A hand fixed below the last moving link, and a finger frozen onto it, weigh on its joints: their
// masses join the link's (centre of mass and inertia about it by parallel axes).
TEST(UrdfImport, LinksFixedOrFrozenOntoALinkAddTheirMass) {
  const std::string arm = R"(<robot name="m">
<link name="base"><inertial><mass value="9"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<link name="arm"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
<link name="flange"><inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
<link name="finger"><inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
<joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
  <limit lower="-2" upper="2" velocity="1" effort="10"/></joint>
<joint name="to_flange" type="fixed"><parent link="arm"/><child link="flange"/><origin xyz="0.4 0 0"/></joint>
<joint name="slide" type="prismatic"><parent link="flange"/><child link="finger"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  <limit lower="0" upper="0.04" velocity="0.1" effort="20"/></joint>
</robot>)";
  UrdfImportOptions options;
  options.tip_link = "flange";
  const RobotModel m = import_urdf(arm, options, "m.urdf");
  ASSERT_EQ(m.links.size(), 2u);
  EXPECT_FALSE(m.links[0].mass.has_value());  // the base carries nothing that moves
  ASSERT_TRUE(m.links[1].mass.has_value());
  const MassProperties& mp = *m.links[1].mass;
  EXPECT_NEAR(mp.mass, 4.0, 1e-15);
  EXPECT_TRUE(mp.p_BCom.isApprox(Eigen::Vector3d(0.3, 0, 0.025), 1e-14)) << mp.p_BCom.transpose();
  EXPECT_NEAR(mp.I_Com(0, 0), 0.0175, 1e-15);
  EXPECT_NEAR(mp.I_Com(1, 1), 0.0575, 1e-15);
  EXPECT_NEAR(mp.I_Com(0, 2), -0.01, 1e-15);
  EXPECT_NEAR(mp.I_Com(2, 0), -0.01, 1e-15);
  EXPECT_NEAR(mp.I_Com(0, 1), 0.0, 1e-15);
}

// What a viewer draws: each URDF link's visual shapes (several per link, with their origins), or
// its collision shapes where it has none; a frozen branch's with the link it hangs from.
TEST(UrdfImport, VisualShapesAreDrawnWhereALinkHasThem) {
  const std::string arm = R"(<robot name="v">
<material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
<link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
<link name="arm">
  <visual><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.04" length="0.2"/></geometry><material name="grey"/></visual>
  <visual><origin xyz="0.2 0 0"/><geometry><sphere radius="0.05"/></geometry></visual>
  <collision><origin xyz="0.1 0 0"/><geometry><box size="0.3 0.1 0.1"/></geometry></collision>
</link>
<link name="finger"><visual><origin xyz="0 0 0.02"/><geometry><box size="0.01 0.01 0.04"/></geometry></visual></link>
<joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
  <limit lower="-2" upper="2" velocity="1" effort="10"/></joint>
<joint name="slide" type="prismatic"><parent link="arm"/><child link="finger"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
  <limit lower="0.01" upper="0.04" velocity="0.1" effort="20"/></joint>
</robot>)";
  UrdfImportOptions options;
  options.tip_link = "arm";
  const RobotModel m = import_urdf(arm, options, "v.urdf");
  ASSERT_EQ(m.links.size(), 2u);
  // The base has no visual: drawn as its collision box.
  ASSERT_EQ(m.links[0].visual.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Box>(m.links[0].visual[0].shape));
  const auto& drawn = m.links[1].visual;
  ASSERT_EQ(drawn.size(), 3u);
  ASSERT_TRUE(std::holds_alternative<Cylinder>(drawn[0].shape));
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(drawn[0].shape).radius, 0.04);
  EXPECT_TRUE(drawn[0].X_BG.is_approx(Pose::from_xyz_rpy(0.1, 0, 0, 0, kPi / 2, 0), 1e-15));
  ASSERT_TRUE(std::holds_alternative<Sphere>(drawn[1].shape));
  EXPECT_TRUE(drawn[1].X_BG.is_approx(Pose::from_translation(0.2, 0, 0), 1e-15));
  // The finger, frozen at its lower limit (0.01 along y), with the arm.
  ASSERT_TRUE(std::holds_alternative<Box>(drawn[2].shape));
  EXPECT_TRUE(drawn[2].X_BG.is_approx(Pose::from_translation(0.3, 0.01, 0.02), 1e-15)) << drawn[2].X_BG;
  // Collision is the collision elements only.
  ASSERT_EQ(m.links[1].collision.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Box>(m.links[1].collision[0].shape));
}

// package://, file:// and relative mesh names; a missing one names the link's line and each path tried.
TEST(UrdfImport, MeshesAreFoundWhereRosWouldFindThem) {
  const TempFolder root("centric_packages");
  const auto package = root.path / "ws" / "src" / "cell_description";
  std::filesystem::create_directories(package / "urdf");
  std::filesystem::create_directories(package / "meshes");
  std::filesystem::create_directories(root.path / "elsewhere" / "meshes");
  for (const auto& f : {package / "meshes" / "a.stl", package / "urdf" / "b.stl", root.path / "elsewhere" / "meshes" / "a.stl"})
    test_support::write_stl_binary(f.string(), test_support::box_mesh({0.05, 0.05, 0.05}));
  const auto urdf = [&](const std::string& mesh) {
    return "<robot name='m'>\n<link name='base'/>\n<link name='l'><collision><geometry><mesh filename='" + mesh +
           "'/></geometry></collision></link>\n<joint name='j' type='revolute'><parent link='base'/><child link='l'/>"
           "<axis xyz='0 0 1'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>\n</robot>";
  };
  const auto mesh_of = [&](const std::string& mesh, const UrdfImportOptions& options = {}) {
    std::ofstream(package / "urdf" / "m.urdf") << urdf(mesh);
    const RobotModel m = import_urdf_file((package / "urdf" / "m.urdf").string(), options);
    return std::filesystem::path(std::get<Mesh>(m.links.back().collision.at(0).shape).path);
  };
  EXPECT_EQ(mesh_of("package://cell_description/meshes/a.stl"), package / "meshes" / "a.stl");  // an ancestor folder
  EXPECT_EQ(mesh_of("b.stl"), package / "urdf" / "b.stl");
  EXPECT_EQ(mesh_of("file://" + (package / "meshes" / "a.stl").string()), package / "meshes" / "a.stl");
  UrdfImportOptions given;
  given.package_paths["cell_description"] = (root.path / "elsewhere").string();
  EXPECT_EQ(mesh_of("package://cell_description/meshes/a.stl", given), root.path / "elsewhere" / "meshes" / "a.stl");
  EXPECT_TRUE(throws<ModelError>([&] { (void)mesh_of("package://cell_description/meshes/gone.stl", given); },
                                 {"m.urdf:3: mesh 'package://cell_description/meshes/gone.stl' not found; tried ",
                                  (root.path / "elsewhere" / "meshes" / "gone.stl").string(),
                                  (package / "meshes" / "gone.stl").string()}));
  EXPECT_TRUE(throws<ModelError>([&] { (void)mesh_of("package://other_description/x.stl"); },
                                 {"m.urdf:3", "'package://other_description/x.stl' not found"}));
}

TEST(UrdfImport, AJointWithoutVelocityLimitCannotGetDerivedLimits) {
  const std::string slow = R"(<robot name="s"><link name="a"/><link name="b"/>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
<limit lower="-1" upper="1" velocity="0" effort="10"/></joint></robot>)";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(slow, {}, "s.urdf"); },
                                 {"joint 'j'", "has no velocity limit", "limits.velocity"}));
  UrdfImportOptions raw;
  raw.default_limits = false;
  EXPECT_EQ(import_urdf(slow, raw, "s.urdf").joints.at(0).limits.acceleration, 0.0);
}

// The payload estimate for a URDF without one: the UR5's masses and torques (the demo package)
// give about its rated 5 kg; the built-in models' torques alone give their rating within 2x.
TEST(PayloadEstimate, IsCloseToTheRatedPayloadOfKnownArms) {
  UrdfImportOptions options;
  options.tip_link = "tool0";
  const RobotModel demo = import_urdf_file(
      std::string(CENTRIC_SOURCE_DIR) + "/models/demo_arm_description/urdf/demo_arm.urdf", options);
  const auto estimate = estimate_payload(demo);
  ASSERT_TRUE(estimate.has_value());
  EXPECT_NEAR(*estimate, 5.0, 0.5);
  EXPECT_DOUBLE_EQ(*estimate_payload(demo), *estimate);  // seeded: the same every time
  for (const std::string& name : RobotModel::builtin_names()) {
    const RobotModel m = RobotModel::builtin(name);
    const auto e = estimate_payload(m);
    ASSERT_TRUE(e.has_value()) << name;
    EXPECT_GE(*e, 0.5 * m.payload) << name;
    EXPECT_LE(*e, 2.0 * m.payload) << name;
  }
  RobotModel weak = demo;
  for (JointModel& j : weak.joints) j.limits.effort = 0.0;
  EXPECT_FALSE(estimate_payload(weak).has_value());
}

// A URDF imported without the defaults cannot make a robot the control drives: refused where it
// is made, naming the joint, not later in a planner by axis number.
TEST(UrdfImport, ARobotWithoutAccelerationLimitsIsRefusedNamingTheJoint) {
  UrdfImportOptions raw;
  raw.default_limits = false;
  const RobotModel model = import_urdf_file(small_arm_file().string(), raw);
  World world;
  EXPECT_TRUE(throws<ModelError>([&] { Robot robot(world, "arm", model, Pose::identity()); },
                                 {"robot 'arm': joint 'j1' has no acceleration limit (0: not given)"}));
  EXPECT_EQ(world.find_object("arm"), nullptr);
  Robot robot(world, "arm", import_urdf_file(small_arm_file().string()), Pose::identity());
  EXPECT_EQ(robot.dof(), 3);
}

// A mesh that is there but unusable (no triangles) is refused at import, at its link's line.
TEST(UrdfImport, AnUnreadableMeshNamesTheUrdfLine) {
  const TempFolder root("centric_bad_mesh");
  std::ofstream(root.path / "empty.stl") << "solid nothing\nendsolid nothing\n";
  std::ofstream(root.path / "m.urdf") << "<robot name='m'>\n<link name='base'/>\n<link name='l'><collision><geometry>"
                                          "<mesh filename='empty.stl'/></geometry></collision></link>\n"
                                          "<joint name='j' type='revolute'><parent link='base'/><child link='l'/>"
                                          "<axis xyz='0 0 1'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>\n</robot>";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf_file((root.path / "m.urdf").string()); },
                                 {"m.urdf:3: mesh 'empty.stl' (", (root.path / "empty.stl").string()}));
}

}  // namespace
}  // namespace centric
