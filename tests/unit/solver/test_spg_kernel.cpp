// The MC-SPG operators on a perturbed 6 x 6 x 6 particle block with volumes that differ. Each
// property is exact algebra of the operators, so each holds to round-off:
// - a linear displacement gives the exact deformation gradient and a linear velocity the exact
//   velocity gradient at every particle, surface ones included;
// - for arbitrary symmetric stresses the internal forces sum to zero and have no moment, also
//   in a deformed configuration (f != I);
// - the forces are the power conjugate of the gradient (sum V sigma : L = sum v . f);
// - the smoothing reproduces linear fields; its transpose, the scatter, keeps the sum and the
//   moment of forces and their power (sum v^ . S^T f = sum (S v^) . f);
// - particles left unsmoothed smooth to themselves and keep their exact gradients;
// - the stiffness bound bounds the highest frequency of the smoothed DNI system, found by power
//   iteration, also where a cut leaves one-sided neighbourhoods.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "solver/spg_kernel.hpp"
#include "../../support/fixed_random.hpp"
#include "../../support/particle_cloud.hpp"

using namespace solver;

namespace {

// A 6 x 6 x 6 lattice moved by up to 0.15, DX = 1.6 times the spacing.
using Block = test_support::ParticleCloud;
Block perturbed_block() { return test_support::perturbed_cloud(6, 0.15, 1.6, 99u); }

Mat3 some_matrix() {
  Mat3 G;
  G << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1, 0.02, 0.4, -0.3;
  return G;
}

// Kernel weights phi(|X_I - X_J| / a_J) V_J of the block's candidate pairs on a box support;
// pairs for which `dropped(i, j)` holds get zero (as broken bonds do).
template <typename Dropped>
std::vector<double> box_weights(const Block& b, const NeighbourLists& candidates, Dropped dropped) {
  std::vector<double> weight(candidates.index.size());
  for (std::size_t i = 0; i < b.x.size(); ++i)
    for (std::size_t k = candidates.offset[i]; k < candidates.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(candidates.index[k]);
      weight[k] = dropped(i, j) ? 0.0 : kernel_value(b.x[i] - b.x[j], b.support[j], KernelShape::cubical) * b.volume[j];
    }
  return weight;
}

}  // namespace

TEST(SpgKernel, LinearFieldsHaveTheirExactGradients) {
  const Block b = perturbed_block();
  SpgKernel kernel;
  kernel.build(b.x, b.support, b.volume, KernelShape::cubical);
  ASSERT_EQ(kernel.n_singular(), 0u);
  const Mat3 A = some_matrix(), G = some_matrix().transpose();
  const std::size_t n = b.x.size();
  std::vector<Vec3> u(n), v(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = A * b.x[i] + Vec3(0.3, 0.1, -0.2), v[i] = Vec3(1.0, -2.0, 0.5) + G * b.x[i];
  std::vector<Mat3> f(n), f_inverse(n, Mat3::Identity()), L(n);
  kernel.deformation_gradient(u, f);
  kernel.velocity_gradient(v, f_inverse, L);
  double worst_f = 0.0, worst_L = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    worst_f = std::max(worst_f, (f[i] - Mat3::Identity() - A).norm());
    worst_L = std::max(worst_L, (L[i] - G).norm());
  }
  EXPECT_LT(worst_f, 1e-12);
  EXPECT_LT(worst_L, 1e-12);
  // In the deformed configuration x = X + u the gradient with respect to x is G (I + A)^-1.
  for (std::size_t i = 0; i < n; ++i) f_inverse[i] = f[i].inverse();
  kernel.velocity_gradient(v, f_inverse, L);
  const Mat3 expected = G * (Mat3::Identity() + A).inverse();
  for (std::size_t i = 0; i < n; ++i) worst_L = std::max(worst_L, (L[i] - expected).norm());
  EXPECT_LT(worst_L, 1e-12);
}

