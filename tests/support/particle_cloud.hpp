#pragma once
// A perturbed particle cloud for the RK and MC-SPG tests: an n x n x n lattice of spacing 1 from
// the origin, every particle moved by up to `jitter` in each direction, with one kernel support
// (`dilation` times the spacing) and volumes that differ by up to 10 %, all from a fixed
// pseudo-random sequence: the same cloud every run.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fixed_random.hpp"

namespace test_support {

struct ParticleCloud {
  std::vector<Eigen::Vector3d> x, support;
  std::vector<double> volume;
};

inline ParticleCloud perturbed_cloud(int n, double jitter, double dilation, std::uint32_t seed) {
  ParticleCloud c;
  FixedRandom random(seed);
  auto next = [&] { return random.symmetric(); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        c.x.emplace_back(i + jitter * next(), j + jitter * next(), k + jitter * next());
        c.support.push_back(Eigen::Vector3d::Constant(dilation));
        c.volume.push_back(1.0 + 0.1 * next());
      }
  return c;
}

}  // namespace test_support
