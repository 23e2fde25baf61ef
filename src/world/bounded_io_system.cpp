#include "world/bounded_io_system.hpp"

#include "centric/world/triangle_mesh.hpp"

#include <assimp/DefaultIOStream.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>

namespace centric::mesh_detail {

namespace {

// DefaultIOStream's constructor from an open FILE is protected.
class FileStream : public Assimp::DefaultIOStream {
 public:
  FileStream(std::FILE* file, const std::string& name) : DefaultIOStream(file, name) {}
};

// Why a file with this status must not be read; nullopt when it may be.
std::optional<std::string> refusal(const struct stat& st) {
  if (!S_ISREG(st.st_mode)) return std::string("not a regular file (only regular files are read)");
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxMeshFileBytes)
    return "larger than the limit of " + std::to_string(kMaxMeshFileBytes) + " bytes";
  return std::nullopt;
}

}  // namespace

bool BoundedIOSystem::Exists(const char* file) const {
  struct stat st {};
  return ::stat(file, &st) == 0 && !refusal(st);
}

Assimp::IOStream* BoundedIOSystem::Open(const char* file, const char* mode) {
  if (mode != nullptr && std::strpbrk(mode, "wa+") != nullptr) {
    refused_.push_back(std::string(file) + ": opened for writing");
    return nullptr;
  }
  // O_NONBLOCK: opening a FIFO for reading otherwise waits for a writer; fstat then judges the
  // file actually opened, not the one stat saw.
  const int fd = ::open(file, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    refused_.push_back(std::string(file) + ": " + std::strerror(errno));
    return nullptr;
  }
  struct stat st {};
  std::optional<std::string> why;
  if (::fstat(fd, &st) != 0) why = std::strerror(errno);
  if (!why) why = refusal(st);
  if (!why && ::fcntl(fd, F_SETFL, 0) != 0) why = std::strerror(errno);  // blocking reads again
  std::FILE* f = why ? nullptr : ::fdopen(fd, "rb");
  if (!f) {
    if (!why) why = std::strerror(errno);
    ::close(fd);
    refused_.push_back(std::string(file) + ": " + *why);
    return nullptr;
  }
  return new FileStream(f, file);
}

}  // namespace centric::mesh_detail
