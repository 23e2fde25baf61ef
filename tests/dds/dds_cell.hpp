// Two sides of the control over the network in one test process, on a domain of the test's
// own: a controller (a scene cell paced at wall time hosted by ControllerHost) and a commander
// (a scene cell whose commands run on DdsControl). Both load scenes/stacking.yaml.
#pragma once

#include "centric/dds/controller_host.hpp"
#include "centric/dds/dds_factory.hpp"
#include "centric/motion/joint_trajectory.hpp"
#include "centric/robot/model_limits.hpp"
#include "centric/scene/scene_parser.hpp"

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace centric::test_support {

inline std::string stacking_scene() { return std::string(CENTRIC_SOURCE_DIR) + "/scenes/stacking.yaml"; }

inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// `centric serve` in the test: every robot and gripper of the scene; what the host logs is kept.
struct Controller {
  scene::SceneCell cell;
  std::mutex mutex;
  std::vector<std::string> log;
  std::unique_ptr<dds::ControllerHost> host;

  explicit Controller(int domain, double commander_timeout = 0.25, const std::string& scene = stacking_scene())
      : cell(scene::load_scene(scene), Pacing::wall_time) {
    dds::HostOptions o{domain, 500.0, commander_timeout, [this](const std::string& text) {
                         const std::lock_guard lock(mutex);
                         log.push_back(text);
                       }, {}};
    if (!cell.joint_names(robot()).empty()) o.joint_names[robot().name()] = cell.joint_names(robot());
    host = std::make_unique<dds::ControllerHost>(cell.world(), cell.control(), std::vector<const Robot*>{&robot()},
                                                 std::vector<Gripper*>{cell.grippers().front().get()}, o);
  }
  const Robot& robot() const { return *cell.robots().front(); }
  std::vector<std::string> logged() {
    const std::lock_guard lock(mutex);
    return log;
  }
};

/// `centric run --control dds` in the test. Tests of other things than a lost controller wait
/// 0.5 s for a joint state, so that a loaded machine does not fail them.
struct Commander {
  scene::SceneCell cell;
  explicit Commander(int domain, double state_timeout = 0.5, double connect_timeout = 5.0,
                     const std::string& scene = stacking_scene())
      : cell(scene::load_scene(scene), Pacing::wall_time,
             dds::dds_factory({.domain = domain, .state_timeout = state_timeout, .connect_timeout = connect_timeout})) {}
  const Robot& robot() const { return *cell.robots().front(); }
  RobotControl& control() { return cell.robot_control(); }
};

/// The PTP move of `robot` from `q0` with the first axis turned by `delta` [rad].
inline JointTrajectory turn_first_axis(const Robot& robot, const JointVector& q0, double delta) {
  JointVector goal = q0;
  goal[0] += delta;
  const std::vector<JointLimits> limits = joint_limits(robot.model());
  return plan_ptp(q0, goal, limits);
}

}  // namespace centric::test_support
