// replay_json / write_replay_html: the page carries the run's numbers exactly, fetches nothing,
// and nothing inlined into it (three.js, names in the recording) can end a <script> early.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>

#include "app/browser/synthetic_recording.hpp"
#include "centric/error.hpp"
#include "centric/replay_assets.hpp"
#include "centric/replay_html.hpp"

namespace centric::app {
namespace {

using nlohmann::json;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::regex& pattern) {
  return static_cast<std::size_t>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), pattern), std::sregex_iterator()));
}

// The text of the element <script ... id="ID"> in page.
std::string script_text(const std::string& page, const std::string& id) {
  std::string open = "id=\"";
  open += id;
  open += "\">";
  const std::size_t begin = page.find(open);
  if (begin == std::string::npos) return {};
  const std::size_t from = begin + open.size();
  return page.substr(from, page.find("</script>", from) - from);
}

// What replay.js does to read a <script type="text/plain"> back (unescapeScriptText).
const char* const kUnescapePattern = R"(<(\\*)\\([/!]))";
std::string unescape_script_text(const std::string& text) {
  return std::regex_replace(text, std::regex(kUnescapePattern), "<$1$2");
}

class ReplayPage : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = "centric_replay_html_test_";
    name += ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const Recording& r) {
    const auto path = dir_ / "replay.html";
    write_replay_html(r, path.string());
    return read_file(path);
  }
  std::filesystem::path dir_;
};

TEST(ReplayJson, CarriesEveryNumberExactly) {
  const Recording r = testing::synthetic_recording();
  const json j = json::parse(replay_json(r));

  EXPECT_EQ(j["scene"], r.scene);
  EXPECT_EQ(j["cycle"].get<double>(), r.cycle);
  EXPECT_EQ(j["decimation"], r.decimation);
  EXPECT_EQ(j["t"].get<std::vector<double>>(), r.t);
  EXPECT_EQ(j["commands"].get<std::vector<std::string>>(), r.commands);
  EXPECT_EQ(j["command_at"].get<std::vector<int>>(), r.command_at);

  ASSERT_EQ(j["robots"].size(), r.robots.size());
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const RobotTrack& robot = r.robots[i];
    const json& jr = j["robots"][i];
    EXPECT_EQ(jr["name"], robot.name);
    EXPECT_EQ(jr["model"], robot.model);
    EXPECT_EQ(jr["chain"].get<std::vector<int>>(), robot.chain);
    ASSERT_EQ(jr["joints"].size(), robot.joints.size());
    for (std::size_t k = 0; k < robot.joints.size(); ++k) {
      const JointTrack& joint = robot.joints[k];
      const json& jj = jr["joints"][k];
      EXPECT_EQ(jj["name"], joint.name);
      EXPECT_EQ(jj["q"].get<std::vector<double>>(), joint.q);
      EXPECT_EQ(jj["qd"].get<std::vector<double>>(), joint.qd);
      EXPECT_EQ(jj["qdd"].get<std::vector<double>>(), joint.qdd);
      EXPECT_EQ(jj["lower"].get<double>(), joint.lower);
      EXPECT_EQ(jj["max_velocity"].get<double>(), joint.max_velocity);
      EXPECT_EQ(jj["max_acceleration"].get<double>(), joint.max_acceleration);
      // JSON has no infinity: an unbounded limit is null.
      if (std::isfinite(joint.upper)) EXPECT_EQ(jj["upper"].get<double>(), joint.upper);
      else EXPECT_TRUE(jj["upper"].is_null());
    }
  }

  ASSERT_EQ(j["bodies"].size(), r.bodies.size());
  for (std::size_t i = 0; i < r.bodies.size(); ++i) {
    const BodyTrack& body = r.bodies[i];
    const json& jb = j["bodies"][i];
    EXPECT_EQ(jb["name"], body.name);
    EXPECT_EQ(jb["kind"], body.kind);
    EXPECT_EQ(jb["fixed"], body.fixed);
    ASSERT_EQ(jb["poses"].size(), body.poses.size()) << body.name;
    for (std::size_t s = 0; s < body.poses.size(); ++s) {
      const auto pose = jb["poses"][s].get<PoseSample>();
      for (std::size_t c = 0; c < 7; ++c) ASSERT_NEAR(pose[c], body.poses[s][c], 1e-12) << body.name;
      EXPECT_EQ(pose, body.poses[s]) << body.name << " sample " << s;  // in fact bit for bit
    }
    // A body stored where it moved carries the sample of each pose.
    if (body.at.empty()) EXPECT_FALSE(jb.contains("at")) << body.name;
    else EXPECT_EQ(jb["at"].get<std::vector<std::uint32_t>>(), body.at) << body.name;
    ASSERT_EQ(jb["shapes"].size(), body.shapes.size());
    for (std::size_t s = 0; s < body.shapes.size(); ++s) {
      const json& js = jb["shapes"][s];
      const char* type = body.shapes[s].type == ShapeSample::Type::box        ? "box"
                         : body.shapes[s].type == ShapeSample::Type::cylinder ? "cylinder"
                                                                              : "sphere";
      EXPECT_EQ(js["type"], type);
      EXPECT_EQ(js["size"].get<std::vector<double>>(),
                std::vector<double>(body.shapes[s].size.begin(), body.shapes[s].size.end()));
      EXPECT_EQ(js["pose"].get<PoseSample>(), body.shapes[s].pose);
    }
  }
}

