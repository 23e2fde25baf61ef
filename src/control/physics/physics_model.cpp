#include "control/physics/physics_model.hpp"

#include "control/physics/mjcf_text.hpp"
#include "control/physics/resting_mesh.hpp"

#include "internal/concat.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace centric::physics_detail {
namespace {

using internal::cat;

/// Geoms of robots and grippers carry mass only (no contacts); workpieces and static geometry
/// touch each other.
enum class Contact { none, full };

/// One MJCF geom of a primitive shape, or nothing for a mesh (a workpiece's is resting_mesh's,
/// a fixture's static_mesh's; the physics model goes without the meshes of robots and tools) or
/// a shape without volume. Geoms that touch are named "<object>#<index>", so that a contact
/// names its objects.
std::string geom(const Geometry& g, Contact contact, double density, const std::string& name = {}) {
  std::string type, size;
  // Meshes first: their volume would read the file, for a geom that is not written.
  if (!std::holds_alternative<Mesh>(g.shape) && !std::holds_alternative<Capsule>(g.shape) && !(volume(g.shape) > 0.0))
    return "";
  if (const auto* b = std::get_if<Box>(&g.shape)) {
    type = "box";
    size = vec(0.5 * b->size);
  } else if (const auto* c = std::get_if<Cylinder>(&g.shape)) {
    type = "cylinder";
    size = cat(num(c->radius), " ", num(0.5 * c->length));
  } else if (const auto* s = std::get_if<Sphere>(&g.shape)) {
    type = "sphere";
    size = num(s->radius);
  } else if (const auto* k = std::get_if<Capsule>(&g.shape)) {
    type = k->length > 0.0 ? "capsule" : "sphere";  // a capsule between coinciding points
    size = k->length > 0.0 ? cat(num(k->radius), " ", num(0.5 * k->length)) : num(k->radius);
  } else {
    return "";
  }
  std::string out = cat("<geom", name.empty() ? "" : cat(" name=\"", xml_escaped(name), "\""), " type=\"", type,
                        "\" size=\"", size, "\"", placement(g.X_BG));
  if (contact == Contact::none) out += " contype=\"0\" conaffinity=\"0\" group=\"1\"";
  if (density >= 0.0) out += cat(" density=\"", num(density), "\"");
  return out + "/>\n";
}

std::string inertial(const MassProperties& m) {
  const Eigen::Matrix3d& I = m.I_Com;
  return cat("<inertial pos=\"", vec(m.p_BCom), "\" mass=\"", num(m.mass), "\" fullinertia=\"", num(I(0, 0)), " ",
             num(I(1, 1)), " ", num(I(2, 2)), " ", num(I(0, 1)), " ", num(I(0, 2)), " ", num(I(1, 2)), "\"/>\n");
}

/// A workpiece's cylinder: its own geom without contacts (drawn, and weighed when the piece has
/// no inertia of its own), and a ring of small spheres inside each end's rim that touch, the
/// lowest points of the bottom ring on the bottom face. Why: MuJoCo 2.2.2 collides a cylinder
/// with a box through one general convex contact point, so a can standing on a table rocks on it
/// and drifts (1.6 mm and 2.7 degrees in 3 s); and its box-box collider, tried for an inscribed
/// hexagonal prism, reports spurious contacts 0.4 m deep. Sphere-box contacts are exact.
std::string resting_cylinder(const Geometry& g, double density, const std::string& name, std::size_t& touching) {
  const auto& c = std::get<Cylinder>(g.shape);
  // chosen: 8 spheres per end, of a tenth of the radius (at most a quarter of the height).
  constexpr int kPerRing = 8;
  const double rs = std::min(0.1 * c.radius, 0.25 * c.length);
  std::string out = geom(g, Contact::none, density);
  int j = 0;
  for (const double z : {-0.5 * c.length + rs, 0.5 * c.length - rs}) {
    for (int i = 0; i < kPerRing; ++i, ++j) {
      const double a = 2.0 * std::numbers::pi * i / kPerRing;
      const Geometry ball{Sphere{rs}, g.X_BG * Pose::from_translation((c.radius - rs) * std::cos(a),
                                                                      (c.radius - rs) * std::sin(a), z)};
      out += geom(ball, Contact::full, density >= 0.0 ? 0.0 : -1.0, cat(name, "_", std::to_string(j)));
      ++touching;
    }
  }
  return out;
}

/// Lowest point of a geometry placed at X_WB (a bound for shapes other than boxes).
double lowest_point(const Pose& X_WB, const Geometry& g) {
  const Pose X_WG = X_WB * g.X_BG;
  const double z = X_WG.translation().z();
  if (const auto* b = std::get_if<Box>(&g.shape)) {
    const Eigen::Matrix3d R = X_WG.rotation().toRotationMatrix();
    return z - 0.5 * (std::abs(R(2, 0)) * b->size.x() + std::abs(R(2, 1)) * b->size.y() + std::abs(R(2, 2)) * b->size.z());
  }
  if (const auto* c = std::get_if<Cylinder>(&g.shape)) return z - std::hypot(c->radius, 0.5 * c->length);
  if (const auto* s = std::get_if<Sphere>(&g.shape)) return z - s->radius;
  if (const auto* k = std::get_if<Capsule>(&g.shape)) return z - k->radius - 0.5 * k->length;
  return z;
}

/// A static box lying flat (a table top, a pallet) is made at least this thick downwards and
/// this much wider on every side. chosen: 0.2 m and 1 cm. MuJoCo 2.2.2's box-box collision makes
/// spurious contacts a metre deep between a support and a box resting on it flush with its edge
/// (side faces in one plane: boxes stored along a table's edge), and more readily on thin
/// supports; what rests on the top face rests as before.
constexpr double kSupportThickness = 0.2;
constexpr double kSupportMargin = 0.01;

Geometry support_slab(const Geometry& placed) {
  const auto* b = std::get_if<Box>(&placed.shape);
  if (b == nullptr) return placed;
  Eigen::Index thin = 0;
  b->size.minCoeff(&thin);
  const Eigen::Vector3d axis = placed.X_BG.rotation() * Eigen::Vector3d::Unit(thin);
  if (std::abs(axis.z()) < std::cos(1e-2)) return placed;
  Geometry out = placed;
  Box thick = *b;
  const double grow = std::max(0.0, kSupportThickness - b->size[thin]);
  thick.size = (b->size.array() + 2.0 * kSupportMargin).matrix();
  thick.size[thin] = b->size[thin] + grow;
  out.shape = thick;
  out.X_BG = Pose::from_translation(0, 0, -0.5 * grow) * placed.X_BG;
  return out;
}

// The model's text as it is written: the bodies (robots' chains, grippers, pieces), the static
// geometry in the world body, the mesh assets, and what sizes the contact buffers.
struct ModelWriter {
  ModelWriter(const World& w, const std::vector<const Robot*>& r, const std::vector<Gripper*>& g, const PhysicsOptions& o)
      : world(w), robots(r), grippers(g), options(o) {}

