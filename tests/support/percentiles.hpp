#pragma once
// The median, 99th percentile and maximum of timing samples, as every benchmark prints them.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace leash::test {

struct Percentiles {
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

/// Sorts `samples` (which must not be empty) and reads the nearest-rank percentiles.
inline Percentiles percentiles(std::vector<double>& samples) {
  std::sort(samples.begin(), samples.end());
  const auto at = [&](double quantile) {
    return samples[static_cast<std::size_t>(quantile * static_cast<double>(samples.size() - 1))];
  };
  return {at(0.5), at(0.99), samples.back()};
}

}  // namespace leash::test
