#include "control/physics/physics_plant.hpp"

#include "control/control_messages.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>

namespace centric {
namespace physics_detail {

Pose body_pose(const mjData* d, int body) {
  const double* p = d->xpos + 3 * body;
  const double* q = d->xquat + 4 * body;
  return Pose::unchecked(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized(), Eigen::Vector3d(p[0], p[1], p[2]));
}

}  // namespace physics_detail

namespace {

using physics_detail::body_pose;

using control_detail::axis_label;
using control_detail::cat;
using control_detail::number;
using control_detail::time_label;

std::string degrees(double rad) { return cat(number(rad * 180.0 / std::numbers::pi), "°"); }

mjModel* compile(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "centric_cell.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0)
    throw ControlError("physics: MuJoCo's virtual file system refused the cell model");
  const int file = mj_findFileVFS(&vfs, name);
  std::memcpy(vfs.filedata[file], xml.data(), xml.size());
  char error[1000] = {};
  mjModel* m = mj_loadXML(name, &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (m == nullptr) {
    // MuJoCo names the line of the MJCF; quote it, since the MJCF exists only in memory.
    std::string quoted;
    if (const char* at = std::strstr(error, "line = ")) {
      const long line = std::strtol(at + 7, nullptr, 10);
      std::size_t begin = 0;
      for (long l = 1; l < line && begin != std::string::npos; ++l) {
        begin = xml.find('\n', begin);
        if (begin != std::string::npos) ++begin;
      }
      if (begin != std::string::npos) quoted = cat(" at: ", xml.substr(begin, xml.find('\n', begin) - begin));
    }
    std::string text = error;
    std::replace(text.begin(), text.end(), '\n', ' ');
    throw ControlError(cat("physics: MuJoCo refused the cell model: ", text, quoted));
  }
  return m;
}

int id_of(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ControlError(cat("physics: the cell model has no '", name, "'"));
  return id;
}


/// MuJoCo counts its warnings in mjData (read after every step); it need not print them too.
void quiet(const char*) {}

/// What MuJoCo's warning counters say went wrong in a step, or "".
std::string warnings(const mjData* d, int (&seen)[mjNWARNING]) {
  static const char* const what[mjNWARNING] = {
      "a body's inertia is (near) singular", "too many contacts",        "too many constraints",
      "too many visual geoms",               "a joint position is not finite", "a joint velocity is not finite",
      "the accelerations are not finite (the simulation was reset)", "a control is not finite"};
  std::string out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > seen[i] && i != mjWARN_VGEOMFULL) out += cat(out.empty() ? "" : "; ", what[i]);
    seen[i] = d->warning[i].number;
  }
  return out;
}

}  // namespace

