// SampleSpill: the samples of a long run kept out of memory. Each track (the sample times, a
// robot's joint states, a body's poses) collects its records in a small buffer that goes, when
// full, to the end of one unnamed temporary file; read() gathers a track's chunks back in order.
// What the run holds is then a buffer per track, however long it runs. Without a temporary file
// (none can be made, or writing to it fails) the records stay in memory, as they would without
// the spill: the outputs come out the same.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace centric::app {

class SampleSpill {
 public:
  explicit SampleSpill(std::size_t tracks, std::size_t chunk_bytes = std::size_t{1} << 13);
  ~SampleSpill();
  SampleSpill(const SampleSpill&) = delete;
  SampleSpill& operator=(const SampleSpill&) = delete;

  /// Appends `bytes` bytes to `track`.
  void append(std::size_t track, const void* data, std::size_t bytes);
  /// Every byte appended to `track`, in order.
  std::vector<char> read(std::size_t track) const;
  /// Bytes held in memory now (the buffers, and what could not go to the file).
  std::size_t in_memory() const;

 private:
  struct Track {
    std::vector<std::pair<long, std::size_t>> chunks;  // offset and size in the file
    std::vector<char> tail;                            // not yet in the file
  };
  void flush(Track& track);

  std::FILE* file_ = nullptr;
  std::size_t chunk_bytes_;
  long end_ = 0;
  std::vector<Track> tracks_;
};

}  // namespace centric::app
