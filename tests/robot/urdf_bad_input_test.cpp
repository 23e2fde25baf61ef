// Malformed URDFs: each is refused naming the file, the line, the link or joint and the value,
// before urdfdom (which crashes on deep nesting and drops what it cannot read) sees the text.
#include "centric/robot/robot_errors.hpp"
#include "centric/robot/urdf_import.hpp"
#include "centric/robot/urdf_limits.hpp"

#include "support/mesh_files.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <sys/stat.h>

namespace centric {
namespace {

using test_support::throws;

// One link `l` with an inertial and a collision shape on line 3, its joint `j` on line 4, a
// frozen finger joint `f` off the chain on line 5; `shape` and the attributes are substituted.
struct Arm {
  std::string origin = "0 0 0.1", mass = "1", ixx = "0.01", shape = "<cylinder radius='0.05' length='0.3'/>";
  std::string axis = "0 0 1", lower = "-1", upper = "1", velocity = "2", effort = "10";
  std::string finger_lower = "0", finger_upper = "0.04";

  std::string text() const {
    return "<robot name='arm'>\n<link name='base'/><link name='finger'/>\n"
           "<link name='l'><inertial><mass value='" + mass + "'/><inertia ixx='" + ixx +
           "' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='0.01'/></inertial><collision><origin xyz='" + origin +
           "'/><geometry>" + shape + "</geometry></collision></link>\n"
           "<joint name='j' type='revolute'><parent link='base'/><child link='l'/><axis xyz='" + axis + "'/><limit lower='" +
           lower + "' upper='" + upper + "' velocity='" + velocity + "' effort='" + effort + "'/></joint>\n"
           "<joint name='f' type='prismatic'><parent link='l'/><child link='finger'/><axis xyz='1 0 0'/><limit lower='" +
           finger_lower + "' upper='" + finger_upper + "' velocity='1' effort='1'/></joint>\n</robot>";
  }
};

::testing::AssertionResult refused(const Arm& arm, std::initializer_list<std::string_view> parts) {
  UrdfImportOptions options;
  options.tip_link = "l";
  return throws<ModelError>([&] { (void)import_urdf(arm.text(), options, "arm.urdf"); }, parts);
}

TEST(UrdfBadInput, TheArmAsWrittenIsRead) {
  UrdfImportOptions options;
  options.tip_link = "l";
  const RobotModel m = import_urdf(Arm{}.text(), options, "arm.urdf");
  ASSERT_EQ(m.links.size(), 2u);
  EXPECT_EQ(m.links.back().collision.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(m.links.back().collision.at(0).shape).radius, 0.05);
  EXPECT_DOUBLE_EQ(m.joints.at(0).limits.velocity, 2.0);
}

// urdfdom reads "nan" as no number and drops the element it is in: the link had no collision
// shape (a fixture inside it went unseen) or no inertial, and the file was accepted.
TEST(UrdfBadInput, NotANumberIsRefusedAtItsLine) {
  Arm a;
  a.shape = "<cylinder radius='nan' length='0.3'/>";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <cylinder> radius is \"nan\"; it must be > 0 and at most 1000 m"}));
  a = Arm{};
  a.mass = "nan";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <mass> value is \"nan\"; it must be within [0, 100000] kg"}));
  a = Arm{};
  a.ixx = "-inf";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <inertia> ixx is \"-inf\"; it must be within [-1e+11, 1e+11] kg m^2"}));
  a = Arm{};
  a.shape = "<mesh filename='m.stl' scale='nan 1 1'/>";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <mesh> scale is \"nan 1 1\"; each must be > 0 and at most 1000"}));
  a = Arm{};
  a.shape = "<box size='0.1 NaN 0.1'/>";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <box> size is \"0.1 NaN 0.1\"; each must be > 0 and at most 1000 m"}));
  a = Arm{};
  a.shape = "<sphere radius='inf'/>";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <sphere> radius is \"inf\"; it must be > 0 and at most 1000 m"}));
  a = Arm{};
  a.axis = "0 0 x";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <axis> xyz is \"0 0 x\"; 'x' is not a number"}));
  a = Arm{};
  a.origin = "0 0";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <origin> xyz is \"0 0\"; needs 3 numbers, has 2"}));
}

