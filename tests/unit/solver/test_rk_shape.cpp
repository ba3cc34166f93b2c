// Reproducing-kernel shape functions on a perturbed particle cloud, at an interior particle, a
// face particle and a corner particle, for both kernel shapes: partition of unity, linear
// reproduction and gradient reproduction to 1e-12 (the properties MC-SPG's momentum consistency
// rests on), the gradient against finite differences of the functions themselves, and a clear
// "singular" with zeros (never NaN) where too few particles are in reach.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/rk_shape.hpp"
#include "../../support/particle_cloud.hpp"

using namespace solver;

namespace {

// A 7 x 7 x 7 lattice of spacing 1, every particle moved by up to 0.2 in each direction; the
// particle volumes are the RK weights.
using Cloud = test_support::ParticleCloud;
Cloud perturbed_cloud(double dilation) { return test_support::perturbed_cloud(7, 0.2, dilation, 12345u); }

struct Shape {
  RkPoint point;
  std::vector<double> psi;
  std::vector<Vec3> gradient;
};
Shape evaluate(const Cloud& c, const Vec3& at, KernelShape shape) {
  Shape s;
  s.psi.resize(c.x.size());
  s.gradient.resize(c.x.size());
  s.point = rk_shape_functions(at, c.x, c.support, c.volume, shape, s.psi, s.gradient);
  return s;
}

// The reproduction properties at particle `at` of the cloud, each to round-off: partition of
// unity, linear reproduction, and gradients that sum to zero and reproduce the identity.
void expect_reproduction(const Cloud& cloud, std::size_t at, const std::vector<double>& psi, const std::vector<Vec3>& gradient) {
  double sum = 0.0;
  Vec3 first = Vec3::Zero(), sum_gradient = Vec3::Zero();
  Eigen::Matrix3d xg = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < cloud.x.size(); ++i) {
    sum += psi[i];
    first += psi[i] * cloud.x[i];
    sum_gradient += gradient[i];
    xg += cloud.x[i] * gradient[i].transpose();
  }
  EXPECT_NEAR(sum, 1.0, 1e-12) << at;
  EXPECT_LT((first - cloud.x[at]).norm(), 1e-12 * 7.0) << at;  // relative to the cloud's size
  EXPECT_LT(sum_gradient.norm(), 1e-12) << at;
  EXPECT_LT((xg - Eigen::Matrix3d::Identity()).norm(), 1e-12) << at;
}

}  // namespace

