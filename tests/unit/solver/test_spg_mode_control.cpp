// The particles' low-energy mode control (spg_mode_control.hpp): springs along the bonds that
// load only what the deformation gradients do not describe, their forces W's exact gradient.
//  - an affine motion (stretch, shear and a rotation of a perturbed lattice, the kernel's own
//    gradients) stores nothing and loads nothing: W and every force below round-off;
//  - on a perturbed cloud the forces (central ones plus the pseudo-stress through the kernel's
//    DNI operator) are W's gradient, against central differences to 1e-6, and sum to zero with
//    no moment (round-off): what keeps energy and both momenta;
//  - an odd-even displacement, which the gradients barely see, is resisted;
//  - one pair pulled apart along its bond with the gradients held: the force k q, with
//    k = QM (lambda + 2 mu) h / 4.33, and W = k q^2 / 2.
//  - a pair that left the control (a particle fell singular) stays out when it could come back.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "solver/spg_kernel.hpp"
#include "solver/spg_mode_control.hpp"

using namespace solver;

namespace {

// A 4 x 4 x 4 lattice of spacing 1, each particle moved off it by a fixed pattern (an irregular
// cloud: no symmetry helps the test), with a box kernel of 1.5 spacings; the control's pairs are
// the kernel's rows, k = 1 for each.
struct Cloud {
  std::vector<Vec3> start;
  SpgKernel kernel;
  SpgModeControl control;
};
void make(Cloud& c) {
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        c.start.emplace_back(i + 0.1 * std::sin(1.0 + i + 3 * j + 9 * k), j + 0.1 * std::cos(2.0 + i * j + k), k + 0.07 * std::sin(0.5 * i + k));
  const std::size_t n = c.start.size();
  c.kernel.build(c.start, std::vector<Vec3>(n, Vec3::Constant(1.5)), std::vector<double>(n, 1.0), KernelShape::cubical);
  std::vector<unsigned char> regular(n);
  for (std::size_t p = 0; p < n; ++p) regular[p] = c.kernel.regular(p) ? 1 : 0;
  c.control.rebuild(c.kernel.neighbours(), regular, std::vector<double>(n, 13.0 / 3.0), c.start,
                    std::vector<Mat3>(n, Mat3::Identity()));
}

struct Loads {
  double energy = 0.0;
  std::vector<Vec3> force;  // internal convention, the pseudo-stress's share included
};
// W and its forces at positions x, the kernel's reference being the start (F^r = I).
Loads loads(Cloud& c, const std::vector<Vec3>& x) {
  const std::size_t n = x.size();
  std::vector<Vec3> u(n), central(n, Vec3::Zero());
  for (std::size_t p = 0; p < n; ++p) u[p] = x[p] - c.start[p];
  std::vector<Mat3> f(n), pseudo(n, Mat3::Zero());
  c.kernel.deformation_gradient(u, f);
  SpgModeControl fresh = c.control;  // a copy: its energy is W itself
  Loads l;
  l.energy = fresh.add_forces(x, f, central, pseudo);
  l.force.resize(n);
  c.kernel.internal_forces(pseudo, l.force);
  for (std::size_t p = 0; p < n; ++p) l.force[p] += central[p];
  return l;
}

}  // namespace

TEST(SpgModeControl, AnAffineMotionStoresAndLoadsNothing) {
  Cloud c;
  make(c);
  // Every lattice pair within the box: 144 along the axes, 216 across faces, 108 across the cubes.
  ASSERT_EQ(c.control.pairs(), 468u);
  Mat3 a;
  a << 1.1, 0.2, 0.0, -0.05, 0.9, 0.1, 0.0, 0.3, 1.2;
  const Mat3 f = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix() * a;
  std::vector<Vec3> x(c.start.size());
  for (std::size_t p = 0; p < x.size(); ++p) x[p] = f * c.start[p] + Vec3(5.0, -2.0, 1.0);
  const Loads l = loads(c, x);
  EXPECT_LT(std::abs(l.energy), 1e-24);
  for (std::size_t p = 0; p < x.size(); ++p) EXPECT_LT(l.force[p].norm(), 1e-11) << "particle " << p;
}

TEST(SpgModeControl, TheForcesAreTheExactGradientOfTheEnergyAndKeepBothMomenta) {
  Cloud c;
  make(c);
  const std::size_t n = c.start.size();
  std::vector<Vec3> x(n);
  for (std::size_t p = 0; p < n; ++p)
    x[p] = 1.05 * c.start[p] + 0.03 * Vec3(std::sin(3.0 * p), std::cos(5.0 * p), std::sin(7.0 * p + 1.0));
  const Loads l = loads(c, x);
  ASSERT_GT(l.energy, 0.0);
  Vec3 sum = Vec3::Zero(), moment = Vec3::Zero();
  double largest = 0.0;
  for (std::size_t p = 0; p < n; ++p) sum += l.force[p], moment += x[p].cross(l.force[p]), largest = std::max(largest, l.force[p].norm());
  EXPECT_LT(sum.norm(), 1e-13 * largest * n);
  EXPECT_LT(moment.norm(), 1e-12 * largest * n);
  const double h = 1e-6;
  for (std::size_t p : {0u, 5u, 21u, 42u, 63u})
    for (int d = 0; d < 3; ++d) {
      std::vector<Vec3> plus = x, minus = x;
      plus[p][d] += h, minus[p][d] -= h;
      const double gradient = (loads(c, plus).energy - loads(c, minus).energy) / (2.0 * h);
      EXPECT_NEAR(l.force[p][d], gradient, 1e-6 * largest) << "particle " << p << ", direction " << d;
    }
}

