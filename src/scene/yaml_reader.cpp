#include "scene/yaml_reader.hpp"

#include "centric/scene/scene_limits.hpp"
#include "internal/concat.hpp"
#include "centric/name_text.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace centric::scene::detail {

using internal::cat;

namespace {

constexpr std::size_t kShownScalarLength = 40;

std::string shortened(const std::string& text) {
  if (text.size() <= kShownScalarLength) return text;
  return cat(std::string_view(text).substr(0, kShownScalarLength), "...");
}

// A bounded range: [lo, hi] (lo excluded when open_lo), its unit and why it is bounded so;
// lo_text and hi_text say the bounds where a number would not ("4 pi").
struct Bounded {
  double lo, hi;
  bool open_lo;
  const char* unit;
  const char* note;
  const char* lo_text = nullptr;
  const char* hi_text = nullptr;
};

Bounded bounds_of(Range range) {
  constexpr const char* cell = "a cell's plausible size";
  switch (range) {
    case Range::position: return {-kMaxCoordinate, kMaxCoordinate, false, "m", cell};
    case Range::length: return {0, kMaxLength, true, "m", cell};
    case Range::duration: return {0, kMaxTime, false, "s", "a day of control time"};
    case Range::cycle: return {kMinCycle, kMaxCycle, false, "s", "10 kHz to 10 Hz"};
    case Range::mass: return {0, kMaxMass, true, "kg", nullptr};
    case Range::load: return {0, kMaxMass, false, "kg", nullptr};
    case Range::distance: return {0, kMaxLength, false, "m", cell};
    case Range::max_move: return {kMinMaxMove, kMaxMaxMove, false, "m", nullptr};
    case Range::planning_time: return {0, kMaxPlanningTime, true, "s", nullptr};
    case Range::angle: return {-kMaxAngle, kMaxAngle, false, "rad", "two turns either way", "-4 pi", "4 pi"};
    case Range::angle_deg: return {-kMaxAngleDeg, kMaxAngleDeg, false, "deg", "two turns either way"};
    case Range::scale: return {0, kMaxScale, true, nullptr, nullptr};
    case Range::following_error: return {0, kMaxFollowingError, true, nullptr, "rad or m", nullptr, "pi"};
    case Range::force: return {0, kMaxForce, true, "N", nullptr};  // 0 N holds nothing
    case Range::joint_velocity: return {kMinJointVelocity, kMaxJointVelocity, false, nullptr, "rad or m per s"};
    case Range::joint_acceleration: return {0, kMaxJointAcceleration, true, nullptr, "rad or m per s^2"};
    case Range::joint_jerk: return {0, kMaxJointJerk, true, nullptr, "rad or m per s^3"};
    case Range::speed: return {kMinSpeed, 1, false, nullptr, "a fraction of the robot's limits, 0.1 % to 100 %"};
    case Range::io_channel: return {0, kMaxIoChannel, false, nullptr, "a digital channel's number"};
    case Range::any:
    case Range::positive:
    case Range::non_negative:
    case Range::unit_interval:
      break;  // said and checked by range_text and in_range themselves
  }
  return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), false, nullptr, nullptr};
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v == std::floor(v) && std::abs(v) < 1e15 ? "%.0f" : "%g", v);
  return buf;
}

std::string range_text(Range range) {
  switch (range) {
    case Range::any: return "finite";
    case Range::positive: return "> 0";
    case Range::non_negative: return ">= 0";
    case Range::unit_interval: return "in (0, 1]";
    default: break;
  }
  const Bounded b = bounds_of(range);
  std::string text = cat(b.lo == -b.hi ? "within " : "in ", b.open_lo ? "(" : "[",
                         b.lo_text ? b.lo_text : number_text(b.lo), ", ", b.hi_text ? b.hi_text : number_text(b.hi), "]");
  if (b.unit) text = cat(text, " ", b.unit);
  if (b.note) text = cat(text, " (", b.note, ")");
  return text;
}

bool in_range(double v, Range range) {
  switch (range) {
    case Range::any: return true;
    case Range::positive: return v > 0;
    case Range::non_negative: return v >= 0;
    case Range::unit_interval: return v > 0 && v <= 1;
    default: break;
  }
  const Bounded b = bounds_of(range);
  return (b.open_lo ? v > b.lo : v >= b.lo) && v <= b.hi;
}

}  // namespace

