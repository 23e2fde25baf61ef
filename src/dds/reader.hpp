// Taking every sample a reader has, each handed to a function as its generated struct.
#pragma once

#include <dds/dds.h>

namespace centric::dds {

/// Calls f(const T&) for every valid sample `reader` holds now (loaned, then returned); returns
/// how many there were.
template <class T, class F>
int take_all(dds_entity_t reader, F&& f) {
  constexpr int kBatch = 16;
  int total = 0;
  for (;;) {
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return total;
    for (int i = 0; i < n; ++i)
      if (infos[i].valid_data) {
        f(*static_cast<const T*>(samples[i]));
        ++total;
      }
    dds_return_loan(reader, samples, n);
    if (n < kBatch) return total;
  }
}

}  // namespace centric::dds
