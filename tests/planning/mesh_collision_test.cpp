// Meshes in CollisionWorld, checked as their convex hulls: the hulls themselves; mesh-vs-mesh and
// mesh-vs-primitive distances and penetrations against FCL's own (triangle BVHs, convexes,
// primitives) and brute force; a robot whose links are meshes. Every mesh file is written by the
// test itself.
#include "centric/planning/collision_world.hpp"
#include "centric/planning/primitive_distance.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/mesh_cache.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"
#include "convex_hull.hpp"
#include "support/mesh_files.hpp"
#include "support/test_support.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <gtest/gtest.h>

#include <memory>
#include <random>

namespace centric {
namespace {

using test_support::TempDir;
using test_support::throws;

// FCL's GJK stops within this of the true distance; both sides of a comparison run it.
constexpr double kGjkTol = 1e-6;

ObjectDescription fixture(const std::string& name, const Shape& shape) {
  ObjectDescription d;
  d.name = name;
  d.kind = ObjectKind::Fixture;
  d.geometry = {Geometry{shape, Pose::identity()}};
  return d;
}

fcl::Transform3d to_fcl(const Pose& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.rotation_matrix();
  T.translation() = X.translation();
  return T;
}

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh(const TriangleMesh& m) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  for (const auto& t : m.triangles)
    tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  model->beginModel();
  model->addSubModel(m.vertices, tris);
  model->endModel();
  return model;
}

std::shared_ptr<fcl::Convexd> convex(const TriangleMesh& m) {
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& t : m.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(std::make_shared<const std::vector<Eigen::Vector3d>>(m.vertices),
                                        static_cast<int>(m.triangles.size()), faces);
}

double fcl_distance(const fcl::CollisionGeometryd& a, const Pose& Xa, const fcl::CollisionGeometryd& b, const Pose& Xb) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return fcl::distance(&a, to_fcl(Xa), &b, to_fcl(Xb), request, result);
}

// The brute-force distance of two disjoint triangle meshes: the closest of their edge pairs and
// vertex-triangle pairs.
double point_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d q = p - n.dot(p - a) * n;  // in the triangle's plane
  const auto inside = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) { return (v - u).cross(q - u).dot(n) >= 0.0; };
  if (inside(a, b) && inside(b, c) && inside(c, a)) return std::abs(n.dot(p - a));
  return std::min({primitive::segment_segment(p, p, a, b), primitive::segment_segment(p, p, b, c),
                   primitive::segment_segment(p, p, c, a)});
}
double brute_distance(const TriangleMesh& A, const Pose& Xa, const TriangleMesh& B, const Pose& Xb) {
  const auto placed = [](const TriangleMesh& m, const Pose& X) {
    TriangleMesh out = m;
    for (auto& v : out.vertices) v = X * v;
    return out;
  };
  const TriangleMesh a = placed(A, Xa), b = placed(B, Xb);
  double best = std::numeric_limits<double>::infinity();
  const auto vertex_triangles = [&](const TriangleMesh& p, const TriangleMesh& t) {
    for (const Eigen::Vector3d& v : p.vertices)
      for (const auto& f : t.triangles)
        best = std::min(best, point_triangle(v, t.vertices[static_cast<std::size_t>(f[0])], t.vertices[static_cast<std::size_t>(f[1])],
                                             t.vertices[static_cast<std::size_t>(f[2])]));
  };
  vertex_triangles(a, b);
  vertex_triangles(b, a);
  for (const auto& f : a.triangles)
    for (const auto& g : b.triangles)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          best = std::min(best, primitive::segment_segment(a.vertices[static_cast<std::size_t>(f[static_cast<std::size_t>(i)])],
                                                           a.vertices[static_cast<std::size_t>(f[static_cast<std::size_t>((i + 1) % 3)])],
                                                           b.vertices[static_cast<std::size_t>(g[static_cast<std::size_t>(j)])],
                                                           b.vertices[static_cast<std::size_t>(g[static_cast<std::size_t>((j + 1) % 3)])]));
  return best;
}

