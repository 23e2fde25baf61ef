// What keeps a long run's recording out of memory: SampleSpill (records back in order, a buffer
// per track in memory) and JointEnvelope (a bounded number of samples that keeps every extreme).
#include "centric/joint_envelope.hpp"
#include "centric/sample_spill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace centric::app {
namespace {

TEST(SampleSpill, GivesEveryTracksRecordsBackInOrderHoldingABufferPerTrack) {
  SampleSpill spill(3, 256);
  for (int i = 0; i < 10000; ++i) {
    const double v = i * 0.5;
    spill.append(static_cast<std::size_t>(i % 3), &v, sizeof v);
    if (i % 7 == 0) spill.append(2, &i, sizeof i);
  }
  EXPECT_LE(spill.in_memory(), 3u * 2u * 256u);  // the rest is in the temporary file
  for (std::size_t track = 0; track < 2; ++track) {
    const std::vector<char> bytes = spill.read(track);
    const std::size_t records = track == 0 ? 3334 : 3333;  // i % 3 == track for i < 10000
    ASSERT_EQ(bytes.size(), records * sizeof(double));
    for (std::size_t k = 0; k < bytes.size() / sizeof(double); ++k) {
      double v = 0;
      std::memcpy(&v, bytes.data() + k * sizeof v, sizeof v);
      ASSERT_EQ(v, static_cast<double>(3 * k + track) * 0.5) << track << " " << k;
    }
  }
  // Track 2 interleaves doubles (i % 3 == 2) and ints (i % 7 == 0) in the order they came.
  const std::vector<char> mixed = spill.read(2);
  std::size_t at = 0;
  for (int i = 0; i < 10000; ++i) {
    if (i % 3 == 2) {
      double v = 0;
      std::memcpy(&v, mixed.data() + at, sizeof v);
      ASSERT_EQ(v, i * 0.5);
      at += sizeof v;
    }
    if (i % 7 == 0) {
      int v = 0;
      std::memcpy(&v, mixed.data() + at, sizeof v);
      ASSERT_EQ(v, i);
      at += sizeof v;
    }
  }
  EXPECT_EQ(at, mixed.size());
}

// Two series over 100,000 samples: a slow sine and a sine with one spike at sample 77,777.
TEST(JointEnvelope, KeepsABoundedNumberOfSamplesWithEveryExtreme) {
  JointEnvelope envelope(2, 100);
  double lowest = 1e9, highest = -1e9;
  for (std::size_t i = 0; i < 100000; ++i) {
    const double a = std::sin(i * 1e-4), b = i == 77777 ? 5.0 : std::sin(i * 3e-3);
    lowest = std::min(lowest, a);
    highest = std::max(highest, a);
    const double values[2] = {a, b};
    envelope.add(i * 1e-3, values);
  }
  EXPECT_EQ(envelope.added(), 100000u);
  const auto kept = envelope.samples();
  EXPECT_LE(kept.size(), 2u * 100u * 4u + 2u);
  EXPECT_GE(kept.size(), 100u);
  EXPECT_EQ(kept.front().number, 0u);
  EXPECT_EQ(kept.back().number, 99999u);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end(), [](const auto& x, const auto& y) { return x.number < y.number; }));
  EXPECT_TRUE(std::any_of(kept.begin(), kept.end(), [](const auto& s) { return s.number == 77777 && s.values[1] == 5.0; }));
  double kept_low = 1e9, kept_high = -1e9;
  for (const auto& s : kept) {
    kept_low = std::min(kept_low, s.values[0]);
    kept_high = std::max(kept_high, s.values[0]);
    EXPECT_EQ(s.t, static_cast<double>(s.number) * 1e-3);
  }
  EXPECT_EQ(kept_low, lowest);
  EXPECT_EQ(kept_high, highest);
}

TEST(JointEnvelope, ASampleCountUnderItsBudgetKeepsTheExtremesOfEachBucket) {
  JointEnvelope envelope(1, 100);
  for (std::size_t i = 0; i < 50; ++i) {
    const double v = static_cast<double>(i % 5);
    envelope.add(static_cast<double>(i), std::span<const double>(&v, 1));
  }
  // Buckets of one sample: every sample kept.
  EXPECT_EQ(envelope.samples().size(), 50u);
}

}  // namespace
}  // namespace centric::app
