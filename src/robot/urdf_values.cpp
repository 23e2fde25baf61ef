#include "robot/urdf_values.hpp"

#include "centric/robot/robot_errors.hpp"
#include "centric/robot/urdf_limits.hpp"

#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <vector>

namespace centric::detail {

namespace {

// A documented range: [lo, hi], or (lo, hi] when `open_below`; with `or_zero`, 0 (not given)
// besides.
struct Range {
  double lo, hi;
  bool open_below;
  const char* unit;
  bool or_zero = false;
  bool contains(double v) const {
    return (or_zero && v == 0.0) || ((open_below ? v > lo : v >= lo) && v <= hi);  // false for NaN
  }
};

constexpr Range kCoordinate{-kMaxUrdfCoordinate, kMaxUrdfCoordinate, false, " m"};
constexpr Range kAngle{-kMaxUrdfAngle, kMaxUrdfAngle, false, " rad"};
constexpr Range kLength{0.0, kMaxUrdfLength, true, " m"};
constexpr Range kScale{0.0, kMaxUrdfScale, true, ""};
constexpr Range kMass{0.0, kMaxUrdfMass, false, " kg"};
constexpr Range kInertia{-kMaxUrdfInertia, kMaxUrdfInertia, false, " kg m^2"};
constexpr Range kAxis{-kMaxUrdfAxis, kMaxUrdfAxis, false, ""};
constexpr Range kPosition{-kMaxUrdfJointPosition, kMaxUrdfJointPosition, false, " (rad or m)"};
constexpr Range kVelocity{kMinUrdfJointVelocity, kMaxUrdfJointVelocity, false, " (rad/s or m/s)", true};
constexpr Range kEffort{kMinUrdfEffort, kMaxUrdfEffort, false, " (N m or N)", true};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string describe(const Range& r) {
  if (r.or_zero) return "0 (not given) or within [" + number(r.lo) + ", " + number(r.hi) + "]" + r.unit;
  if (r.open_below) return "> " + number(r.lo) + " and at most " + number(r.hi) + r.unit;
  return "within [" + number(r.lo) + ", " + number(r.hi) + "]" + r.unit;
}

// The number `token` spells in full ("nan" and "inf" included), or nothing.
std::optional<double> parse(std::string token) {
  if (!token.empty() && token.front() == '+') token.erase(0, 1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size() || token.empty()) return std::nullopt;
  return v;
}

// Checks the numbers of the elements of one link or joint, `owner` ("link 'l'"), in messages.
class Checker {
 public:
  Checker(const std::string& source, std::string owner) : source_(source), owner_(std::move(owner)) {}

  // The `count` numbers of attribute `key` of `e` (when given), each in `range`; their values.
  std::vector<double> numbers(const tinyxml2::XMLElement* e, const char* key, std::size_t count, const Range& range) const {
    const char* text = e ? e->Attribute(key) : nullptr;
    if (!text) return {};
    std::vector<std::string> tokens;
    std::istringstream in(text);
    for (std::string t; in >> t;) tokens.push_back(t);
    if (tokens.size() != count)
      fail(*e, key, text, "needs " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", has " +
                              std::to_string(tokens.size()));
    std::vector<double> values;
    for (const std::string& t : tokens) {
      const std::optional<double> v = parse(t);
      if (!v) fail(*e, key, text, "'" + t + "' is not a number");
      if (!range.contains(*v)) fail(*e, key, text, (count == 1 ? "it must be " : "each must be ") + describe(range));
      values.push_back(*v);
    }
    return values;
  }

  void origin(const tinyxml2::XMLElement* parent) const {
    const tinyxml2::XMLElement* o = parent ? parent->FirstChildElement("origin") : nullptr;
    numbers(o, "xyz", 3, kCoordinate);
    numbers(o, "rpy", 3, kAngle);
  }

  [[noreturn]] void fail(const tinyxml2::XMLElement& e, const char* key, const char* text, const std::string& why) const {
    throw ModelError(source_ + ":" + std::to_string(e.GetLineNum()) + ": " + owner_ + " <" + e.Name() + "> " + key + " is \"" +
                     text + "\"; " + why);
  }

 private:
  const std::string& source_;
  std::string owner_;
};

std::string name_of(const tinyxml2::XMLElement& e) {
  const char* name = e.Attribute("name");
  return name ? name : "";
}

void check_geometry(const Checker& c, const tinyxml2::XMLElement* geometry) {
  if (!geometry) return;
  c.numbers(geometry->FirstChildElement("box"), "size", 3, kLength);
  for (const char* key : {"radius", "length"}) c.numbers(geometry->FirstChildElement("cylinder"), key, 1, kLength);
  c.numbers(geometry->FirstChildElement("sphere"), "radius", 1, kLength);
  c.numbers(geometry->FirstChildElement("mesh"), "scale", 3, kScale);
}

void check_link(const tinyxml2::XMLElement& link, const std::string& source) {
  const Checker c(source, "link '" + name_of(link) + "'");
  if (const tinyxml2::XMLElement* inertial = link.FirstChildElement("inertial")) {
    c.origin(inertial);
    c.numbers(inertial->FirstChildElement("mass"), "value", 1, kMass);
    for (const char* key : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) c.numbers(inertial->FirstChildElement("inertia"), key, 1, kInertia);
  }
  for (const char* kind : {"visual", "collision"})
    for (auto* shape = link.FirstChildElement(kind); shape; shape = shape->NextSiblingElement(kind)) {
      c.origin(shape);
      check_geometry(c, shape->FirstChildElement("geometry"));
    }
}

void check_joint(const tinyxml2::XMLElement& joint, const std::string& source) {
  const Checker c(source, "joint '" + name_of(joint) + "'");
  c.origin(&joint);
  c.numbers(joint.FirstChildElement("axis"), "xyz", 3, kAxis);
  const tinyxml2::XMLElement* limit = joint.FirstChildElement("limit");
  if (!limit) return;
  const std::vector<double> lower = c.numbers(limit, "lower", 1, kPosition);
  const std::vector<double> upper = c.numbers(limit, "upper", 1, kPosition);
  c.numbers(limit, "velocity", 1, kVelocity);
  c.numbers(limit, "effort", 1, kEffort);
  const char* type = joint.Attribute("type");
  const bool bounded = type && (std::string(type) == "revolute" || std::string(type) == "prismatic");
  const double lo = lower.empty() ? 0.0 : lower.front();  // urdfdom's default
  const double hi = upper.empty() ? 0.0 : upper.front();
  if (bounded && lo > hi)
    c.fail(*limit, "lower", limit->Attribute("lower") ? limit->Attribute("lower") : "0",
           "it must be <= upper (" + number(hi) + "): the joint could stand nowhere");
}

}  // namespace

void check_urdf_values(const tinyxml2::XMLElement& robot, const std::string& source) {
  for (auto* link = robot.FirstChildElement("link"); link; link = link->NextSiblingElement("link")) check_link(*link, source);
  for (auto* joint = robot.FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) check_joint(*joint, source);
}

}  // namespace centric::detail
