// RobotModel: the immutable description of a serial manipulator, Pinocchio's "Model". Joint i
// moves link i+1 relative to link i: X_(link i),(link i+1) = X_PJ(i) * motion_i(q_i). The flange
// is fixed on the last link. Built-in models (models/*.yaml) carry the manufacturers' published
// kinematics and limits; URDF files import into the same form.
#pragma once

#include "centric/math/pose.hpp"
#include "centric/robot/joint_limits.hpp"
#include "centric/world/geometry.hpp"
#include "centric/world/mass_properties.hpp"
#include "centric/world/relation.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace centric {

struct JointModel {
  std::string name;
  JointType type = JointType::Revolute;
  Pose X_PJ;                                        // joint frame in the previous link at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  JointLimits limits;
};

struct LinkModel {
  std::string name;
  std::vector<Geometry> collision;  // in the link frame
  std::optional<MassProperties> mass;
  std::vector<Geometry> visual;     // what a viewer draws, in the link frame: each URDF link's
                                    // <visual> shapes, or its collision shapes where it has none;
                                    // empty (models not from a URDF): the collision shapes
};

/// Geometry of arms with an ortho-parallel base and a spherical wrist, in the parametrisation of
/// Brandstoetter, Angerer and Hofbaur (2014), with the map from the robot's joint values q to
/// the paper's angles theta (zero: arm upright) as in ROS-Industrial's opw_kinematics parameter
/// sets: theta_i = sign_i * q_i - offset_i, i.e. q_i = sign_i * (theta_i + offset_i). E.g. a KUKA
/// (A2 = -90 deg is upright) has offsets {0, -pi/2, 0, 0, 0, 0}. The paper's base frame must be the
/// model's base frame; its flange may differ from the model's by a constant transform. See
/// analytic_ik.hpp.
struct OpwParameters {
  double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;  // [m]
  std::array<double, 6> offsets{};                               // [rad]
  std::array<double, 6> sign_corrections{1, 1, 1, 1, 1, 1};
};

/// Geometry of the Universal Robots family (classic DH with the UR joint layout).
struct UrParameters {
  double d1 = 0, a2 = 0, a3 = 0, d4 = 0, d5 = 0, d6 = 0;  // [m]
};

struct RobotModel {
  std::string name;          // id, e.g. "ur5e"
  std::string manufacturer;
  std::string model;
  std::string source;        // where the numbers come from (file, document)
  std::vector<JointModel> joints;
  std::vector<LinkModel> links;  // joints.size() + 1: links[0] is the base link
  Pose X_LF;                     // flange in the last link's frame
  double payload = 0.0;          // rated payload [kg]
  double reach = 0.0;            // published reach [m]
  std::optional<OpwParameters> opw;
  std::optional<UrParameters> ur;
  /// What the description did not give and a documented default filled in, one line each
  /// ("joint 'j1': acceleration 4.35 rad/s^2 (2 x velocity)"); `centric check` lists them.
  std::vector<std::string> defaults;

  int dof() const { return static_cast<int>(joints.size()); }
  /// Throws ModelError naming the joint or link at fault.
  void validate() const;

  /// Reads a model file (the YAML schema of models/README.md). Errors name file and line.
  static RobotModel load(const std::string& path);
  /// A built-in model by id ("ur5e", "ur10e", "iiwa14", "panda", ...).
  static RobotModel builtin(std::string_view name);
  static std::vector<std::string> builtin_names();
  /// Where built-in model files are looked up: $CENTRIC_MODELS_DIR, else the installed or
  /// source-tree models/ folder.
  static std::string models_directory();
};

/// Collision geometry for a chain without any: link i gets a capsule of radius radii[i] along
/// the segment from its origin to the next joint's origin (the last link: to the flange), the
/// segments the replay draws. A cover of the chain, not of the real arm's offsets (a UR's shoulder
/// and elbow sit beside these segments): the radii are chosen wide enough in models/*.yaml.
/// radii.size() must be links.size() (InvalidArgument).
void cover_links_with_capsules(RobotModel& model, const std::vector<double>& radii);

/// A capsule of `radius` around the segment from `from` to `to` (in the link's frame); a sphere
/// when they coincide. Model files list these as `collision_capsules`.
Geometry capsule_between(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius);

}  // namespace centric