// Numbers beyond the documented ranges (urdf_limits.hpp): a velocity of 1e300 gave derived
// accelerations of 2e300; an origin at 1e300 m was reported only as an overlap.
TEST(UrdfBadInput, NumbersOutOfTheirRangeAreRefusedAtTheirLine) {
  Arm a;
  a.origin = "1e300 0 0";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <origin> xyz is \"1e300 0 0\"; each must be within [-1000, 1000] m"}));
  a = Arm{};
  a.velocity = "1e300";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <limit> velocity is \"1e300\"; it must be 0 (not given) or within [0.001, 1000] (rad/s or m/s)"}));
  a = Arm{};
  a.lower = "-1e300";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <limit> lower is \"-1e300\"; it must be within [-1000, 1000] (rad or m)"}));
  a = Arm{};
  a.upper = "1e300";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <limit> upper is \"1e300\"", "[-1000, 1000]"}));
  a = Arm{};
  a.effort = "1e7";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <limit> effort is \"1e7\"; it must be 0 (not given) or within [0.001, 1e+06] (N m or N)"}));
  a = Arm{};
  a.mass = "200000";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <mass> value is \"200000\"", "[0, 100000] kg"}));
  a = Arm{};
  a.shape = "<box size='0.1 0 0.1'/>";
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <box> size is \"0.1 0 0.1\"; each must be > 0"}));
  // The bounds are the largest values read.
  a = Arm{};
  a.velocity = std::to_string(kMaxUrdfJointVelocity);
  a.origin = "1000 -1000 0";
  UrdfImportOptions options;
  options.tip_link = "l";
  EXPECT_DOUBLE_EQ(import_urdf(a.text(), options, "arm.urdf").joints.at(0).limits.velocity, 1000.0);
}

// A velocity of 1e-9 rad/s was accepted and failed only when a motion was planned (it would
// take years); an effort of 1e-9 N m holds nothing. 0 stays "not given", as an absent attribute.
TEST(UrdfBadInput, LimitsTooSmallForAnyMotionAreRefusedAtTheJointsLine) {
  Arm a;
  a.velocity = "1e-9";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <limit> velocity is \"1e-9\"; it must be 0 (not given) or within "
                          "[0.001, 1000] (rad/s or m/s)"}));
  a = Arm{};
  a.effort = "1e-9";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <limit> effort is \"1e-9\"; it must be 0 (not given) or within "
                          "[0.001, 1e+06] (N m or N)"}));
  a = Arm{};
  a.velocity = "-0.5";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <limit> velocity is \"-0.5\""}));
  // The smallest values are read as they are.
  a = Arm{};
  a.velocity = "0.001";
  a.effort = "0.001";
  UrdfImportOptions options;
  options.tip_link = "l";
  options.default_limits = false;
  const RobotModel m = import_urdf(a.text(), options, "arm.urdf");
  EXPECT_DOUBLE_EQ(m.joints.at(0).limits.velocity, kMinUrdfJointVelocity);
  EXPECT_DOUBLE_EQ(m.joints.at(0).limits.effort, kMinUrdfEffort);
  // 0: not given. Nothing to derive acceleration and jerk from: refused naming the joint.
  a = Arm{};
  a.velocity = "0";
  EXPECT_DOUBLE_EQ(import_urdf(a.text(), options, "arm.urdf").joints.at(0).limits.velocity, 0.0);
  EXPECT_TRUE(refused(a, {"joint 'j' of 'arm' has no velocity limit"}));
}