TEST(ConvexHullOfAMesh, KeepsTheCornersAndMovesItsFaces) {
  // A box's corners, its face centres and inner points: the hull is the box.
  std::vector<Eigen::Vector3d> points = test_support::box_mesh({1.0, 2.0, 4.0}).vertices;
  for (const Eigen::Vector3d& p : std::vector<Eigen::Vector3d>(points)) points.push_back(0.5 * p);
  points.emplace_back(0.5, 0, 0);
  points.emplace_back(0, 0, 2.0);
  const collision_detail::ConvexHull hull = collision_detail::convex_hull(points, "box");
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  for (std::size_t f = 0; f < hull.triangles.size(); ++f)
    for (const Eigen::Vector3d& v : hull.vertices) EXPECT_LE(hull.normals[f].dot(v), hull.offsets[f] + 1e-12);
  const auto grown = collision_detail::offset_hull(hull, 0.25);
  const auto shrunk = collision_detail::offset_hull(hull, -0.25);
  ASSERT_TRUE(grown && shrunk);
  EXPECT_EQ(grown->vertices.size(), 8u);
  EXPECT_EQ(shrunk->vertices.size(), 8u);
  for (const Eigen::Vector3d& v : grown->vertices) EXPECT_LT((v.cwiseAbs() - Eigen::Vector3d(0.75, 1.25, 2.25)).norm(), 1e-12);
  for (const Eigen::Vector3d& v : shrunk->vertices) EXPECT_LT((v.cwiseAbs() - Eigen::Vector3d(0.25, 0.75, 1.75)).norm(), 1e-12);
  EXPECT_FALSE(collision_detail::offset_hull(hull, -0.5));  // nothing left of the thin side
  // A convex capsule mesh: every vertex is a corner of its hull.
  const TriangleMesh capsule = test_support::capsule_mesh(0.05, 0.3, 16, 4);
  EXPECT_EQ(collision_detail::convex_hull(capsule.vertices, "capsule").vertices.size(), capsule.vertices.size());
  // A flat mesh bounds nothing; the reason is said in the shape's terms, not qhull's.
  const std::string none = "has no volume (a collision shape needs one): its ";
  EXPECT_TRUE(throws<InvalidArgument>(
      [] { collision_detail::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}}, "mesh 'plate.stl'"); },
      {"mesh 'plate.stl': " + none + "5 vertices lie in a plane"}));
  EXPECT_TRUE(throws<InvalidArgument>(
      [] { collision_detail::convex_hull({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}, "rod"); },
      {"rod: " + none + "4 vertices lie on a line"}));
  EXPECT_TRUE(throws<InvalidArgument>(
      [] { collision_detail::convex_hull({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, "dot"); },
      {"dot: " + none + "4 vertices are all at one point"}));
  EXPECT_TRUE(throws<InvalidArgument>([] { collision_detail::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "tri"); },
                                      {"tri: " + none + "3 vertices are fewer than the 4 a solid has"}));
}

struct TwoMeshes : ::testing::Test {
  TempDir dir;
  TriangleMesh a = test_support::capsule_mesh(0.05, 0.3, 16, 4);
  TriangleMesh b = test_support::prism_mesh(0.08, 0.2, 12);
  std::string file_a = dir.file("a.stl"), file_b = dir.file("b.obj");
  TwoMeshes() {
    test_support::write_stl_binary(file_a, a);
    test_support::write_obj(file_b, b);
    // What the files hold (STL: 32-bit floats), for the references.
    a = read_mesh_file(file_a);
    b = read_mesh_file(file_b);
  }
};

TEST_F(TwoMeshes, DistancesAgreeWithFclsAndBruteForce) {
  std::mt19937 rng(7);
  int apart = 0;
  for (int trial = 0; trial < 40; ++trial) {
    World world;
    const Pose Xa = test_support::random_pose(rng, 0.3);
    const Pose Xb = test_support::random_pose(rng, 0.3);
    world.add_object(fixture("a", Mesh{file_a}), Xa);
    world.add_object(fixture("b", Mesh{file_b}), Xb);
    CollisionWorld cw(world, {});
    const auto got = cw.min_distance();
    ASSERT_TRUE(got);
    const double bvh_distance = fcl_distance(*bvh(a), Xa, *bvh(b), Xb);
    if (bvh_distance <= 0.0) continue;  // penetrating: the penetration test's
    ++apart;
    EXPECT_NEAR(got->distance, fcl_distance(*convex(a), Xa, *convex(b), Xb), kGjkTol);
    EXPECT_NEAR(got->distance, bvh_distance, kGjkTol);  // the meshes are convex: hull = mesh
    EXPECT_NEAR(got->distance, brute_distance(a, Xa, b, Xb), kGjkTol);
    EXPECT_TRUE(cw.collisions().empty());
  }
  EXPECT_GE(apart, 20);
}