// The synthetic box1 rests until it is picked: stored at the first sample, then where it moved,
// and pose_at holds it in between.
TEST(ReplayJson, ABodyStoredWhereItMovedIsHeldWhereItRests) {
  const Recording r = testing::synthetic_recording();
  const BodyTrack& box1 = *std::find_if(r.bodies.begin(), r.bodies.end(), [](const BodyTrack& b) { return b.name == "box1"; });
  ASSERT_GE(box1.at.size(), 3u);
  EXPECT_LT(box1.poses.size(), r.t.size());
  EXPECT_EQ(box1.at[0], 0u);
  EXPECT_GT(box1.at[1], 1u);  // it rests from sample 0 until just before it moves
  EXPECT_EQ(box1.poses[1], box1.poses[0]);
  for (std::uint32_t i = 0; i < box1.at[1]; ++i) EXPECT_EQ(pose_at(box1, i), box1.poses[0]) << i;
  EXPECT_EQ(pose_at(box1, box1.at[2]), box1.poses[2]);
  EXPECT_EQ(pose_at(box1, r.t.size() - 1), box1.poses.back());
}

TEST(ReplayJson, EmptyRecordingIsValid) {
  const json j = json::parse(replay_json(Recording{}));
  EXPECT_TRUE(j["t"].empty());
  EXPECT_TRUE(j["bodies"].empty());
}

TEST_F(ReplayPage, IsSelfContained) {
  const std::string page = write(testing::synthetic_recording());
  EXPECT_EQ(count(page, std::regex(R"(<script[^>]*\ssrc\s*=)", std::regex::icase)), 0u);
  EXPECT_EQ(count(page, std::regex(R"(<link[^>]*href)", std::regex::icase)), 0u);
  EXPECT_EQ(count(page, std::regex(R"(\bimport\s*\(?\s*["']https?:)")), 0u);
  EXPECT_EQ(count(page, std::regex(R"(\bfrom\s*["']https?:)")), 0u);
  // The viewer's own code loads nothing (three.js has loaders, which the page never calls).
  EXPECT_EQ(detail::replay_js().find("fetch("), std::string::npos);
  EXPECT_EQ(detail::replay_js().find("http"), std::string::npos);
  EXPECT_EQ(page.find("@@"), std::string::npos) << "a template placeholder was left unfilled";
  // three.js itself is inside, in full.
  EXPECT_EQ(unescape_script_text(script_text(page, "three-src")), detail::three_module_js());
  EXPECT_NE(page.find(detail::replay_js()), std::string::npos);
}

TEST_F(ReplayPage, RecordingIsPlainJsonInThePage) {
  const Recording r = testing::synthetic_recording();
  const std::string page = write(r);
  EXPECT_EQ(json::parse(script_text(page, "recording")), json::parse(replay_json(r)));
}

TEST_F(ReplayPage, NothingInlinedEndsAScriptEarly) {
  Recording r = testing::synthetic_recording();
  const std::string evil = "</script><script>document.title='owned'</script><!--<script>";
  r.bodies[6].name = evil;
  r.commands[0] = "</SCRIPT>";
  const std::string page = write(r);
  // Every "</script" is the closing tag of one of the page's own three scripts.
  const std::regex open(R"(<script\b)", std::regex::icase), close(R"(</script)", std::regex::icase);
  EXPECT_EQ(count(page, open), 3u);
  EXPECT_EQ(count(page, close), 3u);
  EXPECT_EQ(page.find("<!--<script"), std::string::npos);
  const json j = json::parse(script_text(page, "recording"));
  EXPECT_EQ(j["bodies"][6]["name"], evil);
  EXPECT_EQ(j["commands"][0], "</SCRIPT>");
}

TEST(EscapeScriptText, NeverLeavesACloserAndReadsBack) {
  EXPECT_EQ(escape_script_text("a</script>b"), R"(a<\/script>b)");
  EXPECT_EQ(escape_script_text("<!--"), R"(<\!--)");
  EXPECT_EQ(escape_script_text(R"(<\/x)"), R"(<\\/x)");  // one already there gets one more
  EXPECT_EQ(escape_script_text("a < b"), "a < b");
  // Random strings over the characters that matter: no "<" is ever followed by "/" or "!",
  // and the page's reading-back gives the original.
  std::mt19937 rng(7);
  const std::string alphabet = "<\\/!sS-x";
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text;
    const int length = static_cast<int>(rng() % 12);
    for (int i = 0; i < length; ++i) text += alphabet[rng() % alphabet.size()];
    const std::string escaped = escape_script_text(text);
    EXPECT_EQ(escaped.find("</"), std::string::npos) << text;
    EXPECT_EQ(escaped.find("<!"), std::string::npos) << text;
    EXPECT_EQ(unescape_script_text(escaped), text) << text;
  }
}

TEST(EscapeScriptText, PageUsesTheSameReadingBack) {
  // The C++ mirror above must stay the page's: replay.js carries this exact regex literal.
  std::string literal = "/";
  literal += kUnescapePattern;
  literal += "/g, '<$1$2'";
  EXPECT_NE(detail::replay_js().find(literal), std::string::npos) << literal;
}

TEST_F(ReplayPage, UnwritablePathThrowsNamingIt) {
  const std::string path = (dir_ / "no-such-dir" / "replay.html").string();
  try {
    write_replay_html(testing::synthetic_recording(), path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_replay_html(Recording{}, dir_.string()), Error);  // a directory
}

}  // namespace
}  // namespace centric::app
