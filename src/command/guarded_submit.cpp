#include "guarded_submit.hpp"

#include "centric/command/cell.hpp"
#include "centric/command/motion_guard.hpp"
#include "command_reporter.hpp"
#include "drive_limits.hpp"

namespace centric {

void guarded_submit(const CommandableObject& object, Command& command, GuardedMotion motion,
                    const DescribeMotion& describe, OnBlocked on_blocked) {
  Cell& cell = object.cell();
  RobotControl& control = cell.control();
  MotionMonitor& monitor = cell.motion_guard().monitor();
  const DriveSlowing slowing = keep_within_drives(control, motion.robots, motion.trajectories, motion.what);
  MotionMonitor::Admitted admitted = monitor.admit(motion.robots, std::move(motion.trajectories), motion.what, control);
  command.shared_trace()->add({object.name(), motion.strategy,
                               describe(admitted.trajectories, admitted.waited) + slowing.note(), command.text()});
  std::vector<RobotMotion> motions;
  for (std::size_t i = 0; i < motion.robots.size(); ++i) motions.push_back({motion.robots[i], admitted.trajectories[i]});
  // Held until the command is bound to the execution, so that on simulated time no cycle of
  // it runs before the command can report progress or be cancelled.
  ControlHold hold = control.hold();
  const Execution execution = control.execute(motions);
  const MotionMonitor::WatchId id = monitor.watch(motion.robots, std::move(admitted.trajectories), execution, control);
  CommandReporter::bind(command, control, execution, {},
                        [&monitor, id, on_blocked = std::move(on_blocked)](const Execution&) {
                          const std::optional<MotionBlock> block = monitor.take_block(id);
                          return block && on_blocked(*block);
                        });
}

}  // namespace centric
