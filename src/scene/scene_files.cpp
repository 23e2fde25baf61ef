#include "scene/scene_files.hpp"

#include "centric/scene/scene_limits.hpp"
#include "internal/concat.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace centric::scene::detail {

using internal::cat;

namespace {

namespace fs = std::filesystem;

const char* kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a folder, ";
    case fs::file_type::character: return "a character device, ";
    case fs::file_type::block: return "a block device, ";
    case fs::file_type::fifo: return "a FIFO, ";
    case fs::file_type::socket: return "a socket, ";
    default: return "";
  }
}

std::string size_text(std::uintmax_t bytes) {
  return cat(std::to_string(bytes), " bytes (", std::to_string(bytes >> 20), " MiB)");
}

std::string over_limit(std::uintmax_t size, std::uintmax_t max_bytes) {
  return cat("larger than the limit of ", size_text(max_bytes), ": ", std::to_string(size), " bytes");
}

void check_mesh(const MeshFileDescription& mesh, const std::string& owner, Problems& problems) {
  if (mesh.file.empty()) return;
  if (auto why = file_refusal(mesh.resolved, kMaxMeshFileBytes))
    problems.add(mesh.where, cat("'file' of 'mesh' of ", owner, ": '", mesh.file, "' is ", *why));
}

void check_shapes(const std::vector<ShapeDescription>& shapes, const std::string& owner, Problems& problems) {
  for (const ShapeDescription& s : shapes)
    if (s.type == ShapeDescription::Type::mesh) check_mesh(s.mesh, owner, problems);
}

}  // namespace

std::optional<std::string> file_refusal(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows symbolic links
  if (ec == std::errc::too_many_symbolic_link_levels) return cat("a loop of symbolic links (", ec.message(), ")");
  if (ec && ec != std::errc::no_such_file_or_directory) return cat("not readable (", ec.message(), ")");
  if (!fs::exists(status)) return std::nullopt;
  if (!fs::is_regular_file(status))
    return cat(kind_of(status.type()), "not a regular file (only regular files are read)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) return over_limit(size, max_bytes);
  return std::nullopt;
}

std::optional<std::string> read_bounded_file(const std::string& path, std::uintmax_t max_bytes, std::string& why) {
  if (auto refusal = file_refusal(path, max_bytes)) {
    why = *refusal;
    return std::nullopt;
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    why = std::strerror(errno);
    return std::nullopt;
  }
  std::string text;
  char buffer[1 << 14];
  std::size_t n = 0;
  // One byte past the limit tells a file that grew since it was looked at.
  while (text.size() <= max_bytes && (n = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) text.append(buffer, n);
  if (std::ferror(f.get())) {
    why = std::strerror(errno);
    return std::nullopt;
  }
  if (text.size() > max_bytes) {
    why = over_limit(text.size(), max_bytes);
    return std::nullopt;
  }
  return text;
}

void check_named_files(const SceneDescription& scene, Problems& problems) {
  for (const RobotDescription& r : scene.robots)
    if (r.urdf)
      if (auto why = file_refusal(r.urdf->file_resolved, kMaxUrdfFileBytes))
        problems.add(r.model_where, cat("'urdf' of robot '", r.name, "': '", r.urdf->file, "' is ", *why));
  for (const GripperDescription& g : scene.grippers) check_mesh(g.mesh, cat("gripper '", g.name, "'"), problems);
  for (const WorkpieceDescription& w : scene.workpieces)
    if (w.shape == WorkpieceDescription::Shape::mesh) check_mesh(w.mesh, cat("workpiece '", w.name, "'"), problems);
  for (const FixtureDescription& f : scene.fixtures)
    check_shapes(f.shapes, cat(f.obstacle ? "obstacle '" : "fixture '", f.name, "'"), problems);
  for (const TimelineEvent& e : scene.timeline)
    if (e.kind == TimelineEvent::Kind::add_obstacle)
      check_shapes(e.obstacle.shapes, cat("obstacle '", e.obstacle.name, "'"), problems);
}

}  // namespace centric::scene::detail
