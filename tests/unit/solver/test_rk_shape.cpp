// Reproducing-kernel shape functions on a perturbed particle cloud, at an interior particle, a
// face particle and a corner particle, for both kernel shapes: partition of unity, linear
// reproduction and gradient reproduction to 1e-12 (the properties MC-SPG's momentum consistency
// rests on), the gradient against finite differences of the functions themselves, and a clear
// "singular" with zeros (never NaN) where too few particles are in reach.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/rk_shape.hpp"
#include "../../support/fixed_random.hpp"

using namespace solver;

namespace {

// A 7 x 7 x 7 lattice of spacing 1, every particle moved by up to 0.2 in each direction by a
// fixed pseudo-random sequence (the same cloud every run).
struct Cloud {
  std::vector<Vec3> x, support;
  std::vector<double> weight;
};
Cloud perturbed_cloud(double dilation) {
  Cloud c;
  test_support::FixedRandom random(12345u);
  auto next = [&] { return random.symmetric(); };
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 7; ++k) {
        c.x.emplace_back(i + 0.2 * next(), j + 0.2 * next(), k + 0.2 * next());
        c.support.push_back(Vec3::Constant(dilation));  // DX times the spacing 1
        c.weight.push_back(1.0 + 0.1 * next());         // volumes that differ a little
      }
  return c;
}

struct Shape {
  RkPoint point;
  std::vector<double> psi;
  std::vector<Vec3> gradient;
};
Shape evaluate(const Cloud& c, const Vec3& at, KernelShape shape) {
  Shape s;
  s.psi.resize(c.x.size());
  s.gradient.resize(c.x.size());
  s.point = rk_shape_functions(at, c.x, c.support, c.weight, shape, s.psi, s.gradient);
  return s;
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

TEST_P(RkReproduction, ConstantsLinearFieldsAndGradientsAreExact) {
  // DX = 1.5 for the box, 1.8 for the ball (a ball of radius 1.5 leaves a corner particle with
  // too few neighbours off its own plane).
  const KernelShape shape = GetParam();
  const Cloud cloud = perturbed_cloud(shape == KernelShape::cubical ? 1.5 : 1.8);
  const std::size_t interior = (3 * 7 + 3) * 7 + 3, face = (0 * 7 + 3) * 7 + 3, corner = 0;
  for (std::size_t at : {interior, face, corner}) {
    const Shape s = evaluate(cloud, cloud.x[at], shape);
    ASSERT_TRUE(s.point.regular) << "particle " << at;
    double sum = 0.0;
    Vec3 first = Vec3::Zero(), sum_gradient = Vec3::Zero();
    Eigen::Matrix3d xg = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < cloud.x.size(); ++i) {
      sum += s.psi[i];
      first += s.psi[i] * cloud.x[i];
      sum_gradient += s.gradient[i];
      xg += cloud.x[i] * s.gradient[i].transpose();
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << at;
    EXPECT_LT((first - cloud.x[at]).norm(), 1e-12 * 7.0) << at;  // relative to the cloud's size
    EXPECT_LT(sum_gradient.norm(), 1e-12) << at;
    EXPECT_LT((xg - Eigen::Matrix3d::Identity()).norm(), 1e-12) << at;
    EXPECT_GE(s.point.in_support, 4);  // a linear basis in 3D needs four
    EXPECT_GT(s.point.reciprocal_condition, 1e-6) << at;
  }
}

TEST_P(RkReproduction, GradientIsTheDerivativeOfTheFunctions) {
  // Central differences of Psi_I with h = 1e-6 agree with the exact gradient to O(h^2) plus
  // round-off over h, about 1e-9.
  const KernelShape shape = GetParam();
  const Cloud cloud = perturbed_cloud(shape == KernelShape::cubical ? 1.5 : 1.8);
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
  const Cloud cloud = perturbed_cloud(shape == KernelShape::cubical ? 1.5 : 1.8);
  const std::size_t interior = (3 * 7 + 3) * 7 + 3, face = (0 * 7 + 3) * 7 + 3, corner = 0;
  for (std::size_t at : {interior, face, corner}) {
    const Shape direct = evaluate(cloud, cloud.x[at], shape);
    std::vector<double> weight(cloud.x.size()), psi(cloud.x.size());
    std::vector<Vec3> gradient(cloud.x.size());
    for (std::size_t i = 0; i < cloud.x.size(); ++i)
      weight[i] = kernel_value(cloud.x[at] - cloud.x[i], cloud.support[i], shape) * cloud.weight[i];
    const RkPoint point = rk_shape_functions_from_weights(cloud.x[at], cloud.x, weight, 1.5, psi, gradient);
    ASSERT_TRUE(point.regular) << at;
    double worst_psi = 0.0, sum = 0.0;
    Vec3 sum_gradient = Vec3::Zero();
    Eigen::Matrix3d xg = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < cloud.x.size(); ++i) {
      worst_psi = std::max(worst_psi, std::fabs(psi[i] - direct.psi[i]));
      sum += psi[i];
      sum_gradient += gradient[i];
      xg += cloud.x[i] * gradient[i].transpose();
    }
    EXPECT_LT(worst_psi, 1e-12) << at;
    EXPECT_NEAR(sum, 1.0, 1e-12) << at;
    EXPECT_LT(sum_gradient.norm(), 1e-12) << at;
    EXPECT_LT((xg - Eigen::Matrix3d::Identity()).norm(), 1e-12) << at;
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
