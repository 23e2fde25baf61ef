// JointEnvelope: the joint samples joints.svg draws, kept to a bounded number however long the
// run. Samples come in buckets of equal length; of each bucket only the samples where some
// joint's position, velocity or acceleration is smallest or largest are kept, and when there are
// too many buckets neighbours merge (keeping the extremes of both), so that every peak a plot
// could show stays, in memory independent of the run's length.
#pragma once

#include "centric/recording.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace centric::app {

class JointEnvelope {
 public:
  /// `series`: values per sample (q, qd, qdd of every joint of every robot); at most
  /// 2 * `buckets` buckets are held before neighbours merge.
  explicit JointEnvelope(std::size_t series, std::size_t buckets = 500);

  /// The next sample (values.size() == series).
  void add(double t, std::span<const double> values);

  /// The kept samples in time order (the first and the last always), as time and values.
  struct Sample {
    std::size_t number = 0;  // of all samples added
    double t = 0;
    std::vector<double> values;
  };
  std::vector<Sample> samples() const;
  std::size_t added() const { return added_; }

 private:
  using Bucket = std::vector<Sample>;
  Bucket extremes(const Bucket& candidates) const;
  void close_bucket();

  std::size_t series_, max_buckets_;
  std::size_t width_ = 1;  // samples per bucket
  std::size_t added_ = 0;
  std::vector<Bucket> closed_;
  Bucket open_;            // per series its smallest then its largest sample so far
  std::size_t in_open_ = 0;
  Sample first_, last_;
};

/// `layout`'s robots (names, limits) with the envelope's samples as their joint tracks, values
/// in the order q, qd, qdd per joint, robots in order; `samples_taken` says how many there were.
Recording joint_recording(const Recording& layout, const JointEnvelope& envelope);

}  // namespace centric::app
