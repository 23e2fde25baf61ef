// WallTime: adds the wall time of a scope to a total (the guard's time spent checking and
// planning, under its lock).
#pragma once

#include <chrono>

namespace centric {

class WallTime {
 public:
  explicit WallTime(double& total) : total_(total) {}
  ~WallTime() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  WallTime(const WallTime&) = delete;
  WallTime& operator=(const WallTime&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace centric
