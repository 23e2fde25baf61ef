#include "model_file.hpp"

#include "centric/robot/robot_errors.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>

namespace centric::internal {
namespace {

// Errors point at file:line (1-based) of the offending node.
struct Reader {
  std::string path;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    const YAML::Mark m = at.Mark();
    std::string where = path;
    if (m.line >= 0) {
      where += ':';
      where += std::to_string(m.line + 1);
    }
    throw ModelError(where + ": " + message);
  }

  YAML::Node required(const YAML::Node& map, const char* key, const std::string& context) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, context + ": missing key '" + key + "'");
    return n;
  }

  double number(const YAML::Node& n, const std::string& context) const {
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, context + " is not finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, context + " must be a number, is '" + (n.IsScalar() ? n.Scalar() : std::string("not a scalar")) + "'");
    }
  }

  double number(const YAML::Node& map, const char* key, const std::string& context) const {
    return number(required(map, key, context), context + " '" + key + "'");
  }

  double number_or(const YAML::Node& map, const char* key, double fallback, const std::string& context) const {
    return map[key] ? number(map[key], context + " '" + key + "'") : fallback;
  }

  std::string text(const YAML::Node& map, const char* key, const std::string& context) const {
    const YAML::Node n = required(map, key, context);
    if (!n.IsScalar()) fail(n, context + " '" + key + "' must be text");
    return n.Scalar();
  }

  Eigen::Vector3d vector3(const YAML::Node& n, const std::string& context) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, context + " must be a list of 3 numbers");
    return {number(n[0], context), number(n[1], context), number(n[2], context)};
  }

  template <std::size_t N>
  std::array<double, N> array(const YAML::Node& n, const std::string& context) const {
    if (!n.IsSequence() || n.size() != N) fail(n, context + " must be a list of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = number(n[i], context);
    return out;
  }

  Pose pose(const YAML::Node& n, const std::string& context) const {
    if (!n) return Pose::identity();
    if (!n.IsMap()) fail(n, context + " must be a map with xyz and rpy");
    const Eigen::Vector3d xyz = n["xyz"] ? vector3(n["xyz"], context + " xyz") : Eigen::Vector3d::Zero();
    const Eigen::Vector3d rpy = n["rpy"] ? vector3(n["rpy"], context + " rpy") : Eigen::Vector3d::Zero();
    return Pose::from_xyz_rpy(xyz.x(), xyz.y(), xyz.z(), rpy.x(), rpy.y(), rpy.z());
  }
};

bool near(double a, double b) { return std::abs(a - b) < 1e-9; }

}  // namespace

void dh_to_joints(const std::vector<DhRow>& rows, bool modified, const Pose& X_lastDH_flange,
                  std::vector<JointModel>& joints, Pose& X_LF) {
  // Classic: X_(i-1),i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha) = Mz(q) F_i, so the motion comes
  // before the row's fixed part: joint i's frame is the previous row's F, the flange follows F_n.
  // Modified: X_(i-1),i = Rx(alpha) Tx(a) Rz(theta + q) Tz(d) = F_i Mz(q): motion after F_i.
  // (Rz and Tz commute, so prismatic rows, where q adds to d, take the same form.) A row with
  // direction -1 turns by -q: its axis is -z.
  Pose previous = Pose::identity();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DhRow& r = rows[i];
    JointModel& j = joints[i];
    j.type = r.type;
    j.axis = r.direction * Eigen::Vector3d::UnitZ();
    if (modified) {
      j.X_PJ = Pose::from_modified_dh(r.a, r.alpha, r.d, r.theta);
    } else {
      j.X_PJ = previous;
      previous = Pose::from_dh(r.a, r.alpha, r.d, r.theta);
    }
  }
  X_LF = modified ? X_lastDH_flange : previous * X_lastDH_flange;
}

