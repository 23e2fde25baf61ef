// centric: runs work cells described in scene files.
//
//   centric run scenes/stacking.yaml [--out DIR] [--realtime] [--rate HZ] [--quiet]
//   centric check scenes/stacking.yaml
//   centric frames scenes/stacking.yaml [--dot]
//   centric export scenes/stacking.yaml --to urscript,krl,rapid [--robot NAME] [--out DIR] [--check]
//   centric serve scenes/stacking.yaml [--robots NAMES] [--domain N] [--physics]   (built with Cyclone DDS)
//   centric run scenes/stacking.yaml --control dds [--domain N] [--state-timeout S]
#include "centric/check_scene.hpp"
#include "centric/export_scene.hpp"
#include "centric/option_checks.hpp"
#include "centric/run_scene.hpp"
#include "centric/planning/path_planning_process.hpp"
#include "centric/scene/scene_limits.hpp"

#ifdef CENTRIC_HAVE_DDS
#include "centric/dds/dds_factory.hpp"
#include "centric/serve_scene.hpp"
#endif

#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <iostream>
#include <unistd.h>

namespace {

// The first SIGINT or SIGTERM asks the run to stop (run_scene cancels the task and writes the
// outputs); the handler then steps aside, so that a second one ends the program at once.
std::atomic<int> interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");

extern "C" void on_interrupt(int signal) {
  interrupt_signal.store(signal);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace centric::app;
  // OMPL quiet and seeded for the whole run: the same scene plans the same paths every run.
  centric::set_path_planning_process({.quiet = true, .seed = 1});
  CLI::App app{"centric: object-centric robot programs from scene files"};
  app.require_subcommand(1);

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "validate a scene, run its task in the simulated control, write the outputs");
  run_cmd->add_option("scene", run.scene, "scene file (YAML)")->required();
  run_cmd->add_option("--out", run.out, "output folder (default: out/<scene name>)");
  run_cmd->add_flag("--realtime", run.realtime, "pace the control at wall time instead of as fast as possible");
  run_cmd->add_option("--rate", run.rate, "control rate [Hz] (default: the scene's, 1000)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress output");
  run_cmd->add_option("--trace-every", run.trace_every, "trace.csv: a row every N control cycles (default: every 5 ms of control time)")
      ->check(CLI::Range(1, 1'000'000'000, "1 to 10^9"));
  // Bounded, so that the decimation of the replay's samples stays a countable number.
  run_cmd->add_option("--replay-hz", run.replay_hz, "replay.html: samples per second, 0.1 to 1000 (default 50)")
      ->check(finite_in(0.1, 1000.0, "from 0.1 to 1000"));
  bool collisions = false;
  int collision_every = 10;
  run_cmd->add_flag("--collisions", collisions,
                    "check the run for collisions (robot links, tools, held pieces, everything else); a "
                    "collision fails the run; summary.json gets min_clearance_m");
  run_cmd->add_option("--collision-every", collision_every, "with --collisions: check every N control cycles (default 10)")
      ->check(CLI::Range(1, 1'000'000'000, "1 to 10^9"));
  run_cmd->add_flag("--physics", run.physics,
                    "run the robots and workpieces in a MuJoCo physics simulation behind the control; what physics "
                    "finds (a piece that does not stay where it was placed, a slip, a saturated drive) fails the "
                    "run; summary.json gets \"physics\"");
  run_cmd->add_option("--max-sim-time", run.max_sim_time,
                      "stop a task still running after this many seconds of control time, as a failure with its "
                      "outputs written (default 86400: a day)")
      ->check(positive_up_to(1e12, "> 0 s, at most 10^12"));
  run_cmd->add_option("--physics-settle", run.physics_settle,
                      "with --physics: seconds physics runs on after the task before the pieces are judged, "
                      "at most 86400 (default 1)")
      ->check(finite_in(0.0, centric::scene::kMaxTime, "from 0 to 86400 s"));

  std::string control = "sim";
  int domain = 0;
  run_cmd->add_option("--control", control,
                      "sim: the robots in this process (default); dds: hosted by `centric serve` on a DDS domain, "
                      "commanded over ROS 2's topics")
      ->check(CLI::IsMember({"sim", "dds"}));
  run_cmd->add_option("--domain", domain, "with --control dds: the DDS domain, 0 to 232 (default 0)")
      ->check(CLI::Range(0, 232));
  double state_timeout = 0.1;
  run_cmd->add_option("--state-timeout", state_timeout,
                      "with --control dds: seconds without a robot's joint state before its motion fails and "
                      "it is out of service, 0.01 to 60 (default 0.1)")
      ->check(finite_in(0.01, 60.0, "from 0.01 to 60 s"));
#ifdef CENTRIC_HAVE_DDS
  centric::app::ServeOptions serve;
  auto* serve_cmd = app.add_subcommand("serve", "host a scene's robots and grippers as controllers on a DDS domain");
  serve_cmd->add_option("scene", serve.scene, "scene file (YAML)")->required();
  serve_cmd->add_option("--robots", serve.robots, "the robots to host (default: all)")->delimiter(',');
  serve_cmd->add_option("--domain", serve.domain, "the DDS domain, 0 to 232 (default 0)")->check(CLI::Range(0, 232));
  serve_cmd->add_option("--joint-state-rate", serve.joint_state_rate, "rt/joint_states per second (default 500)")
      ->check(CLI::Range(1.0, 1000.0));
  serve_cmd->add_option("--commander-timeout", serve.commander_timeout,
                        "seconds without the commander's heartbeat before moving robots stop (default 0.25)")
      ->check(CLI::Range(0.01, 60.0));
  serve_cmd->add_flag("--physics", serve.physics,
                      "drive the robots in MuJoCo (PhysicsControl) instead of kinematically; its report on exit");
  serve_cmd->add_flag("--quiet", serve.quiet, "no output but errors");
#endif

  ExportOptions exporting;
  std::vector<std::string> languages;
  bool no_collisions = false;
  auto* export_cmd = app.add_subcommand(
      "export", "run a scene's task as `run` does and write each robot's program for its controller");
  export_cmd->add_option("scene", exporting.scene, "scene file (YAML)")->required();
  export_cmd->add_option("--to", languages, "urscript, krl, rapid (several: comma-separated)")
      ->required()
      ->delimiter(',')
      ->check(CLI::IsMember({"urscript", "krl", "rapid"}));
  export_cmd->add_option("--robot", exporting.robots, "only these robots' programs (default: every robot that moves)")
      ->delimiter(',');
  export_cmd->add_option("--out", exporting.out, "folder of the programs, one subfolder per language (default: out/<scene name>/programs)");
  export_cmd->add_flag("--check", exporting.check,
                       "read every program back and compare it with the plan: targets, order, kinds, blends");
  export_cmd->add_flag("--no-collision-check", no_collisions,
                       "leave out the run's independent collision check (the motion guard still checks)");
  export_cmd->add_flag("--quiet", exporting.quiet, "no output but errors");

  std::string check_path;
  auto* check_cmd = app.add_subcommand("check", "validate a scene without running it");
  check_cmd->add_option("scene", check_path, "scene file (YAML)")->required();

  std::string frames_path;
  bool dot = false;
  auto* frames_cmd = app.add_subcommand("frames", "print the scene's frame tree");
  frames_cmd->add_option("scene", frames_path, "scene file (YAML)")->required();
  frames_cmd->add_flag("--dot", dot, "Graphviz DOT instead of text");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : exit_bad_scene;
  }

  if (*run_cmd && control == "dds") {
#ifdef CENTRIC_HAVE_DDS
    if (run.physics) {
      std::cerr << "centric: --physics runs in the controller; it cannot be combined with --control dds\n";
      return exit_bad_scene;
    }
    run.control_factory = centric::dds::dds_factory({.domain = domain, .state_timeout = state_timeout});
#else
    std::cerr << "centric: --control dds needs a centric built with Cyclone DDS\n";
    return exit_bad_scene;
#endif
  }
#ifdef CENTRIC_HAVE_DDS
  if (*serve_cmd) {
    serve.interrupt = &interrupt_signal;
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    return serve_scene(serve, std::cout, std::cerr);
  }
#endif
  if (*run_cmd) {
    run.terminal = isatty(STDOUT_FILENO) != 0;
    run.collisions_every = collisions ? collision_every : 0;
    run.interrupt = &interrupt_signal;
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    return run_scene(run, std::cout, std::cerr);
  }
  if (*check_cmd) return check_scene(check_path, std::cout, std::cerr);
  if (*export_cmd) {
    for (const std::string& l : languages) exporting.languages.push_back(language_named(l));
    if (no_collisions) exporting.collisions_every = 0;
    return export_scene(exporting, std::cout, std::cerr);
  }
  return print_frames(frames_path, dot, std::cout, std::cerr);
}
