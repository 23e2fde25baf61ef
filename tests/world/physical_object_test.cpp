// Physical objects in a world: box frames, stacking convention, hierarchy through frames,
// attach/detach, mass properties and the errors of bad descriptions.
#include "centric/error.hpp"
#include "centric/world/frame_errors.hpp"
#include "centric/world/object_errors.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <variant>

namespace centric {
namespace {

using namespace test_support;

using Eigen::Vector3d;
constexpr double kTol = 1e-12;
const double kPi = std::numbers::pi;

//   box 0.4 x 0.3 x 0.2, centre at (1, 2, 0.1) in the world
//        top     (1, 2, 0.2)   z up
//        center  (1, 2, 0.1)
//        bottom  (1, 2, 0.0)   z up
//        grip_top (1, 2, 0.2)  z down
//        grip_px  (1.2, 2, 0.1) z -x, x up
TEST(Workpiece, BoxFramesFollowTheDocumentedConvention) {
  World world;
  const PhysicalObject& box = world.add_object(Workpiece::box("box1", {0.4, 0.3, 0.2}, 2.0),
                                               Pose::from_translation(1, 2, 0.1));
  const FrameGraph& g = world.frames();
  EXPECT_TRUE(g.world_pose(box.frame("top")).is_approx(Pose::from_translation(1, 2, 0.2), kTol));
  EXPECT_TRUE(g.world_pose(box.frame("bottom")).is_approx(Pose::from_translation(1, 2, 0.0), kTol));
  EXPECT_TRUE(g.world_pose(box.frame("center")).is_approx(Pose::from_translation(1, 2, 0.1), kTol));
  EXPECT_EQ(g.id("box1/bottom"), box.frame("bottom"));
  EXPECT_EQ(box.frame("base"), box.base());
  EXPECT_EQ(g.name(box.base()), "box1");

  const Pose grip_top = g.world_pose(box.frame("grip_top"));
  EXPECT_NEAR(grip_top.translation().z(), 0.2, kTol);
  EXPECT_TRUE((grip_top.rotation() * Vector3d::UnitZ()).isApprox(-Vector3d::UnitZ(), kTol));
  EXPECT_TRUE((grip_top.rotation() * Vector3d::UnitX()).isApprox(Vector3d::UnitX(), kTol));

  struct Side {
    const char* name;
    Vector3d origin;
    Vector3d z;
  };
  for (const Side& side : {Side{"grip_px", {1.2, 2, 0.1}, -Vector3d::UnitX()},
                           Side{"grip_nx", {0.8, 2, 0.1}, Vector3d::UnitX()},
                           Side{"grip_py", {1, 2.15, 0.1}, -Vector3d::UnitY()},
                           Side{"grip_ny", {1, 1.85, 0.1}, Vector3d::UnitY()}}) {
    const Pose X = g.world_pose(box.frame(side.name));
    EXPECT_TRUE(X.translation().isApprox(side.origin, kTol)) << side.name << ": " << X;
    EXPECT_TRUE((X.rotation() * Vector3d::UnitZ()).isApprox(side.z, kTol)) << side.name;
    EXPECT_TRUE((X.rotation() * Vector3d::UnitX()).isApprox(Vector3d::UnitZ(), kTol)) << side.name;
  }
  ASSERT_EQ(box.grip_sites().size(), 5u);
  EXPECT_TRUE(accepts(box.grip_sites()[0].tools, ToolKinds::ParallelJaw));
  EXPECT_DOUBLE_EQ(box.grip_sites()[0].jaw_width, 0.3);
  EXPECT_FALSE(accepts(box.grip_sites()[1].tools, ToolKinds::ParallelJaw));
}

// Making box1/bottom coincide with box2/top stacks box1 upright on box2:
//   box2 (0.5 high) at the origin, yawed 30 deg; box1 (0.2 high) placed so that its bottom
//   frame equals box2's top frame: box1's centre is 0.25 + 0.1 above box2's centre, same yaw.
TEST(Workpiece, BottomOntoTopStacksUpright) {
  World world;
  const Pose X_WB2 = Pose::from_xyz_rpy(0.3, -0.2, 0.25, 0, 0, kPi / 6);
  const PhysicalObject& box2 = world.add_object(Workpiece::box("box2", {0.6, 0.4, 0.5}, 5.0), X_WB2);
  const PhysicalObject& box1 = world.add_object(Workpiece::box("box1", {0.3, 0.3, 0.2}, 1.0), Pose::identity());
  const FrameGraph& g = world.frames();
  // X_W,box1 such that X_W,box1 * X_box1,bottom == X_W,box2top.
  const Pose X_WTop = g.world_pose(box2.frame("top"));
  const Pose X_B1Bottom = g.lookup(box1.base(), box1.frame("bottom"));
  world.place(box1, world.frames().world(), X_WTop * X_B1Bottom.inverse());

  const Pose X_WB1 = world.pose(box1);
  EXPECT_TRUE(g.lookup(box2.frame("top"), box1.frame("bottom")).is_approx(Pose::identity(), kTol));
  EXPECT_NEAR(X_WB1.translation().z(), 0.25 + 0.25 + 0.1, kTol);
  EXPECT_NEAR(angular_distance(X_WB1, X_WB2), 0.0, kTol);  // upright, same yaw
  EXPECT_TRUE((X_WB1.rotation() * Vector3d::UnitZ()).isApprox(Vector3d::UnitZ(), kTol));
}

TEST(Workpiece, MassPropertiesOfASolidBox) {
  const ObjectDescription d = Workpiece::box("b", {0.4, 0.3, 0.2}, 12.0);
  EXPECT_DOUBLE_EQ(d.mass.mass, 12.0);
  EXPECT_NEAR(d.mass.I_Com(0, 0), 12.0 / 12.0 * (0.09 + 0.04), 1e-15);
  EXPECT_NEAR(d.mass.I_Com(1, 1), 12.0 / 12.0 * (0.16 + 0.04), 1e-15);
  EXPECT_NEAR(d.mass.I_Com(2, 2), 12.0 / 12.0 * (0.16 + 0.09), 1e-15);
  EXPECT_EQ(d.mass.I_Com(0, 1), 0.0);
  EXPECT_NEAR(volume(d.geometry.at(0).shape), 0.024, 1e-15);
}

TEST(MassProperties, SolidShapesAndValidation) {
  const MassProperties cyl = MassProperties::solid_cylinder(2.0, 0.1, 0.6);
  EXPECT_NEAR(cyl.I_Com(2, 2), 0.5 * 2.0 * 0.01, 1e-15);
  EXPECT_NEAR(cyl.I_Com(0, 0), 2.0 * (0.03 + 0.36) / 12.0, 1e-15);
  const MassProperties sph = MassProperties::solid_sphere(3.0, 0.2);
  EXPECT_NEAR(sph.I_Com(1, 1), 0.4 * 3.0 * 0.04, 1e-15);
  EXPECT_NO_THROW(cyl.validate("cyl"));

  MassProperties bad = sph;
  bad.mass = -1.0;
  EXPECT_TRUE(throws<InvalidArgument>([&] { bad.validate("box7"); }, {"box7", "mass", "-1"}));
  bad = sph;
  bad.I_Com(0, 0) = 10.0;  // 10 > 0.048 + 0.048: violates the triangle inequality
  EXPECT_TRUE(throws<InvalidArgument>([&] { bad.validate("box7"); }, {"box7", "not physical"}));
  bad = sph;
  bad.I_Com(0, 1) = 0.01;
  EXPECT_TRUE(throws<InvalidArgument>([&] { bad.validate("box7"); }, {"box7", "symmetric"}));
}

//   world
//   ├── table (fixture)            at x = 1
//   │   └── box2 (workpiece)       on the table
//   └── gripper (tool)
//       └── gripper/tcp
//           └── box1 (workpiece)   held by the gripper
TEST(World, ObjectHierarchyFollowsTheFrames) {
  World world;
  ObjectDescription table{.name = "table", .kind = ObjectKind::Fixture, .frames = {{"surface", Pose::from_translation(0, 0, 0.4)}}};
  table.geometry = {Geometry{Box{{1.0, 1.0, 0.8}}, Pose::identity()}};
  const PhysicalObject& t = world.add_object(table, Pose::from_translation(1, 0, 0.4));
  const PhysicalObject& box2 =
      world.add_object(Workpiece::box("box2", {0.2, 0.2, 0.2}, 1.0), t.frame("surface"), Pose::from_translation(0, 0, 0.1));
  ObjectDescription gripper{.name = "gripper", .kind = ObjectKind::Tool, .frames = {{"tcp", Pose::from_translation(0, 0, 0.1)}}};
  const PhysicalObject& gr = world.add_object(gripper, Pose::from_translation(0, 0, 1.5));
  const PhysicalObject& box1 =
      world.add_object(Workpiece::box("box1", {0.2, 0.2, 0.2}, 1.0), gr.frame("tcp"), Pose::from_translation(0, 0, 0.1));

  EXPECT_EQ(world.parent_object(box2), &t);
  EXPECT_EQ(world.parent_object(box1), &gr);
  EXPECT_EQ(world.parent_object(t), nullptr);
  ASSERT_EQ(world.child_objects(t).size(), 1u);
  EXPECT_EQ(world.child_objects(t)[0], &box2);
  EXPECT_EQ(world.owner(box1.frame("top")), &box1);
  EXPECT_EQ(world.owner(world.frames().world()), nullptr);
  EXPECT_EQ(world.objects().size(), 4u);
  EXPECT_EQ(&world.object("box1"), &box1);

  // Release box1 onto box2: it keeps its world pose and now hangs from box2.
  const Pose before = world.pose(box1);
  world.attach(box1, box2.frame("top"));
  EXPECT_TRUE(world.pose(box1).is_approx(before, kTol));
  EXPECT_EQ(world.parent_object(box1), &box2);
  EXPECT_EQ(world.child_objects(gr).size(), 0u);

  // Moving the table moves everything on it, box1 included.
  world.frames().set_fixed_pose(t.base(), Pose::from_translation(2, 0, 0.4));
  EXPECT_TRUE(world.pose(box1).translation().isApprox(before.translation() + Vector3d(1, 0, 0), kTol));

  // An object cannot hang from its own frames.
  EXPECT_THROW(world.attach(box2, box1.frame("top")), CycleError);
}

//   arm (base at x = 1)
//   └── arm/link1   revolute z, 0.3 above the base
//       └── arm/link2   prismatic x, 0.5 along link1's x
//           └── arm/tool  fixed, 0.1 above link2
TEST(World, DescriptionFramesMayFormAChainOfJoints) {
  World world;
  ObjectDescription arm{.name = "arm", .kind = ObjectKind::Robot};
  arm.frames = {{"link1", revolute(Vector3d::UnitZ(), Pose::from_translation(0, 0, 0.3))},
                {"link2", prismatic(Vector3d::UnitX(), Pose::from_translation(0.5, 0, 0)), "link1"},
                {"tool", Pose::from_translation(0, 0, 0.1), "link2"}};
  const PhysicalObject& a = world.add_object(arm, Pose::from_translation(1, 0, 0));
  FrameGraph& g = world.frames();
  EXPECT_EQ(g.parent(a.frame("link2")), a.frame("link1"));
  EXPECT_TRUE(g.world_pose(a.frame("tool")).is_approx(Pose::from_translation(1.5, 0, 0.4), kTol));
  g.set_joint_values(std::vector<FrameId>{a.frame("link1"), a.frame("link2")}, std::vector<double>{kPi / 2, 0.2});
  // link1 turned 90 deg: link2's x now points along world y, and slid 0.2 further.
  EXPECT_TRUE(g.world_pose(a.frame("tool")).translation().isApprox(Vector3d(1, 0.7, 0.4), kTol));
  EXPECT_EQ(world.owner(a.frame("tool")), &a);

  ObjectDescription bad{.name = "bad"};
  bad.frames = {{"a", Pose::identity(), "b"}, {"b", Pose::identity()}};
  EXPECT_TRUE(throws<InvalidObject>([&] { world.add_object(bad, Pose::identity()); }, {"bad", "'a'", "'b'", "before"}));
}

TEST(World, RemoveObjectIsRefusedWhileOthersHangFromIt) {
  World world;
  const PhysicalObject& box2 = world.add_object(Workpiece::box("box2", {0.2, 0.2, 0.2}, 1.0), Pose::identity());
  const PhysicalObject& box1 =
      world.add_object(Workpiece::box("box1", {0.2, 0.2, 0.2}, 1.0), box2.frame("top"), Pose::from_translation(0, 0, 0.1));
  const std::size_t frames_before = world.frames().size();
  EXPECT_TRUE(throws<InvalidState>([&] { world.remove_object("box2"); }, {"box2", "box1"}));
  EXPECT_EQ(world.frames().size(), frames_before);
  const FrameId top1 = box1.frame("top");
  world.remove_object("box1");
  EXPECT_EQ(world.find_object("box1"), nullptr);
  EXPECT_FALSE(world.frames().contains(top1));
  EXPECT_FALSE(world.frames().find("box1/top").has_value());
  EXPECT_EQ(world.owner(top1), nullptr);
  EXPECT_EQ(world.frames().size(), frames_before - 9);  // base + 8 named frames
  EXPECT_NO_THROW(world.remove_object("box2"));
  EXPECT_EQ(world.frames().size(), 1u);  // the world frame
}

TEST(World, ResizeBoxMovesItsFramesAndKeepsItsBottomInTheWorld) {
  World world;
  const Pose X_W = Pose::from_xyz_rpy(0.8, 0.3, 0.15, 0, 0, 0.4);
  ObjectDescription d = Workpiece::box("box", {0.4, 0.3, 0.3}, 4.0);
  d.frames.push_back({"label", Pose::from_translation(0.05, 0, 0), "top"});
  const PhysicalObject& box = world.add_object(std::move(d), X_W);
  const FrameGraph& f = world.frames();
  const Pose bottom_before = f.world_pose(box.frame("bottom"));

  world.resize_box(box, {0.5, 0.35, 0.45});  // as measured
  EXPECT_TRUE(poses_near(f.world_pose(box.frame("bottom")), bottom_before, 1e-12));
  EXPECT_TRUE(poses_near(f.lookup(box.frame("bottom"), box.frame("top")), Pose::from_translation(0, 0, 0.45), 1e-12));
  EXPECT_TRUE(poses_near(world.pose(box), bottom_before * Pose::from_translation(0, 0, 0.225), 1e-12));
  EXPECT_NEAR(f.lookup(box.base(), box.frame("grip_px")).translation().x(), 0.25, 1e-12);
  EXPECT_NEAR(f.lookup(box.base(), box.frame("grip_ny")).translation().y(), -0.175, 1e-12);
  EXPECT_TRUE(poses_near(f.lookup(box.frame("top"), box.frame("label")), Pose::from_translation(0.05, 0, 0), 1e-12));
  EXPECT_DOUBLE_EQ(box.mass().mass, 4.0);
  EXPECT_NEAR(box.mass().I_Com(2, 2), 4.0 * (0.5 * 0.5 + 0.35 * 0.35) / 12.0, 1e-12);
  EXPECT_DOUBLE_EQ(box.grip_sites().front().jaw_width, 0.35);
  EXPECT_DOUBLE_EQ(std::get<Box>(box.geometry().front().shape).size.z(), 0.45);

  // Keeping the top instead: the top stays, the bottom moves.
  const Pose top_before = f.world_pose(box.frame("top"));
  world.resize_box(box, {0.5, 0.35, 0.2}, "top");
  EXPECT_TRUE(poses_near(f.world_pose(box.frame("top")), top_before, 1e-12));
  EXPECT_NEAR(f.world_pose(box.frame("bottom")).translation().z(), top_before.translation().z() - 0.2, 1e-12);
}

TEST(World, ResizeBoxKeepsDeclaredGripSitesOnTheirFrames) {
  World world;
  ObjectDescription d = Workpiece::box("crate", {1.2, 0.4, 0.3}, 30.0);
  d.frames.push_back({"grip_end", Pose::from_xyz_rpy(0.3, 0, 0, std::numbers::pi, 0, 0), "top"});
  d.grip_sites.insert(d.grip_sites.begin(), GripSite{"grip_end", ToolKinds::Vacuum, 0.0});
  const PhysicalObject& with_derived = world.add_object(d, Pose::identity());
  d.name = "only_declared";
  d.grip_sites.resize(1);
  const PhysicalObject& only_declared = world.add_object(d, Pose::from_translation(2, 0, 0));

  world.resize_box(with_derived, {1.2, 0.4, 0.5});
  world.resize_box(only_declared, {1.2, 0.4, 0.5});
  ASSERT_EQ(with_derived.grip_sites().size(), 6u);
  EXPECT_EQ(with_derived.grip_sites().front().frame, "grip_end");  // first, as declared
  EXPECT_EQ(with_derived.grip_sites()[1].frame, "grip_top");
  ASSERT_EQ(only_declared.grip_sites().size(), 1u);
  EXPECT_EQ(only_declared.grip_sites().front().frame, "grip_end");
  // On the top, which moved up with the new height.
  EXPECT_NEAR(world.frames().lookup(with_derived.base(), with_derived.frame("grip_end")).translation().z(), 0.25, 1e-12);
}

TEST(World, ResizeBoxRefusesWhatItCannotMeasureAndChangesNothing) {
  World world;
  const PhysicalObject& box2 = world.add_object(Workpiece::box("box2", {0.4, 0.3, 0.3}, 4.0), Pose::identity());
  const PhysicalObject& box1 = world.add_object(Workpiece::box("box1", {0.3, 0.3, 0.2}, 2.0), box2.frame("top"),
                                                Pose::from_translation(0, 0, 0.1));
  ObjectDescription table;
  table.name = "table";
  table.geometry = {Geometry{Box{{1, 1, 0.04}}, Pose::identity()}};
  const PhysicalObject& fixture = world.add_object(std::move(table), Pose::identity());
  const Pose before = world.pose(box1);
  EXPECT_TRUE(throws<InvalidState>([&] { world.resize_box(box2, {0.5, 0.3, 0.3}); }, {"box2", "'box1' hangs from it"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.resize_box(box1, {0.3, -0.3, 0.2}); }, {"box1", "positive"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.resize_box(box1, {0.3, 0.3, 0.2}, "side"); }, {"no frame 'side'"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.resize_box(fixture, {1, 1, 1}); }, {"table", "no box workpiece"}));
  EXPECT_TRUE(poses_near(world.pose(box1), before, 0.0));
  EXPECT_DOUBLE_EQ(std::get<Box>(box2.geometry().front().shape).size.x(), 0.4);
}

TEST(World, BadDescriptionsAreRefusedAndChangeNothing) {
  World world;
  world.add_object(Workpiece::box("box1", {0.2, 0.2, 0.2}, 1.0), Pose::identity());
  const std::size_t frames_before = world.frames().size();

  EXPECT_TRUE(throws<InvalidObject>([&] { world.add_object(Workpiece::box("box1", {0.2, 0.2, 0.2}, 1.0), Pose::identity()); },
                                    {"box1", "exists"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.add_object(Workpiece::box("box2", {0.2, -0.1, 0.2}, 1.0), Pose::identity()); },
                                      {"box2", "size y", "-0.1"}));
  EXPECT_TRUE(throws<InvalidArgument>([&] { world.add_object(Workpiece::box("box3", {0.2, 0.2, 0.2}, -4.0), Pose::identity()); },
                                      {"box3", "mass", "-4"}));
  ObjectDescription twice{.name = "plate", .frames = {{"a", Pose::identity()}, {"a", Pose::identity()}}};
  EXPECT_TRUE(throws<InvalidObject>([&] { world.add_object(twice, Pose::identity()); }, {"plate", "'a'", "twice"}));
  ObjectDescription grip{.name = "plate", .frames = {{"a", Pose::identity()}}};
  grip.grip_sites = {{"b", ToolKinds::Vacuum, 0.0}};
  EXPECT_TRUE(throws<InvalidObject>([&] { world.add_object(grip, Pose::identity()); }, {"plate", "unknown frame 'b'", "a"}));
  ObjectDescription slash{.name = "pl/ate"};
  EXPECT_TRUE(throws<InvalidObject>([&] { world.add_object(slash, Pose::identity()); }, {"pl/ate"}));
  // A frame name clash with a free frame already in the graph rolls the whole object back.
  world.frames().add_frame("crate/top", world.frames().world(), Pose::identity());
  const std::size_t with_free_frame = world.frames().size();
  EXPECT_THROW(world.add_object(Workpiece::box("crate", {0.2, 0.2, 0.2}, 1.0), Pose::identity()), InvalidFrameOperation);
  EXPECT_EQ(world.frames().size(), with_free_frame);
  EXPECT_EQ(world.find_object("crate"), nullptr);
  EXPECT_FALSE(world.frames().find("crate").has_value());
  EXPECT_EQ(with_free_frame, frames_before + 1);
}

TEST(World, UnknownNamesSuggestTheClosest) {
  World world;
  const PhysicalObject& box = world.add_object(Workpiece::box("box1", {0.2, 0.2, 0.2}, 1.0), Pose::identity());
  EXPECT_TRUE(throws<UnknownObject>([&] { (void)world.object("bx1"); }, {"bx1", "did you mean 'box1'"}));
  EXPECT_TRUE(throws<UnknownFrame>([&] { (void)box.frame("botom"); }, {"box1", "botom", "did you mean 'bottom'", "grip_top"}));
  EXPECT_FALSE(box.find_frame("side").has_value());
}

TEST(World, ClockDrivesTimeFunctionFrames) {
  World world;
  SimulatedClock* clock = world.simulated_clock();
  ASSERT_NE(clock, nullptr);
  // A conveyor moving at 0.5 m/s along x.
  const FrameId belt = world.frames().add_frame(
      "belt", world.frames().world(), function_of_time([](double t) { return Pose::from_translation(0.5 * t, 0, 0); }));
  const PhysicalObject& box = world.add_object(Workpiece::box("box1", {0.2, 0.2, 0.2}, 1.0), belt, Pose::identity());
  EXPECT_NEAR(world.pose(box).translation().x(), 0.0, kTol);
  clock->advance(2.0);
  EXPECT_NEAR(world.pose(box).translation().x(), 1.0, kTol);
  EXPECT_THROW(clock->advance(-1.0), InvalidArgument);
  EXPECT_THROW(clock->set(1.0), InvalidArgument);
}

}  // namespace
}  // namespace centric