std::optional<UrParameters> detect_ur(const std::vector<DhRow>& rows, const Pose& X_lastDH_flange) {
  constexpr double h = std::numbers::pi / 2;
  if (rows.size() != 6 || !X_lastDH_flange.is_approx(Pose::identity())) return std::nullopt;
  const double alpha[6] = {h, 0, 0, h, -h, 0};
  for (std::size_t i = 0; i < 6; ++i)
    if (rows[i].type != JointType::Revolute || rows[i].direction != 1.0 || !near(rows[i].alpha, alpha[i]) ||
        !near(rows[i].theta, 0.0))
      return std::nullopt;
  if (!near(rows[0].a, 0) || !near(rows[3].a, 0) || !near(rows[4].a, 0) || !near(rows[5].a, 0) ||
      !near(rows[1].d, 0) || !near(rows[2].d, 0))
    return std::nullopt;
  return UrParameters{rows[0].d, rows[1].a, rows[2].a, rows[3].d, rows[4].d, rows[5].d};
}

namespace {

YAML::Node read_yaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ModelError(path + ": cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw ModelError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ModelError(path + ": a robot model file must be a YAML map");
  return root;
}

// One entry of `joints`: its DH row and its joint (name and limits).
DhRow read_joint(const Reader& r, const YAML::Node& jn, JointModel& j) {
  if (!jn.IsMap()) r.fail(jn, "each joint must be a map");
  j.name = r.text(jn, "name", "joint");
  const std::string ctx = "joint '" + j.name + "'";
  const std::string type = jn["type"] ? r.text(jn, "type", ctx) : "revolute";
  if (type != "revolute" && type != "prismatic") r.fail(jn["type"], ctx + ": type must be revolute or prismatic");
  DhRow row{r.number(jn, "a", ctx), r.number(jn, "alpha", ctx), r.number(jn, "d", ctx),
            r.number_or(jn, "theta", 0.0, ctx), type == "prismatic" ? JointType::Prismatic : JointType::Revolute,
            r.number_or(jn, "direction", 1.0, ctx)};
  if (row.direction != 1.0 && row.direction != -1.0) r.fail(jn["direction"], ctx + ": direction must be 1 or -1");
  j.limits.lower = r.number(jn, "lower", ctx);
  j.limits.upper = r.number(jn, "upper", ctx);
  if (j.limits.lower > j.limits.upper)
    r.fail(jn["lower"], ctx + ": lower limit " + std::to_string(j.limits.lower) + " is above upper limit " +
                            std::to_string(j.limits.upper));
  j.limits.velocity = r.number(jn, "velocity", ctx);
  j.limits.acceleration = r.number_or(jn, "acceleration", 0.0, ctx);
  j.limits.jerk = r.number_or(jn, "jerk", 0.0, ctx);
  j.limits.effort = r.number_or(jn, "effort", 0.0, ctx);
  for (const char* key : {"velocity", "acceleration", "jerk", "effort"})
    if (jn[key] && r.number(jn[key], ctx) < 0.0) r.fail(jn[key], ctx + ": " + key + " must be >= 0");
  return row;
}

// collision_radii (capsules between joint origins) or collision_capsules (each given).
void read_collision(const Reader& r, const YAML::Node& root, RobotModel& m) {
  if (const YAML::Node radii = root["collision_radii"]) {
    if (!radii.IsSequence() || radii.size() != m.links.size())
      r.fail(radii, "collision_radii must list " + std::to_string(m.links.size()) + " radii (the base, then every link)");
    std::vector<double> values;
    for (const YAML::Node& v : radii) {
      values.push_back(r.number(v, "collision_radii"));
      if (!(values.back() > 0.0)) r.fail(v, "collision_radii must be > 0");
    }
    cover_links_with_capsules(m, values);
  }
  if (const YAML::Node capsules = root["collision_capsules"]) {
    if (root["collision_radii"]) r.fail(capsules, "give collision_radii or collision_capsules, not both");
    if (!capsules.IsSequence() || capsules.size() == 0) r.fail(capsules, "collision_capsules must be a non-empty list");
    for (std::size_t k = 0; k < capsules.size(); ++k) {
      const YAML::Node c = capsules[k];
      const std::string ctx = "collision_capsules[" + std::to_string(k) + "]";
      if (!c.IsMap()) r.fail(c, ctx + " must be a map with link, from, to, radius");
      const double link = r.number(c, "link", ctx);
      if (link != std::floor(link) || link < 0 || link >= static_cast<double>(m.links.size()))
        r.fail(c["link"], ctx + ": link must be 0 (the base) to " + std::to_string(m.links.size() - 1));
      const double radius = r.number(c, "radius", ctx);
      if (!(radius > 0.0)) r.fail(c["radius"], ctx + ": radius must be > 0");
      m.links[static_cast<std::size_t>(link)].collision.push_back(
          capsule_between(r.vector3(r.required(c, "from", ctx), ctx + " 'from'"),
                          r.vector3(r.required(c, "to", ctx), ctx + " 'to'"), radius));
    }
  }
}

OpwParameters read_opw(const Reader& r, const YAML::Node& o) {
  OpwParameters p;
  p.a1 = r.number(o, "a1", "opw");
  p.a2 = r.number(o, "a2", "opw");
  p.b = r.number(o, "b", "opw");
  p.c1 = r.number(o, "c1", "opw");
  p.c2 = r.number(o, "c2", "opw");
  p.c3 = r.number(o, "c3", "opw");
  p.c4 = r.number(o, "c4", "opw");
  if (o["offsets"]) p.offsets = r.array<6>(o["offsets"], "opw offsets");
  if (o["sign_corrections"]) {
    p.sign_corrections = r.array<6>(o["sign_corrections"], "opw sign_corrections");
    for (double s : p.sign_corrections)
      if (s != 1.0 && s != -1.0) r.fail(o["sign_corrections"], "opw sign_corrections must be 1 or -1");
  }
  return p;
}

}  // namespace

