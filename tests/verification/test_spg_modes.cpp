// MC-SPG's low-energy modes under compression (spg_mode_control.hpp), through the full model
// path: a particle strip squeezed far past yield follows the bilinear answer, and without the
// mode control (QM = 0) it folds up and loses its load.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/domain.hpp"
#include "../support/deck_text.hpp"
#include "../support/hex_block.hpp"
#include "../support/spg_deck.hpp"

using namespace solver;

namespace {

using test_support::field;
using test_support::ifield;

struct StripResult {
  double force = 0.0;          // |z reaction| at the top end, at the end
  double log_strain = 0.0;     // ln(L0 / L) at the end
  double energy_ratio = 0.0;   // (kinetic + internal) / external work at the end
  double mode_share = 0.0;     // the mode control's energy (hourglass) / internal
};

// A 1.5 x 1 x 3 mm strip of 0.25 mm particles (6 x 4 x 12 elements), steel with a 200 MPa yield
// and a 20 GPa tangent (the joints' sheet), its end layers z = 0 and 3 driven towards each other
// at 3 mm/ms (ramped over 0.02 ms), free across the load everywhere (frictionless platens): a
// uniform uniaxial compression to a log strain of about 0.2 in 0.1 ms. `qm` is the part's
// *HOURGLASS QM (the mode control's scale).
StripResult squeeze_strip(double qm) {
  const test_support::Block strip{6, 4, 12, 0.25};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(0.1) + "\n" + strip.mesh([](int, int, int) { return 1; });
  d += "*PART\nstrip\n" + ifield(1) + ifield(1) + ifield(1) + ifield(0) + ifield(1) + "\n";
  d += "*HOURGLASS\n" + ifield(1) + ifield(0) + field(qm) + "\n";
  d += test_support::spg_section(1, 1.5, 0, 15, 10.0) + test_support::steel(1, 200.0, 20000.0);
  for (int set = 1; set <= 2; ++set) {
    d += "*SET_NODE_LIST\n" + ifield(set) + "\n";
    int count = 0;
    for (int j = 0; j <= strip.ny; ++j)
      for (int i = 0; i <= strip.nx; ++i, ++count) d += ifield(strip.node(i, j, set == 1 ? 0 : strip.nz)) + (count % 8 == 7 ? "\n" : "");
    d += "\n*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(set) + ifield(3) + ifield(0) + ifield(1) + field(set == 1 ? 3.0 : -3.0) + "\n";
  }
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(0.0, 20) + "\n" + field(0.02, 20) + field(1.0, 20) + "\n" +
       field(10.0, 20) + field(1.0, 20) + "\n*END\n";
  const Model model = test_support::build(d);
  Domain domain(model);
  StripResult r;
  while (domain.time() < 0.1 - 1e-12) {
    const auto failure = domain.step(std::min(domain.stable_time_step(), 0.1 - domain.time()));
    if (failure) ADD_FAILURE() << failure->message;
    if (failure) return r;
    for (const Reaction& reaction : domain.reactions())
      if (reaction.set == 2) r.force = std::abs(reaction.force.z());
  }
  const auto z = [&](int i, int j, int k) { return domain.positions()[static_cast<std::size_t>(strip.node(i, j, k) - 1)].z(); };
  r.log_strain = std::log(3.0 / (z(0, 0, strip.nz) - z(0, 0, 0)));
  const GlobalState& g = domain.global();
  r.energy_ratio = (g.kinetic + g.internal) / g.external_work;  // the hourglass energy is in the internal
  r.mode_share = g.hourglass / g.internal;
  return r;
}

// Uniaxial compression of MAT_PLASTIC_KINEMATIC (bilinear): the true stress
// sigma = sigma_y + E_t (eps - sigma_y / E) at the log strain eps, on the area grown by the
// lateral expansion, elastic (nu sigma / E) and plastic (eps_p / 2, incompressible), in both
// directions across the load.
double bilinear_compression_force(double eps) {
  const double e = test_support::steel_modulus, nu = test_support::steel_poisson, yield = 200.0, tangent = 20000.0;
  const double sigma = yield + tangent * (eps - yield / e);
  const double plastic = eps - sigma / e, lateral = nu * sigma / e + 0.5 * plastic;
  return sigma * 1.5 * 1.0 * std::exp(2.0 * lateral);
}

}  // namespace

// Squeezed to a log strain of 0.2 (ten times the yield strain in plastic flow, the stress past
// 4 GPa), the strip carries the bilinear answer within 2 % (measured -0.7 %; 2 % is what the
// particles' surface quadrature costs in the tension tests too), keeps its energy balance within
// 0.5 % (measured 2e-5), and the mode control stores under 1 % of the internal energy (measured
// 0.3 %): it loads only what a uniform deformation does not describe (at the driven ends).
// Without it (QM = 0) the odd-even modes grow under the compressive stress: the strip folds after
// a peak of 2.9 kN at a log strain of 0.08 and at the end carries under a fifth of the answer
// (measured 3 %).
TEST(SpgModes, AStripSqueezedFarPastYieldFollowsTheBilinearAnswerAndFoldsWithoutTheModeControl) {
  const StripResult held = squeeze_strip(0.1);
  ASSERT_GT(held.log_strain, 0.19);
  const double expected = bilinear_compression_force(held.log_strain);
  EXPECT_NEAR(held.force / expected, 1.0, 0.02) << held.force << " N against " << expected << " N at eps " << held.log_strain;
  EXPECT_NEAR(held.energy_ratio, 1.0, 0.005);
  EXPECT_LT(held.mode_share, 0.01);
  const StripResult free_modes = squeeze_strip(0.0);
  EXPECT_LT(free_modes.force, 0.2 * bilinear_compression_force(free_modes.log_strain)) << free_modes.force << " N";
}
