// Every *SECTION_SOLID_SPG KERNEL the solver runs, verified against answers known
// in closed form or by the hexahedra, through the whole model path (deck text, model builder,
// domain); the one it cannot run refused:
//  - uniaxial tension of an all-SPG block, lateral contraction free: the end force against the
//    bilinear answer sigma(eps) A(eps) of its material (2 %);
//  - a free-flying, spinning block: linear momentum to round-off and kinetic energy kept;
//  - simple shear to a shear strain of 2 against the hexahedra's uniform answer (2 %);
//  - KERNEL 1 (Eulerian) an input error at its field (it carried a quarter of the tension
//    block's force at 1 % strain and softened as it was pulled).
// KERNEL 0 (updated Lagrangian) and 2 (pseudo-Lagrangian) are one kernel with other SMSTEP
// defaults (15 and 30 steps between kernel updates); each is run.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "keyword/reader.hpp"
#include "solver/domain.hpp"
#include "solver/model_builder.hpp"
#include "../support/deck_text.hpp"
#include "../support/hex_block.hpp"
#include "../support/spg_deck.hpp"

using namespace solver;
using test_support::Block;
using test_support::build;
using test_support::field;
using test_support::ifield;

namespace {

constexpr double rho = test_support::steel_density, E = test_support::steel_modulus, nu = test_support::steel_poisson;  // mm, ms, g, N, MPa

// The block as part 1: *SECTION_SOLID_SPG 1 with DX = 1.5, the KERNEL given, SMSTEP its default,
// no bond failure; material 1 as `material` gives it.
std::string block_part(const Block& block, int kernel, const std::string& material) {
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block.mesh([](int, int, int) { return 1; }) +
         test_support::part(1, 1, 1) + test_support::spg_section(1, 1.5, kernel, 0, 1e10) + material;
}

// A node set of the block's nodes that `pick(i, j, k)` selects.
template <class Pick>
std::string node_set(int sid, const Block& block, Pick pick) {
  std::string d = "*SET_NODE_LIST\n" + ifield(sid) + "\n";
  int count = 0;
  for (int k = 0; k <= block.nz; ++k)
    for (int j = 0; j <= block.ny; ++j)
      for (int i = 0; i <= block.nx; ++i)
        if (pick(i, j, k)) d += ifield(block.node(i, j, k)) + (++count % 8 == 0 ? "\n" : "");
  return d + (count % 8 == 0 ? "" : "\n");
}

// A velocity that ramps from 0 to 1 over `ramp` ms and then holds (curve 1).
std::string ramp_curve(double ramp) {
  return "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(0.0, 20) + "\n" + field(ramp, 20) + field(1.0, 20) + "\n" +
         field(10.0, 20) + field(1.0, 20) + "\n";
}

void run_to(Domain& domain, double end, const std::function<void()>& each_step = {}) {
  while (domain.time() < end - 1e-12) {
    const auto failure = domain.step(std::min(domain.stable_time_step(), end - domain.time()));
    ASSERT_FALSE(failure.has_value()) << failure->message;
    if (each_step) each_step();
  }
}

class SpgKernelRun : public ::testing::TestWithParam<int> {};

}  // namespace