TEST_F(TwoMeshes, PenetrationIsFoundAndItsDepthMatchesFcls) {
  // The capsule mesh's side 10 mm into a box mesh's face (its round side is a polygon: the
  // 16-gon's flat at angle 0 reaches r, the corners r too).
  World world;
  TempDir here;
  test_support::write_stl_binary(here.file("box.stl"), test_support::box_mesh({0.5, 0.5, 0.5}));
  world.add_object(fixture("box", Mesh{here.file("box.stl")}), Pose::identity());
  const Pose Xa = Pose::from_translation(0.25 + 0.05 - 0.01, 0, 0);
  world.add_object(fixture("a", Mesh{file_a}), Xa);
  CollisionWorld cw(world, {});
  const auto hits = cw.collisions();
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].distance, -0.01, kGjkTol) << hits[0].describe();
  fcl::CollisionRequestd request(1, true);
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::CollisionResultd result;
  const auto box = convex(test_support::box_mesh({0.5, 0.5, 0.5}));
  fcl::collide(box.get(), to_fcl(Pose::identity()), convex(a).get(), to_fcl(Xa), request, result);
  ASSERT_EQ(result.numContacts(), 1u);
  EXPECT_NEAR(hits[0].distance, -std::abs(result.getContact(0).penetration_depth), kGjkTol);  // FCL's sign varies
  // Resting on it (touching within the contact tolerance) is not colliding.
  World resting;
  resting.add_object(fixture("box", Mesh{here.file("box.stl")}), Pose::identity());
  resting.add_object(fixture("a", Mesh{file_a}), Pose::from_translation(0.25 + 0.05 - 2e-5, 0, 0));
  EXPECT_TRUE(CollisionWorld(resting, {}).collisions().empty());
}

TEST_F(TwoMeshes, AgainstEveryPrimitiveTheDistanceIsFcls) {
  const std::vector<std::pair<Shape, std::shared_ptr<fcl::CollisionGeometryd>>> primitives = {
      {Box{{0.2, 0.1, 0.3}}, std::make_shared<fcl::Boxd>(0.2, 0.1, 0.3)},
      {Sphere{0.07}, std::make_shared<fcl::Sphered>(0.07)},
      {Capsule{0.04, 0.25}, std::make_shared<fcl::Capsuled>(0.04, 0.25)},
      {Cylinder{0.06, 0.2}, std::make_shared<fcl::Cylinderd>(0.06, 0.2)},
  };
  std::mt19937 rng(11);
  for (std::size_t k = 0; k < primitives.size(); ++k) {
    SCOPED_TRACE(describe(primitives[k].first));
    int apart = 0, deep = 0;
    for (int trial = 0; trial < 30; ++trial) {
      World world;
      const Pose Xa = test_support::random_pose(rng, 0.25), Xp = test_support::random_pose(rng, 0.25);
      world.add_object(fixture("a", Mesh{file_a}), Xa);
      world.add_object(fixture("p", primitives[k].first), Xp);
      CollisionWorld cw(world, {});
      const double want = fcl_distance(*convex(a), Xa, *primitives[k].second, Xp);
      const auto got = cw.min_distance();
      ASSERT_TRUE(got);
      if (want > 1e-3) {
        ++apart;
        EXPECT_NEAR(got->distance, want, kGjkTol);
        EXPECT_TRUE(cw.collisions().empty());
      } else if (want < 0.0) {
        ++deep;
        EXPECT_LT(got->distance, 0.0);
      }
    }
    EXPECT_GE(apart, 10);
    EXPECT_GE(apart + deep, 15);
  }
}

TEST(MeshBodies, AFileManyBodiesShareIsReadOnce) {
  TempDir dir;
  test_support::write_stl_binary(dir.file("crate.stl"), test_support::box_mesh({0.5, 0.25, 0.125}));
  World world;
  for (int i = 0; i < 5; ++i)
    world.add_object(fixture("crate" + std::to_string(i), Mesh{dir.file("crate.stl"), Eigen::Vector3d::Constant(1.0 + i)}),
                     Pose::from_translation(3.0 * i, 0, 0));
  const std::size_t before = MeshCache::shared().reads();
  CollisionWorld first(world, {});
  CollisionWorld second(world, {});
  EXPECT_EQ(MeshCache::shared().reads() - before, 1u);
  EXPECT_EQ(first.bodies().size(), 5u + 1u);  // and the floor, which fixtures may touch
  // Each with its own scale: crate i is 0.5 (1 + i) m long, 3 m from the next; crates 3 and 4
  // (2 and 2.5 m long) are the closest, 0.75 m apart.
  const auto closest = first.min_distance();
  ASSERT_TRUE(closest);
  EXPECT_EQ(closest->a + " " + closest->b, "crate3 crate4");
  EXPECT_NEAR(closest->distance, 0.75, kGjkTol);
}

TEST(MeshBodies, AMeshFileThatCannotBeUsedNamesThePathAndTheBody) {
  TempDir dir;
  World world;
  world.add_object(fixture("bracket", Mesh{dir.file("bracket.stl")}), Pose::identity());
  EXPECT_TRUE(throws<MeshFileError>([&] { CollisionWorld(world, {}); }, {dir.file("bracket.stl"), "no such file", "'bracket'"}));
  std::ofstream(dir.file("flat.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
  World flat;
  flat.add_object(fixture("plate", Mesh{dir.file("flat.obj")}), Pose::identity());
  EXPECT_TRUE(throws<InvalidArgument>([&] { CollisionWorld(flat, {}); }, {dir.file("flat.obj"), "'plate'", "its 4 vertices lie in a plane"}));
}

}  // namespace
}  // namespace centric