  const World& world;
  const std::vector<const Robot*>& robots;
  const std::vector<Gripper*>& grippers;
  const PhysicsOptions& options;
  PhysicsModel out;
  std::ostringstream body;
  std::ostringstream statics;
  double floor = 0.0;
  std::size_t touching = 0;  // the pieces' geoms with contacts
  MeshAssets meshes;
  // A fixture has a mesh: MuJoCo 2.2.2 collides a box with it at one general convex contact
  // point, on which the box rocks; multi-point convex collision gives it a face's worth.
  bool multiccd = false;

  // Grippers by the robot they hang from (their base's parent object is the robot).
  void name_grippers() {
    out.grippers.resize(grippers.size());
    for (std::size_t g = 0; g < grippers.size(); ++g) {
      GripperNames& n = out.grippers[g];
      n.gripper = grippers[g];
      n.body = cat("gripper", std::to_string(g));
      n.weld = cat("hold", std::to_string(g));
      const PhysicalObject* parent = world.parent_object(grippers[g]->object());
      for (std::size_t r = 0; r < robots.size(); ++r)
        if (parent == &robots[r]->object()) n.robot = static_cast<int>(r);
    }
  }

  void gripper_body(std::size_t g, const Pose& X_PB) {
    const Gripper& gr = *grippers[g];
    const bool massive = gr.object().mass().mass > 0.0;
    body << "<body name=\"" << out.grippers[g].body << "\"" << placement(X_PB) << ">\n";
    if (massive) body << inertial(gr.object().mass());
    for (const Geometry& geo : gr.object().geometry()) body << geom(geo, Contact::none, massive ? -1.0 : options.link_density);
    body << "</body>\n";
  }