// Members assigned one by one: brace-initialised temporaries here make GCC 12 report a false
// -Wmaybe-uninitialized.
SourceLocation Diagnostics::whole_file() const {
  SourceLocation where;
  where.file = file_;
  return where;
}

SourceLocation Diagnostics::at(const YAML::Mark& mark) const {
  SourceLocation where = whole_file();
  if (mark.is_null()) return where;
  where.line = mark.line + 1;
  where.column = mark.column + 1;
  return where;
}

void Diagnostics::final_error(SourceLocation where, std::string message) {
  Diagnostic& d = list_.emplace_back();
  d.where = std::move(where);
  d.message = std::move(message);
}

void Diagnostics::error(SourceLocation where, std::string message) {
  final_error(std::move(where), std::move(message));
  if (list_.size() >= kMaxErrors) {
    final_error(whole_file(), cat("too many errors (", std::to_string(kMaxErrors), "), stopping"));
    throw TooManyErrors{};
  }
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return quoted(shortened(node.Scalar()));
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "?";
}

std::string quoted(std::string_view name) { return cat("'", printable(name), "'"); }

std::string join(const std::vector<std::string_view>& words) {
  std::string s;
  for (std::string_view w : words) {
    if (!s.empty()) s += ", ";
    s += w;
  }
  return s;
}

std::optional<double> read_number(Diagnostics& diagnostics, const YAML::Node& value, const SourceLocation& where,
                                  const std::string& subject, Range range) {
  double v = 0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, v)) {
    diagnostics.error(where, cat(subject, " must be a number, got ", describe(value)));
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    diagnostics.error(where, cat(subject, " must be a finite number, got ", shortened(value.Scalar())));
    return std::nullopt;
  }
  if (!in_range(v, range)) {
    diagnostics.error(where, cat(subject, " must be ", range_text(range), ", got ", shortened(value.Scalar())));
    return std::nullopt;
  }
  return v;
}

MapReader::MapReader(Diagnostics& diagnostics, const YAML::Node& node, SourceLocation where, std::string what,
                     std::vector<std::string_view> allowed)
    : MapReader(diagnostics, node, std::move(where), std::move(what), &allowed) {}

MapReader::MapReader(Diagnostics& diagnostics, const YAML::Node& node, SourceLocation where, std::string what, AnyKeys)
    : MapReader(diagnostics, node, std::move(where), std::move(what), nullptr) {}

MapReader::MapReader(Diagnostics& diagnostics, const YAML::Node& node, SourceLocation where, std::string what,
                     const std::vector<std::string_view>* allowed)
    : diagnostics_(&diagnostics), what_(std::move(what)), where_(std::move(where)) {
  if (!node.IsMap()) {
    diagnostics.error(where_, cat(what_, " must be a mapping, got ", describe(node)));
    return;
  }
  is_map_ = true;
  for (const auto& kv : node) {
    const YAML::Node& key = kv.first;
    if (!key.IsScalar()) {
      diagnostics.error(diagnostics.at(key), cat("keys of ", what_, " must be names, got ", describe(key)));
      continue;
    }
    const std::string& name = key.Scalar();
    if (const Entry* first = entry(name)) {
      diagnostics.error(diagnostics.at(key), cat("key ", quoted(name), " appears twice in ", what_, " (first at ",
                                                 diagnostics.at(first->key_node).to_string(), ")"));
      continue;
    }
    bool known = !allowed;
    if (allowed)
      for (std::string_view a : *allowed) known = known || a == name;
    if (!known) {
      diagnostics.error(diagnostics.at(key),
                        cat("unknown key ", quoted(name), " in ", what_, " (expected one of: ", join(*allowed), ")"));
      continue;
    }
    entries_.push_back({name, key, kv.second});
  }
}

