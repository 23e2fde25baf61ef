#include "centric/output_file.hpp"

#include "centric/error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

namespace centric::app {

void write_output_file(const std::string& path, const std::string& what,
                       const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const std::string partial = path + ".partial";
  errno = 0;
  std::ofstream file(partial, std::ios::binary | std::ios::trunc);
  if (file) write(file);
  if (file) file.close();
  std::error_code ec;
  if (file) fs::rename(partial, path, ec);
  if (file && !ec) return;
  const std::string reason = ec ? ec.message() : errno != 0 ? std::strerror(errno) : "the stream failed";
  fs::remove(partial, ec);
  if (fs::is_regular_file(path, ec)) fs::remove(path, ec);  // an older run's, which would pass for this one's
  throw Error(what + ": cannot write '" + path + "': " + reason);
}

}  // namespace centric::app

namespace centric::app {

int StreamedOutputFile::Buffer::sync() {
  for (const char* at = pbase(); at < pptr() && error == 0;) {
    const ssize_t n = ::write(fd, at, static_cast<std::size_t>(pptr() - at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) error = n < 0 ? errno : EIO;
    else at += n;
  }
  setp(data_, data_ + sizeof data_);
  return error == 0 ? 0 : -1;
}

StreamedOutputFile::Buffer::int_type StreamedOutputFile::Buffer::overflow(int_type c) {
  if (sync() != 0) return traits_type::eof();
  if (c != traits_type::eof()) sputc(traits_type::to_char_type(c));
  return traits_type::not_eof(c);
}

StreamedOutputFile::StreamedOutputFile(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  buffer_.fd = ::open((path_ + ".partial").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (buffer_.fd < 0) fail(std::strerror(errno));
}

StreamedOutputFile::~StreamedOutputFile() {
  if (buffer_.fd >= 0) ::close(buffer_.fd);
  std::error_code ec;
  if (!done_) std::filesystem::remove(path_ + ".partial", ec);
}

void StreamedOutputFile::fail(const std::string& reason) {
  std::error_code ec;
  if (buffer_.fd >= 0) ::close(buffer_.fd);
  buffer_.fd = -1;
  std::filesystem::remove(path_ + ".partial", ec);
  if (std::filesystem::is_regular_file(path_, ec)) std::filesystem::remove(path_, ec);
  done_ = true;
  throw Error(what_ + ": cannot write '" + path_ + "': " + reason);
}

void StreamedOutputFile::finish() {
  if (done_) return;
  stream_.flush();
  if (buffer_.error != 0 || !stream_) fail(std::strerror(buffer_.error != 0 ? buffer_.error : EIO));
  const int fd = buffer_.fd;
  buffer_.fd = -1;
  if (::close(fd) != 0) fail(std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(path_ + ".partial", path_, ec);
  if (ec) fail(ec.message());
  done_ = true;
}

}  // namespace centric::app