TEST(CubicSpline, IsTwiceContinuousAndVanishesAtOne) {
  EXPECT_DOUBLE_EQ(cubic_spline(0.0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(cubic_spline(1.0), 0.0);
  EXPECT_DOUBLE_EQ(cubic_spline_slope(1.0), 0.0);
  EXPECT_DOUBLE_EQ(cubic_spline_slope(0.0), 0.0);
  const double e = 1e-9;  // both pieces meet at 1/2 in value, slope and curvature
  EXPECT_NEAR(cubic_spline(0.5 - e), cubic_spline(0.5 + e), 1e-8);
  EXPECT_NEAR(cubic_spline_slope(0.5 - e), cubic_spline_slope(0.5 + e), 1e-8);
  EXPECT_NEAR((cubic_spline_slope(0.5) - cubic_spline_slope(0.5 - 1e-5)) / 1e-5,
              (cubic_spline_slope(0.5 + 1e-5) - cubic_spline_slope(0.5)) / 1e-5, 1e-3);
}

class RkReproduction : public ::testing::TestWithParam<KernelShape> {};

// DX = 1.5 for the box, 1.8 for the ball (a ball of radius 1.5 leaves a corner particle with too
// few neighbours off its own plane).
Cloud cloud_for(KernelShape shape) { return perturbed_cloud(shape == KernelShape::cubical ? 1.5 : 1.8); }

// Particles of the 7^3 cloud to check at: one inside, one in the middle of a face, a corner.
constexpr std::size_t probes[] = {(3 * 7 + 3) * 7 + 3, (0 * 7 + 3) * 7 + 3, 0};

TEST_P(RkReproduction, ConstantsLinearFieldsAndGradientsAreExact) {
  const KernelShape shape = GetParam();
  const Cloud cloud = cloud_for(shape);
  for (std::size_t at : probes) {
    const Shape s = evaluate(cloud, cloud.x[at], shape);
    ASSERT_TRUE(s.point.regular) << "particle " << at;
    expect_reproduction(cloud, at, s.psi, s.gradient);
    EXPECT_GE(s.point.in_support, 4);  // a linear basis in 3D needs four
    EXPECT_GT(s.point.reciprocal_condition, 1e-6) << at;
  }
}

TEST_P(RkReproduction, GradientIsTheDerivativeOfTheFunctions) {
  // Central differences of Psi_I with h = 1e-6 agree with the exact gradient to O(h^2) plus
  // round-off over h, about 1e-9.
  const KernelShape shape = GetParam();
  const Cloud cloud = cloud_for(shape);
  const Vec3 at(3.1, 2.7, 3.3);
  const Shape s = evaluate(cloud, at, shape);
  ASSERT_TRUE(s.point.regular);
  const double h = 1e-6;
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) {
    const Shape plus = evaluate(cloud, at + h * Vec3::Unit(k), shape);
    const Shape minus = evaluate(cloud, at - h * Vec3::Unit(k), shape);
    for (std::size_t i = 0; i < cloud.x.size(); ++i)
      worst = std::max(worst, std::fabs((plus.psi[i] - minus.psi[i]) / (2.0 * h) - s.gradient[i][k]));
  }
  EXPECT_LT(worst, 1e-8);
}

TEST_P(RkReproduction, SynchronizedGradientFromWeightsReproducesTooAndSharesTheFunctions) {
  // The weighted form (what a Lagrangian kernel uses): the same Psi as the direct construction,
  // and its synchronized gradient reproduces constant and linear gradients to 1e-12 as well.
  const KernelShape shape = GetParam();
  const Cloud cloud = cloud_for(shape);
  for (std::size_t at : probes) {
    const Shape direct = evaluate(cloud, cloud.x[at], shape);
    std::vector<double> weight(cloud.x.size()), psi(cloud.x.size());
    std::vector<Vec3> gradient(cloud.x.size());
    for (std::size_t i = 0; i < cloud.x.size(); ++i)
      weight[i] = kernel_value(cloud.x[at] - cloud.x[i], cloud.support[i], shape) * cloud.volume[i];
    const RkPoint point = rk_shape_functions_from_weights(cloud.x[at], cloud.x, weight, 1.5, psi, gradient);
    ASSERT_TRUE(point.regular) << at;
    double worst_psi = 0.0;
    for (std::size_t i = 0; i < cloud.x.size(); ++i) worst_psi = std::max(worst_psi, std::fabs(psi[i] - direct.psi[i]));
    EXPECT_LT(worst_psi, 1e-12) << at;
    expect_reproduction(cloud, at, psi, gradient);
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, RkReproduction, ::testing::Values(KernelShape::cubical, KernelShape::spherical),
                         [](const auto& info) { return info.param == KernelShape::cubical ? "box" : "ball"; });

TEST(RkShape, TooFewNeighboursIsSingularAndWritesZeros) {
  // Three particles in reach: a linear basis in 3D needs four off one plane.
  const std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(0, 0.5, 0), Vec3(5, 5, 5)};
  const std::vector<Vec3> support(4, Vec3::Constant(1.0));
  const std::vector<double> weight(4, 1.0);
  std::vector<double> psi(4, 7.0);
  std::vector<Vec3> gradient(4, Vec3::Constant(7.0));
  const RkPoint p = rk_shape_functions(Vec3(0.1, 0.1, 0.0), x, support, weight, KernelShape::cubical, psi, gradient);
  EXPECT_FALSE(p.regular);
  EXPECT_EQ(p.in_support, 3);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(psi[i], 0.0);
    EXPECT_TRUE(gradient[i].isZero());
  }
}
