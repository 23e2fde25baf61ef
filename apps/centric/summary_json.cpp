#include "centric/summary_json.hpp"

#include "centric/error.hpp"
#include "centric/output_file.hpp"

#include <cmath>

namespace centric::app {
namespace {

// NaN (a step that never ran) is not JSON: null.
nlohmann::json time_or_null(double t) { return std::isfinite(t) ? nlohmann::json(t) : nlohmann::json(); }

}  // namespace

nlohmann::json summary_json(const RunReport& r) {
  nlohmann::json j;
  j["scene"] = r.scene;
  j["file"] = r.file;
  j["status"] = r.succeeded ? "succeeded" : r.interrupted ? "interrupted" : "failed";
  if (!r.succeeded) j["error"] = r.error;
  nlohmann::json commands = nlohmann::json::array();
  for (const StepReport& s : r.steps) {
    nlohmann::json c;
    c["text"] = s.text;
    c["status"] = to_string(s.status);
    c["robots"] = s.robots;
    c["start_s"] = time_or_null(s.start_s);
    c["end_s"] = time_or_null(s.end_s);
    c["where"] = s.where.to_string();
    c["depth"] = s.depth;
    if (!s.chain.empty()) c["chain"] = s.chain;
    if (!s.selection.empty()) c["selection"] = s.selection;
    if (!s.reason.empty()) c["reason"] = s.reason;
    commands.push_back(std::move(c));
  }
  j["commands"] = std::move(commands);
  j["robots_used"] = r.robots_used;
  j["sim_duration_s"] = r.sim_duration_s;
  j["wall_s"] = r.wall_s;
  j["planning_wall_s"] = r.planning_wall_s;
  j["blends"] = {{"blended", r.blends.blended},
                 {"exact_stops", r.blends.exact_stops},
                 {"saved_s", r.blends.saved_s},
                 {"max_deviation_over_radius", r.blends.max_deviation_share}};
  nlohmann::json guard;
  guard["policy"] = r.collision_policy;
  if (r.guard) {
    guard["trajectories_checked"] = r.guard->checked;
    guard["planned_around"] = r.guard->planned;
    guard["line_detours"] = r.guard->detours;
    guard["refused"] = r.guard->refused;
    guard["waits"] = r.guard->waits;
    guard["stopped_when_blocked"] = r.guard->stops;
    guard["wall_s"] = r.guard->wall_s;
  }
  j["collision_guard"] = std::move(guard);
  if (!r.timeline.empty() || !r.timeline_not_reached.empty()) {
    const auto event = [](const scene::TimelineRecord& e) {
      return nlohmann::json{{"name", e.name}, {"kind", e.kind}, {"at_s", e.at}, {"where", e.where}};
    };
    nlohmann::json events = nlohmann::json::array(), not_reached = nlohmann::json::array();
    for (const scene::TimelineRecord& e : r.timeline) {
      nlohmann::json x = event(e);
      x.update({{"t_s", e.t}, {"event", e.what}, {"stopped_motions", e.stopped}});
      if (!e.error.empty()) x["error"] = e.error;
      events.push_back(std::move(x));
    }
    for (const scene::TimelineRecord& e : r.timeline_not_reached) not_reached.push_back(event(e));
    j["timeline"] = std::move(events);
    j["timeline_not_reached"] = std::move(not_reached);
  }
  if (r.physics) {
    const PhysicsReport& p = *r.physics;
    nlohmann::json ph;
    ph["max_tracking_error_rad"] = p.max_tracking_error;
    ph["worst_axis"] = p.worst_axis;
    ph["max_torque_ratio"] = p.max_torque_ratio;
    ph["simulated_s"] = p.simulated_time;
    ph["physics_wall_s"] = p.wall_time;
    ph["realtime_factor"] = r.wall_s > 0 ? p.simulated_time / r.wall_s : 0.0;
    nlohmann::json position = nlohmann::json::object(), angle = nlohmann::json::object(),
                   slip = nlohmann::json::object();
    for (const PhysicsObjectReport& o : p.objects) {
      position[o.name] = o.position_error;
      angle[o.name] = o.orientation_error * 180.0 / 3.14159265358979323846;
      slip[o.name] = o.max_slip;
    }
    ph["final_pose_error_m"] = std::move(position);
    ph["final_angle_error_deg"] = std::move(angle);
    ph["max_slip_m"] = std::move(slip);
    ph["failures"] = p.failures;
    j["physics"] = std::move(ph);
  }
  nlohmann::json poses = nlohmann::json::object();
  for (const auto& [name, X] : r.final_poses) {
    const auto& p = X.translation();
    const auto& q = X.rotation();
    poses[name] = {{"xyz", {p.x(), p.y(), p.z()}}, {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
  }
  j["final_poses"] = std::move(poses);
  j["limit_violations"] = r.limit_violations;
  if (!r.first_violation.empty()) j["first_limit_violation"] = r.first_violation;
  if (r.collision_check) {
    const CollisionReport& c = *r.collision_check;
    nlohmann::json check;
    check["every_cycles"] = c.every;
    check["horizon_m"] = c.horizon_m;
    check["contact_tolerance_m"] = c.contact_tolerance_m;
    nlohmann::json hits = nlohmann::json::array();
    for (const CollisionRecord& h : c.collisions)
      hits.push_back({{"a", h.a}, {"b", h.b}, {"first_s", h.first_s}, {"last_s", h.last_s}, {"deepest_m", h.deepest_m},
                      {"samples", h.samples}});
    check["collisions"] = std::move(hits);
    if (!std::isnan(c.min_clearance_m)) {
      check["closest"] = c.closest;
      check["closest_s"] = c.closest_s;
      j["min_clearance_m"] = c.min_clearance_m;
    } else {
      j["min_clearance_m"] = nullptr;  // nothing came within the horizon
    }
    j["collision_check"] = std::move(check);
  }
  return j;
}

void write_summary_json(const RunReport& report, const std::string& path) {
  // A path that is not UTF-8 (a file the command line named) cannot be JSON text: its stray
  // bytes become U+FFFD rather than ending the program (nlohmann's default throws).
  const std::string text = summary_json(report).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  write_output_file(path, "summary.json", [&](std::ostream& out) { out << text << '\n'; });
}

}  // namespace centric::app
