// The MC-SPG operators on a perturbed 6 x 6 x 6 particle block with volumes that differ: a linear
// velocity field is smoothed into itself and its gradient is exact at every particle, surface
// ones included; for arbitrary symmetric stresses the internal forces sum to zero and have no
// moment (linear and angular momentum conserved); and the forces are the power conjugate of the
// gradient (sum V sigma : L = sum v . f). Each to round-off.

#include <gtest/gtest.h>

#include <vector>

#include <Eigen/Geometry>

#include "solver/spg_kernel.hpp"
#include "../../support/fixed_random.hpp"

using namespace solver;

namespace {

struct Block {
  std::vector<Vec3> x, support;
  std::vector<double> volume;
};

Block perturbed_block() {
  Block b;
  test_support::FixedRandom random(99u);
  auto next = [&] { return random.symmetric(); };
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) {
        b.x.emplace_back(i + 0.15 * next(), j + 0.15 * next(), k + 0.15 * next());
        b.support.push_back(Vec3::Constant(1.6));  // DX = 1.6 times the spacing
        b.volume.push_back(1.0 + 0.1 * next());
      }
  return b;
}

}  // namespace

TEST(SpgKernel, LinearVelocityIsSmoothedIntoItselfWithItsExactGradient) {
  const Block b = perturbed_block();
  SpgKernel kernel;
  kernel.build(b.x, b.support, b.volume, KernelShape::cubical);
  ASSERT_EQ(kernel.n_singular(), 0u);
  Mat3 G;
  G << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1, 0.02, 0.4, -0.3;
  const Vec3 v0(1.0, -2.0, 0.5);
  std::vector<Vec3> v, smoothed(b.x.size());
  for (const Vec3& p : b.x) v.push_back(v0 + G * p);
  kernel.smooth(v, smoothed);
  std::vector<Mat3> L(b.x.size());
  kernel.velocity_gradient(smoothed, L);
  double worst_v = 0.0, worst_L = 0.0;
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    worst_v = std::max(worst_v, (smoothed[i] - v[i]).norm());
    worst_L = std::max(worst_L, (L[i] - G).norm());
  }
  EXPECT_LT(worst_v, 1e-12 * 10.0);  // relative to velocities of order 10
  EXPECT_LT(worst_L, 1e-12);
}

TEST(SpgKernel, ForcesConserveMomentumAndAreThePowerConjugateOfTheGradient) {
  const Block b = perturbed_block();
  SpgKernel kernel;
  kernel.build(b.x, b.support, b.volume, KernelShape::spherical);
  test_support::FixedRandom random(5u);
  auto next = [&] { return random.symmetric(); };
  std::vector<Mat3> stress(b.x.size());
  std::vector<Vec3> v(b.x.size());
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    Mat3 s;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s(r, c) = 100.0 * next();
    stress[i] = 0.5 * (s + s.transpose());  // symmetric, random, ~100 MPa
    v[i] = Vec3(next(), next(), next());
  }
  std::vector<Vec3> force(b.x.size());
  kernel.internal_forces(stress, b.volume, force);
  Vec3 total = Vec3::Zero(), moment = Vec3::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < b.x.size(); ++i) total += force[i], moment += b.x[i].cross(force[i]), scale += force[i].norm();
  EXPECT_LT(total.norm(), 1e-12 * scale);
  EXPECT_LT(moment.norm(), 1e-12 * scale * 6.0);  // lever arms up to the block's size
  std::vector<Vec3> smoothed(b.x.size());
  std::vector<Mat3> L(b.x.size());
  kernel.smooth(v, smoothed);
  kernel.velocity_gradient(smoothed, L);
  double stress_power = 0.0, force_power = 0.0, magnitude = 0.0;
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    stress_power += b.volume[i] * (stress[i].cwiseProduct(L[i])).sum();
    force_power += v[i].dot(force[i]);
    magnitude += std::fabs(v[i].dot(force[i]));
  }
  EXPECT_NEAR(stress_power, force_power, 1e-12 * magnitude);
}

TEST(SpgKernel, AParticleWithTooFewNeighboursIsAFreeMassPoint) {
  // The block and one particle far away: the far one has only itself in reach.
  Block b = perturbed_block();
  b.x.emplace_back(50.0, 50.0, 50.0), b.support.push_back(Vec3::Constant(1.6)), b.volume.push_back(1.0);
  SpgKernel kernel;
  kernel.build(b.x, b.support, b.volume, KernelShape::cubical);
  EXPECT_EQ(kernel.n_singular(), 1u);
  std::vector<Vec3> v(b.x.size(), Vec3::Zero()), smoothed(b.x.size());
  v.back() = Vec3(3.0, 0.0, 0.0);
  kernel.smooth(v, smoothed);
  EXPECT_EQ(smoothed.back(), v.back());  // keeps its own velocity
  std::vector<Mat3> stress(b.x.size(), Mat3::Identity() * 50.0);
  std::vector<Vec3> force(b.x.size());
  kernel.internal_forces(stress, b.volume, force);
  EXPECT_TRUE(force.back().isZero());  // and carries no stress force
}
