#include "centric/output_file.hpp"

#include "centric/error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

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
