// `centric serve`: the controller side of the control over the network. Loads a scene, runs its
// robots (all, or those named) and the grippers on them in a SimControl paced at wall time and
// hosts them on a DDS domain (dds::ControllerHost) until SIGINT or SIGTERM.
#pragma once

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

namespace centric::app {

struct ServeOptions {
  std::string scene;
  std::vector<std::string> robots;  // empty: every robot of the scene
  int domain = 0;
  double joint_state_rate = 500.0;   // [Hz]
  double commander_timeout = 0.25;   // [s]
  bool physics = false;              // the robots driven in MuJoCo (PhysicsControl)
  bool quiet = false;
  /// Set to a signal number by the caller's handler: the host stops and the command returns.
  const std::atomic<int>* interrupt = nullptr;
};

/// Returns an ExitCode (run_scene.hpp): exit_ok after a signal, exit_bad_scene for a scene or
/// robot name that is wrong, exit_io if DDS refuses the domain.
int serve_scene(const ServeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace centric::app
