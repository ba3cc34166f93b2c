#pragma once
// Where a compression front is in a column of samples (sample k at position k): the first place,
// from the undisturbed end k = 0 on, where the samples, interpolated linearly between them, reach
// `level` (a negative stress). The column's length when they never do.

#include <cstddef>
#include <vector>

namespace test_support {

inline double front_position(const std::vector<double>& samples, double level) {
  for (std::size_t k = 0; k + 1 < samples.size(); ++k)
    if (samples[k] > level && samples[k + 1] <= level)
      return static_cast<double>(k) + (level - samples[k]) / (samples[k + 1] - samples[k]);
  return static_cast<double>(samples.size());
}

}  // namespace test_support
