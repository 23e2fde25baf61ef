// DdsControl's work at every cycle of its clock: joint states in, the world model updated,
// submissions out, executions judged.
#include "control/control_messages.hpp"
#include "dds/dds_control_impl.hpp"
#include "dds/reader.hpp"

#include "centric_msgs.h"

#include <cmath>

namespace centric::dds {

using control_detail::cat;

void DdsControl::Impl::take_joint_states(long long now_ns) {
  take_all<sensor_msgs_msg_dds__JointState_>(joint_states.get(), [&](const sensor_msgs_msg_dds__JointState_& msg) {
    const double stamp = from_time(msg.header.stamp);
    // Each controller stamps its own robots: a message counts only for the robots it names.
    for (RemoteRobot& r : robots) r.in_message = false;
    for (uint32_t k = 0; k < msg.name._length; ++k) {
      const auto it = joint_index.find(std::string_view(msg.name._buffer[k]));
      if (it == joint_index.end() || k >= msg.position._length) continue;
      RemoteRobot& r = robots[it->second.first];
      if (!r.in_message) {
        // Older than what is known: reordered on the way, dropped. After a silence beyond the
        // state timeout it is a controller that started again, its clock from zero: heard anew.
        const bool restarted = r.heard && static_cast<double>(now_ns - r.received_ns) * 1e-9 > options.state_timeout;
        if (stamp < r.stamp && !restarted) continue;
        r.in_message = true;
      }
      r.q[it->second.second] = msg.position._buffer[k];
      r.qd[it->second.second] = k < msg.velocity._length ? msg.velocity._buffer[k] : 0.0;
      r.heard = r.changed = true;
      r.received_ns = now_ns;
    }
    for (RemoteRobot& r : robots)
      if (r.in_message) r.stamp = stamp;
  });
}

// One atomic frame-graph edit for all robots, as SimControl makes it.
void DdsControl::Impl::write_world() {
  edit_frames.clear();
  edit_values.clear();
  for (RemoteRobot& r : robots)
    if (r.changed) {
      for (int i = 0; i < r.robot->dof(); ++i) {
        edit_frames.push_back(r.robot->link(i + 1));
        edit_values.push_back(r.q[i]);
      }
      r.changed = false;
    }
  if (!edit_frames.empty()) world.frames().set_joint_values(edit_frames, edit_values);
}

// Every 20 ms on a thread of its own while the control lives: the clock cycles only while
// there is work, and a commander that plans for a while is not silent.
void DdsControl::Impl::beat() {
  std::unique_lock lock(beat_mutex);
  while (!beat_stop) {
    centric_msgs_msg_dds__Heartbeat_ h{};
    h.header.stamp = to_time(clock.now());
    h.header.frame_id = const_cast<char*>(options.name.c_str());
    dds_write(heartbeats.get(), &h);
    beat_wake.wait_for(lock, std::chrono::milliseconds(20), [&] { return beat_stop; });
  }
}

std::vector<std::shared_ptr<ExecutionState>> DdsControl::Impl::on_cycle(double t, long long now_ns) {
  std::vector<std::shared_ptr<ExecutionState>> ended;
  take_joint_states(now_ns);
  write_world();
  std::vector<Run*> unsent;
  for (Run& r : runs)
    if (r.sent_ns == 0) {
      if (r.stop_ns != 0) finish(r, r.stop_status, "", t, ended);  // never started
      else if (holds == 0) unsent.push_back(&r);
    }
  if (!unsent.empty()) send(unsent, t, now_ns);
  take_grip_results(ended, t);
  for (Run& r : runs)
    if (r.sent_ns != 0 && r.sent_ns != now_ns) judge(r, t, now_ns, ended);
  std::erase_if(runs, [](const Run& r) { return is_final(r.state->status()); });
  if (runs.empty() && keep_alive.valid()) {
    clock.cancel(keep_alive);
    keep_alive = Execution();
  }
  return ended;
}

// Motions submitted together start at one moment a little ahead, each robot's stamp on its own
// controller's clock (controllers started at different times count from different zeros); one
// alone starts at once (stamp 0).
void DdsControl::Impl::send(std::vector<Run*>& unsent, double t, long long now_ns) {
  std::size_t moving = 0;
  for (const Run* r : unsent) moving += r->robots.size();
  const auto start_stamp = [&](const RemoteRobot& rr) {
    if (moving <= 1) return 0.0;
    return rr.stamp + static_cast<double>(now_ns - rr.received_ns) * 1e-9 + options.start_delay;
  };
  for (Run* r : unsent) {
    if (r->motion) {
      for (std::size_t k = 0; k < r->robots.size(); ++k) {
        const RemoteRobot& rr = robots[r->robots[k]];
        const TrajectoryMessage msg(rr.joints, &r->trajectories[k], clock.cycle(), start_stamp(rr));
        check(dds_write(rr.trajectories.get(), &msg.get()), cat("sending the trajectory of '", rr.robot->name(), "'"));
      }
    } else {
      centric_msgs_msg_dds__GripperCommand_ c{};
      const std::string object = r->object ? r->object->name() : "";
      const std::string onto = r->onto.valid() ? world.frames().name(r->onto) : "";
      c.header.stamp = to_time(t);
      c.header.frame_id = const_cast<char*>(options.name.c_str());
      c.id = r->id;
      c.action = r->action == GripperAction::grip ? 0 : 1;
      c.object = const_cast<char*>(object.c_str());
      c.site = const_cast<char*>(r->site.c_str());
      c.onto = const_cast<char*>(onto.c_str());
      check(dds_write(grippers[r->gripper].commands.get(), &c), "sending a gripper command");
    }
    r->sent_ns = now_ns;
    r->sent_stamp = r->motion ? robots[r->robots.front()].stamp : 0.0;
    r->state->start(t);
  }
}

namespace {

bool at_rest(const RemoteRobot& r) { return r.qd.cwiseAbs().maxCoeff() <= 1e-9; }

bool at_goal(const RemoteRobot& r, const Trajectory& tr) {
  return (r.q - tr.goal()).cwiseAbs().maxCoeff() <= 1e-9 && at_rest(r);
}

}  // namespace

void DdsControl::Impl::judge(Run& run, double t, long long now_ns, std::vector<std::shared_ptr<ExecutionState>>& ended) {
  const double elapsed = static_cast<double>(now_ns - run.sent_ns) * 1e-9;
  if (!run.motion) {
    const Gripper& g = *grippers[run.gripper].gripper;
    if (elapsed > actuation_time(g.spec()) + options.end_allowance)
      finish(run, ExecutionStatus::failed, cat("no result from gripper '", g.name(), "'"), t, ended);
    return;
  }
  bool goal = true, rest = true;
  for (std::size_t k = 0; k < run.robots.size(); ++k) {
    const RemoteRobot& r = robots[run.robots[k]];
    if (overdue(r, now_ns)) {
      send_stop(run);  // a controller that still hears this side brings its robots to rest
      return finish(run, ExecutionStatus::failed,
                    cat("no joint state from '", r.robot->name(), "' for ") +
                        std::to_string(std::lround(options.state_timeout * 1e3)) + " ms",
                    t, ended);
    }
    goal = goal && at_goal(r, run.trajectories[k]);
    rest = rest && at_rest(r);
  }
  if (run.stop_ns != 0) {
    // At rest in joint states sent after the stop arrived (20 ms: several joint states later).
    if (rest && now_ns - run.stop_ns > 20'000'000)
      finish(run, goal ? ExecutionStatus::succeeded : run.stop_status, "", t, ended);
    return;
  }
  // On the controller's clock: one that falls behind wall time (overrunning cycles) is not late.
  const double controller = robots[run.robots.front()].stamp - run.sent_stamp;
  run.state->set_progress(run.duration > 0 ? std::clamp(controller / run.duration, 0.0, 1.0) : 1.0);
  if (goal && controller >= run.duration) return finish(run, ExecutionStatus::succeeded, "", t, ended);
  if (controller <= run.duration + options.end_allowance) return;
  send_stop(run);
  finish(run, ExecutionStatus::failed,
         cat("'", robots[run.robots.front()].robot->name(), "' did not reach the end of its trajectory ") +
             control_detail::number(options.end_allowance) + " s after its planned end",
         t, ended);
}

void DdsControl::Impl::take_grip_results(std::vector<std::shared_ptr<ExecutionState>>& ended, double t) {
  for (std::size_t g = 0; g < grippers.size(); ++g)
    take_all<centric_msgs_msg_dds__GripperResult_>(grippers[g].results.get(), [&](const auto& msg) {
      const auto run = std::find_if(runs.begin(), runs.end(), [&](const Run& r) {
        return !r.motion && r.gripper == g && r.id == msg.id && r.sent_ns != 0 && !is_final(r.state->status());
      });
      if (run == runs.end()) return;  // a duplicate, or another commander's
      if (!msg.succeeded) return finish(*run, ExecutionStatus::failed, msg.reason, t, ended);
      // The remote gripper holds (or let go): so does the world model.
      try {
        Gripper& gripper = *grippers[g].gripper;
        if (run->action == GripperAction::grip) gripper.grip(*run->object, run->site);
        else gripper.release(run->onto);
        finish(*run, ExecutionStatus::succeeded, "", t, ended);
      } catch (const Error& e) {
        finish(*run, ExecutionStatus::failed, e.what(), t, ended);
      }
    });
}

void DdsControl::Impl::send_stop(const Run& run) {
  for (std::size_t i : run.robots) {
    const TrajectoryMessage msg(robots[i].joints, nullptr, clock.cycle(), 0.0);
    dds_write(robots[i].trajectories.get(), &msg.get());
  }
}

void DdsControl::Impl::finish(Run& run, ExecutionStatus status, std::string reason, double t,
                              std::vector<std::shared_ptr<ExecutionState>>& ended) {
  for (std::size_t i : run.robots)
    if (robots[i].busy == run.state.get()) robots[i].busy = nullptr;
  if (run.state->finish(status, std::move(reason), t)) ended.push_back(run.state);
}

}  // namespace centric::dds
