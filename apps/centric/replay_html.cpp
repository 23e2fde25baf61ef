#include "centric/replay_html.hpp"

#include <nlohmann/json.hpp>

#include "centric/error.hpp"
#include "centric/output_file.hpp"
#include "centric/replay_assets.hpp"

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

json robot_json(const RobotTrack& robot) {
  json joints = json::array();
  for (const JointTrack& j : robot.joints) {
    // nlohmann writes non-finite doubles (an unbounded limit) as null.
    joints.push_back({{"name", j.name}, {"lower", j.lower}, {"upper", j.upper},
                      {"max_velocity", j.max_velocity}, {"max_acceleration", j.max_acceleration},
                      {"q", j.q}, {"qd", j.qd}, {"qdd", j.qdd}});
  }
  return {{"name", robot.name}, {"model", robot.model}, {"joints", joints}, {"chain", robot.chain}};
}

json body_json(const BodyTrack& body) {
  json shapes = json::array();
  for (const ShapeSample& s : body.shapes) {
    json shape{{"type", shape_type_name(s.type)}, {"size", s.size}, {"pose", s.pose}};
    if (s.type == ShapeSample::Type::mesh) shape["mesh"] = s.mesh;
    shapes.push_back(std::move(shape));
  }
  json out{{"name", body.name}, {"kind", body.kind}, {"fixed", body.fixed}, {"shapes", shapes}, {"poses", body.poses}};
  if (!body.present.empty()) out["present"] = std::vector<int>(body.present.begin(), body.present.end());
  return out;
}

/// Fills the template's @@NAME@@ placeholders in one pass, so text put in is never rescanned
/// (a body named "@@x@@" stays as it is).
std::string fill_template(const std::string& page, const std::string& css, const std::string& js,
                          const std::string& three, const std::string& recording) {
  std::string out;
  out.reserve(page.size() + css.size() + js.size() + three.size() + recording.size());
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = page.find("@@", pos);
    const std::size_t close = open == std::string::npos ? open : page.find("@@", open + 2);
    if (close == std::string::npos) break;
    out.append(page, pos, open - pos);
    const std::string key = page.substr(open + 2, close - open - 2);
    if (key == "REPLAY_CSS") out += css;
    else if (key == "REPLAY_JS") out += js;
    else if (key == "THREE_SRC") out += three;
    else if (key == "RECORDING_JSON") out += recording;
    else {
      std::string what = "replay.html template: unknown placeholder @@";
      what += key;
      what += "@@";
      throw Error(what);
    }
    pos = close + 2;
  }
  out.append(page, pos, std::string::npos);
  return out;
}

}  // namespace

std::string replay_json(const Recording& r) {
  json robots = json::array();
  for (const RobotTrack& robot : r.robots) robots.push_back(robot_json(robot));
  json bodies = json::array();
  for (const BodyTrack& body : r.bodies) bodies.push_back(body_json(body));
  json meshes = json::array();
  for (const MeshSample& m : r.meshes) meshes.push_back({{"vertices", m.vertices}, {"triangles", m.triangles}});
  const json doc = {{"scene", r.scene}, {"cycle", r.cycle}, {"decimation", r.decimation},
                    {"t", r.t}, {"robots", robots}, {"bodies", bodies}, {"meshes", meshes},
                    {"commands", r.commands}, {"command_at", r.command_at}};
  // Bad UTF-8 in a name must not stop the outputs of a finished run: replace it.
  return doc.dump(-1, ' ', false, json::error_handler_t::replace);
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

void write_replay_html(const Recording& recording, const std::string& path) {
  // In JSON "<" only occurs inside strings, where \u003c means the same: no "</script" or
  // "<!--" can end or confuse the <script type="application/json"> element, and the text stays
  // plain JSON.
  std::string data;
  for (const char c : replay_json(recording)) {
    if (c == '<') data += "\\u003c";
    else data += c;
  }
  const std::string page =
      fill_template(detail::replay_template_html(), detail::replay_css(), detail::replay_js(),
                    escape_script_text(detail::three_module_js()), data);

  write_output_file(path, "replay.html",
                    [&](std::ostream& out) { out.write(page.data(), static_cast<std::streamsize>(page.size())); });
}

}  // namespace centric::app