RobotModel load_model_file(const std::string& path) {
  Reader r{path};
  const YAML::Node root = read_yaml(path);
  RobotModel m;
  m.name = r.text(root, "name", "model");
  m.manufacturer = root["manufacturer"] ? r.text(root, "manufacturer", "model") : "";
  m.model = root["model"] ? r.text(root, "model", "model") : m.name;
  m.source = path;
  m.payload = r.number(root, "payload", "model");
  m.reach = r.number_or(root, "reach", 0.0, "model");

  const std::string chain = r.text(root, "chain", "model");
  if (chain != "dh" && chain != "modified_dh")
    r.fail(root["chain"], "chain must be 'dh' or 'modified_dh', is '" + chain + "'");
  const YAML::Node joints = r.required(root, "joints", "model");
  if (!joints.IsSequence() || joints.size() == 0) r.fail(joints, "joints must be a non-empty list");
  std::vector<DhRow> rows;
  for (const YAML::Node& jn : joints) rows.push_back(read_joint(r, jn, m.joints.emplace_back()));
  const Pose X_lastDH_flange = r.pose(root["flange"], "flange");
  dh_to_joints(rows, chain == "modified_dh", X_lastDH_flange, m.joints, m.X_LF);

  m.links.push_back({m.name + "_base", {}, std::nullopt, {}});
  for (std::size_t i = 0; i < m.joints.size(); ++i) m.links.push_back({m.name + "_link" + std::to_string(i + 1), {}, std::nullopt, {}});
  read_collision(r, root, m);
  if (chain == "dh") m.ur = detect_ur(rows, X_lastDH_flange);
  if (const YAML::Node o = root["opw"]) m.opw = read_opw(r, o);
  try {
    m.validate();
  } catch (const ModelError& e) {
    throw ModelError(path + ": " + e.what());
  }
  return m;
}

}  // namespace centric::internal
