// The built-in models' link geometry stands on the mounting plane: no point of the base's or the
// first link's collision shapes lies below z = 0 of the base, in any configuration within the
// limits, so a robot stands on a pedestal flush with its base without touching it. The check
// itself is shown to find a shape that does reach below.
#include "centric/robot/kinematics.hpp"
#include "centric/robot/robot_model.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <variant>

namespace centric {
namespace {

// The lowest z, in the base frame, of a capsule, sphere or box placed at X_BG.
double lowest_point(const Geometry& g, const Pose& X_BL) {
  const Pose X_BG = X_BL * g.X_BG;
  const Eigen::Vector3d c = X_BG.translation();
  const Eigen::Matrix3d R = X_BG.rotation().toRotationMatrix();
  if (const auto* capsule = std::get_if<Capsule>(&g.shape))
    return c.z() - std::abs(R(2, 2)) * 0.5 * capsule->length - capsule->radius;
  if (const auto* sphere = std::get_if<Sphere>(&g.shape)) return c.z() - sphere->radius;
  if (const auto* box = std::get_if<Box>(&g.shape))
    return c.z() - 0.5 * (R.row(2).cwiseAbs().dot(box->size));
  ADD_FAILURE() << "unexpected shape kind in a built-in model";
  return -std::numeric_limits<double>::infinity();
}

// The lowest point of links 0 and 1 over `samples` seeded configurations within the limits;
// `shapes` counts the shapes looked at per configuration.
double lowest_of_base_and_link1(const RobotModel& model, int samples, int* shapes) {
  const Kinematics k(model);
  std::mt19937 rng(17);
  double lowest = std::numeric_limits<double>::infinity();
  for (int s = 0; s < samples; ++s) {
    const JointVector q = test_support::random_within_limits(k, rng);
    *shapes = 0;
    for (int link = 0; link <= 1; ++link) {
      const Pose X_BL = k.link_pose(q, link);
      for (const Geometry& g : model.links[static_cast<std::size_t>(link)].collision) {
        lowest = std::min(lowest, lowest_point(g, X_BL));
        ++*shapes;
      }
    }
  }
  return lowest;
}

TEST(BuiltinLinkGeometry, NoShapeOfTheBaseOrLink1ReachesBelowTheMountingPlane) {
  const auto names = RobotModel::builtin_names();
  ASSERT_EQ(names.size(), 5u);
  for (const std::string& name : names) {
    const RobotModel model = RobotModel::builtin(name);
    int shapes = 0;
    const double lowest = lowest_of_base_and_link1(model, 1000, &shapes);
    EXPECT_GE(shapes, 2) << name << ": the base and link 1 have collision shapes";
    EXPECT_GE(lowest, 0.0) << name << ": a shape of the base or link 1 reaches " << -lowest << " m below the base";
    // Within a centimetre: the shapes do cover the base down to the plane it stands on.
    EXPECT_LE(lowest, 0.01) << name;
  }
}

TEST(BuiltinLinkGeometry, EveryLinkHasCollisionShapes) {
  for (const std::string& name : RobotModel::builtin_names()) {
    const RobotModel model = RobotModel::builtin(name);
    for (const LinkModel& link : model.links) EXPECT_FALSE(link.collision.empty()) << name << " " << link.name;
  }
}

TEST(BuiltinLinkGeometry, TheCheckFindsAShapeBelowThePlane) {
  // The UR10e's shoulder capsule 2 cm lower (where the old model had it): found, by 1.9 cm.
  RobotModel model = RobotModel::builtin("ur10e");
  model.links[1].collision.push_back(capsule_between({0, 0, 0.057}, {0, 0, 0.1807}, 0.075));
  int shapes = 0;
  EXPECT_NEAR(lowest_of_base_and_link1(model, 10, &shapes), 0.057 - 0.075, 1e-9);
  // A capsule tilted in link 1 (across the shoulder) is measured along its axis and radius.
  model = RobotModel::builtin("ur10e");
  model.links[1].collision = {capsule_between({0.1, 0, 0.02}, {-0.1, 0, 0.0}, 0.01)};
  EXPECT_NEAR(lowest_of_base_and_link1(model, 10, &shapes), -0.01, 1e-9);
}

}  // namespace
}  // namespace centric
