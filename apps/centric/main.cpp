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

// What the command line asks for: every subcommand's options, and which subcommand it is.
struct Commands {
  CLI::App* run_cmd = nullptr;
  CLI::App* serve_cmd = nullptr;
  CLI::App* export_cmd = nullptr;
  CLI::App* check_cmd = nullptr;
  CLI::App* frames_cmd = nullptr;
  centric::app::RunOptions run;
  bool collisions = false;
  int collision_every = 10;
  std::string control = "sim";
  int domain = 0;
  double state_timeout = 0.1;
#ifdef CENTRIC_HAVE_DDS
  centric::app::ServeOptions serve;
#endif
  centric::app::ExportOptions exporting;
  std::vector<std::string> languages;
  bool no_collisions = false;
  std::string check_path, frames_path;
  bool dot = false;
};

void add_run(CLI::App& app, Commands& c) {
  using centric::app::finite_in;
  using centric::app::positive_up_to;
  centric::app::RunOptions& run = c.run;
  auto* run_cmd = c.run_cmd = app.add_subcommand("run", "validate a scene, run its task in the simulated control, write the outputs");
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
  run_cmd->add_flag("--collisions", c.collisions,
                    "check the run for collisions (robot links, tools, held pieces, everything else); a "
                    "collision fails the run; summary.json gets min_clearance_m");
  run_cmd->add_option("--collision-every", c.collision_every, "with --collisions: check every N control cycles (default 10)")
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
  run_cmd->add_option("--control", c.control,
                      "sim: the robots in this process (default); dds: hosted by `centric serve` on a DDS domain, "
                      "commanded over ROS 2's topics")
      ->check(CLI::IsMember({"sim", "dds"}));
  run_cmd->add_option("--domain", c.domain, "with --control dds: the DDS domain, 0 to 232 (default 0)")
      ->check(CLI::Range(0, 232));
  run_cmd->add_option("--state-timeout", c.state_timeout,
                      "with --control dds: seconds without a robot's joint state before its motion fails and "
                      "it is out of service, 0.01 to 60 (default 0.1)")
      ->check(finite_in(0.01, 60.0, "from 0.01 to 60 s"));
}

#ifdef CENTRIC_HAVE_DDS
void add_serve(CLI::App& app, Commands& c) {
  centric::app::ServeOptions& serve = c.serve;
  auto* serve_cmd = c.serve_cmd = app.add_subcommand("serve", "host a scene's robots and grippers as controllers on a DDS domain");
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
}
#endif

void add_export_check_frames(CLI::App& app, Commands& c) {
  centric::app::ExportOptions& exporting = c.exporting;
  auto* export_cmd = c.export_cmd = app.add_subcommand(
      "export", "run a scene's task as `run` does and write each robot's program for its controller");
  export_cmd->add_option("scene", exporting.scene, "scene file (YAML)")->required();
  export_cmd->add_option("--to", c.languages, "urscript, krl, rapid (several: comma-separated)")
      ->required()
      ->delimiter(',')
      ->check(CLI::IsMember({"urscript", "krl", "rapid"}));
  export_cmd->add_option("--robot", exporting.robots, "only these robots' programs (default: every robot that moves)")
      ->delimiter(',');
  export_cmd->add_option("--out", exporting.out, "folder of the programs, one subfolder per language (default: out/<scene name>/programs)");
  export_cmd->add_flag("--check", exporting.check,
                       "read every program back and compare it with the plan: targets, order, kinds, blends");
  export_cmd->add_flag("--no-collision-check", c.no_collisions,
                       "leave out the run's independent collision check (the motion guard still checks)");
  export_cmd->add_flag("--quiet", exporting.quiet, "no output but errors");

  c.check_cmd = app.add_subcommand("check", "validate a scene without running it");
  c.check_cmd->add_option("scene", c.check_path, "scene file (YAML)")->required();

  c.frames_cmd = app.add_subcommand("frames", "print the scene's frame tree");
  c.frames_cmd->add_option("scene", c.frames_path, "scene file (YAML)")->required();
  c.frames_cmd->add_flag("--dot", c.dot, "Graphviz DOT instead of text");
}

// `run --control dds`: the cell's control factory; false (said on standard error) where it
// cannot be.
bool choose_control(Commands& c) {
  if (c.control != "dds") return true;
#ifdef CENTRIC_HAVE_DDS
  if (c.run.physics) {
    std::cerr << "centric: --physics runs in the controller; it cannot be combined with --control dds\n";
    return false;
  }
  c.run.control_factory = centric::dds::dds_factory({.domain = c.domain, .state_timeout = c.state_timeout});
  return true;
#else
  std::cerr << "centric: --control dds needs a centric built with Cyclone DDS\n";
  return false;
#endif
}

int dispatch(Commands& c) {
  using namespace centric::app;
#ifdef CENTRIC_HAVE_DDS
  if (*c.serve_cmd) {
    c.serve.interrupt = &interrupt_signal;
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    return serve_scene(c.serve, std::cout, std::cerr);
  }
#endif
  if (*c.run_cmd) {
    if (!choose_control(c)) return exit_bad_scene;
    c.run.terminal = isatty(STDOUT_FILENO) != 0;
    c.run.collisions_every = c.collisions ? c.collision_every : 0;
    c.run.interrupt = &interrupt_signal;
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    return run_scene(c.run, std::cout, std::cerr);
  }
  if (*c.check_cmd) return check_scene(c.check_path, std::cout, std::cerr);
  if (*c.export_cmd) {
    for (const std::string& l : c.languages) c.exporting.languages.push_back(language_named(l));
    if (c.no_collisions) c.exporting.collisions_every = 0;
    return export_scene(c.exporting, std::cout, std::cerr);
  }
  return print_frames(c.frames_path, c.dot, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  // OMPL quiet and seeded for the whole run: the same scene plans the same paths every run.
  centric::set_path_planning_process({.quiet = true, .seed = 1});
  CLI::App app{"centric: object-centric robot programs from scene files"};
  app.require_subcommand(1);
  Commands commands;
  add_run(app, commands);
#ifdef CENTRIC_HAVE_DDS
  add_serve(app, commands);
#endif
  add_export_check_frames(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : centric::app::exit_bad_scene;
  }
  return dispatch(commands);
}