const MapReader::Entry* MapReader::entry(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

std::vector<std::string_view> MapReader::keys() const {
  std::vector<std::string_view> out;
  for (const Entry& e : entries_) out.push_back(e.key);
  return out;
}

const YAML::Node* MapReader::find(std::string_view key) const {
  const Entry* e = entry(key);
  return e ? &e->value : nullptr;
}

SourceLocation MapReader::value_where(std::string_view key) const {
  const Entry* e = entry(key);
  if (!e) return where_;
  return diagnostics_->at(e->value.IsNull() ? e->key_node : e->value);
}

std::string MapReader::subject(std::string_view key) const { return cat(quoted(key), " of ", what_); }

bool MapReader::require(std::string_view key) const {
  if (!is_map_) return false;
  if (has(key)) return true;
  diagnostics_->error(where_, cat(what_, " has no ", quoted(key)));
  return false;
}

bool MapReader::exclusive(std::string_view a, std::string_view b) const {
  if (!has(a) || !has(b)) return true;
  diagnostics_->error(value_where(b), cat(what_, " has both ", quoted(a), " and ", quoted(b), " (give one)"));
  return false;
}

std::optional<std::string> MapReader::string(std::string_view key) const {
  const YAML::Node* value = find(key);
  if (!value) return std::nullopt;
  if (!value->IsScalar()) {
    diagnostics_->error(value_where(key), cat(subject(key), " must be a string, got ", describe(*value)));
    return std::nullopt;
  }
  // Names, references and paths are read by a person in messages and outputs: printable text.
  if (auto why = name_text_problem(value->Scalar(), key == "description")) {
    // A mapping's `name` is in its subject already ("'name' of robot 'r\t1'").
    const std::string shown = key == "name" ? "" : cat(" ", quoted(shortened(value->Scalar())));
    diagnostics_->error(value_where(key), cat(subject(key), shown, " ", *why));
    return std::nullopt;
  }
  return value->Scalar();
}

std::optional<double> MapReader::number(std::string_view key, Range range) const {
  const YAML::Node* value = find(key);
  if (!value) return std::nullopt;
  return read_number(*diagnostics_, *value, value_where(key), subject(key), range);
}

std::optional<std::vector<double>> MapReader::numbers(std::string_view key, Range range) const {
  const YAML::Node* value = find(key);
  if (!value) return std::nullopt;
  if (!value->IsSequence()) {
    diagnostics_->error(value_where(key), cat(subject(key), " must be a list of numbers, got ", describe(*value)));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  std::size_t i = 0;
  for (const YAML::Node& item : *value) {
    const std::string item_subject = cat(quoted(cat(key, "[", std::to_string(i++), "]")), " of ", what_);
    const std::optional<double> v = read_number(*diagnostics_, item, diagnostics_->at(item), item_subject, range);
    if (v) out.push_back(*v);
    ok = ok && v.has_value();
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Eigen::Vector3d> MapReader::vector3(std::string_view key, Range range) const {
  const YAML::Node* value = find(key);
  if (!value) return std::nullopt;
  if (!value->IsSequence() || value->size() != 3) {
    std::string got = value->IsSequence() ? cat("a list of ", std::to_string(value->size())) : describe(*value);
    diagnostics_->error(value_where(key), cat(subject(key), " must be a list of 3 numbers, got ", got));
    return std::nullopt;
  }
  Eigen::Vector3d out;
  bool ok = true;
  Eigen::Index i = 0;
  for (const YAML::Node& item : *value) {
    const std::string item_subject = cat(quoted(cat(key, "[", std::to_string(i), "]")), " of ", what_);
    const std::optional<double> v = read_number(*diagnostics_, item, diagnostics_->at(item), item_subject, range);
    if (v) out[i] = *v;
    ok = ok && v.has_value();
    ++i;
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::vector<YAML::Node>> MapReader::list(std::string_view key) const {
  const YAML::Node* value = find(key);
  if (!value) return std::nullopt;
  if (value->IsNull()) return std::vector<YAML::Node>{};
  if (!value->IsSequence()) {
    diagnostics_->error(value_where(key), cat(subject(key), " must be a list, got ", describe(*value)));
    return std::nullopt;
  }
  std::vector<YAML::Node> items;
  for (const YAML::Node& item : *value) items.push_back(item);
  return items;
}

std::string element_label(const YAML::Node& node, std::string_view kind, std::size_t index) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (kv.first.IsScalar() && kv.first.Scalar() == "name" && kv.second.IsScalar() && !kv.second.Scalar().empty())
        return cat(kind, " ", quoted(shortened(kv.second.Scalar())));
    }
  }
  return cat(kind, " at index ", std::to_string(index));
}

}  // namespace centric::scene::detail
