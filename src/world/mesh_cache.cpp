#include "centric/world/mesh_cache.hpp"

#include <chrono>
#include <filesystem>

namespace centric {

std::shared_ptr<const TriangleMesh> MeshCache::get(const std::string& path) {
  std::error_code size_error, time_error;
  const std::uintmax_t size = std::filesystem::file_size(path, size_error);
  const auto time = std::filesystem::last_write_time(path, time_error);
  const std::int64_t modified = time_error ? 0 : static_cast<std::int64_t>(time.time_since_epoch().count());
  // One lock over the read too: a file many threads ask for at once is still read once.
  const std::lock_guard lock(mutex_);
  auto it = entries_.find(path);
  if (it != entries_.end() && !size_error && it->second.size == size && it->second.modified == modified)
    return it->second.mesh;
  auto mesh = std::make_shared<const TriangleMesh>(read_mesh_file(path));
  ++reads_;
  entries_[path] = Entry{size, modified, mesh};
  return mesh;
}

std::size_t MeshCache::reads() const {
  const std::lock_guard lock(mutex_);
  return reads_;
}

MeshCache& MeshCache::shared() {
  static MeshCache cache;
  return cache;
}

}  // namespace centric
