// Material updates against closed-form answers, plane stress (shells) and 3D (solids): Hooke's
// law, the bilinear uniaxial curve with ETAN as its slope, the Bauschinger shift of kinematic
// hardening (reverse yield at sigma_max - 2 sigma_0), the symmetric reverse yield of isotropic
// hardening, a yield curve followed, and purely elastic volume change under plastic flow.

#include <gtest/gtest.h>

#include <cmath>

#include "solver/material.hpp"

using namespace solver;

namespace {

constexpr double E = 210000.0, nu = 0.3, sigma0 = 200.0, Et = 2000.0;

// The lateral strain increment that makes `lateral_stress` vanish, by the secant method from the
// elastic and the incompressible guesses.
template <class Stress>
double lateral_strain(double dxx, Stress&& lateral_stress) {
  double a = -nu * dxx, fa = lateral_stress(a);
  double b = -0.5 * dxx, fb = lateral_stress(b);
  for (int i = 0; i < 60 && std::fabs(fb) > 1e-10; ++i) {
    const double c = b - fb * (b - a) / (fb - fa);
    a = b, fa = fb, b = c, fb = lateral_stress(b);
  }
  return b;
}

// One uniaxial-stress step: the lateral strain increment that keeps sigma_yy = 0, then applied;
// `state` holds the new stress.
void uniaxial_step(const Material& m, double dxx, ShellPointState& state) {
  const double b = lateral_strain(dxx, [&](double dyy) {
    ShellPointState trial = state;
    update_plane_stress(m, {dxx, dyy, 0.0}, trial);
    return trial.stress[1];
  });
  update_plane_stress(m, {dxx, b, 0.0}, state);
}

// The analytic bilinear curve for monotonic uniaxial tension: slope E, then ETAN past yield.
double bilinear(double strain) { return strain <= sigma0 / E ? E * strain : sigma0 + Et * (strain - sigma0 / E); }

}  // namespace

TEST(Material, ElasticIsHookesLawInPlaneStress) {
  const Material m = ElasticMaterial{7.85e-3, E, nu};
  ShellPointState s;
  const double dzz = update_plane_stress(m, {1e-4, 2e-4, 5e-5}, s);
  EXPECT_NEAR(s.stress[0], E / (1 - nu * nu) * (1e-4 + nu * 2e-4), 1e-9);
  EXPECT_NEAR(s.stress[1], E / (1 - nu * nu) * (2e-4 + nu * 1e-4), 1e-9);
  EXPECT_NEAR(s.stress[2], E / (1 + nu) * 5e-5, 1e-9);  // sigma_xy = 2 G eps_xy
  EXPECT_NEAR(dzz, -nu / (1 - nu) * 3e-4, 1e-18);
}

TEST(Material, PlasticKinematicBelowYieldIsElastic) {
  const Material elastic = ElasticMaterial{7.85e-3, E, nu};
  const Material plastic = PlasticKinematicMaterial{7.85e-3, E, nu, sigma0, Et, 0.0};
  ShellPointState a, b;
  update_plane_stress(elastic, {3e-4, -1e-4, 2e-4}, a);
  update_plane_stress(plastic, {3e-4, -1e-4, 2e-4}, b);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.stress[k], b.stress[k], 1e-9);
  EXPECT_EQ(b.plastic_strain, 0.0);
}

TEST(Material, UniaxialTensionFollowsTheBilinearCurve) {
  for (double beta : {0.0, 0.5, 1.0}) {
    const Material m = PlasticKinematicMaterial{7.85e-3, E, nu, sigma0, Et, beta};
    ShellPointState s;
    const double step = 2e-5;
    for (int i = 1; i <= 1000; ++i) {  // up to 2 % strain
      uniaxial_step(m, step, s);
      // Radial return is exact for linear hardening, so the curve is matched to round-off.
      ASSERT_NEAR(s.stress[0], bilinear(i * step), 1e-6 * sigma0) << "beta " << beta << " strain " << i * step;
    }
    // Plastic strain: total minus elastic part, sigma / E.
    EXPECT_NEAR(s.plastic_strain, 0.02 - s.stress[0] / E, 1e-9);
  }
}