PhysicsControl::Impl::Impl(World& w, SimControl& c, std::vector<const Robot*> robot_list, std::vector<Gripper*> grippers,
                           PhysicsOptions o)
    : world(w), controller(c), options(o) {
  const double ratio = controller.cycle() / options.timestep, inverse = 1.0 / ratio;
  const bool substepping = std::abs(ratio - std::round(ratio)) <= 1e-9 && std::round(ratio) >= 1.0;
  const bool skipping = std::abs(inverse - std::round(inverse)) <= 1e-9 && std::round(inverse) >= 1.0;
  if (!(options.timestep > 0.0) || !(substepping || skipping))
    throw ControlError(cat("physics: the control cycle ", number(controller.cycle()),
                           " s is no whole multiple or fraction of the timestep ", number(options.timestep), " s"));
  substeps = substepping ? static_cast<int>(std::round(ratio)) : 1;
  cycles_per_step = substepping ? 1 : static_cast<int>(std::round(inverse));
  mju_user_warning = quiet;
  names = physics_detail::write_physics_model(world, robot_list, grippers, options);
  model.reset(compile(names.xml));
  m = model.get();
  data.reset(mj_makeData(m));
  d = data.get();
  if (d == nullptr) throw ControlError("physics: MuJoCo could not allocate the cell's data");

  for (const physics_detail::RobotNames& rn : names.robots) {
    RobotPlant r;
    r.robot = rn.robot;
    r.command = controller.state(*rn.robot);
    for (std::size_t i = 0; i < rn.joints.size(); ++i) {
      const int j = id_of(m, mjOBJ_JOINT, rn.joints[i]);
      r.qpos.push_back(m->jnt_qposadr[j]);
      r.dof.push_back(m->jnt_dofadr[j]);
      r.actuator.push_back(id_of(m, mjOBJ_ACTUATOR, rn.actuators[i]));
      r.effort.push_back(rn.robot->model().joints[i].limits.effort);
      d->qpos[r.qpos.back()] = r.command.q[static_cast<Eigen::Index>(i)];
    }
    robots.push_back(std::move(r));
  }
  for (const physics_detail::PieceNames& pn : names.pieces) {
    Piece p;
    p.object = pn.object;
    p.body = id_of(m, mjOBJ_BODY, pn.body);
    p.predicted = world.pose(*pn.object);
    pieces.push_back(p);
  }
  for (const physics_detail::GripperNames& gn : names.grippers) {
    GripPlant g;
    g.gripper = gn.gripper;
    g.body = id_of(m, mjOBJ_BODY, gn.body);
    g.weld = pieces.empty() ? -1 : id_of(m, mjOBJ_EQUALITY, gn.weld);
    g.robot = gn.robot;
    grips.push_back(g);
  }
  acceleration.assign(static_cast<std::size_t>(m->nv), 0.0);
  torque.assign(static_cast<std::size_t>(m->nv), 0.0);
  jacobian.assign(static_cast<std::size_t>(3 * m->nv), 0.0);
  mj_forward(m, d);
  // Pieces held at the start are welded as they hang.
  for (GripPlant& g : grips)
    if (g.gripper->held() != nullptr) {
      const std::string why = weld(g, piece_of(g.gripper->held()));
      if (!why.empty()) throw ControlError(cat("physics: ", why));
    }
}

int PhysicsControl::Impl::piece_of(const PhysicalObject* object) const {
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (pieces[i].object == object) return static_cast<int>(i);
  return -1;
}

int PhysicsControl::Impl::grip_of(const Gripper& gripper) const {
  for (std::size_t i = 0; i < grips.size(); ++i)
    if (grips[i].gripper == &gripper) return static_cast<int>(i);
  return -1;
}

std::string PhysicsControl::Impl::weld(GripPlant& g, int piece) {
  if (piece < 0 || g.weld < 0) return "";  // not a workpiece of the model: nothing to hold
  Piece& p = pieces[static_cast<std::size_t>(piece)];
  const Pose actual = body_pose(d, p.body);
  const Pose expected = world.pose(*p.object);
  const double dp = translation_distance(actual, expected), da = angular_distance(actual, expected);
  const Pose grasp = body_pose(d, g.body).inverse() * actual;
  double* e = m->eq_data + static_cast<std::ptrdiff_t>(mjNEQDATA) * g.weld;
  e[0] = e[1] = e[2] = 0.0;  // anchor: the piece's origin
  e[3] = grasp.translation().x();
  e[4] = grasp.translation().y();
  e[5] = grasp.translation().z();
  e[6] = grasp.rotation().w();
  e[7] = grasp.rotation().x();
  e[8] = grasp.rotation().y();
  e[9] = grasp.rotation().z();
  e[10] = 1.0;  // torques weigh as much as forces
  m->eq_obj2id[g.weld] = p.body;
  m->eq_active[g.weld] = 1;
  g.piece = piece;
  g.grasp = grasp;
  if (dp > options.position_tolerance || da > options.orientation_tolerance)
    return cat(g.gripper->name(), " grips ", p.object->name(), " where physics has it, ", number(dp), " m and ", degrees(da),
               " from where the world model has it (tolerance ", number(options.position_tolerance), " m, ",
               degrees(options.orientation_tolerance), ")");
  return "";
}

