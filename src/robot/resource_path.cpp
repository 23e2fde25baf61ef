#include "centric/robot/resource_path.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace centric {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPackage = "package://";
constexpr std::string_view kFile = "file://";

// The <name> a package.xml declares, or empty.
std::string package_xml_name(const fs::path& folder) {
  std::ifstream in(folder / "package.xml");
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  const auto open = xml.find("<name>");
  const auto close = xml.find("</name>", open == std::string::npos ? 0 : open);
  if (open == std::string::npos || close == std::string::npos) return {};
  std::string name = xml.substr(open + 6, close - open - 6);
  const auto first = name.find_first_not_of(" \t\r\n");
  const auto last = name.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : name.substr(first, last - first + 1);
}

std::vector<std::string> split_path_list(const char* value) {
  std::vector<std::string> out;
  if (!value) return out;
  std::stringstream in(value);
  for (std::string item; std::getline(in, item, ':');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// Folders that may be package `name`, in lookup order.
std::vector<fs::path> package_folders(const std::string& name, const ResourceLookup& lookup) {
  std::vector<fs::path> out;
  if (auto it = lookup.package_paths.find(name); it != lookup.package_paths.end()) out.emplace_back(it->second);
  std::error_code ec;
  const fs::path start = fs::absolute(lookup.description_folder, ec);
  for (fs::path p = start; !p.empty(); p = p.parent_path()) {
    if (p.filename() == name || package_xml_name(p) == name) out.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (const std::string& entry : split_path_list(std::getenv("ROS_PACKAGE_PATH"))) {
    out.push_back(fs::path(entry) / name);
    if (fs::path(entry).filename() == name) out.emplace_back(entry);
  }
  for (const std::string& prefix : split_path_list(std::getenv("AMENT_PREFIX_PATH")))
    out.push_back(fs::path(prefix) / "share" / name);
  return out;
}

}  // namespace

std::vector<std::string> resource_candidates(const std::string& uri, const ResourceLookup& lookup) {
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    std::vector<std::string> out;
    for (const fs::path& folder : package_folders(package, lookup)) out.push_back((folder / inside).lexically_normal().string());
    return out;
  }
  const std::string path = uri.rfind(kFile, 0) == 0 ? uri.substr(kFile.size()) : uri;
  if (fs::path(path).is_absolute()) return {path};
  return {(lookup.description_folder / path).lexically_normal().string()};
}

std::string why_not_a_regular_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec == std::errc::too_many_symbolic_link_levels) return "a symlink loop (its symbolic links lead back to each other)";
  if (ec == std::errc::no_such_file_or_directory || st.type() == fs::file_type::not_found) return "no such file";
  if (ec) return ec.message();
  switch (st.type()) {
    case fs::file_type::regular: return {};
    case fs::file_type::directory: return "a folder, not a regular file";
    case fs::file_type::fifo: return "a FIFO, not a regular file";
    case fs::file_type::block: return "a block device, not a regular file";
    case fs::file_type::character: return "a character device, not a regular file";
    case fs::file_type::socket: return "a socket, not a regular file";
    default: return "not a regular file";
  }
}

std::string resolve_resource(const std::string& uri, const ResourceLookup& lookup) {
  if (uri.empty()) throw ModelError("a mesh has an empty file name");
  if (uri == kFile) throw ModelError("mesh 'file://' has an empty path (nothing after file://)");
  if (uri.rfind(kPackage, 0) == 0 && (uri.size() == kPackage.size() || uri[kPackage.size()] == '/'))
    throw ModelError("mesh '" + uri + "' names no package (package://<package>/<path>)");
  const std::vector<std::string> candidates = resource_candidates(uri, lookup);
  // Found: the first regular file. Else the first candidate there but unusable is named.
  std::string unusable;
  for (const std::string& c : candidates) {
    const std::string why = why_not_a_regular_file(c);
    if (why.empty()) return c;
    if (unusable.empty() && why != "no such file") unusable = c + ": " + why;
  }
  std::string msg = "mesh '" + uri + "' " + (unusable.empty() ? "not found" : "cannot be read: " + unusable);
  if (uri.rfind(kPackage, 0) == 0 && candidates.empty())
    msg += " (no folder of its package is known: give the package's folder in package_paths)";
  if (unusable.empty() || candidates.size() > 1)
    for (std::size_t i = 0; i < candidates.size(); ++i) msg += (i == 0 ? "; tried " : ", ") + candidates[i];
  throw ModelError(msg);
}

}  // namespace centric