// A 6 x 6 x 12 mm block of particles at 1 mm spacing, steel with a 200 MPa yield and a 2 GPa
// tangent modulus, its end layers pulled apart at 2 mm/ms each (ramped over 0.02 ms), free in x
// and y. Against the log strain of its length: sigma = (sigma_y + H eps) / (1 + H / E) with
// H = E E_t / (E - E_t), on the area A_0 exp(-eps_p) (1 - nu sigma / E)^2. Direct nodal
// integration misses part of the boundary's quadrature, an error that falls with the share of
// particles on the surface: measured 1.0 % low here at every strain from 0.5 % to 3 % (2.0 % on a
// 4 x 4 section), held to 2 %.
TEST_P(SpgKernelRun, UniaxialTensionCarriesTheBilinearForce) {
  const Block block{6, 6, 12, 1.0};
  constexpr double yield = 200.0, tangent = 2000.0, speed = 2.0;
  std::string d = block_part(block, GetParam(),
                             test_support::steel(1, yield, tangent));
  d += node_set(1, block, [&](int, int, int k) { return k == 0; }) + node_set(2, block, [&](int, int, int k) { return k == block.nz; });
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(1) + ifield(3) + ifield(0) + ifield(1) + field(-speed) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(2) + ifield(3) + ifield(0) + ifield(1) + field(speed) + "\n";
  d += ramp_curve(0.02) + "*END\n";
  const Model model = build(d);
  Domain domain(model);
  const double hardening = E * tangent / (E - tangent);
  const auto bottom = static_cast<std::size_t>(block.node(0, 0, 0) - 1), top = static_cast<std::size_t>(block.node(0, 0, block.nz) - 1);
  int checked = 0;
  double next = 0.005;
  run_to(domain, 0.105, [&] {
    const double strain = std::log((domain.positions()[top].z() - domain.positions()[bottom].z()) / block.nz);
    if (strain < next) return;
    next += 0.005;
    double force = 0.0;
    for (const Reaction& r : domain.reactions())
      if (r.set == 2) force = r.force.z();
    const double sigma = (yield + hardening * strain) / (1.0 + hardening / E), plastic = strain - sigma / E;
    const double area = block.nx * block.ny * std::exp(-plastic) * std::pow(1.0 - nu * sigma / E, 2);
    EXPECT_NEAR(std::abs(force) / (sigma * area), 1.0, 0.02) << "at a log strain of " << strain;
    ++checked;
  });
  EXPECT_GE(checked, 6);  // 0.5 % to 3 %
}

// A 5 x 5 x 5 mm steel block flying at 5 mm/ms and spinning at 2 rad/ms about its centre's z
// axis, with a particle-scale ripple of 0.5 mm/ms on top, for 0.2 ms (about 2,700 steps; 180
// kernel updates, 90 with KERNEL 2): its linear momentum keeps to round-off (the internal forces
// sum to zero), and kinetic plus internal energy keeps to the O(dt^2) error of central
// differences (5e-5 of the kinetic energy measured, held to 1e-3).
TEST_P(SpgKernelRun, FreeFlightKeepsMomentumAndEnergy) {
  const Block block{5, 5, 5, 1.0};
  std::string d = block_part(block, GetParam(),
                             test_support::steel(1, 200.0, 2000.0));
  d += "*INITIAL_VELOCITY_NODE\n";
  for (int k = 0; k <= block.nz; ++k)
    for (int j = 0; j <= block.ny; ++j)
      for (int i = 0; i <= block.nx; ++i) {
        const Vec3 x(i, j, k), spin = Vec3(0.0, 0.0, 2.0).cross(x - Vec3(2.5, 2.5, 2.5));
        const Vec3 ripple = 0.5 * Vec3((i + j + k) % 2 ? 1.0 : -1.0, 0.0, 0.0);
        const Vec3 v = Vec3(5.0, 0.0, 0.0) + spin + ripple;
        d += ifield(block.node(i, j, k)) + field(v.x()) + field(v.y()) + field(v.z()) + "\n";
      }
  d += "*END\n";
  const Model model = build(d);
  Domain domain(model);
  ASSERT_FALSE(domain.step(domain.stable_time_step()).has_value());
  const GlobalState start = domain.global();
  double scale = 0.0;  // sum m |v|
  for (std::size_t n = 0; n < domain.masses().size(); ++n) scale += domain.masses()[n] * model.initial_velocity[n].norm();
  run_to(domain, 0.2);
  const GlobalState& end = domain.global();
  EXPECT_LT((end.momentum - start.momentum).norm(), 1e-12 * scale);
  EXPECT_NEAR((end.kinetic + end.internal) / start.kinetic, 1.0, 1e-3);
  EXPECT_GT(domain.particles().kernel_updates(), 20);
  EXPECT_EQ(domain.particles().n_failed(), 0u);
}

INSTANTIATE_TEST_SUITE_P(UpdatedAndPseudoLagrangian, SpgKernelRun, ::testing::Values(0, 2),
                         [](const ::testing::TestParamInfo<int>& info) { return "KERNEL" + std::to_string(info.param); });