std::string PhysicsControl::Impl::judge(int piece) {
  Piece& p = pieces[static_cast<std::size_t>(piece)];
  const Pose actual = body_pose(d, p.body);
  const Pose predicted = world.pose(*p.object);
  const double dp = translation_distance(actual, predicted), da = angular_distance(actual, predicted);
  p.predicted = predicted;
  ++p.placements;
  FrameGraph& frames = world.frames();
  const bool stays = dp <= options.position_tolerance && da <= options.orientation_tolerance;
  // It is where physics says: on what it was placed onto if it stayed, else loose in the world.
  const FrameId parent = stays ? frames.parent(p.object->base()) : frames.world();
  world.place(*p.object, parent, frames.world_pose(parent).inverse() * actual);
  if (stays) return "";
  return cat(p.object->name(), " did not stay where it was placed: after ", number(options.settle_time),
             " s physics has it ", number(dp), " m and ", degrees(da), " away (tolerance ", number(options.position_tolerance),
             " m, ", degrees(options.orientation_tolerance), ")");
}

bool PhysicsControl::Impl::held(const Piece& p) const {
  for (std::size_t i = 0; i < grips.size(); ++i)
    if (grips[i].gripper->held() == p.object || (grips[i].piece >= 0 && &pieces[static_cast<std::size_t>(grips[i].piece)] == &p))
      return true;
  return false;
}

void PhysicsControl::Impl::sync_loose_pieces(double t) {
  FrameGraph& frames = world.frames();
  for (Piece& p : pieces) {
    if (held(p)) continue;
    const Pose actual = body_pose(d, p.body);
    const Pose now = world.pose(*p.object);
    // Resting contacts give a little (a tenth of a millimetre under a stack): not worth a write.
    if (translation_distance(actual, now) <= 1e-4 && angular_distance(actual, now) <= 1e-3) continue;
    const bool in_place = translation_distance(actual, p.predicted) <= options.position_tolerance &&
                          angular_distance(actual, p.predicted) <= options.orientation_tolerance;
    if (!in_place && !p.knocked) {
      p.knocked = true;
      fail(cat(p.object->name(), " was knocked from where it was put: at ", time_label(t), " physics has it ",
               number(translation_distance(actual, p.predicted)), " m and ", degrees(angular_distance(actual, p.predicted)),
               " away"));
    }
    const FrameId parent = in_place ? frames.parent(p.object->base()) : frames.world();
    world.place(*p.object, parent, frames.world_pose(parent).inverse() * actual);
  }
}