TEST(Material, KinematicHardeningShowsTheBauschingerShift) {
  // Load to 1 % strain, then reverse: with beta = 0 the elastic range keeps its size 2 sigma_0,
  // so reverse yielding starts at sigma_max - 2 sigma_0; with beta = 1 it starts at -sigma_max.
  for (double beta : {0.0, 1.0}) {
    const Material m = PlasticKinematicMaterial{7.85e-3, E, nu, sigma0, Et, beta};
    ShellPointState s;
    const double step = 1e-5;
    for (int i = 0; i < 1000; ++i) uniaxial_step(m, step, s);
    const double sigma_max = s.stress[0];
    EXPECT_NEAR(sigma_max, bilinear(0.01), 1e-6 * sigma0);
    const double expected_reverse_yield = beta == 0.0 ? sigma_max - 2.0 * sigma0 : -sigma_max;
    // Unload elastically until the plastic strain moves again.
    double previous = s.plastic_strain, yield_at = 0.0;
    for (int i = 0; i < 5000; ++i) {
      const double before = s.stress[0];
      uniaxial_step(m, -step / 10, s);
      if (s.plastic_strain > previous + 1e-12) {
        yield_at = before;  // the last elastic stress: within one step of the yield point
        break;
      }
      previous = s.plastic_strain;
    }
    // One unloading step changes the stress by E * 1e-6 = 0.21 MPa: the tolerance.
    EXPECT_NEAR(yield_at, expected_reverse_yield, E * step / 10) << "beta " << beta;
  }
}

TEST(Material, PlaneStressHoldsUnderBiaxialPlasticFlow) {
  // Equibiaxial stretching: sigma_xx = sigma_yy and the thickness strain keeps sigma_zz = 0,
  // which for a plastic point means a thickness rate close to -(dxx + dyy) (incompressible flow).
  const Material m = PlasticKinematicMaterial{7.85e-3, E, nu, sigma0, 0.0, 1.0};  // perfectly plastic
  ShellPointState s;
  double dzz = 0.0;
  for (int i = 0; i < 500; ++i) dzz = update_plane_stress(m, {1e-4, 1e-4, 0.0}, s);
  EXPECT_NEAR(s.stress[0], s.stress[1], 1e-9);
  EXPECT_NEAR(s.stress[0], sigma0, 1e-6 * sigma0);  // von Mises under equibiaxial stress: sigma = sigma_0
  EXPECT_NEAR(dzz, -2e-4, 1e-9);
}

TEST(Material, PiecewiseLinearFollowsItsYieldCurve) {
  // Yield 200 -> 250 MPa over 1 % plastic strain, then 250 -> 300 over the next 4 %, extended.
  const Material m = PiecewiseLinearMaterial{7.85e-3, E, nu, {0.0, 0.01, 0.05}, {200.0, 250.0, 300.0}};
  // Uniaxial: sigma = Y(eps - sigma/E); on a segment of slope H from (p_i, Y_i):
  // sigma = (Y_i + H (eps - p_i)) / (1 + H / E).
  auto expected = [](double eps) {
    if (eps <= 200.0 / E) return E * eps;
    const double p[3] = {0.0, 0.01, 0.05}, y[3] = {200.0, 250.0, 300.0};
    for (int i = 0; i < 2; ++i) {
      const double H = (y[i + 1] - y[i]) / (p[i + 1] - p[i]);
      const double sigma = (y[i] + H * (eps - p[i])) / (1.0 + H / E);
      if (eps - sigma / E <= p[i + 1] || i == 1) return sigma;
    }
    return 0.0;
  };
  ShellPointState s;
  const double step = 5e-5;
  double worst = 0.0;
  for (int i = 1; i <= 1600; ++i) {  // to 8 %: through both segments and onto the extension
    uniaxial_step(m, step, s);
    worst = std::max(worst, std::fabs(s.stress[0] - expected(i * step)));
  }
  // Exact for a piecewise-linear curve but at the steps that cross a kink (one step of error).
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR(s.plastic_strain, 0.08 - s.stress[0] / E, 1e-9);
}

