#include "centric/robot/urdf_import.hpp"

#include "centric/error.hpp"
#include "centric/robot/limit_defaults.hpp"
#include "centric/robot/resource_path.hpp"
#include "centric/robot/robot_errors.hpp"
#include "centric/world/mesh_cache.hpp"
#include "centric/world/triangle_mesh.hpp"
#include "planning/convex_hull.hpp"
#include "robot/urdf_shape_line.hpp"
#include "robot/urdf_xml_check.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

namespace centric {
namespace {

// urdfdom reports parse errors through console_bridge; collect them for the exception message.
// It returns a model even after some errors (an element it could not read is left out), so an
// error refuses the text too.
class CollectErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) failed = true;
  }
  std::string messages;
  bool failed = false;
};

std::mutex& console_mutex() {
  static std::mutex m;  // console_bridge's output handler is process-wide
  return m;
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  detail::check_urdf_xml(xml, source);
  CollectErrors errors;
  urdf::ModelInterfaceSharedPtr model;
  {
    std::lock_guard lock(console_mutex());
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&errors);
    model = urdf::parseURDF(xml);
    console_bridge::useOutputHandler(previous);
  }
  if (!model || errors.failed) throw ModelError(source + ": not a valid URDF: " + (errors.messages.empty() ? "parse failed" : errors.messages));
  return model;
}

// "file:line" of the element <tag name="name", when it can be found in the text.
std::string where(const std::string& xml, const std::string& source, const std::string& tag, const std::string& name) {
  for (const char* quote : {"\"", "'"}) {
    const std::string needle = "name=" + std::string(quote) + name + quote;
    for (std::size_t at = xml.find(needle); at != std::string::npos; at = xml.find(needle, at + 1)) {
      const std::size_t open = xml.rfind('<', at);
      if (open != std::string::npos && xml.compare(open + 1, tag.size(), tag) == 0) {
        const auto line = 1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(open), '\n');
        return source + ":" + std::to_string(line);
      }
    }
  }
  return source;
}

Pose to_pose(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return Pose(Eigen::Quaterniond(w, x, y, z).normalized(), Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
}

// The shape of a URDF geometry; a mesh's file resolved and found on disk (ModelError naming the
// link's line and every path tried otherwise).
Shape to_shape(const urdf::Geometry& g, const ResourceLookup& lookup, const std::string& link_where) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      return Box{{b.dim.x, b.dim.y, b.dim.z}};
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return Cylinder{c.radius, c.length};
    }
    case urdf::Geometry::SPHERE:
      return Sphere{static_cast<const urdf::Sphere&>(g).radius};
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      std::string path;
      try {
        path = resolve_resource(m.filename, lookup);
        (void)MeshCache::shared().get(path);  // readable, with triangles: said here, at its line
      } catch (const ModelError& e) {
        throw ModelError(link_where + ": " + e.what());
      } catch (const MeshFileError& e) {
        throw ModelError(link_where + ": mesh '" + m.filename + "' (" + e.path() + "): " + e.reason());
      }
      return Mesh{path, {m.scale.x, m.scale.y, m.scale.z}};
    }
  }
  throw ModelError(link_where + ": a collision geometry of unknown type");
}

// A collision mesh must bound a volume, as the collision checks use it (its convex hull): a flat
// one is refused at its <mesh> element's line, naming the link (`at` when the line is not found).
void require_solid(const Shape& shape, const urdf::Geometry& g, const std::string& xml, const std::string& source,
                   const urdf::Link& link, std::size_t index, const std::string& at) {
  const auto* mesh = std::get_if<Mesh>(&shape);
  if (!mesh) return;
  std::string why;
  try {
    if (collision_detail::try_convex_hull(load_mesh(*mesh).vertices, why)) return;
  } catch (const MeshFileError& e) {
    why = e.reason();
  }
  const int line = detail::urdf_shape_line(xml, link.name, "collision", index);
  throw ModelError((line > 0 ? source + ":" + std::to_string(line) : at) + ": link '" + link.name + "' <collision> mesh '" +
                   static_cast<const urdf::Mesh&>(g).filename + "' (" + mesh->path + "): " + why);
}