void PhysicsControl::Impl::servo() {
  // Computed torque: M (qdd* + kp e + kd ed) + bias, plus the weight of held pieces carried
  // through the gripper's Jacobian (the payload a controller is told about): all of it at the
  // piece's centre of mass for one holder; shared, each its part at its own TCP.
  const double w = 2.0 * std::numbers::pi * options.servo_frequency;
  const double kp = w * w, kd = 2.0 * w;
  std::fill(acceleration.begin(), acceleration.end(), 0.0);
  for (const RobotPlant& r : robots)
    for (std::size_t i = 0; i < r.dof.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const double e = r.command.q[k] - d->qpos[r.qpos[i]];
      const double ed = r.command.qd[k] - d->qvel[r.dof[i]];
      acceleration[static_cast<std::size_t>(r.dof[i])] = r.command.qdd[k] + kp * e + kd * ed;
    }
  mj_mulM(m, d, torque.data(), acceleration.data());
  for (std::size_t i = 0; i < torque.size(); ++i) torque[i] += d->qfrc_bias[i];
  for (const GripPlant& g : grips) {
    if (g.piece < 0) continue;
    const Piece& p = pieces[static_cast<std::size_t>(g.piece)];
    int holders = 0;
    for (const GripPlant& h : grips) holders += h.piece == g.piece ? 1 : 0;
    const double share = p.object->mass().mass / holders;
    mjtNum com[3];
    const Eigen::Vector3d c = holders == 1 ? body_pose(d, p.body) * p.object->mass().p_BCom
                                           : body_pose(d, g.body) * g.gripper->spec().X_BT.translation();
    com[0] = c.x();
    com[1] = c.y();
    com[2] = c.z();
    mj_jac(m, d, jacobian.data(), nullptr, com, g.body);
    const int nv = m->nv;
    for (int v = 0; v < nv; ++v)
      for (int a = 0; a < 3; ++a) torque[static_cast<std::size_t>(v)] -= jacobian[static_cast<std::size_t>(a * nv + v)] * share * m->opt.gravity[a];
  }
  for (RobotPlant& r : robots)
    for (std::size_t i = 0; i < r.dof.size(); ++i) {
      double tau = torque[static_cast<std::size_t>(r.dof[i])];
      if (r.effort[i] > 0.0) {
        totals.max_torque_ratio = std::max(totals.max_torque_ratio, std::abs(tau) / r.effort[i]);
        if (std::abs(tau) > r.effort[i]) {
          if (!r.faulted) {
            r.faulted = true;
            std::string why = cat(r.robot->name(), " ", axis_label(*r.robot, static_cast<int>(i)), " saturates at ",
                                  time_label(d->time), ": it needs ", number(tau), " Nm, its drive gives ", number(r.effort[i]),
                                  " Nm");
            fail(why);
            controller.report_fault(*r.robot, std::move(why));
          }
          tau = std::copysign(r.effort[i], tau);
        }
      }
      d->ctrl[r.actuator[i]] = tau;
    }
}

void PhysicsControl::Impl::watch_holds(double t) {
  for (GripPlant& g : grips) {
    if (g.piece < 0) continue;
    Piece& p = pieces[static_cast<std::size_t>(g.piece)];
    // A vacuum holds up to its holding force, parallel jaws up to the friction of their clamping
    // force on both faces: the weld's force (its first three rows) beyond it and the piece drops.
    // Only while the piece touches nothing: pressed onto its target the gripper pushes, it does
    // not pull (and what it hits on the way is a knock, a tracking error or a deep contact).
    const bool vacuum = g.gripper->kind() == GripperKind::Vacuum;
    const double holding = (vacuum ? 1.0 : 2.0 * physics_detail::kFriction) * g.gripper->spec().grip_force;
    if (holding > 0.0 && !touches(p.body)) {
      double pull = 0.0;
      for (int row = 0; row < d->nefc; ++row)
        if (d->efc_type[row] == mjCNSTR_EQUALITY && d->efc_id[row] == g.weld) {
          for (int k = 0; k < 3; ++k) pull += d->efc_force[row + k] * d->efc_force[row + k];
          break;
        }
      pull = std::sqrt(pull);
      if (pull > holding) {
        m->eq_active[g.weld] = 0;
        g.piece = -1;
        // The world model lets go too (this is the control thread, where grippers change): the
        // piece hangs from the world where it dropped, the report measures its fall from there.
        if (g.gripper->held() == p.object) {
          g.gripper->release(world.frames().world());
          p.predicted = world.pose(*p.object);
        }
        p.knocked = true;  // its fall is this failure
        std::string why = cat(p.object->name(), " drops from ", g.gripper->name(), " at ", time_label(t), ": it pulls ",
                              number(pull), vacuum ? " N, the vacuum holds " : " N, the jaws' friction holds ",
                              number(holding), " N");
        fail(why);
        if (g.robot >= 0 && !robots[static_cast<std::size_t>(g.robot)].faulted) {
          robots[static_cast<std::size_t>(g.robot)].faulted = true;
          controller.report_fault(*robots[static_cast<std::size_t>(g.robot)].robot, std::move(why));
        }
        continue;
      }
    }
    const Pose now = body_pose(d, g.body).inverse() * body_pose(d, p.body);
    const double slip = (now.translation() - g.grasp.translation()).norm();
    p.max_slip = std::max(p.max_slip, slip);
    if (slip > options.slip_tolerance && g.robot >= 0) {
      RobotPlant& r = robots[static_cast<std::size_t>(g.robot)];
      if (!r.faulted) {
        r.faulted = true;
        std::string why = cat(p.object->name(), " slips ", number(slip), " m in ", g.gripper->name(), " at ", time_label(t),
                              " (tolerance ", number(options.slip_tolerance), " m)");
        fail(why);
        controller.report_fault(*r.robot, std::move(why));
      }
    }
  }
}

