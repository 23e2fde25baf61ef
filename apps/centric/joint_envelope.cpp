#include "centric/joint_envelope.hpp"

#include <algorithm>

namespace centric::app {

JointEnvelope::JointEnvelope(std::size_t series, std::size_t buckets)
    : series_(series), max_buckets_(std::max<std::size_t>(buckets, 2)) {}

void JointEnvelope::add(double t, std::span<const double> values) {
  last_.number = added_;
  last_.t = t;
  last_.values.assign(values.begin(), values.end());
  if (added_ == 0) first_ = last_;
  ++added_;
  if (open_.empty()) {
    open_.assign(2 * series_, last_);
  } else {
    for (std::size_t s = 0; s < series_; ++s) {
      if (values[s] < open_[2 * s].values[s]) open_[2 * s] = last_;
      if (values[s] > open_[2 * s + 1].values[s]) open_[2 * s + 1] = last_;
    }
  }
  if (++in_open_ == width_) close_bucket();
}

// Of `candidates`, the samples holding some series' smallest or largest value, in time order.
JointEnvelope::Bucket JointEnvelope::extremes(const Bucket& candidates) const {
  std::vector<std::size_t> keep;
  for (std::size_t s = 0; s < series_; ++s) {
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 1; i < candidates.size(); ++i) {
      if (candidates[i].values[s] < candidates[lo].values[s]) lo = i;
      if (candidates[i].values[s] > candidates[hi].values[s]) hi = i;
    }
    keep.push_back(lo);
    keep.push_back(hi);
  }
  Bucket out;
  for (std::size_t i : keep) out.push_back(candidates[i]);
  std::sort(out.begin(), out.end(), [](const Sample& a, const Sample& b) { return a.number < b.number; });
  out.erase(std::unique(out.begin(), out.end(), [](const Sample& a, const Sample& b) { return a.number == b.number; }),
            out.end());
  return out;
}

void JointEnvelope::close_bucket() {
  closed_.push_back(extremes(open_));
  open_.clear();
  in_open_ = 0;
  if (closed_.size() < 2 * max_buckets_) return;
  // Twice as long buckets: each pair of neighbours becomes one.
  std::vector<Bucket> merged;
  for (std::size_t i = 0; i + 1 < closed_.size(); i += 2) {
    Bucket both = closed_[i];
    both.insert(both.end(), closed_[i + 1].begin(), closed_[i + 1].end());
    merged.push_back(extremes(both));
  }
  closed_ = std::move(merged);
  width_ *= 2;
}

std::vector<JointEnvelope::Sample> JointEnvelope::samples() const {
  std::vector<Sample> out;
  if (added_ == 0) return out;
  out.push_back(first_);
  for (const Bucket& b : closed_) out.insert(out.end(), b.begin(), b.end());
  if (!open_.empty()) {
    const Bucket open = extremes(open_);
    out.insert(out.end(), open.begin(), open.end());
  }
  out.push_back(last_);
  std::sort(out.begin(), out.end(), [](const Sample& a, const Sample& b) { return a.number < b.number; });
  out.erase(std::unique(out.begin(), out.end(), [](const Sample& a, const Sample& b) { return a.number == b.number; }),
            out.end());
  return out;
}

Recording joint_recording(const Recording& layout, const JointEnvelope& envelope) {
  Recording out;
  out.scene = layout.scene;
  out.cycle = layout.cycle;
  out.decimation = layout.decimation;
  out.robots = layout.robots;
  out.samples_taken = envelope.added();
  for (RobotTrack& r : out.robots)
    for (JointTrack& j : r.joints) j.q.clear(), j.qd.clear(), j.qdd.clear();
  for (const JointEnvelope::Sample& s : envelope.samples()) {
    out.t.push_back(s.t);
    std::size_t k = 0;
    for (RobotTrack& r : out.robots)
      for (JointTrack& j : r.joints) {
        j.q.push_back(s.values[k++]);
        j.qd.push_back(s.values[k++]);
        j.qdd.push_back(s.values[k++]);
      }
  }
  return out;
}

}  // namespace centric::app
