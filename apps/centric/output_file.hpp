// Writing one output of a run so that it is complete or absent: written into "<path>.partial"
// and renamed once flushed; when writing fails (a full disk, say) neither the partial file nor
// an older file of the same name is left behind to pass for this run's.
#pragma once

#include <functional>
#include <ostream>
#include <streambuf>
#include <string>

namespace centric::app {

/// Calls write(stream) for `path`; throws Error "<what>: cannot write '<path>': <reason>" (the
/// system's reason: "No space left on device") when it cannot be written completely.
void write_output_file(const std::string& path, const std::string& what,
                       const std::function<void(std::ostream&)>& write);

}  // namespace centric::app

namespace centric::app {

/// An output written while the run goes on, complete or absent as write_output_file's: into
/// "<path>.partial" from the start, renamed by finish(). The stream remembers why a write first
/// failed, so that the error names the system's reason however late it is noticed.
class StreamedOutputFile {
 public:
  /// Opens "<path>.partial"; Error as write_output_file's when it cannot.
  StreamedOutputFile(std::string path, std::string what);
  /// Removes the partial file unless finish() renamed it.
  ~StreamedOutputFile();
  StreamedOutputFile(const StreamedOutputFile&) = delete;
  StreamedOutputFile& operator=(const StreamedOutputFile&) = delete;

  std::ostream& stream() { return stream_; }
  /// Flushes, closes and renames the file; Error (and neither file left) when any write failed.
  void finish();

 private:
  class Buffer : public std::streambuf {
   public:
    int fd = -1;
    int error = 0;  // errno of the first failed write
    Buffer() { setp(data_, data_ + sizeof data_); }
    int sync() override;
    int_type overflow(int_type c) override;

   private:
    char data_[1 << 16];
  };
  [[noreturn]] void fail(const std::string& reason);

  std::string path_, what_;
  Buffer buffer_;
  std::ostream stream_{&buffer_};
  bool done_ = false;
};

}  // namespace centric::app