// Link and joint names with control characters or bytes that are not UTF-8 went into messages,
// summary.json and joints.svg raw (the SVG then did not parse): refused at their line.
TEST(UrdfBadInput, NamesThatAreNotPrintableTextAreRefusedAtTheirLine) {
  const auto urdf = [](const std::string& link, const std::string& joint) {
    return "<robot name='arm'>\n<link name='base'/>\n<link name='" + link + "'/>\n<joint name='" + joint +
           "' type='revolute'><parent link='base'/><child link='" + link +
           "'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>\n</robot>";
  };
  const auto refused_text = [](const std::string& text, std::initializer_list<std::string_view> parts) {
    return throws<ModelError>([&] { (void)import_urdf(text, {}, "arm.urdf"); }, parts);
  };
  EXPECT_TRUE(refused_text(urdf("l\x1b[2J", "j"), {"arm.urdf:3: <link> name \"l\\x1b[2J\" contains the control character "
                                                   "\\x1b at character 2 (names are printable text)"}));
  EXPECT_TRUE(refused_text(urdf("l", "j\xff"), {"arm.urdf:4: <joint> name \"j\\xff\" is not valid UTF-8 (byte \\xff at "
                                                "character 2)"}));
  EXPECT_TRUE(refused_text(urdf("l", "j\t1"), {"arm.urdf:4: <joint> name \"j\\t1\" contains the control character \\t"}));
  // A character reference is the character: refused as one.
  EXPECT_TRUE(refused_text(urdf("l", "j&#27;"), {"arm.urdf:4: <joint> name \"j\\x1b\" contains the control character \\x1b"}));
  EXPECT_NO_THROW((void)import_urdf(urdf("Glied-\xc3\xa4", "Gelenk \xcf\x80"), {}, "arm.urdf"));
}

// An inertia that no body has was refused without the URDF's line.
TEST(UrdfBadInput, AnInertiaThatIsNotPhysicalIsRefusedAtItsLink) {
  Arm a;
  a.ixx = std::string("1");  // (not from a literal: GCC 12 warns falsely) 1 > 0.01 + 0.01: violates the triangle inequality
  EXPECT_TRUE(refused(a, {"arm.urdf:3: link 'l' <inertial>: inertia with principal moments", "is not physical"}));
}

// On the chain, lower > upper was refused (without a line); off it (a finger) it was accepted.
TEST(UrdfBadInput, ALowerLimitAboveTheUpperIsRefusedOnAndOffTheChain) {
  Arm a;
  a.finger_lower = "0.05";
  EXPECT_TRUE(refused(a, {"arm.urdf:5: joint 'f' <limit> lower is \"0.05\"; it must be <= upper (0.04)"}));
  a = Arm{};
  a.lower = "2";
  EXPECT_TRUE(refused(a, {"arm.urdf:4: joint 'j' <limit> lower is \"2\"; it must be <= upper (1)"}));
}

// urdfdom's TinyXML recursed once per element: 50,000 nested elements overflowed the stack.
TEST(UrdfBadInput, DeeplyNestedElementsAreRefusedWithTheDepthLimit) {
  std::string deep = "<robot name=\"x\"><link name=\"a\"/>";
  for (int i = 0; i < 50000; ++i) deep += "<a>";
  for (int i = 0; i < 50000; ++i) deep += "</a>";
  deep += "</robot>";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(deep, {}, "deep.urdf"); },
                                 {"deep.urdf:1: not a valid URDF: elements are nested more than 100 deep (the limit)"}));
}

