// A robot's `joint_names` (a driver's names on the wire): one per joint, plain words, none
// twice in the cell; each mistake named at its place in the file.
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_error.hpp"
#include "centric/scene/scene_parser.hpp"
#include "support/scene_build_errors.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace centric::scene {
namespace {

using ::testing::HasSubstr;
using test::build_errors_of;

std::string robots(const std::string& left_names, const std::string& right_names) {
  return "robots:\n"
         "  - {name: left, model: ur5e, joint_names: " + left_names + "}\n"
         "  - {name: right, model: ur5e, base: {xyz: [2, 0, 0]}, joint_names: " + right_names + "}\n";
}

const std::string kSix = "[a1, a2, a3, a4, a5, a6]";

TEST(JointNames, AreKeptPerRobotInTheirOrder) {
  SceneCell cell(parse_scene(robots(kSix, "[b1, b2, b3, b4, b5, b6]") + "  - {name: third, model: ur5e, base: {xyz: [4, 0, 0]}}\n",
                             "t.yaml"));
  EXPECT_EQ(cell.joint_names(*cell.robots()[0]), (std::vector<std::string>{"a1", "a2", "a3", "a4", "a5", "a6"}));
  EXPECT_EQ(cell.joint_names(*cell.robots()[1]).back(), "b6");
  EXPECT_TRUE(cell.joint_names(*cell.robots()[2]).empty());  // the wire's own then
}

TEST(JointNames, OnePerJoint) {
  EXPECT_THAT(build_errors_of(robots("[a1, a2, a3]", "[b1, b2, b3, b4, b5, b6]")),
              HasSubstr("t.yaml:2:44: error: robot 'left' has 6 joints, 'joint_names' gives 3 names"));
}

TEST(JointNames, NoneTwiceInARobotOrInTheCell) {
  EXPECT_THAT(build_errors_of(robots("[a1, a2, a3, a4, a5, a1]", "[b1, b2, b3, b4, b5, b6]")),
              HasSubstr("t.yaml:2:65: error: joint name 'a1' of robot 'left' is given twice"));
  EXPECT_THAT(build_errors_of(robots(kSix, "[b1, b2, a3, b4, b5, b6]")),
              HasSubstr("t.yaml:3:69: error: joint name 'a3' of robot 'right' is robot 'left's too"));
}

TEST(JointNames, PlainWordsOnly) {
  EXPECT_THAT(build_errors_of(robots("[a1, \"a 2\", a3, a4, a5, a6]", "[b1, b2, b3, b4, b5, b6]")),
              HasSubstr("t.yaml:2:49: error: joint name 'a 2' of robot 'left' holds a space (ROS names have none)"));
  EXPECT_THAT(build_errors_of(robots("[a1, \"a\\t2\", a3, a4, a5, a6]", "[b1, b2, b3, b4, b5, b6]")),
              HasSubstr("t.yaml:2:49: error: joint name of robot 'left' contains the control character \\t at character 2"));
  EXPECT_THAT(build_errors_of(robots("[a1, a\xff, a3, a4, a5, a6]", "[b1, b2, b3, b4, b5, b6]")),
              HasSubstr("joint name of robot 'left' is not valid UTF-8"));
  EXPECT_THAT(build_errors_of(robots("[a1, [x], a3, a4, a5, a6]", "[b1, b2, b3, b4, b5, b6]")),
              HasSubstr("t.yaml:2:49: error: each of 'joint_names' of robot 'left' must be a non-empty name"));
  EXPECT_THAT(build_errors_of(robots("a1", "[b1, b2, b3, b4, b5, b6]")), HasSubstr("'joint_names' of robot 'left' must be a list"));
}

}  // namespace
}  // namespace centric::scene
