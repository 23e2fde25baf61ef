// PhysicsControl: scenes run with MuJoCo behind the control. Physics confirms what the program
// claims (box1 rests on box2 where the kinematic model put it, and stays there; a shared box does
// not slip) and catches what it does not (a box let go above its target or beyond an edge, a
// drive too weak for the motion).
#include "centric/control/physics_control.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/robot/urdf_import.hpp"
#include "centric/scene/physics_factory.hpp"
#include "centric/scene/scene_cell.hpp"
#include "centric/scene/scene_parser.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace centric {
namespace {

using ::testing::HasSubstr;

const std::string kScenes = std::string(CENTRIC_SOURCE_DIR) + "/scenes/";
constexpr double kTwoDegrees = 2.0 * std::numbers::pi / 180.0;

struct PhysicsCell {
  PhysicsControl* physics = nullptr;
  std::unique_ptr<scene::SceneCell> scene;

  explicit PhysicsCell(scene::SceneDescription description)
      : scene(std::make_unique<scene::SceneCell>(std::move(description), Pacing::as_fast_as_possible,
                                                 scene::physics_factory(physics))) {}
  /// Runs the task; its final status.
  CommandStatus run() {
    scene::Task task = scene->make_task();
    task.root->execute();
    task.root->wait();
    scene->control().wait_idle();
    reason = task.root->reason();
    return task.root->status();
  }
  /// Physics runs on for `seconds` with the robots at rest.
  void settle(double seconds) { EXPECT_EQ(physics->wait(seconds).wait(), ExecutionStatus::succeeded); }
  const PhysicsObjectReport& object(const std::string& name) {
    last = physics->report();
    for (const PhysicsObjectReport& o : last.objects)
      if (o.name == name) return o;
    ADD_FAILURE() << "no report of " << name;
    return last.objects.front();
  }
  std::string reason;
  PhysicsReport last;
};

/// scenes/stacking.yaml as text, to be edited.
std::string stacking_text() {
  std::ifstream in(kScenes + "stacking.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The stacking scene with its task written in: box1's bottom onto box2's top + offset, released.
// box1's bottom onto box2's top at `offset`, then let go: onto box2, or where it is (a release
// onto box2 is refused unless box1 touches it).
scene::SceneDescription stacking_released_at(const std::string& offset, const std::string& release = "onto: box2") {
  std::string s = stacking_text();
  const std::string task_line = "task_file: tasks/stacking.yaml";
  s.replace(s.find(task_line), task_line.size(),
            "task:\n  - move: {frame: box1/bottom, onto: box2/top, offset: {xyz: " + offset +
                "}}\n  - release: {object: box1" + (release.empty() ? "" : ", " + release) + "}\n");
  return scene::parse_scene(s, kScenes + "stacking_test.yaml");
}

TEST(PhysicsControl, StackedBoxRestsOnTheOtherWhereTheKinematicModelPutItAndStaysThere) {
  PhysicsCell cell(scene::load_scene(kScenes + "stacking.yaml"));
  ASSERT_EQ(cell.run(), CommandStatus::succeeded) << cell.reason;
  const World& world = cell.scene->world();
  const FrameGraph& f = world.frames();
  const PhysicalObject& box1 = world.object("box1");
  const PhysicalObject& box2 = world.object("box2");
  // The kinematic claim: box1's bottom on box2's top. Physics has box2 where it was and box1 there.
  const Pose X_box2_box1 = f.lookup(box2.base(), f.id("box2/top")) * f.lookup(f.id("box1/bottom"), box1.base());
  const Pose released = cell.physics->physics_pose(box1);
  const Pose claimed = cell.physics->physics_pose(box2) * X_box2_box1;
  EXPECT_LE(translation_distance(released, claimed), 5e-3);
  EXPECT_LE(angular_distance(released, claimed), kTwoDegrees);
  EXPECT_LE(cell.object("box1").position_error, 5e-3);
  EXPECT_LE(cell.object("box1").orientation_error, kTwoDegrees);
  EXPECT_EQ(cell.object("box1").placements, 1);
  // The world model took the pose from physics at the release.
  EXPECT_LE(translation_distance(world.pose(box1), released), 1e-4);

  cell.settle(2.0);
  const Pose later = cell.physics->physics_pose(box1);
  EXPECT_LE(translation_distance(later, released), 1e-3);
  EXPECT_LE(angular_distance(later, released), 0.2 * kTwoDegrees);
  EXPECT_LE(translation_distance(later, cell.physics->physics_pose(box2) * X_box2_box1), 5e-3);

  const PhysicsReport r = cell.physics->report();
  EXPECT_TRUE(r.failures.empty()) << r.failures.front();
  EXPECT_GT(r.max_tracking_error, 0.0);  // a real servo lags a little ...
  EXPECT_LT(r.max_tracking_error, 0.01);  // ... within the drive's limit
  EXPECT_GT(r.max_torque_ratio, 0.05);
  EXPECT_LT(r.max_torque_ratio, 1.0);
  EXPECT_NEAR(r.simulated_time, cell.scene->control().now(), 0.01);  // physics ran all the way
  EXPECT_THAT(cell.physics->model_xml(), HasSubstr("<freejoint/>"));
}

TEST(PhysicsControl, BoxLetGoTenCentimetresAboveItsTargetFailsTheReleaseAndTheWorldShowsWhereItFell) {
  PhysicsCell cell(stacking_released_at("[0, 0, 0.1]", ""));  // dropped where it is
  EXPECT_EQ(cell.run(), CommandStatus::failed);
  EXPECT_THAT(cell.reason, HasSubstr("box1 did not stay where it was placed"));
  const PhysicalObject& box1 = cell.scene->world().object("box1");
  // It fell onto box2: about 10 cm below where it was let go; the world model has it there.
  EXPECT_NEAR(cell.object("box1").position_error, 0.1, 0.01);
  EXPECT_LE(translation_distance(cell.scene->world().pose(box1), cell.physics->physics_pose(box1)), 1e-3);
  ASSERT_EQ(cell.physics->report().failures.size(), 1u);
}

TEST(PhysicsControl, BoxLetGoBeyondTheEdgeTopplesAndTheReleaseFails) {
  // box1's centre 0.25 m beyond box2's centre along its long side: most of it over the edge.
  PhysicsCell cell(stacking_released_at("[0.25, 0, 0]"));
  EXPECT_EQ(cell.run(), CommandStatus::failed);
  EXPECT_THAT(cell.reason, HasSubstr("box1 did not stay where it was placed"));
  EXPECT_GT(cell.object("box1").position_error, 5e-3);
}

TEST(PhysicsControl, VacuumTooWeakForThePieceLetsItDropAndTheMotionFails) {
  // box1 weighs 2.5 kg (24.5 N); the cup holds 20 N.
  scene::SceneDescription description = stacking_released_at("[0, 0, 0]");
  description.grippers.front().grip_force = 20.0;
  PhysicsCell cell(std::move(description));
  EXPECT_EQ(cell.run(), CommandStatus::failed);
  EXPECT_THAT(cell.reason, HasSubstr("box1 drops from gripper"));
  EXPECT_THAT(cell.reason, HasSubstr("the vacuum holds 20 N"));
  // The world model let go of it where it dropped; physics has it falling from there.
  EXPECT_FALSE(cell.scene->grippers().front()->holding());
  cell.settle(0.3);
  EXPECT_GT(cell.object("box1").position_error, 0.05);
  EXPECT_LT(cell.physics->physics_pose(cell.scene->world().object("box1")).translation().z(),
            cell.scene->world().pose(cell.scene->world().object("box1")).translation().z() - 0.05);
}

TEST(PhysicsControl, ParallelJawsHoldByFrictionAndLetGoOfAPieceTooHeavyForIt) {
  // box1 weighs 24.5 N. Jaws clamping 14 N hold 2 x 0.8 x 14 = 22.4 N by friction: it slips out
  // at once. Clamping 20 N (32 N) they carry it along its line and place it.
  for (const double clamp : {14.0, 20.0}) {
    scene::SceneDescription description = stacking_released_at("[0, 0, 0]");
    scene::GripperDescription& jaws = description.grippers.front();
    jaws.kind = scene::GripperKindName::parallel_jaw;
    jaws.stroke = 0.35;
    jaws.grip_force = clamp;
    PhysicsCell cell(std::move(description));
    const CommandStatus status = cell.run();
    if (clamp == 14.0) {
      EXPECT_EQ(status, CommandStatus::failed);
      EXPECT_THAT(cell.reason, HasSubstr("box1 drops from gripper"));
      EXPECT_THAT(cell.reason, HasSubstr("the jaws' friction holds 22.4 N"));
    } else {
      EXPECT_EQ(status, CommandStatus::succeeded) << cell.reason;
    }
  }
}

TEST(PhysicsControl, CansTakenFromTheSideStandInTheTrayWhereTheProgramPutThem) {
  PhysicsCell cell(scene::load_scene(kScenes + "cans.yaml"));
  ASSERT_EQ(cell.run(), CommandStatus::succeeded) << cell.reason;
  const FrameGraph& f = cell.scene->world().frames();
  const auto judge = [&](const char* when) {
    for (int i = 1; i <= 4; ++i) {
      const std::string can = "can" + std::to_string(i);
      const PhysicalObject& o = cell.scene->world().object(can);
      // Physics has the can on its place: its bottom frame on tray/placeN (the tray is fixed).
      const Pose claimed = f.world_pose(f.id("tray/place" + std::to_string(i))) * f.lookup(f.id(can + "/bottom"), o.base());
      const Pose actual = cell.physics->physics_pose(o);
      EXPECT_LE(translation_distance(actual, claimed), 5e-3) << can << " " << when;
      EXPECT_LE(angular_distance(actual, claimed), kTwoDegrees) << can << " " << when;
      EXPECT_LE(cell.object(can).position_error, 5e-3) << can << " " << when;
      EXPECT_LE(cell.object(can).max_slip, 5e-3) << can << " " << when;
      EXPECT_EQ(cell.object(can).placements, 1) << can;
    }
  };
  judge("at the end of the task");
  cell.settle(2.0);
  judge("2 s later");
  EXPECT_TRUE(cell.physics->report().failures.empty()) << cell.physics->report().failures.front();
  // can3 (0.5 kg, r 0.05, h 0.12) is a free body with the solid cylinder's inertia:
  // I_xx = I_yy = m (3 r^2 + h^2) / 12, I_zz = m r^2 / 2.
  const std::string& xml = cell.physics->model_xml();
  const std::size_t body = xml.find("name=\"can3#0_0\"");  // its first contact sphere
  ASSERT_NE(body, std::string::npos);
  const std::size_t at = xml.rfind("mass=\"", body);
  ASSERT_NE(at, std::string::npos);
  std::istringstream in(xml.substr(at));
  double mass = 0, I[6] = {};
  in.ignore(6) >> mass;
  in.ignore(std::string(" fullinertia=\"").size() + 1);
  for (double& v : I) in >> v;
  EXPECT_EQ(mass, 0.5);
  EXPECT_NEAR(I[0], 0.5 * (3 * 0.0025 + 0.0144) / 12, 1e-12);
  EXPECT_NEAR(I[1], 0.5 * (3 * 0.0025 + 0.0144) / 12, 1e-12);
  EXPECT_NEAR(I[2], 0.5 * 0.5 * 0.0025, 1e-12);
  for (int k = 3; k < 6; ++k) EXPECT_EQ(I[k], 0.0);
}

TEST(PhysicsControl, MeshPartsStandOnThePlateWhereTheProgramPutThem) {
  PhysicsCell cell(scene::load_scene(kScenes + "mesh_part.yaml"));
  ASSERT_EQ(cell.run(), CommandStatus::succeeded) << cell.reason;
  const FrameGraph& f = cell.scene->world().frames();
  const auto judge = [&](const char* when) {
    for (int i = 1; i <= 4; ++i) {
      const std::string part = "part" + std::to_string(i);
      const PhysicalObject& o = cell.scene->world().object(part);
      const Pose claimed = f.world_pose(f.id("plate/place" + std::to_string(i))) * f.lookup(f.id(part + "/bottom"), o.base());
      const Pose actual = cell.physics->physics_pose(o);
      EXPECT_LE(translation_distance(actual, claimed), 5e-3) << part << " " << when;
      EXPECT_LE(angular_distance(actual, claimed), kTwoDegrees) << part << " " << when;
      EXPECT_LE(cell.object(part).position_error, 5e-3) << part << " " << when;
      EXPECT_EQ(cell.object(part).placements, 1) << part;
    }
  };
  judge("at the end of the task");
  cell.settle(2.0);
  judge("2 s later");
  EXPECT_TRUE(cell.physics->report().failures.empty()) << cell.physics->report().failures.front();
  // One mesh asset for the four parts: the hull's 14 corners (the flange's 8, the boss top's 6),
  // and a free body with the mesh solid's mass properties.
  const std::string& xml = cell.physics->model_xml();
  EXPECT_NE(xml.find("<mesh name=\"mesh0\" vertex=\""), std::string::npos);
  EXPECT_EQ(xml.find("<mesh name=\"mesh1\""), std::string::npos);
  EXPECT_NE(xml.find("name=\"part4#0_13\""), std::string::npos);
  EXPECT_EQ(xml.find("name=\"part4#0_14\""), std::string::npos);
  const MassProperties& m = cell.scene->world().object("part1").mass();
  const std::size_t sphere = xml.find("name=\"part1#0_0\"");
  ASSERT_NE(sphere, std::string::npos);
  const std::size_t at = xml.rfind("<inertial pos=\"", sphere);
  ASSERT_NE(at, std::string::npos);
  std::istringstream in(xml.substr(at + std::string("<inertial pos=\"").size()));
  double p[3] = {}, mass = 0, I[6] = {};
  for (double& v : p) in >> v;
  in.ignore(std::string("\" mass=\"").size());
  in >> mass;
  in.ignore(std::string("\" fullinertia=\"").size());
  for (double& v : I) in >> v;
  EXPECT_EQ(mass, 0.2);
  EXPECT_NEAR(p[2], 0.0152339, 1e-6);
  EXPECT_EQ(p[2], m.p_BCom.z());
  EXPECT_EQ(I[0], m.I_Com(0, 0));
  EXPECT_EQ(I[2], m.I_Com(2, 2));
}

// The stand is a mesh: a static mesh geom that touches (MuJoCo collides it as its hull, the
// frustum itself), and the boxes set on it rest where the program put them.
TEST(PhysicsControl, BoxesRestOnAMeshStandWhereTheProgramPutThem) {
  PhysicsCell cell(scene::load_scene(kScenes + "mesh_fixture.yaml"));
  ASSERT_EQ(cell.run(), CommandStatus::succeeded) << cell.reason;
  const FrameGraph& f = cell.scene->world().frames();
  const auto judge = [&](const char* when) {
    for (int i = 1; i <= 2; ++i) {
      const std::string box = "box" + std::to_string(i);
      const PhysicalObject& o = cell.scene->world().object(box);
      const Pose claimed = f.world_pose(f.id("stand/place" + std::to_string(i))) * f.lookup(f.id(box + "/bottom"), o.base());
      const Pose actual = cell.physics->physics_pose(o);
      EXPECT_LE(translation_distance(actual, claimed), 5e-3) << box << " " << when;
      EXPECT_LE(angular_distance(actual, claimed), kTwoDegrees) << box << " " << when;
      EXPECT_LE(cell.object(box).position_error, 5e-3) << box << " " << when;
      EXPECT_EQ(cell.object(box).placements, 1) << box;
    }
  };
  judge("at the end of the task");
  cell.settle(2.0);
  judge("2 s later");
  EXPECT_TRUE(cell.physics->report().failures.empty()) << cell.physics->report().failures.front();
  const std::string& xml = cell.physics->model_xml();
  EXPECT_THAT(xml, HasSubstr("<mesh name=\"mesh0\" vertex=\""));
  EXPECT_THAT(xml, HasSubstr("<geom name=\"stand#0\" type=\"mesh\" mesh=\"mesh0\" pos=\"0.75 0.3"));
  EXPECT_THAT(xml, HasSubstr("<flag multiccd=\"enable\"/>"));  // a box on a mesh rests on a face
}

TEST(PhysicsControl, PieceKnockedByACarriedBoxIsReportedAndTheWorldModelHasItWhereItLies) {
  // A light, tall box3 in the way of box1's line, the collision guard off: box1 sweeps through
  // its top half.
  std::string s = stacking_text();
  s.replace(s.find("workpieces:\n"), 12,
            "collisions: {policy: off}\nworkpieces:\n  - {name: box3, size: [0.12, 0.12, 0.4], mass: 0.3, "
            "pose: {xyz: [0.14, -0.33, 0.2]}}\n");
  s.replace(s.find("task_file: tasks/stacking.yaml"), 30, "task:\n  - move: {frame: box1/bottom, onto: box2/top}\n");
  PhysicsCell cell(scene::parse_scene(s, kScenes + "knocked.yaml"));
  cell.run();
  const PhysicsReport r = cell.physics->report();
  // The blow also jolts the wrist beyond its following error limit; box3 is reported either way.
  EXPECT_THAT(r.failures, ::testing::Contains(HasSubstr("box3 was knocked from where it was put")));
  const PhysicalObject& box3 = cell.scene->world().object("box3");
  EXPECT_GT(cell.object("box3").position_error, 5e-3);
  EXPECT_LE(translation_distance(cell.scene->world().pose(box3), cell.physics->physics_pose(box3)), 1e-3);
}

TEST(PhysicsControl, PiecesThatOverlapMoreThanAnyContactExplainsStopTheRunNamingBoth) {
  std::string s = stacking_text();
  s.replace(s.find("xyz: [0.7, -0.35, 0.15]"), 23, "xyz: [0.7, -0.35, 0.12]");  // box2 3 cm into the floor
  s.replace(s.find("task_file: tasks/stacking.yaml"), 30, "task:\n  - move: {frame: box1/bottom, onto: box2/top}\n");
  PhysicsCell cell(scene::parse_scene(s, kScenes + "sunk.yaml"));
  EXPECT_EQ(cell.run(), CommandStatus::failed);
  EXPECT_THAT(cell.reason, HasSubstr("the floor and box2 overlap by 0.03"));
}

TEST(PhysicsControl, SharedBoxIsCarriedByTwoRobotsWithoutSlipping) {
  PhysicsCell cell(scene::load_scene(kScenes + "load_sharing.yaml"));
  ASSERT_EQ(cell.run(), CommandStatus::succeeded) << cell.reason;
  const PhysicsObjectReport& box1 = cell.object("box1");
  EXPECT_GT(box1.max_slip, 0.0);  // the cups give a little ...
  EXPECT_LE(box1.max_slip, 5e-3);  // ... and hold
  EXPECT_LE(box1.position_error, 5e-3);
  EXPECT_LE(box1.orientation_error, kTwoDegrees);
  EXPECT_TRUE(cell.physics->report().failures.empty());
}

TEST(PhysicsControl, DriveTooWeakForTheMotionSaturatesAndFailsTheExecution) {
  World world(std::make_shared<SimulatedClock>());
  RobotModel model = RobotModel::builtin("ur10e");
  model.joints[1].limits.effort = 5.0;  // the shoulder cannot even hold the arm up
  Robot robot(world, "weak", model, Pose::identity());
  SimControl control(world);
  control.add(robot);
  PhysicsControl physics(world, control, {&robot}, {});
  const JointVector start = robot.joint_positions();
  JointVector goal = start;
  goal[0] += 0.5;
  Execution e = physics.execute(robot, Trajectory(plan_ptp(start, goal, joint_limits(model))));
  EXPECT_EQ(e.wait(), ExecutionStatus::failed);
  EXPECT_THAT(e.reason(), HasSubstr("weak joint"));
  EXPECT_THAT(e.reason(), HasSubstr("saturates"));
  EXPECT_THAT(e.reason(), HasSubstr("its drive gives 5 Nm"));
  EXPECT_EQ(physics.report().max_torque_ratio > 1.0, true);
}

// A URDF's inertials are the physics' masses: a 2 kg arm with its centre of mass 0.5 m out on a
// horizontal axis needs 9.81 Nm to be held level.
TEST(PhysicsControl, UrdfInertialsAreTheMassesThePhysicsCarries) {
  const char* pendulum = R"(<robot name="pendulum">
    <link name="base"/>
    <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
    <joint name="hinge" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" velocity="1" effort="20"/></joint>
  </robot>)";
  UrdfImportOptions options;
  options.derivative_limits["hinge"] = JointLimits{.acceleration = 1, .jerk = 10};
  World world(std::make_shared<SimulatedClock>());
  Robot robot(world, "pendulum", import_urdf(pendulum, options), Pose::identity());
  SimControl control(world);
  control.add(robot);
  PhysicsControl physics(world, control, {&robot}, {});
  EXPECT_THAT(physics.model_xml(), HasSubstr("mass=\"2\""));
  ASSERT_EQ(physics.wait(0.2).wait(), ExecutionStatus::succeeded);
  EXPECT_NEAR(physics.report().max_torque_ratio, 2.0 * 9.81 * 0.5 / 20.0, 1e-3);
  EXPECT_LT(physics.report().max_tracking_error, 1e-4);
}

TEST(PhysicsControl, ControlCycleThatIsNoMultipleOfTheTimestepIsRefused) {
  World world(std::make_shared<SimulatedClock>());
  SimControl control(world);
  PhysicsOptions o;
  o.timestep = 0.0007;
  EXPECT_THROW(PhysicsControl(world, control, {}, {}, o), ControlError);
}

}  // namespace
}  // namespace centric
