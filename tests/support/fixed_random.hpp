#pragma once
// A fixed pseudo-random sequence for tests (a linear congruential generator): the same numbers
// on every machine and every run, so that a perturbed particle cloud or a random stress is the
// same cloud or stress each time a test runs.

#include <cstdint>

namespace test_support {

class FixedRandom {
 public:
  explicit FixedRandom(std::uint32_t seed) : state_(seed) {}
  /// In [0, 1).
  double uniform() {
    state_ = 1664525u * state_ + 1013904223u;
    return static_cast<double>(state_ >> 8) / static_cast<double>(1u << 24);
  }
  /// In [-1, 1).
  double symmetric() { return 2.0 * uniform() - 1.0; }

 private:
  std::uint32_t state_;
};

}  // namespace test_support
