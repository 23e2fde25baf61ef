// A robot whose links are meshes, with a mesh tool holding a mesh part, checked by
// CollisionWorld: a known collision is found, a known free configuration is free, the quick
// per-configuration checks agree with the world moved there, the clearance is FCL's distance of
// the meshes, and what free_span clears is free.
#include "centric/planning/collision_world.hpp"
#include "support/mesh_arm.hpp"
#include "support/test_support.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <gtest/gtest.h>

#include <random>

namespace centric {
namespace {

ObjectDescription post(const Eigen::Vector3d& size, const std::string& name = "post") {
  ObjectDescription d;
  d.name = name;
  d.kind = ObjectKind::Fixture;
  d.geometry = {Geometry{Box{size}, Pose::identity()}};
  return d;
}

bool moving(const std::string& body) { return body.rfind("iiwa", 0) == 0 || body == "cup" || body == "part"; }

// FCL's distance of the mesh's triangles (not its hull) at X_WG to a box of `size` at X_WP.
double mesh_box_distance(const std::string& file, const Pose& X_WG, const Eigen::Vector3d& size, const Pose& X_WP) {
  const TriangleMesh m = read_mesh_file(file);
  fcl::BVHModel<fcl::OBBRSSd> model;
  std::vector<fcl::Triangle> tris;
  for (const auto& t : m.triangles)
    tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  model.beginModel();
  model.addSubModel(m.vertices, tris);
  model.endModel();
  const fcl::Boxd box(size.x(), size.y(), size.z());
  const auto T = [](const Pose& X) {
    fcl::Transform3d out = fcl::Transform3d::Identity();
    out.linear() = X.rotation_matrix();
    out.translation() = X.translation();
    return out;
  };
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return fcl::distance(&model, T(X_WG), &box, T(X_WP), request, result);
}

TEST(MeshRobot, EveryLinkIsAHullAndOnlyLinksWithoutGeometryAreSkipped) {
  test_support::MeshArm arm;
  CollisionWorld cw(arm.world, {&arm.robot});
  std::vector<std::string> bare;
  for (int i = 0; i <= arm.robot.dof(); ++i)
    if (arm.robot.model().links[static_cast<std::size_t>(i)].collision.empty())
      bare.push_back(arm.world.frames().name(arm.robot.link(i)));
  EXPECT_EQ(cw.skipped(), bare);
  EXPECT_EQ(cw.bodies().size(), static_cast<std::size_t>(arm.robot.dof() + 1 + 3));  // links, cup, part, floor
  EXPECT_TRUE(cw.collisions().empty());
}

TEST(MeshRobot, AKnownCollisionIsFoundAndAKnownFreeConfigurationIsFree) {
  test_support::MeshArm arm;
  // A post where the part is now: the arm at its start configuration runs the part into it.
  const Pose X_WPart = arm.world.frames().lookup(arm.world.frames().world(), arm.part->base());
  arm.world.add_object(post({0.1, 0.1, 0.1}), X_WPart);
  // Built with the arm turned away, so that the start's overlap is not taken as an allowed one.
  JointVector away = test_support::MeshArm::start();
  away[0] = 2.5;
  arm.robot.set_joint_positions(away);
  CollisionWorld cw(arm.world, {&arm.robot});
  EXPECT_TRUE(cw.is_free(arm.robot, away));
  const auto hit = cw.first_collision(arm.robot, test_support::MeshArm::start());
  ASSERT_TRUE(hit);
  EXPECT_TRUE(hit->a == "post" || hit->b == "post") << hit->describe();
  const auto all = cw.collisions_at(arm.robot, test_support::MeshArm::start());
  const bool part_hits = std::any_of(all.begin(), all.end(), [](const CollisionPair& p) {
    return (p.a == "part" && p.b == "post") || (p.a == "post" && p.b == "part");
  });
  EXPECT_TRUE(part_hits);
  EXPECT_LT(cw.free_motion(arm.robot, test_support::MeshArm::start(), 1.0), 0.0);
  EXPECT_GT(cw.free_motion(arm.robot, away, 1.0), 0.0);
}

TEST(MeshRobot, TheClearanceIsFclsDistanceOfTheMeshes) {
  test_support::MeshArm arm;
  const Eigen::Vector3d size(0.3, 0.3, 1.5);
  const Pose X_WP = Pose::from_translation(0.2, 0.75, 0.75);
  arm.world.add_object(post(size), X_WP);
  CollisionWorld cw(arm.world, {&arm.robot});
  cw.set_obstacles({"post"});
  std::mt19937 rng(5);
  int measured = 0;
  for (int k = 0; k < 30; ++k) {
    const JointVector q = test_support::random_within_limits(arm.robot.kinematics(), rng);
    arm.robot.set_joint_positions(q);
    cw.update();
    // The reference: every mesh the robot moves (links, cup, part) against the post.
    double want = std::numeric_limits<double>::infinity();
    const auto measure = [&](FrameId frame, const std::vector<Geometry>& geometry) {
      const Pose X_WB = arm.world.frames().lookup(arm.world.frames().world(), frame);
      for (const Geometry& g : geometry)
        want = std::min(want, mesh_box_distance(std::get<Mesh>(g.shape).path, X_WB * g.X_BG, size, X_WP));
    };
    for (int i = 0; i <= arm.robot.dof(); ++i)
      measure(arm.robot.link(i), arm.robot.model().links[static_cast<std::size_t>(i)].collision);
    measure(arm.cup->object().base(), arm.cup->object().geometry());
    measure(arm.part->base(), arm.part->geometry());
    const auto got = cw.min_clearance();
    ASSERT_TRUE(got);
    if (want <= 0.0) continue;  // in the post: the collision tests'
    ++measured;
    EXPECT_NEAR(got->distance, want, 1e-6) << got->describe();  // GJK's tolerance
  }
  EXPECT_GE(measured, 15);
}

TEST(MeshRobot, QuickChecksAgreeWithTheWorldMovedThereAndFreeSpansAreFree) {
  test_support::MeshArm arm;
  arm.world.add_object(post({0.3, 0.3, 1.5}), Pose::from_translation(0.2, 0.75, 0.75));
  arm.world.add_object(post({0.5, 0.8, 0.1}, "shelf"), Pose::from_translation(0.55, -0.3, 0.45));
  arm.world.add_object(post({0.2, 0.2, 0.2}, "block"), Pose::from_translation(-0.3, -0.5, 0.9));
  CollisionWorld cw(arm.world, {&arm.robot});
  std::mt19937 rng(9);
  int free = 0, blocked = 0;
  for (int k = 0; k < 150; ++k) {
    const JointVector q = test_support::random_within_limits(arm.robot.kinematics(), rng);
    const bool quick = cw.is_free(arm.robot, q);
    arm.robot.set_joint_positions(q);
    cw.update();
    bool whole = true;
    for (const CollisionPair& p : cw.collisions())
      if (moving(p.a) || moving(p.b)) whole = false;
    EXPECT_EQ(quick, whole) << "at configuration " << k;
    (quick ? free : blocked)++;
    if (!quick) continue;
    // Nothing within the span that free_span clears along a random direction collides.
    JointVector dq(7);
    for (int i = 0; i < 7; ++i) dq[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    const double span = cw.free_span(arm.robot, q, dq, 2.0);
    EXPECT_GT(span, 0.0);
    for (int s = 1; s <= 20; ++s) {
      const double t = span * s / 20.0;
      EXPECT_TRUE(cw.is_free(arm.robot, q + t * dq)) << "configuration " << k << " at " << t << " of " << span;
      EXPECT_TRUE(cw.is_free(arm.robot, q - t * dq)) << "configuration " << k << " at -" << t << " of " << span;
    }
  }
  EXPECT_GT(free, 20);
  EXPECT_GT(blocked, 20);
}

TEST(MeshRobot, IsClearKeepsTheClearanceFromMeshesAndCylinders) {
  test_support::MeshArm arm;
  arm.world.add_object(post({0.3, 0.3, 1.5}), Pose::from_translation(0.2, 0.75, 0.75));
  ObjectDescription drum = post({1, 1, 1}, "drum");
  drum.geometry = {Geometry{Cylinder{0.2, 0.8}, Pose::identity()}};
  arm.world.add_object(drum, Pose::from_xyz_rpy(0.6, -0.3, 0.6, 0.3, 0, 0));
  ObjectDescription bracket = post({1, 1, 1}, "bracket");
  bracket.geometry = {Geometry{Mesh{arm.dir.file("part.stl"), {1.5, 2.0, 3.0}}, Pose::identity()}};
  arm.world.add_object(bracket, Pose::from_xyz_rpy(-0.4, -0.4, 0.8, 0.2, 0.4, 0.6));
  const double clearance = 0.03;
  CollisionWorld cw(arm.world, {&arm.robot}, CollisionOptions{1e-4, clearance});
  cw.set_obstacles({"post", "drum", "bracket"});
  std::mt19937 rng(3);
  int near = 0, far = 0;
  for (int k = 0; k < 400; ++k) {
    const JointVector q = test_support::random_within_limits(arm.robot.kinematics(), rng);
    const bool clear = cw.is_clear(arm.robot, q);
    arm.robot.set_joint_positions(q);
    cw.update();
    if (!cw.collisions().empty()) continue;
    const auto closest = cw.min_clearance();
    ASSERT_TRUE(closest);
    // Closer than the clearance: not clear. Farther than twice it: clear (a padded shape's
    // corners stay sharp, reaching out up to sqrt(3) times the clearance at a box's).
    if (closest->distance < clearance) {
      ++near;
      EXPECT_FALSE(clear) << closest->describe();
    } else if (closest->distance > 2.0 * clearance) {
      ++far;
      EXPECT_TRUE(clear) << closest->describe();
    }
  }
  EXPECT_GT(near, 10);
  EXPECT_GT(far, 10);
}

}  // namespace
}  // namespace centric
