// The one payload rule: what a robot with its tool may carry, as selection and the carrying
// strategies both read it.
#include "centric/robot/carrying_capacity.hpp"

#include <gtest/gtest.h>

namespace centric {
namespace {

GripperSpec tool(double mass, double max_payload) {
  GripperSpec s;
  s.mass.mass = mass;
  s.max_payload = max_payload;
  return s;
}

RobotModel rated(double payload) {
  RobotModel m = RobotModel::builtin("ur10e");
  m.payload = payload;
  return m;
}

TEST(CarryingCapacity, TheRatingLessTheToolCappedByTheTool) {
  EXPECT_EQ(carrying_capacity(rated(12.5), tool(2.5, 20.0)), 10.0);  // the robot limits
  EXPECT_EQ(carrying_capacity(rated(12.5), tool(2.5, 6.0)), 6.0);    // the tool limits
  EXPECT_EQ(carrying_capacity(rated(210.0), tool(40.0, 200.0)), 170.0);
}

TEST(CarryingCapacity, NeverBelowZeroAndTheToolAloneForAnUnratedRobot) {
  EXPECT_EQ(carrying_capacity(rated(5.0), tool(8.0, 10.0)), 0.0);  // the tool outweighs the rating
  EXPECT_EQ(carrying_capacity(rated(0.0), tool(8.0, 10.0)), 10.0);  // an imported model without one
}

}  // namespace
}  // namespace centric