TEST(SpgModeControl, AnOddEvenDisplacementIsResisted) {
  Cloud c;
  make(c);
  const std::size_t n = c.start.size();
  std::vector<Vec3> x(n), displacement(n);
  for (std::size_t p = 0; p < n; ++p) {
    const int parity = (p % 4 + p / 4 % 4 + p / 16) % 2 == 0 ? 1 : -1;  // (-1)^(i + j + k)
    displacement[p] = 0.01 * parity * Vec3(1.0, 0.5, -0.3);
    x[p] = c.start[p] + displacement[p];
  }
  const Loads l = loads(c, x);
  double work = 0.0;
  for (std::size_t p = 0; p < n; ++p) work += l.force[p].dot(displacement[p]);
  EXPECT_GT(l.energy, 0.0);
  EXPECT_GT(work, 0.0);  // internal convention (M a = -f): a resisting force points along the displacement
}

TEST(SpgModeControl, OnePairPulledApartCarriesKTimesItsStretchAndStoresHalfKStretchSquared) {
  // Two particles 1 apart along x; QM (lambda + 2 mu) h = 0.1 * 282692 * 0.5 (steel, h 0.5 mm).
  const std::vector<Vec3> start{Vec3::Zero(), Vec3::UnitX()};
  NeighbourLists bonds;
  bonds.offset = {0, 2, 4};
  bonds.index = {0, 1, 0, 1};
  const double scale = 0.1 * 282692.0 * 0.5, k = scale / (13.0 / 3.0);
  SpgModeControl control;
  const std::vector<Mat3> held(2, Mat3::Identity());
  control.rebuild(bonds, std::vector<unsigned char>(2, 1), std::vector<double>(2, scale), start, held);
  ASSERT_EQ(control.pairs(), 1u);
  EXPECT_DOUBLE_EQ(control.row_bounds()[0], 2.0 * k);
  double energy = 0.0;
  std::vector<Vec3> force(2, Vec3::Zero());
  std::vector<Mat3> pseudo(2, Mat3::Zero());
  for (const double q : {0.1, 0.25, 0.2}) {  // out, further, back: W follows the stretch
    force.assign(2, Vec3::Zero());
    energy += control.add_forces(std::vector<Vec3>{start[0], start[1] + q * Vec3::UnitX()}, held, force, pseudo);
    EXPECT_NEAR(force[1].x(), k * q, 1e-12 * k);
    EXPECT_NEAR(force[0].x(), -k * q, 1e-12 * k);
    EXPECT_NEAR(energy, 0.5 * k * q * q, 1e-12 * k);
  }
}

TEST(SpgModeControl, APairThatLeftDoesNotComeBackWithEnergyItNeverStored) {
  // Two particles 1 apart along x, their bond stretched by 0.2 while one of them is singular
  // (the pair out of the control), then regular again at the next rebuild: the pair stays out,
  // and W does not jump by k 0.2^2 / 2 from nothing.
  const std::vector<Vec3> start{Vec3::Zero(), Vec3::UnitX()};
  NeighbourLists bonds;
  bonds.offset = {0, 2, 4};
  bonds.index = {0, 1, 0, 1};
  const std::vector<double> scale(2, 13.0 / 3.0);  // k = 1
  const std::vector<Mat3> held(2, Mat3::Identity());
  SpgModeControl control;
  control.rebuild(bonds, std::vector<unsigned char>(2, 1), scale, start, held);
  ASSERT_EQ(control.pairs(), 1u);
  control.rebuild(bonds, std::vector<unsigned char>{1, 0}, scale, start, held);
  EXPECT_EQ(control.pairs(), 0u);
  control.rebuild(bonds, std::vector<unsigned char>(2, 1), scale, start, held);
  EXPECT_EQ(control.pairs(), 0u);
  std::vector<Vec3> force(2, Vec3::Zero());
  std::vector<Mat3> pseudo(2, Mat3::Zero());
  EXPECT_EQ(control.add_forces(std::vector<Vec3>{start[0], start[1] + 0.2 * Vec3::UnitX()}, held, force, pseudo), 0.0);
  EXPECT_EQ(force[1].norm(), 0.0);
}