// KERNEL 1 is refused at its field, with a message that says what to use instead.
TEST(SpgKernelOption, EulerianKernelIsAnInputErrorAtItsField) {
  const Block block{2, 2, 2, 1.0};
  const std::string d = block_part(block, 1, "*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + "\n") + "*END\n";
  keyword::Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck_text(d, "/tmp/eulerian.k", diagnostics);
  ASSERT_FALSE(diagnostics.has_errors());
  (void)build_model(deck, diagnostics);
  ASSERT_EQ(diagnostics.n_errors(), 1u);
  const keyword::Diagnostic& error = diagnostics.all().front();
  EXPECT_EQ(error.keyword, "*SECTION_SOLID_SPG");
  EXPECT_EQ(error.field, "kernel");
  EXPECT_NE(error.message.find("KERNEL=1 (Eulerian) is not supported"), std::string::npos) << error.message;
}


namespace {

// The simple-shear block: 8 x 8 x 8 mm at 1 mm spacing, its whole surface driven as
// x = X + gamma Z about the middle (v_x = 10/ms (z - 4), y and z held), steel with a 200 MPa
// yield and a 2 GPa tangent modulus (kinematic hardening), `section` its part's section card(s).
struct ShearSample {
  double gamma;
  Vec3 stress;         // xz, xx, zz at the centre (the centre particle; the centre elements' mean)
  double mean_stress;  // there: (xx + yy + zz) / 3
  double shear_low, shear_high;  // particles: the extremes of xz over the 27 round the centre
  double deviation;    // particles: the largest distance of an inner one from the affine motion
};
constexpr double shear_rate = 10.0;  // 1/ms

std::vector<ShearSample> simple_shear(const std::string& section, bool particles, double end_gamma, int n = 8) {
  const Block block{n, n, n, 1.0};
  const int c = n / 2;
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block.mesh([](int, int, int) { return 1; }) +
                  test_support::part(1, 1, 1) + section + test_support::steel(1, 200.0, 2000.0);
  for (int k = 0; k <= block.nz; ++k)
    for (int j = 0; j <= block.ny; ++j)
      for (int i = 0; i <= block.nx; ++i) {
        if (i > 0 && i < block.nx && j > 0 && j < block.ny && k > 0 && k < block.nz) continue;
        const int n = block.node(i, j, k);
        d += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n" + ifield(n) + ifield(1) + ifield(0) + ifield(1) + field(shear_rate * (k - c)) + "\n";
        d += "*BOUNDARY_SPC_NODE\n" + ifield(n) + ifield(0) + ifield(0) + ifield(1) + ifield(1) + "\n";
      }
  d += ramp_curve(1e-6) + "*END\n";
  const Model model = build(d);
  Domain domain(model);
  std::vector<ShearSample> samples;
  double next = 0.25;
  run_to(domain, end_gamma / shear_rate, [&] {
    const double gamma = shear_rate * domain.time();
    if (gamma < next - 1e-9) return;
    next += 0.25;
    ShearSample sample{gamma, Vec3::Zero(), 0.0, 1e30, -1e30, 0.0};
    if (particles) {
      const SpgParticles& p = domain.particles();
      auto stress = [&](int i, int j, int k) -> const std::array<double, 6>& {
        return p.point(static_cast<std::size_t>(p.particle_of(static_cast<std::size_t>(block.node(i, j, k) - 1)))).stress;
      };
      const auto& s = stress(c, c, c);
      sample.stress = Vec3(s[5], s[0], s[2]), sample.mean_stress = (s[0] + s[1] + s[2]) / 3.0;
      for (int k = c - 1; k <= c + 1; ++k)
        for (int j = c - 1; j <= c + 1; ++j)
          for (int i = c - 1; i <= c + 1; ++i)
            sample.shear_low = std::min(sample.shear_low, stress(i, j, k)[5]), sample.shear_high = std::max(sample.shear_high, stress(i, j, k)[5]);
      for (int k = 1; k < block.nz; ++k)
        for (int j = 1; j < block.ny; ++j)
          for (int i = 1; i < block.nx; ++i) {
            const Vec3 affine = Vec3(i, j, k) + Vec3(gamma * (k - c), 0.0, 0.0);
            sample.deviation = std::max(sample.deviation, (domain.positions()[static_cast<std::size_t>(block.node(i, j, k) - 1)] - affine).norm());
          }
    } else {
      for (int k = c - 1; k <= c; ++k)
        for (int j = c - 1; j <= c; ++j)
          for (int i = c - 1; i <= c; ++i) {
            const auto& s = domain.solid_states()[static_cast<std::size_t>((k * block.ny + j) * block.nx + i)].point.stress;
            sample.stress += Vec3(s[5], s[0], s[2]) / 8.0, sample.mean_stress += (s[0] + s[1] + s[2]) / 24.0;
          }
    }
    samples.push_back(sample);
  });
  return samples;
}

}  // namespace

// Simple shear to a shear strain of 2 (the paper's large-deformation claim for its adaptive
// Lagrangian kernel): the particles' centre follows the hexahedra's, whose uniform deformation
// gives the material's own Jaumann answer (with kinematic hardening the shear stress rises to
// 781 MPa at gamma = 1.5 and falls as the back stress turns with the material, while the normal
// stresses grow to +-940 MPa), and the inner particles stay on the affine motion. Measured at
// every quarter of gamma: the shear stress within 0.6 % of the peak, the normal stress
// difference (xx - zz) / 2 within 0.8 %, the 27 particles round the centre within 0.6 %, the
// inner particles within 0.0125 mm (1.25 % of the spacing) of the affine motion; all held to
// 2 % (and 5 % of the spacing). The mean stress, zero in the answer (plastic flow keeps the
// volume), is the particles' one error here: the driven surface's share of the boundary
// quadrature that direct nodal integration misses (docs/verification.md) dilates the inside a
// little, 111 MPa at gamma = 2, and it falls with the spacing over the block's size (at gamma = 1:
// 63 / 39 / 21 MPa for 4 / 8 / 12 spacings): held to 15 % of the peak shear stress at 8 spacings
// (14 % measured), and at gamma = 1 to fall by at least 1.4 from 4 spacings to 8 (1.6).
TEST_P(SpgKernelRun, SimpleShearToAStrainOfTwoFollowsTheHexahedra) {
  const std::string spg_section = test_support::spg_section(1, 1.5, GetParam(), 0, 1e10);
  const std::vector<ShearSample> spg = simple_shear(spg_section, true, 2.0);
  const std::vector<ShearSample> hex = simple_shear("*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n", false, 2.0);
  ASSERT_EQ(spg.size(), 8u);
  ASSERT_EQ(hex.size(), spg.size());
  double peak = 0.0;
  for (const ShearSample& h : hex) peak = std::max(peak, std::abs(h.stress.x()));
  EXPECT_NEAR(peak, 781.0, 5.0);  // the hexahedra's own answer, as measured (a check on the deck)
  for (std::size_t k = 0; k < spg.size(); ++k) {
    SCOPED_TRACE("gamma " + std::to_string(spg[k].gamma));
    const ShearSample &s = spg[k], &h = hex[k];
    EXPECT_NEAR(s.stress.x(), h.stress.x(), 0.02 * peak);
    EXPECT_NEAR(s.shear_low, h.stress.x(), 0.02 * peak);
    EXPECT_NEAR(s.shear_high, h.stress.x(), 0.02 * peak);
    EXPECT_NEAR(s.stress.y() - s.stress.z(), h.stress.y() - h.stress.z(), 2.0 * 0.02 * peak);
    EXPECT_LT(std::abs(s.mean_stress), 0.15 * peak);
    EXPECT_LT(s.deviation, 0.05);
  }
  const std::vector<ShearSample> coarse = simple_shear(spg_section, true, 1.0, 4);
  ASSERT_EQ(coarse.size(), 4u);
  EXPECT_GT(coarse.back().mean_stress, 1.4 * spg[3].mean_stress);
  EXPECT_GT(spg[3].mean_stress, 0.0);
}
