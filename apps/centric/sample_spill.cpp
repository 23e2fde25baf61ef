#include "centric/sample_spill.hpp"

#include "centric/error.hpp"

#include <cerrno>
#include <cstring>

namespace centric::app {

SampleSpill::SampleSpill(std::size_t tracks, std::size_t chunk_bytes)
    : file_(std::tmpfile()), chunk_bytes_(chunk_bytes < 64 ? 64 : chunk_bytes), tracks_(tracks) {}

SampleSpill::~SampleSpill() {
  if (file_) std::fclose(file_);
}

void SampleSpill::append(std::size_t track, const void* data, std::size_t bytes) {
  Track& t = tracks_[track];
  const char* p = static_cast<const char*>(data);
  t.tail.insert(t.tail.end(), p, p + bytes);
  if (t.tail.size() >= chunk_bytes_) flush(t);
}

void SampleSpill::flush(Track& t) {
  if (!file_) return;
  if (std::fseek(file_, end_, SEEK_SET) != 0 || std::fwrite(t.tail.data(), 1, t.tail.size(), file_) != t.tail.size()) {
    // The temporary file is full or gone: keep the rest in memory (the chunks so far are read
    // back from where they were written).
    std::clearerr(file_);
    chunk_bytes_ = static_cast<std::size_t>(-1);
    return;
  }
  t.chunks.emplace_back(end_, t.tail.size());
  end_ += static_cast<long>(t.tail.size());
  t.tail.clear();
}

std::vector<char> SampleSpill::read(std::size_t track) const {
  const Track& t = tracks_[track];
  std::vector<char> out;
  for (const auto& [offset, size] : t.chunks) {
    const std::size_t at = out.size();
    out.resize(at + size);
    std::fflush(file_);
    if (std::fseek(file_, offset, SEEK_SET) != 0 || std::fread(out.data() + at, 1, size, file_) != size)
      throw Error("replay.html: cannot read back the run's samples from a temporary file: " +
                  std::string(std::strerror(errno)));
  }
  out.insert(out.end(), t.tail.begin(), t.tail.end());
  return out;
}

std::size_t SampleSpill::in_memory() const {
  std::size_t n = 0;
  for (const Track& t : tracks_) n += t.tail.capacity();
  return n;
}

}  // namespace centric::app
