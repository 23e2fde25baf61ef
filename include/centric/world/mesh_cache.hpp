// MeshCache: mesh files read once and shared. A robot whose links share a file, or a cell of
// fifty identical obstacles, reads it once. The cache holds file contents only (as the operating
// system's file cache does), never anything of a cell, so a cached load gives what a fresh read
// gives; load_mesh uses one cache for the process.
#pragma once

#include "centric/world/triangle_mesh.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace centric {

class MeshCache {
 public:
  /// The file's unscaled mesh (read_mesh_file), read on first use and again when its size or
  /// modification time changed. Thread-safe; throws MeshFileError (failures are not cached).
  std::shared_ptr<const TriangleMesh> get(const std::string& path);
  /// How many times a file was actually read (for tests and benches).
  std::size_t reads() const;

  /// The process's cache, which load_mesh uses.
  static MeshCache& shared();

 private:
  struct Entry {
    std::uintmax_t size = 0;
    std::int64_t modified = 0;
    std::shared_ptr<const TriangleMesh> mesh;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  std::size_t reads_ = 0;
};

}  // namespace centric