// One link's motion at the position a branch off the chain is frozen in: 0, or the limit
// nearest to it. A moving joint's zero axis is refused at `at` (it would turn by NaN).
Pose frozen_motion(const urdf::Joint& j, const std::string& at) {
  if (j.type == urdf::Joint::FIXED) return Pose::identity();
  double q = 0.0;
  if (j.limits && j.type != urdf::Joint::CONTINUOUS) q = std::clamp(0.0, j.limits->lower, std::max(j.limits->lower, j.limits->upper));
  const Eigen::Vector3d raw(j.axis.x, j.axis.y, j.axis.z);
  const bool moves = j.type == urdf::Joint::PRISMATIC || j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS;
  if (moves && !(raw.norm() > 1e-12))
    throw ModelError(at + ": joint '" + j.name + "' (off the chain) has a zero axis");
  const Eigen::Vector3d axis = moves ? raw.normalized() : Eigen::Vector3d::UnitX();
  if (j.type == urdf::Joint::PRISMATIC) return Pose::from_translation(q * axis);
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS)
    return Pose::from_rotation(Eigen::Quaterniond(Eigen::AngleAxisd(q, axis)));
  return Pose::identity();
}

// The link's mass properties; ModelError at `at` (its line) for an inertia that is not physical.
std::optional<MassProperties> mass_of(const urdf::Link& link, const std::string& at) {
  if (!link.inertial) return std::nullopt;
  const auto& in = *link.inertial;
  MassProperties mp;
  mp.mass = in.mass;
  const Pose X_LI = to_pose(in.origin);
  mp.p_BCom = X_LI.translation();
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d R = X_LI.rotation_matrix();
  mp.I_Com = R * I * R.transpose();
  try {
    mp.validate(at + ": link '" + link.name + "' <inertial>");
  } catch (const InvalidArgument& e) {
    throw ModelError(e.what());
  }
  return mp;
}

// `part` (in its own frame, at X_LP in the link's) added to what the link already carries: a link
// fixed to it (a hand, a flange) or a branch frozen onto it moves with it and weighs on its joints.
void add_mass(std::optional<MassProperties>& to, const MassProperties& part, const Pose& X_LP) {
  if (!(part.mass > 0.0)) return;
  to = merged(to && to->mass > 0.0 ? *to : MassProperties{}, part, X_LP);
}

// Builds the chain's RobotModel link by link: every URDF link on the chain, and every branch off
// it (a hand's fingers, a `base` frame), adds its collision and visual geometry (and a branch its
// mass) to the model link it moves with.
class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& urdf, const std::string& xml, const std::string& source,
               ResourceLookup lookup, std::set<std::string> chain_links)
      : urdf_(urdf), xml_(xml), source_(source), lookup_(std::move(lookup)), chain_(std::move(chain_links)) {}

  // `link` moves with the model's last link, at X_LinkFrom in its frame; the masses of the
  // branches below it are added to that link's (not to the base's: `weigh` false).
  void add(LinkModel& to, const urdf::Link& link, const Pose& X_LinkFrom, bool weigh = true) {
    std::vector<urdf::CollisionSharedPtr> all = link.collision_array;
    if (all.empty() && link.collision) all.push_back(link.collision);
    const std::string at = where(xml_, source_, "link", link.name);
    const std::size_t first = to.collision.size();
    for (std::size_t i = 0; i < all.size(); ++i) {
      const auto& c = all[i];
      if (!c || !c->geometry) continue;
      Shape shape = to_shape(*c->geometry, lookup_, at);
      require_solid(shape, *c->geometry, xml_, source_, link, i, at);
      to.collision.push_back({std::move(shape), X_LinkFrom * to_pose(c->origin)});
    }
    // Drawn: the link's visual shapes, or its collision shapes where it has none.
    std::vector<urdf::VisualSharedPtr> seen = link.visual_array;
    if (seen.empty() && link.visual) seen.push_back(link.visual);
    const std::size_t drawn = to.visual.size();
    for (const auto& v : seen)
      if (v && v->geometry) to.visual.push_back({to_shape(*v->geometry, lookup_, at), X_LinkFrom * to_pose(v->origin)});
    if (to.visual.size() == drawn) to.visual.insert(to.visual.end(), to.collision.begin() + static_cast<std::ptrdiff_t>(first), to.collision.end());
    for (const auto& child : link.child_joints) {
      if (chain_.count(child->child_link_name)) continue;
      const auto below = urdf_.getLink(child->child_link_name);
      if (!below) continue;
      const Pose X_LinkBelow = X_LinkFrom * to_pose(child->parent_to_joint_origin_transform) *
                               frozen_motion(*child, where(xml_, source_, "joint", child->name));
      if (const auto mass = mass_of(*below, where(xml_, source_, "link", below->name)); mass && weigh) add_mass(to.mass, *mass, X_LinkBelow);
      add(to, *below, X_LinkBelow, weigh);
    }
  }

 private:
  const urdf::ModelInterface& urdf_;
  const std::string& xml_;
  const std::string& source_;
  ResourceLookup lookup_;
  std::set<std::string> chain_;
};

