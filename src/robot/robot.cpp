#include "centric/robot/robot.hpp"

#include "centric/error.hpp"
#include "centric/robot/robot_errors.hpp"

#include <sstream>
#include <utility>

namespace centric {
namespace {
// Zero where the range allows it, else the middle of the range.
double home_value(const JointLimits& l) { return l.contains(0.0) ? 0.0 : l.middle(); }

// A robot the control drives needs every joint's velocity, acceleration and jerk limit: one that
// is "not given" (0, a URDF's acceleration and jerk) is refused here, named, not in a planner.
void require_motion_limits(const RobotModel& m, const std::string& robot) {
  for (const JointModel& j : m.joints)
    for (const auto& [value, what] : {std::pair{j.limits.velocity, "velocity"}, std::pair{j.limits.acceleration, "acceleration"},
                                      std::pair{j.limits.jerk, "jerk"}})
      if (!(value > 0.0))
        throw ModelError("robot '" + robot + "': joint '" + j.name + "' has no " + what +
                         " limit (0: not given); fill_missing_limits() gives documented defaults, a scene's robot "
                         "takes 'limits'");
}
}  // namespace

Robot::Robot(World& world, std::string name, RobotModel model, FrameId parent, const Pose& X_PB)
    : world_(&world), kinematics_(std::move(model)), ik_(kinematics_) {
  const RobotModel& m = kinematics_.model();
  require_motion_limits(m, name);
  ObjectDescription d;
  d.name = std::move(name);
  d.kind = ObjectKind::Robot;
  for (int i = 0; i < m.dof(); ++i) {
    const JointModel& j = m.joints[static_cast<std::size_t>(i)];
    d.frames.emplace_back("link" + std::to_string(i + 1), JointRelation{j.type, j.X_PJ, j.axis, home_value(j.limits)},
                          i == 0 ? std::string() : "link" + std::to_string(i));
  }
  d.frames.emplace_back("flange", m.X_LF, "link" + std::to_string(m.dof()));
  for (const LinkModel& l : m.links)
    if (l.mass) d.mass.mass += l.mass->mass;  // the arm's own mass, where the model gives it
  object_ = &world.add_object(std::move(d), parent, X_PB);
  for (int i = 1; i <= m.dof(); ++i) links_.push_back(object_->frame("link" + std::to_string(i)));
  flange_ = object_->frame("flange");
}

FrameId Robot::link(int i) const {
  if (i == 0) return base();
  if (i < 0 || i > dof())
    throw InvalidArgument("robot '" + name() + "' has links 0.." + std::to_string(dof()) + ", not " + std::to_string(i));
  return links_[static_cast<std::size_t>(i - 1)];
}

JointVector Robot::home() const {
  JointVector q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = home_value(model().joints[static_cast<std::size_t>(i)].limits);
  return q;
}

JointVector Robot::joint_positions() const {
  JointVector q(dof());
  world_->frames().joint_values(links_, std::span<double>(q.data(), static_cast<std::size_t>(q.size())));
  return q;
}

void Robot::set_joint_positions(const JointVector& q) {
  if (q.size() != dof())
    throw InvalidArgument("robot '" + name() + "': " + std::to_string(q.size()) + " joint values given, it has " +
                          std::to_string(dof()) + " joints");
  for (int i = 0; i < dof(); ++i) {
    const JointModel& j = model().joints[static_cast<std::size_t>(i)];
    if (!std::isfinite(q[i]) || !j.limits.contains(q[i])) {
      std::ostringstream os;
      os.precision(10);
      os << "robot '" << name() << "' joint '" << j.name << "': value " << q[i] << " is outside its range ["
         << j.limits.lower << ", " << j.limits.upper << "]";
      throw InvalidArgument(os.str());
    }
  }
  world_->frames().set_joint_values(links_, std::span<const double>(q.data(), static_cast<std::size_t>(q.size())));
}

Pose Robot::flange_pose() const { return world_->frames().world_pose(flange_); }

}  // namespace centric