TEST(SpgKernel, ForcesConserveMomentumAndAreThePowerConjugateOfTheGradient) {
  const Block b = perturbed_block();
  SpgKernel kernel;
  kernel.build(b.x, b.support, b.volume, KernelShape::spherical);
  const std::size_t n = b.x.size();
  // A deformed configuration (linear map plus noise), so that f differs from particle to particle.
  test_support::FixedRandom random(5u);
  auto next = [&] { return random.symmetric(); };
  std::vector<Vec3> u(n), x(n), v(n);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = 0.1 * (some_matrix() * b.x[i]) + Vec3(0.02 * next(), 0.02 * next(), 0.02 * next());
    x[i] = b.x[i] + u[i];
    v[i] = Vec3(next(), next(), next());
  }
  std::vector<Mat3> f(n), f_inverse(n), stress(n), P(n), L(n);
  kernel.deformation_gradient(u, f);
  for (std::size_t i = 0; i < n; ++i) {
    Mat3 s;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s(r, c) = 100.0 * next();
    stress[i] = 0.5 * (s + s.transpose());  // symmetric, random, ~100 MPa
    f_inverse[i] = f[i].inverse();
    P[i] = b.volume[i] * stress[i] * f_inverse[i].transpose();
  }
  std::vector<Vec3> force(n);
  kernel.internal_forces(P, force);
  Vec3 total = Vec3::Zero(), moment = Vec3::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += force[i], moment += x[i].cross(force[i]), scale += force[i].norm();
  EXPECT_LT(total.norm(), 1e-12 * scale);
  EXPECT_LT(moment.norm(), 1e-12 * scale * 6.0);  // lever arms up to the block's size
  kernel.velocity_gradient(v, f_inverse, L);
  double stress_power = 0.0, force_power = 0.0, magnitude = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    stress_power += b.volume[i] * (stress[i].cwiseProduct(L[i])).sum();
    force_power += v[i].dot(force[i]);
    magnitude += std::fabs(v[i].dot(force[i]));
  }
  EXPECT_NEAR(stress_power, force_power, 1e-12 * magnitude);
}

TEST(SpgKernel, SmoothingReproducesLinearFieldsAndTheScatterIsItsMomentumKeepingTranspose) {
  const Block b = perturbed_block();
  SpgKernel kernel;
  kernel.build(b.x, b.support, b.volume, KernelShape::cubical);
  const std::size_t n = b.x.size();
  // A linear velocity (a drift, a spin and a stretch) is its own smoothing, surface particles too.
  std::vector<Vec3> v(n), smoothed(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = Vec3(1.0, -2.0, 0.5) + some_matrix() * b.x[i];
  kernel.smooth(v, smoothed);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, (smoothed[i] - v[i]).norm());
  EXPECT_LT(worst, 1e-12 * 10.0);  // relative to velocities of order 10
  // Random forces: the scattered ones have the same sum and the same moment (linear
  // reproduction), and the same power on the unsmoothed velocities as the forces on the smoothed.
  test_support::FixedRandom random(7u);
  auto next = [&] { return random.symmetric(); };
  std::vector<Vec3> f(n), scattered(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = Vec3(next(), next(), next()), v[i] = Vec3(next(), next(), next());
  kernel.scatter(f, scattered);
  kernel.smooth(v, smoothed);
  Vec3 sum = Vec3::Zero(), sum_scattered = Vec3::Zero(), moment = Vec3::Zero(), moment_scattered = Vec3::Zero();
  double power = 0.0, power_scattered = 0.0, magnitude = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += f[i], sum_scattered += scattered[i];
    moment += b.x[i].cross(f[i]), moment_scattered += b.x[i].cross(scattered[i]);
    power += smoothed[i].dot(f[i]), power_scattered += v[i].dot(scattered[i]), magnitude += std::fabs(smoothed[i].dot(f[i]));
  }
  EXPECT_LT((sum - sum_scattered).norm(), 1e-12 * static_cast<double>(n));
  EXPECT_LT((moment - moment_scattered).norm(), 1e-12 * 6.0 * static_cast<double>(n));  // lever arms up to 6
  EXPECT_NEAR(power, power_scattered, 1e-12 * magnitude);
}

TEST(SpgKernel, AParticleWithTooFewNeighboursIsAFreeMassPoint) {
  // The block and one particle far away: the far one has only itself in reach.
  Block b = perturbed_block();
  b.x.emplace_back(50.0, 50.0, 50.0), b.support.push_back(Vec3::Constant(1.6)), b.volume.push_back(1.0);
  SpgKernel kernel;
  kernel.build(b.x, b.support, b.volume, KernelShape::cubical);
  EXPECT_EQ(kernel.n_singular(), 1u);
  EXPECT_FALSE(kernel.regular(b.x.size() - 1));
  const std::size_t n = b.x.size();
  std::vector<Vec3> v(n, Vec3::Zero()), smoothed(n);
  v.back() = Vec3(3.0, 0.0, 0.0);
  kernel.smooth(v, smoothed);
  EXPECT_EQ(smoothed.back(), v.back());  // keeps its own velocity
  std::vector<Mat3> P(n, Mat3::Identity() * 50.0);
  std::vector<Vec3> force(n);
  kernel.internal_forces(P, force);
  EXPECT_TRUE(force.back().isZero());  // and carries no stress force
}

