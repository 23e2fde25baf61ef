#include "centric/trace_reader.hpp"

#include "centric/error.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <map>

namespace centric::app {
namespace {

constexpr std::array<const char*, 7> kPose{"x", "y", "z", "qw", "qx", "qy", "qz"};
constexpr std::string_view kPassing = "# bodies that come and go (the timeline's): ";
constexpr const char* kBadHeader = "the header is not t, the joints, then body,x,y,z,qw,qx,qy,qz,present";
constexpr std::size_t kGroup = 9;  // body, seven pose values, present

// One CSV record of `line` (RFC 4180 quoting; a record does not span lines here: the writer
// turns line breaks in names into quoted fields only in the header, which names never need).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += line[++i];
      else if (c == '"') quoted = false;
      else fields.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

struct Reader {
  const std::string& source;
  std::size_t line_no = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(source + ":" + std::to_string(line_no) + ": " + what);
  }
  double number(const std::string& field) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (ec != std::errc() || end != field.data() + field.size()) fail("not a number: '" + field + "'");
    return v;
  }
};

// A body's columns in the table: the first of its seven pose columns, and its present column.
struct BodyColumns {
  std::size_t pose = 0;
  std::ptrdiff_t present = -1;
};

}  // namespace

const std::vector<double>& TraceTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return values[i];
  throw Error("trace.csv: no column '" + std::string(name) + "'");
}

namespace {

// Fills a table row by row: the joints' columns from the header, a body's seven (and present)
// columns where it first appears, every column carried on where a row leaves it out.
struct Expander {
  Reader& r;
  TraceTable table;
  std::vector<std::string> passing;  // the timeline's bodies, from the comment line
  std::map<std::string, BodyColumns> bodies;
  std::size_t joints = 0;  // columns before the body groups, t included
  bool header = false;

  void comment(const std::string& line) {
    if (line.rfind(kPassing, 0) != 0) return;
    const std::string names = line.substr(kPassing.size());
    for (std::size_t at = 0; names != "none" && at <= names.size();) {
      const std::size_t end = std::min(names.find("; ", at), names.size());
      passing.push_back(names.substr(at, end - at));
      at = end + 2;
    }
  }

  void header_row(const std::vector<std::string>& fields) {
    header = true;
    while (joints < fields.size() && fields[joints] != "body") ++joints;
    if (fields.empty() || fields[0] != "t" || fields.size() != joints + kGroup) r.fail(kBadHeader);
    table.columns.assign(fields.begin(), fields.begin() + static_cast<std::ptrdiff_t>(joints));
    table.values.resize(joints);
  }

  const BodyColumns& columns_of(const std::string& name, std::size_t row) {
    if (const auto it = bodies.find(name); it != bodies.end()) return it->second;
    if (row > 0) r.fail("body '" + name + "' first appears after the first row");
    BodyColumns cols{table.columns.size(), -1};
    for (const char* p : kPose) table.columns.push_back(name + "." + p);
    if (std::find(passing.begin(), passing.end(), name) != passing.end()) {
      cols.present = static_cast<std::ptrdiff_t>(table.columns.size());
      table.columns.push_back(name + ".present");
    }
    table.values.resize(table.columns.size());
    return bodies.emplace(name, cols).first->second;
  }

  void row(const std::vector<std::string>& fields) {
    if (fields.size() < joints || (fields.size() - joints) % kGroup != 0)
      r.fail("a row has " + std::to_string(fields.size()) + " fields: not the " + std::to_string(joints) +
             " of the joints and groups of 9 per body");
    const std::size_t n = table.rows();
    for (std::size_t c = 0; c < joints; ++c) table.values[c].push_back(r.number(fields[c]));
    for (std::size_t g = joints; g < fields.size(); g += kGroup) {
      const BodyColumns& cols = columns_of(fields[g], n);
      for (std::size_t k = 0; k < kPose.size(); ++k) {
        std::vector<double>& v = table.values[cols.pose + k];
        if (v.size() > n) r.fail("body '" + fields[g] + "' twice in one row");
        v.push_back(r.number(fields[g + 1 + k]));
      }
      if (cols.present >= 0) table.values[static_cast<std::size_t>(cols.present)].push_back(r.number(fields[g + 8]));
    }
    // The bodies this row leaves out are where they were.
    for (std::vector<double>& v : table.values)
      if (v.size() == n) v.push_back(v.back());
  }
};

}  // namespace

TraceTable read_trace_csv(std::istream& in, const std::string& source) {
  Reader r{source};
  Expander e{r, {}, {}, {}, 0, false};
  for (std::string line; std::getline(in, line);) {
    ++r.line_no;
    e.comment(line);
    if (line.empty() || line[0] == '#') continue;
    if (!e.header) e.header_row(split(line));
    else e.row(split(line));
  }
  if (!e.header) r.fail(kBadHeader);
  return std::move(e.table);
}

TraceTable read_trace_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "'");
  return read_trace_csv(in, path);
}

}  // namespace centric::app
