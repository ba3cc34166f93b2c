// The highest squared frequency by Lanczos (highest_frequency.hpp) against closed-form spectra:
// theta below omega_max^2 and theta + r above it, close after a few steps, exact once the
// space closes, and a warm start from the last Ritz vector converged in fewer steps.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "solver/highest_frequency.hpp"
#include "../../support/fixed_random.hpp"

using namespace solver;

namespace {

// A chain of n masses m joined by springs k along x and held at both ends: omega_j^2 =
// (4 k / m) sin^2(j pi / (2 (n + 1))), j = 1..n. The y and z components carry k / 4 springs
// (a second, lower spectrum beside it).
struct Chain {
  int n;
  double k, m;
  void operator()(std::span<const Vec3> u, std::span<Vec3> f) const {
    for (std::size_t i = 0; i < u.size(); ++i) {
      const Vec3 left = i > 0 ? u[i - 1] : Vec3::Zero(), right = i + 1 < u.size() ? u[i + 1] : Vec3::Zero();
      const Vec3 stretch = 2.0 * u[i] - left - right;
      f[i] = Vec3(k * stretch.x(), 0.25 * k * stretch.y(), 0.25 * k * stretch.z());
    }
  }
  [[nodiscard]] double highest() const {
    const double s = std::sin(n * std::numbers::pi / (2.0 * (n + 1)));
    return 4.0 * k / m * s * s;
  }
};

std::vector<Vec3> random_start(std::size_t n, unsigned seed) {
  test_support::FixedRandom random(seed);
  std::vector<Vec3> q(n);
  for (Vec3& value : q) value = Vec3(random.symmetric(), random.symmetric(), random.symmetric());
  return q;
}

}  // namespace

TEST(HighestFrequency, BracketsTheTopOfAChainsSpectrumAndTightensWithTheSteps) {
  const Chain chain{400, 2.0e5, 7.85e-3};
  const std::vector<double> mass(400, chain.m);
  double previous_gap = 1e300;
  for (const int steps : {8, 16, 32}) {
    SCOPED_TRACE(steps);
    std::vector<Vec3> q = random_start(400, 3u);
    const FrequencyEstimate e = highest_squared_frequency(chain, mass, q, steps);
    EXPECT_EQ(e.iterations, steps);
    // A Ritz value never exceeds the largest eigenvalue (round-off aside); with its residual it
    // reaches above it.
    EXPECT_LE(e.ritz, chain.highest() * (1.0 + 1e-12));
    EXPECT_GE(e.squared(), chain.highest());
    const double gap = e.squared() / chain.highest() - 1.0;
    EXPECT_LT(gap, previous_gap);
    previous_gap = gap;
  }
  // 32 steps on a spectrum of 1,200 dense at its top: within 10 % above it (measured below).
  EXPECT_LT(previous_gap, 0.1);
}

TEST(HighestFrequency, AWarmStartFromTheLastRitzVectorNeedsFewSteps) {
  const Chain chain{400, 2.0e5, 7.85e-3};
  const std::vector<double> mass(400, chain.m);
  std::vector<Vec3> q = random_start(400, 5u);
  const FrequencyEstimate cold = highest_squared_frequency(chain, mass, q, 32);
  // The same system, then a stiffer one (springs 10 % stiffer): six steps from the Ritz vector.
  const FrequencyEstimate warm = highest_squared_frequency(chain, mass, q, 6);
  EXPECT_LE(warm.ritz, chain.highest() * (1.0 + 1e-12));
  EXPECT_GE(warm.squared(), chain.highest());
  EXPECT_LT(warm.squared(), cold.squared() * (1.0 + 1e-9));
  const Chain stiffer{400, 2.2e5, 7.85e-3};
  const FrequencyEstimate changed = highest_squared_frequency(stiffer, mass, q, 6);
  EXPECT_GE(changed.squared(), stiffer.highest());
  EXPECT_LT(changed.squared(), 1.1 * stiffer.highest());
}

TEST(HighestFrequency, ExactWhenTheSpaceCloses) {
  // Three masses: the space closes after at most three steps with theta the exact top.
  const Chain chain{3, 1.0, 2.0};
  const std::vector<double> mass(3, chain.m);
  std::vector<Vec3> q{Vec3(1.0, 0.0, 0.0), Vec3(0.3, 0.0, 0.0), Vec3(-0.5, 0.0, 0.0)};
  const FrequencyEstimate e = highest_squared_frequency(chain, mass, q, 10);
  EXPECT_LE(e.iterations, 3);
  EXPECT_NEAR(e.ritz, chain.highest(), 1e-12 * chain.highest());
  EXPECT_LT(e.residual, 1e-9 * chain.highest());
}