// The only leaf below the base, or ModelError listing them all.
urdf::LinkConstSharedPtr only_leaf(const urdf::LinkConstSharedPtr& base, const std::string& xml, const std::string& source) {
  std::vector<urdf::LinkConstSharedPtr> todo{base};
  std::vector<urdf::LinkConstSharedPtr> leaves;
  while (!todo.empty()) {
    auto l = todo.back();
    todo.pop_back();
    if (l->child_links.empty()) leaves.push_back(l);
    for (const auto& c : l->child_links) todo.push_back(c);
  }
  if (leaves.size() == 1) return leaves.front();
  std::string list;
  for (const auto& l : leaves) list += (list.empty() ? "'" : ", '") + l->name + "'";
  throw ModelError(where(xml, source, "link", base->name) + ": the tree below '" + base->name + "' branches into " +
                   std::to_string(leaves.size()) + " leaves (" + list +
                   "); name the link at the end of the arm with tip_link (e.g. its flange or tool0); "
                   "branches off the chain (fingers, frames) move with the link they hang from");
}

// The joints from the base down to the tip.
std::vector<urdf::JointConstSharedPtr> chain_between(const urdf::LinkConstSharedPtr& base, const urdf::LinkConstSharedPtr& tip,
                                                     const std::string& xml, const std::string& source) {
  std::vector<urdf::JointConstSharedPtr> chain;
  for (auto l = tip; l->name != base->name; l = l->getParent()) {
    if (!l->parent_joint || !l->getParent())
      throw ModelError(where(xml, source, "link", tip->name) + ": tip link '" + tip->name + "' is not below base link '" +
                       base->name + "'");
    chain.push_back(l->parent_joint);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

JointModel moving_joint(const urdf::Joint& j, const Pose& X_PJ, const std::string& at) {
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS && j.type != urdf::Joint::PRISMATIC)
    throw ModelError(at + ": joint '" + j.name + "' is floating, planar or of unknown type; a chain needs revolute, "
                                                  "continuous, prismatic or fixed joints");
  if (j.mimic) throw ModelError(at + ": joint '" + j.name + "' mimics another joint; mimic joints are not supported in a chain");
  JointModel jm;
  jm.name = j.name;
  jm.type = j.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
  jm.X_PJ = X_PJ;
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!(axis.norm() > 1e-12)) throw ModelError(at + ": joint '" + j.name + "' has a zero axis");
  jm.axis = axis.normalized();
  if (j.type == urdf::Joint::CONTINUOUS) {
    jm.limits.lower = -std::numeric_limits<double>::infinity();
    jm.limits.upper = std::numeric_limits<double>::infinity();
  } else {
    if (!j.limits) throw ModelError(at + ": joint '" + j.name + "' has no <limit> element");
    jm.limits.lower = j.limits->lower;
    jm.limits.upper = j.limits->upper;
  }
  if (j.limits) {
    jm.limits.velocity = j.limits->velocity;
    jm.limits.effort = j.limits->effort;
  }
  return jm;
}