TEST(SpgKernel, UnsmoothedParticlesSmoothToThemselvesAndKeepTheirGradients) {
  const Block b = perturbed_block();
  const std::size_t n = b.x.size();
  const NeighbourLists candidates = find_neighbours(b.x, b.support, KernelShape::cubical);
  const std::vector<double> weight = box_weights(b, candidates, [](std::size_t, std::size_t) { return false; });
  const std::vector<double> scale(n, 1.6);
  std::vector<unsigned char> unsmoothed(n, 0);
  for (std::size_t i = 0; i < n; i += 5) unsmoothed[i] = 1;  // interior and surface particles
  SpgKernel kernel;
  kernel.build(b.x, candidates, weight, scale, unsmoothed);
  test_support::FixedRandom random(3u);
  std::vector<Vec3> v(n), smoothed(n), u(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = Vec3(random.symmetric(), random.symmetric(), random.symmetric());
    u[i] = some_matrix() * b.x[i];
  }
  kernel.smooth(v, smoothed);
  std::vector<Mat3> f(n);
  kernel.deformation_gradient(u, f);
  for (std::size_t i = 0; i < n; ++i) {
    if (unsmoothed[i]) {
      EXPECT_EQ(smoothed[i], v[i]) << i;
    }
    EXPECT_LT((f[i] - Mat3::Identity() - some_matrix()).norm(), 1e-12) << i;
  }
}

namespace {

// The largest eigenvalue of M^-1 S^T K S, the stiffness the unsmoothed velocities see, for an
// isotropic elastic material (lambda, mu) and particle masses m: power iteration in the
// mass-weighted inner product, where the operator is symmetric.
double highest_squared_frequency(const SpgKernel& kernel, std::span<const double> volume, std::span<const double> mass,
                                 double lambda, double mu) {
  const std::size_t n = kernel.size();
  test_support::FixedRandom random(11u);
  std::vector<Vec3> q(n), u(n), force(n), a(n);
  for (Vec3& value : q) value = Vec3(random.symmetric(), random.symmetric(), random.symmetric());
  std::vector<Mat3> f(n), P(n);
  double estimate = 0.0;
  for (int iteration = 0; iteration < 400; ++iteration) {
    double norm = 0.0;
    for (std::size_t i = 0; i < n; ++i) norm += mass[i] * q[i].squaredNorm();
    for (Vec3& value : q) value /= std::sqrt(norm);
    kernel.smooth(q, u);
    kernel.deformation_gradient(u, f);
    for (std::size_t i = 0; i < n; ++i) {
      const Mat3 strain = 0.5 * (f[i] - Mat3::Identity() + (f[i] - Mat3::Identity()).transpose());
      P[i] = volume[i] * (lambda * strain.trace() * Mat3::Identity() + 2.0 * mu * strain);
    }
    kernel.internal_forces(P, force);
    kernel.scatter(force, a);
    estimate = 0.0;  // Rayleigh quotient q . S^T K S q / q . M q, with q . M q = 1
    for (std::size_t i = 0; i < n; ++i) estimate += q[i].dot(a[i]), q[i] = a[i] / mass[i];
  }
  return estimate;
}

}  // namespace

TEST(SpgKernel, StiffnessBoundHoldsThroughTheSmoothingAlsoAcrossACut) {
  // The perturbed block, and the same block cut in two at x = 2.5 (the pairs across it dropped,
  // as broken bonds are): its particles next to the cut have one-sided neighbourhoods, where the
  // RK smoothing has |S| row sums above 1 and raises the stiffness.
  const Block b = perturbed_block();
  const std::size_t n = b.x.size();
  const double lambda = 1.0, mu = 0.7, modulus = lambda + 2.0 * mu;
  std::vector<double> mass(n);
  for (std::size_t i = 0; i < n; ++i) mass[i] = b.volume[i] * (1.0 + 0.2 * std::sin(static_cast<double>(i)));
  const NeighbourLists candidates = find_neighbours(b.x, b.support, KernelShape::cubical);
  for (const bool cut : {false, true}) {
    const std::vector<double> weight =
        box_weights(b, candidates, [&](std::size_t i, std::size_t j) { return cut && (b.x[i].x() < 2.5) != (b.x[j].x() < 2.5); });
    const std::vector<double> scale(n, 1.6);
    SpgKernel kernel;
    kernel.build(b.x, candidates, weight, scale);
    ASSERT_EQ(kernel.n_singular(), 0u);
    std::vector<double> bound(n);
    kernel.stiffness_bound(b.volume, bound);
    double bounded = 0.0;
    for (std::size_t i = 0; i < n; ++i) bounded = std::max(bounded, modulus * bound[i] / mass[i]);
    const double highest = highest_squared_frequency(kernel, b.volume, mass, lambda, mu);
    // A bound, and not a loose one: on this cloud the highest squared frequency is 0.19 of it,
    // whole and cut (Gershgorin's sums of absolute values). Held above 0.1: a bound ten times the
    // true value would take a step over three times shorter than the stable one.
    EXPECT_LE(highest, bounded) << (cut ? "cut" : "whole");
    EXPECT_GT(highest, 0.1 * bounded) << (cut ? "cut" : "whole");
  }
}