  // A robot: a chain of bodies at q = 0, each joint's frame placed in its parent link, kArmature
  // on every joint.
  void robot_chain(std::size_t r) {
    const Robot& robot = *robots[r];
    const RobotModel& model = robot.model();
    RobotNames names;
    names.robot = &robot;
    const std::string prefix = cat("robot", std::to_string(r), "_");
    auto link_body = [&](int i) { return cat(prefix, "link", std::to_string(i)); };
    auto link_content = [&](int i) {
      const LinkModel& link = model.links[static_cast<std::size_t>(i)];
      if (link.mass) body << inertial(*link.mass);
      for (const Geometry& geo : link.collision) body << geom(geo, Contact::none, link.mass ? -1.0 : options.link_density);
    };
    const Pose X_WB = world.pose(robot.object());
    floor = std::min(floor, X_WB.translation().z());
    body << "<body name=\"" << link_body(0) << "\"" << placement(X_WB) << ">\n";
    link_content(0);
    for (int i = 0; i < model.dof(); ++i) {
      const JointModel& j = model.joints[static_cast<std::size_t>(i)];
      const std::string joint = cat(prefix, "joint", std::to_string(i + 1));
      body << "<body name=\"" << link_body(i + 1) << "\"" << placement(j.X_PJ) << ">\n";
      body << "<joint name=\"" << joint << "\" type=\"" << (j.type == JointType::Revolute ? "hinge" : "slide")
           << "\" axis=\"" << vec(j.axis) << "\" armature=\"" << kArmature << "\"/>\n";
      link_content(i + 1);
      names.joints.push_back(joint);
      names.actuators.push_back(cat(prefix, "drive", std::to_string(i + 1)));
    }
    names.last_link = link_body(model.dof());
    for (std::size_t g = 0; g < grippers.size(); ++g)
      if (out.grippers[g].robot == static_cast<int>(r))
        gripper_body(g, world.frames().lookup(robot.link(model.dof()), grippers[g]->object().base()));
    for (int i = 0; i <= model.dof(); ++i) body << "</body>\n";
    out.robots.push_back(std::move(names));
  }

  // A workpiece: a free body.
  void piece(const PhysicalObject& o) {
    PieceNames p;
    p.object = &o;
    p.body = cat("piece", std::to_string(out.pieces.size()));
    body << "<body name=\"" << p.body << "\"" << placement(world.pose(o)) << ">\n<freejoint/>\n";
    if (o.mass().mass > 0.0) body << inertial(o.mass());
    int k = 0;
    const double density = o.mass().mass > 0.0 ? -1.0 : kPieceDensity;
    for (const Geometry& geo : o.geometry()) {
      const std::string name = cat(o.name(), "#", std::to_string(k++));
      if (std::holds_alternative<Cylinder>(geo.shape)) {
        body << resting_cylinder(geo, density, name, touching);
      } else if (std::holds_alternative<Mesh>(geo.shape)) {
        body << resting_mesh(geo, density, meshes, name, touching);
      } else {
        body << geom(geo, Contact::full, density, name);
        ++touching;
      }
    }
    body << "</body>\n";
    out.pieces.push_back(std::move(p));
  }