namespace {

// One 3D uniaxial-stress step: the lateral strain increment (the same in y and z) that keeps
// sigma_yy = sigma_zz = 0, found by the secant method, then applied.
void uniaxial_solid_step(const MaterialLaw& law, double dxx, SolidPointState& state) {
  const double b = lateral_strain(dxx, [&](double lateral) {
    SolidPointState trial = state;
    update_solid(law, {dxx, lateral, lateral, 0.0, 0.0, 0.0}, trial);
    return trial.stress[1];
  });
  update_solid(law, {dxx, b, b, 0.0, 0.0, 0.0}, state);
}

}  // namespace

TEST(SolidMaterial, UniaxialTensionAndReversalFollowTheBilinearCurve) {
  // The same curve as the shell's: slope E to sigma_0, then ETAN; reversed after 1 %, reverse
  // yield at sigma_max - 2 sigma_0 (kinematic, BETA = 0) or -sigma_max (isotropic, BETA = 1).
  // The radial return is exact for linear hardening: round-off.
  for (double beta : {0.0, 1.0}) {
    const Material m = PlasticKinematicMaterial{7.85e-3, E, nu, sigma0, Et, beta};
    const MaterialLaw law = material_law(m);
    SolidPointState s;
    const double step = 1e-5;
    for (int i = 1; i <= 1000; ++i) {
      uniaxial_solid_step(law, step, s);
      ASSERT_NEAR(s.stress[0], bilinear(i * step), 1e-6 * sigma0) << "beta " << beta << " strain " << i * step;
      ASSERT_NEAR(s.stress[2], 0.0, 1e-8);
    }
    const double sigma_max = s.stress[0];
    const double expected_reverse_yield = beta == 0.0 ? sigma_max - 2.0 * sigma0 : -sigma_max;
    double previous = s.plastic_strain, yield_at = 0.0;
    for (int i = 0; i < 5000 && yield_at == 0.0; ++i) {
      const double before = s.stress[0];
      uniaxial_solid_step(law, -step / 10, s);
      if (s.plastic_strain > previous + 1e-12) yield_at = before;
      previous = s.plastic_strain;
    }
    // The reverse yield lies within one load step (E x 1e-6 = 0.21 MPa) of the analytic point.
    EXPECT_NEAR(yield_at, expected_reverse_yield, E * step / 10) << "beta " << beta;
  }
}

TEST(SolidMaterial, VolumeChangeStaysElasticUnderPlasticFlow) {
  // J2 flow is deviatoric: after plastic straining the mean stress is still K times the
  // volumetric strain, K = E / (3 (1 - 2 nu)), to round-off.
  const MaterialLaw law = material_law(PiecewiseLinearMaterial{7.85e-3, E, nu, {0.0, 0.1, 1.0}, {200.0, 260.0, 300.0}});
  SolidPointState s;
  const std::array<double, 6> d{3e-4, -1e-4, 0.5e-4, 2e-4, -1e-4, 0.7e-4};
  for (int i = 0; i < 400; ++i) update_solid(law, d, s);
  EXPECT_GT(s.plastic_strain, 0.05);  // well into the curve's first segment and past it
  const double K = E / (3.0 * (1.0 - 2.0 * nu));
  EXPECT_NEAR((s.stress[0] + s.stress[1] + s.stress[2]) / 3.0, K * 400.0 * (d[0] + d[1] + d[2]), 1e-9 * K);
  // And it sits on the yield curve: the equivalent stress is the curve's value.
  const double p = (s.stress[0] + s.stress[1] + s.stress[2]) / 3.0;
  const double q = std::sqrt(1.5 * ((s.stress[0] - p) * (s.stress[0] - p) + (s.stress[1] - p) * (s.stress[1] - p) +
                                    (s.stress[2] - p) * (s.stress[2] - p) +
                                    2.0 * (s.stress[3] * s.stress[3] + s.stress[4] * s.stress[4] + s.stress[5] * s.stress[5])));
  const double expected = s.plastic_strain <= 0.1 ? 200.0 + 600.0 * s.plastic_strain : 260.0 + 40.0 / 0.9 * (s.plastic_strain - 0.1);
  EXPECT_NEAR(q, expected, 1e-9 * expected);
}