// Malformed XML is refused with tinyxml2's line; text urdfdom accepted (a second <robot>,
// text after the root) is refused too.
TEST(UrdfBadInput, MalformedXmlIsRefusedAtItsLine) {
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf("<robot name='x'>\n<link name='a'></lnk></robot>", {}, "m.urdf"); },
                                 {"m.urdf:2: not a valid URDF: an end tag does not match the element it closes"}));
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf("<robot name='x'>\n\n<link name='a' name='b'/></robot>", {}, "m.urdf"); },
                                 {"m.urdf:3: not a valid URDF: an attribute is malformed or given twice"}));
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf("<robot name='x'><link name='a'/></robot>\nmore", {}, "m.urdf"); },
                                 {"m.urdf:2: not a valid URDF: text outside the root element"}));
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf("<robot name='x'><link name='a'/></robot>\n\n<robot name='y'/>", {}, "two.urdf"); },
                                 {"two.urdf:3: not a valid URDF: a second top-level element <robot> after the <robot> of line 1"}));
  // Two URDF files pasted into one: the second's declaration is where it goes wrong.
  EXPECT_TRUE(throws<ModelError>(
      [] { (void)import_urdf("<?xml version='1.0'?>\n<robot name='x'/>\n<?xml version='1.0'?>\n<robot name='y'/>", {}, "m.urdf"); },
      {"m.urdf:3: not a valid URDF: a declaration (<?...?>) is malformed or not at the start of the file"}));
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf("<?xml version='1.0'?>\n<model name='x'/>", {}, "m.urdf"); },
                                 {"m.urdf:2: not a valid URDF: the top-level element is <model>, not <robot>"}));
  EXPECT_TRUE(throws<ModelError>([] { (void)import_urdf("", {}, "empty.urdf"); },
                                 {"empty.urdf: not a valid URDF: the file has no XML element"}));
}

// urdfdom logs an element it cannot read and returns the model without it: refused with its words.
TEST(UrdfBadInput, WhatUrdfdomWouldDropIsRefused) {
  const std::string red = "<robot name='r'>\n<link name='a'><visual><geometry><box size='1 1 1'/></geometry>"
                          "<material name='m'><color rgba='nan 0 0 1'/></material></visual></link>\n</robot>";
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf(red, {}, "c.urdf"); },
                                 {"c.urdf: not a valid URDF: ", "Material [m] has malformed color rgba values", "[nan]"}));
}

// A mesh that is there but not a regular file was reported as "not found"; `file://` with no
// path listed "tried " and nothing.
TEST(UrdfBadInput, AMeshThatIsNoRegularFileSaysWhatItIs) {
  const test_support::TempDir dir;
  std::filesystem::create_directory(dir.file("folder.stl"));
  ASSERT_EQ(::mkfifo(dir.file("fifo.stl").c_str(), 0600), 0);
  std::filesystem::create_symlink(dir.file("loop_b.stl"), dir.file("loop_a.stl"));
  std::filesystem::create_symlink(dir.file("loop_a.stl"), dir.file("loop_b.stl"));
  const auto import_with = [&](const std::string& mesh) {
    Arm a;
    a.shape = "<mesh filename='" + mesh + "'/>";
    std::ofstream(dir.file("arm.urdf")) << a.text();
    UrdfImportOptions options;
    options.tip_link = "l";
    (void)import_urdf_file(dir.file("arm.urdf"), options);
  };
  const std::string at = dir.file("arm.urdf") + ":3: ";
  EXPECT_TRUE(throws<ModelError>([&] { import_with("folder.stl"); },
                                 {at + "mesh 'folder.stl' cannot be read: " + dir.file("folder.stl") + ": a folder, not a regular file"}));
  EXPECT_TRUE(throws<ModelError>([&] { import_with("fifo.stl"); },
                                 {at + "mesh 'fifo.stl' cannot be read: " + dir.file("fifo.stl") + ": a FIFO, not a regular file"}));
  EXPECT_TRUE(throws<ModelError>([&] { import_with("loop_a.stl"); },
                                 {at + "mesh 'loop_a.stl' cannot be read: " + dir.file("loop_a.stl") + ": a symlink loop"}));
  EXPECT_TRUE(throws<ModelError>([&] { import_with("file://"); }, {at + "mesh 'file://' has an empty path (nothing after file://)"}));
  EXPECT_TRUE(throws<ModelError>([&] { import_with("package:///m.stl"); }, {at + "mesh 'package:///m.stl' names no package"}));
  // A URDF that is a symlink loop: the reason, not only "cannot read".
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf_file(dir.file("loop_a.stl")); },
                                 {dir.file("loop_a.stl") + ": cannot read the file: a symlink loop"}));
  EXPECT_TRUE(throws<ModelError>([&] { (void)import_urdf_file(dir.file("gone.urdf")); },
                                 {dir.file("gone.urdf") + ": cannot read the file: no such file"}));
}

}  // namespace
}  // namespace centric
