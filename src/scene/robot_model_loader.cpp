#include "scene/robot_model_loader.hpp"

#include "centric/robot/limit_defaults.hpp"
#include "centric/robot/payload_estimate.hpp"
#include "centric/robot/urdf_import.hpp"
#include "internal/concat.hpp"
#include "internal/quantity_text.hpp"
#include "scene/mesh_shape_check.hpp"

#include <algorithm>
#include <variant>

namespace centric::scene::detail {
namespace {

using internal::cat;

RobotModel read_model(const RobotDescription& r) {
  if (!r.urdf) return RobotModel::builtin(r.model);
  UrdfImportOptions options;
  options.base_link = r.urdf->base_link;
  options.tip_link = r.urdf->tip_link;
  options.package_paths = r.urdf->package_paths;
  options.default_limits = false;  // the scene's limits go first
  return import_urdf_file(r.urdf->file_resolved, options);
}

// The payload the entry gives, else the model's, else an estimate from the joint efforts. A robot
// whose payload is neither (no effort limits, or efforts that do not even hold the arm) is
// refused: a model without a rating would let the tool alone decide what it carries.
void settle_payload(const RobotDescription& r, LoadedRobotModel& loaded, Problems& problems) {
  RobotModel& m = loaded.model;
  if (r.payload) {
    m.payload = *r.payload;
    return;
  }
  if (m.payload > 0.0) return;
  const std::string who = cat("robot '", r.name, "': ");
  const auto estimate = estimate_payload(m);
  if (!estimate || !(*estimate > 0.0)) {
    problems.add(r.model_where, cat(who, "its payload is not given and cannot be estimated from its joints' effort ",
                                    estimate ? "limits (they do not even hold the arm)"
                                             : "limits (none bounds a load at the flange)",
                                    ": give 'payload' [kg]"));
    return;
  }
  m.payload = *estimate;
  loaded.defaults.push_back(cat(who, "payload ", internal::kg(*estimate),
                                " (not given: estimated as half of what the joint efforts hold statically; give 'payload')"));
}

}  // namespace

std::optional<LoadedRobotModel> load_robot_model(const RobotDescription& r, Problems& problems) {
  LoadedRobotModel loaded;
  try {
    loaded.model = read_model(r);
  } catch (const Error& e) {
    problems.add(r.model_where, cat("robot '", r.name, "': ", e.what()));
    return std::nullopt;
  }
  try {
    apply_limit_overrides(loaded.model, r.limits);
  } catch (const Error& e) {
    problems.add(r.limits_where, cat("robot '", r.name, "': ", e.what()));
    return std::nullopt;
  }
  try {
    for (const std::string& line : fill_missing_limits(loaded.model)) loaded.defaults.push_back(cat("robot '", r.name, "': ", line));
  } catch (const Error& e) {
    problems.add(r.model_where, cat("robot '", r.name, "': ", e.what()));
    return std::nullopt;
  }
  settle_payload(r, loaded, problems);  // refused there, the model is still checked further
  return loaded;
}

void require_collision_geometry(const RobotDescription& r, const RobotModel& model, Problems& problems) {
  const bool any = std::any_of(model.links.begin(), model.links.end(), [](const LinkModel& l) { return !l.collision.empty(); });
  if (any) return;
  std::string links;
  for (const LinkModel& l : model.links) links += (links.empty() ? "'" : ", '") + l.name + "'";
  problems.add(r.model_where, cat("robot '", r.name, "' has no collision geometry (none of its links ", links,
                                  " has any), so its motions cannot be checked; add <collision> elements to its "
                                  "description, or set collisions: {policy: off}"));
}

bool check_link_meshes(const RobotDescription& r, const RobotModel& model, Problems& problems) {
  bool ok = true;
  for (const LinkModel& l : model.links)
    for (const Geometry& g : l.collision)
      if (const auto* mesh = std::get_if<Mesh>(&g.shape))
        if (auto why = mesh_solid_problem(*mesh)) {
          problems.add(r.model_where, cat("robot '", r.name, "': collision mesh '", mesh->path, "' of link '", l.name,
                                          "': ", *why));
          ok = false;
        }
  return ok;
}

}  // namespace centric::scene::detail