  // A fixture or obstacle: static geometry in the world body.
  void fixture(const PhysicalObject& o) {
    const Pose X_WB = world.pose(o);
    int k = 0;
    for (const Geometry& geo : o.geometry()) {
      Geometry placed = geo;
      placed.X_BG = X_WB * geo.X_BG;
      const std::string name = cat(o.name(), "#", std::to_string(k++));
      if (std::holds_alternative<Mesh>(placed.shape)) {
        statics << static_mesh(placed, meshes, name, floor);
        multiccd = true;
        continue;
      }
      placed = support_slab(placed);
      statics << geom(placed, Contact::full, -1.0, name);
      floor = std::min(floor, lowest_point(Pose::identity(), placed));
    }
  }

  // Sizes: contacts of boxes on boxes come in fours; each takes four rows (pyramidal cones).
  std::string document() const {
    const std::size_t contacts = 40 + 8 * touching;
    std::ostringstream xml;
    xml << "<mujoco model=\"centric\">\n"
        << "<compiler angle=\"radian\" inertiafromgeom=\"auto\" boundmass=\"0.001\" boundinertia=\"1e-06\"/>\n"
        << "<option timestep=\"" << num(options.timestep) << "\" gravity=\"0 0 -9.81\" integrator=\"Euler\">"
        << (multiccd ? "<flag multiccd=\"enable\"/>" : "") << "</option>\n"
        << "<size nconmax=\"" << contacts << "\" njmax=\"" << 4 * contacts + 12 * grippers.size() << "\"/>\n"
        << "<default><geom friction=\"" << num(kFriction) << " 0.005 0.0001\" solref=\"0.004 1\"/>"
        << "<equality solref=\"" << num(kWeldTimeSteps * options.timestep) << " 1\"/></default>\n"
        << meshes.xml()
        << "<worldbody>\n<geom name=\"the floor#0\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 " << num(floor) << "\"/>\n"
        << statics.str() << body.str() << "</worldbody>\n";
    if (!grippers.empty() && !out.pieces.empty()) {
      xml << "<equality>\n";
      for (const GripperNames& g : out.grippers)
        xml << "<weld name=\"" << g.weld << "\" body1=\"" << g.body << "\" body2=\"" << out.pieces.front().body
            << "\" active=\"false\"/>\n";
      xml << "</equality>\n";
    }
    xml << "<actuator>\n";
    for (const RobotNames& r : out.robots)
      for (std::size_t i = 0; i < r.joints.size(); ++i)
        xml << "<motor name=\"" << r.actuators[i] << "\" joint=\"" << r.joints[i] << "\" gear=\"1\"/>\n";
    xml << "</actuator>\n</mujoco>\n";
    return xml.str();
  }
};

}  // namespace

PhysicsModel write_physics_model(const World& world, const std::vector<const Robot*>& robots,
                                 const std::vector<Gripper*>& grippers, const PhysicsOptions& options) {
  ModelWriter w(world, robots, grippers, options);
  w.name_grippers();
  for (std::size_t r = 0; r < robots.size(); ++r) w.robot_chain(r);
  for (std::size_t g = 0; g < grippers.size(); ++g)
    if (w.out.grippers[g].robot < 0) w.gripper_body(g, world.pose(grippers[g]->object()));
  for (const PhysicalObject* o : world.objects()) {
    if (o->kind() == ObjectKind::Workpiece)
      w.piece(*o);
    else if (o->kind() == ObjectKind::Fixture)
      w.fixture(*o);
  }
  w.out.xml = w.document();
  return std::move(w.out);
}

}  // namespace centric::physics_detail