void apply_derivative_limits(RobotModel& m, const UrdfImportOptions& options, const std::string& source) {
  for (const auto& entry : options.derivative_limits) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda.
    const std::string& joint = entry.first;
    const auto& limits = entry.second;
    auto it = std::find_if(m.joints.begin(), m.joints.end(), [&](const JointModel& jm) { return jm.name == joint; });
    if (it == m.joints.end())
      throw ModelError(source + ": derivative limits given for joint '" + joint + "', which is not a moving joint of the chain");
    it->limits.acceleration = limits.acceleration;
    it->limits.jerk = limits.jerk;
  }
}

}  // namespace

RobotModel import_urdf(const std::string& xml, const UrdfImportOptions& options, const std::string& source) {
  namespace fs = std::filesystem;
  const urdf::ModelInterfaceSharedPtr urdf_model = parse(xml, source);
  const fs::path folder = source.front() == '<' ? fs::current_path() : fs::path(source).parent_path();

  const std::string base_name = options.base_link.empty() ? urdf_model->getRoot()->name : options.base_link;
  const urdf::LinkConstSharedPtr base = urdf_model->getLink(base_name);
  if (!base) throw ModelError(source + ": base link '" + base_name + "' is not in the URDF");
  urdf::LinkConstSharedPtr tip = options.tip_link.empty() ? only_leaf(base, xml, source) : urdf_model->getLink(options.tip_link);
  if (!tip) throw ModelError(source + ": tip link '" + options.tip_link + "' is not in the URDF");
  const std::vector<urdf::JointConstSharedPtr> chain = chain_between(base, tip, xml, source);

  std::set<std::string> chain_links{base->name};
  for (const auto& j : chain) chain_links.insert(j->child_link_name);
  ChainBuilder links(*urdf_model, xml, source, ResourceLookup{folder, options.package_paths}, chain_links);

  RobotModel m;
  m.name = options.name.empty() ? urdf_model->getName() : options.name;
  m.model = urdf_model->getName();
  m.source = source;
  m.payload = options.payload;
  m.links.push_back({base->name, {}, std::nullopt, {}});
  links.add(m.links.back(), *base, Pose::identity(), false);

  Pose pending = Pose::identity();  // fixed joints since the last moving one
  for (const auto& j : chain) {
    const Pose X_origin = to_pose(j->parent_to_joint_origin_transform);
    const auto child = urdf_model->getLink(j->child_link_name);
    if (j->type == urdf::Joint::FIXED) {
      pending = pending * X_origin;
      const bool moves = !m.joints.empty();  // below the first moving joint: not the base
      if (const auto mass = mass_of(*child, where(xml, source, "link", child->name)); mass && moves) add_mass(m.links.back().mass, *mass, pending);
      links.add(m.links.back(), *child, pending, moves);
      continue;
    }
    m.joints.push_back(moving_joint(*j, pending * X_origin, where(xml, source, "joint", j->name)));
    m.links.push_back({child->name, {}, mass_of(*child, where(xml, source, "link", child->name)), {}});
    links.add(m.links.back(), *child, Pose::identity());
    pending = Pose::identity();
  }
  if (m.joints.empty())
    throw ModelError(source + ": no moving joint between '" + base_name + "' and '" + tip->name + "'");
  m.X_LF = pending;
  apply_derivative_limits(m, options, source);
  if (options.default_limits)
    for (std::string& line : fill_missing_limits(m)) m.defaults.push_back(std::move(line));
  try {
    m.validate();
  } catch (const ModelError& e) {
    throw ModelError(source + ": " + e.what());
  }
  return m;
}

RobotModel import_urdf_file(const std::string& path, const UrdfImportOptions& options) {
  const std::string why = why_not_a_regular_file(path);
  if (!why.empty()) throw ModelError(path + ": cannot read the file: " + why);
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) > kMaxUrdfFileBytes && !ec)
    throw ModelError(path + ": larger than the limit of " + std::to_string(kMaxUrdfFileBytes) + " bytes");
  errno = 0;
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot read the file: " + (errno ? std::strerror(errno) : "it cannot be opened"));
  std::stringstream text;
  text << in.rdbuf();
  return import_urdf(text.str(), options, path);
}

}  // namespace centric
