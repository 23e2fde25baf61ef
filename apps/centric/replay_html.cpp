#include "centric/replay_html.hpp"

#include <nlohmann/json.hpp>

#include "centric/error.hpp"
#include "centric/output_file.hpp"
#include "centric/replay_assets.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>
#include <type_traits>

namespace centric::app {
namespace {

using nlohmann::json;

const char* shape_type_name(ShapeSample::Type type) {
  switch (type) {
    case ShapeSample::Type::box: return "box";
    case ShapeSample::Type::cylinder: return "cylinder";
    case ShapeSample::Type::sphere: return "sphere";
    case ShapeSample::Type::capsule: return "capsule";
    case ShapeSample::Type::mesh: return "mesh";
  }
  return "box";
}

// The recording's JSON written as it is read, without building it whole in memory first: a long
// run's replay holds millions of numbers. Strings go through nlohmann (escaping, bad UTF-8
// replaced); "<" inside them becomes \u003c, so the text can sit in a <script> element.
class JsonOut {
 public:
  explicit JsonOut(std::ostream& out) : out_(out) {}
  JsonOut& raw(std::string_view text) {
    out_.write(text.data(), static_cast<std::streamsize>(text.size()));
    return *this;
  }
  JsonOut& key(std::string_view name) { return raw("\"").raw(name).raw("\":"); }
  JsonOut& string(const std::string& text) {
    const std::string quoted = json(text).dump(-1, ' ', false, json::error_handler_t::replace);
    for (std::size_t at = 0, next; at < quoted.size(); at = next + 1) {
      next = std::min(quoted.find('<', at), quoted.size());
      raw(std::string_view(quoted).substr(at, next - at));
      if (next < quoted.size()) raw("\\u003c");
    }
    return *this;
  }
  // Shortest text that reads back as the same double; non-finite (an unbounded limit): null.
  JsonOut& number(double v) {
    if (!std::isfinite(v)) return raw("null");
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return raw(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
  }
  JsonOut& number(long long v) { return raw(std::to_string(v)); }
  template <class Range, class Each>
  JsonOut& array(const Range& range, Each each) {
    raw("[");
    bool first = true;
    for (const auto& v : range) {
      if (!first) raw(",");
      first = false;
      each(v);
    }
    return raw("]");
  }
  template <class Range>
  JsonOut& numbers(const Range& range) {
    return array(range, [&](auto v) {
      if constexpr (std::is_floating_point_v<decltype(v)>) number(static_cast<double>(v));
      else number(static_cast<long long>(v));
    });
  }

 private:
  std::ostream& out_;
};

// `joint(k)`: the robot's joint k with its samples.
template <class JointAt>
void robot_json(JsonOut& o, const RobotTrack& robot, JointAt joint) {
  o.raw("{").key("name").string(robot.name).raw(",").key("model").string(robot.model).raw(",").key("joints");
  o.array(robot.joints, [&](const JointTrack& layout) {
    const auto& j = joint(static_cast<std::size_t>(&layout - robot.joints.data()));
    o.raw("{").key("name").string(j.name).raw(",").key("lower").number(j.lower).raw(",").key("upper").number(j.upper);
    o.raw(",").key("max_velocity").number(j.max_velocity).raw(",").key("max_acceleration").number(j.max_acceleration);
    o.raw(",").key("q").numbers(j.q).raw(",").key("qd").numbers(j.qd).raw(",").key("qdd").numbers(j.qdd).raw("}");
  });
  o.raw(",").key("chain").numbers(robot.chain).raw("}");
}

void body_json(JsonOut& o, const BodyTrack& body) {
  o.raw("{").key("name").string(body.name).raw(",").key("kind").string(body.kind);
  o.raw(",").key("fixed").raw(body.fixed ? "true" : "false").raw(",").key("shapes");
  o.array(body.shapes, [&](const ShapeSample& s) {
    o.raw("{").key("type").string(shape_type_name(s.type)).raw(",").key("size").numbers(s.size);
    o.raw(",").key("pose").numbers(s.pose);
    if (s.type == ShapeSample::Type::mesh) o.raw(",").key("mesh").number(static_cast<long long>(s.mesh));
    o.raw("}");
  });
  o.raw(",").key("poses").array(body.poses, [&](const PoseSample& p) { o.numbers(p); });
  if (!body.at.empty()) o.raw(",").key("at").numbers(body.at);
  if (!body.present.empty()) o.raw(",").key("present").numbers(body.present);
  o.raw("}");
}

// `tracks` (if given) holds the samples of `r`'s tracks: each is asked for as it is written.
void write_replay_json(const Recording& r, const ReplayTracks* tracks, std::ostream& out) {
  JsonOut o(out);
  o.raw("{").key("scene").string(r.scene).raw(",").key("cycle").number(r.cycle);
  o.raw(",").key("decimation").number(static_cast<long long>(r.decimation)).raw(",").key("t");
  o.numbers(tracks ? tracks->times() : r.t);
  o.raw(",").key("robots").array(r.robots, [&](const RobotTrack& robot) {
    const auto index = static_cast<std::size_t>(&robot - r.robots.data());
    if (tracks) robot_json(o, robot, [&](std::size_t j) { return tracks->joint(index, j); });
    else robot_json(o, robot, [&](std::size_t j) -> const JointTrack& { return robot.joints[j]; });
  });
  o.raw(",").key("bodies").array(r.bodies, [&](const BodyTrack& body) {
    body_json(o, tracks ? tracks->body(static_cast<std::size_t>(&body - r.bodies.data())) : body);
  });
  o.raw(",").key("meshes").array(r.meshes, [&](const MeshSample& m) {
    o.raw("{").key("vertices").numbers(m.vertices).raw(",").key("triangles").numbers(m.triangles).raw("}");
  });
  o.raw(",").key("commands").array(r.commands, [&](const std::string& c) { o.string(c); });
  o.raw(",").key("command_at").numbers(tracks ? tracks->command_at() : r.command_at).raw("}");
}

/// Writes the template with its @@NAME@@ placeholders filled, in one pass, so text put in is
/// never rescanned (a body named "@@x@@" stays as it is).
void fill_template(std::ostream& out, const std::string& page, const std::string& css, const std::string& js,
                   const std::string& three, const Recording& recording, const ReplayTracks* tracks) {
  std::size_t pos = 0;
  const auto put = [&](const std::string& text) { out.write(text.data(), static_cast<std::streamsize>(text.size())); };
  while (true) {
    const std::size_t open = page.find("@@", pos);
    const std::size_t close = open == std::string::npos ? open : page.find("@@", open + 2);
    if (close == std::string::npos) break;
    out.write(page.data() + pos, static_cast<std::streamsize>(open - pos));
    const std::string key = page.substr(open + 2, close - open - 2);
    if (key == "REPLAY_CSS") put(css);
    else if (key == "REPLAY_JS") put(js);
    else if (key == "THREE_SRC") put(three);
    else if (key == "RECORDING_JSON") write_replay_json(recording, tracks, out);
    else {
      std::string what = "replay.html template: unknown placeholder @@";
      what += key;
      what += "@@";
      throw Error(what);
    }
    pos = close + 2;
  }
  out.write(page.data() + pos, static_cast<std::streamsize>(page.size() - pos));
}

}  // namespace

std::string replay_json(const Recording& r) {
  std::ostringstream out;
  write_replay_json(r, nullptr, out);
  return std::move(out).str();
}

std::string escape_script_text(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] != '<') continue;
    std::size_t j = i + 1;
    while (j < text.size() && text[j] == '\\') ++j;
    if (j < text.size() && (text[j] == '/' || text[j] == '!')) out += '\\';
  }
  return out;
}

namespace {

void write_page(const Recording& recording, const ReplayTracks* tracks, const std::string& path) {
  // In the JSON "<" only occurs inside strings, where it is written \u003c: no "</script" or
  // "<!--" can end or confuse the <script type="application/json"> element, and the text stays
  // plain JSON.
  const std::string three = escape_script_text(detail::three_module_js());
  write_output_file(path, "replay.html", [&](std::ostream& out) {
    fill_template(out, detail::replay_template_html(), detail::replay_css(), detail::replay_js(), three, recording,
                  tracks);
  });
}

}  // namespace

void write_replay_html(const Recording& recording, const std::string& path) { write_page(recording, nullptr, path); }

void write_replay_html(const Recording& layout, const ReplayTracks& tracks, const std::string& path) {
  write_page(layout, &tracks, path);
}

}  // namespace centric::app