bool PhysicsControl::Impl::touches(int body) const {
  for (int c = 0; c < d->ncon; ++c)
    if (m->geom_bodyid[d->contact[c].geom1] == body || m->geom_bodyid[d->contact[c].geom2] == body) return true;
  return false;
}

std::string PhysicsControl::Impl::geom_owner(int geom) const {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
  if (name == nullptr) return "an unnamed geometry";
  const std::string n = name;
  return n.substr(0, n.rfind('#'));
}

void PhysicsControl::Impl::watch_contacts(double t) {
  constexpr double kDeepContact = 0.02;  // [m]
  if (deep_contact_reported) return;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& k = d->contact[c];
    if (k.dist >= -kDeepContact) continue;
    deep_contact_reported = true;
    std::string why = cat("physics at ", time_label(t), ": ", geom_owner(k.geom1), " and ", geom_owner(k.geom2),
                          " overlap by ", number(-k.dist), " m, more than ", number(kDeepContact),
                          " m no contact explains (a collision the kinematic model let through, or MuJoCo's)");
    fail(why);
    for (RobotPlant& r : robots)
      if (!r.faulted) {
        r.faulted = true;
        controller.report_fault(*r.robot, why);
      }
    return;
  }
}

void PhysicsControl::Impl::step(double t) {
  if (++cycles % cycles_per_step != 0) return;
  const auto start = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex);
  for (int s = 0; s < substeps; ++s) {
    mj_step1(m, d);
    servo();
    mj_step2(m, d);
  }
  for (RobotPlant& r : robots) {
    // This cycle's command: what the step just ran towards, the next step's reference.
    r.command = controller.state(*r.robot);
    if (!r.command.fault.empty()) r.faulted = true;  // the control knows: one reason is enough
    for (std::size_t i = 0; i < r.qpos.size(); ++i) {
      const double e = std::abs(r.command.q[static_cast<Eigen::Index>(i)] - d->qpos[r.qpos[i]]);
      if (e > totals.max_tracking_error) {
        totals.max_tracking_error = e;
        totals.worst_axis = cat(r.robot->name(), " ", axis_label(*r.robot, static_cast<int>(i)));
      }
      if (e > options.tracking_error_limit && !r.faulted) {
        r.faulted = true;
        std::string why = cat("tracking error of ", number(e), " on ", r.robot->name(), " ",
                              axis_label(*r.robot, static_cast<int>(i)), " at ", time_label(t), " in physics exceeds the limit ",
                              number(options.tracking_error_limit));
        fail(why);
        controller.report_fault(*r.robot, std::move(why));
      }
    }
  }
  watch_holds(t);
  watch_contacts(t);
  if (const std::string w = warnings(d, warnings_seen); !w.empty()) {
    std::string why = cat("physics at ", time_label(t), ": ", w);
    fail(why);
    for (RobotPlant& r : robots)
      if (!r.faulted) {
        r.faulted = true;
        controller.report_fault(*r.robot, why);
      }
  }
  totals.simulated_time += substeps * options.timestep;
  totals.wall_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace centric
