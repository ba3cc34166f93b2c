// Shell verification through the full model path: a deck is read, built into a model and run by
// the shell domain, and the result is compared with a closed-form answer.
//  - one element in uniaxial tension, loaded and reversed: the bilinear curve and the Bauschinger
//    shift of kinematic hardening (reverse yield at sigma_max - 2 sigma_0), within 1 %;
//  - a cantilever strip in free vibration: first frequency against Euler-Bernoulli within 2 %, and
//    total energy conserved within 1 % over several periods;
//  - the same results on one thread and on two.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include <omp.h>

#include "keyword/reader.hpp"
#include "solver/model_builder.hpp"
#include "solver/domain.hpp"
#include "../support/deck_text.hpp"
#include "../support/wave_front.hpp"

using namespace solver;

namespace {

using test_support::build;
using test_support::field;
using test_support::ifield;
using test_support::efield;

constexpr double E = 210000.0, nu = 0.3, rho = 7.85e-3, sigma0 = 200.0, Et = 2000.0;  // mm, ms, g, N, MPa

// Uniaxial tension of one 10 x 10 x 1 element: nodes 1, 4 held in x, node 1 in y, all in z and
// rotation; nodes 2, 3 pulled in x by a velocity that ramps up, holds, and reverses.
std::string tension_deck(double beta) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(2.0) + "\n*NODE\n";
  const double xy[4][2] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (int i = 0; i < 4; ++i) d += ifield(i + 1, 8) + field(xy[i][0], 16) + field(xy[i][1], 16) + field(0.0, 16) + "\n";
  d += "*ELEMENT_SHELL\n" + ifield(1, 8) + ifield(1, 8) + ifield(1, 8) + ifield(2, 8) + ifield(3, 8) + ifield(4, 8) + "\n";
  d += "*PART\nplate\n" + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*SECTION_SHELL\n" + ifield(1) + ifield(2) + field(5.0 / 6.0) + ifield(5) + "\n" + field(1.0) + "\n";
  d += "*MAT_PLASTIC_KINEMATIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + field(sigma0) + field(Et) + field(beta) + "\n";
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n" + ifield(1) + ifield(4) + "\n";
  d += "*SET_NODE_LIST\n" + ifield(2) + "\n" + ifield(2) + ifield(3) + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(2) + ifield(0) + ifield(0) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*BOUNDARY_SPC_NODE\n" + ifield(1) + ifield(0) + ifield(0) + ifield(1) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(2) + ifield(1) + ifield(0) + ifield(1) + field(1.0) + "\n";
  // 0.2 mm/ms for 1 ms (2 % strain), then -0.2 mm/ms, with 0.1 ms ramps (no shock).
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n";
  for (auto [t, v] : std::vector<std::pair<double, double>>{{0, 0}, {0.1, 0.2}, {0.95, 0.2}, {1.05, -0.2}, {3.0, -0.2}})
    d += field(t, 20) + field(v, 20) + "\n";
  return d + "*END\n";
}

// Analytic uniaxial stress after loading to eps_max and reversing (bilinear, linear hardening).
double reversed_bilinear(double eps, double eps_max, bool loading, double beta) {
  auto monotonic = [](double e) { return e <= sigma0 / E ? E * e : sigma0 + Et * (e - sigma0 / E); };
  if (loading) return monotonic(eps);
  const double s_max = monotonic(eps_max);
  const double s_rev = beta == 0.0 ? s_max - 2.0 * sigma0 : -s_max;
  const double s = s_max - E * (eps_max - eps);
  if (s >= s_rev) return s;
  const double eps_rev = eps_max - (s_max - s_rev) / E;
  return s_rev - Et * (eps_rev - eps);
}

}  // namespace

TEST(ShellVerification, UniaxialTensionAndReversalFollowTheBilinearCurve) {
  for (double beta : {0.0, 1.0}) {
    const Model model = build(tension_deck(beta));
    Domain domain(model);
    double eps_max = 0.0, worst = 0.0;
    bool loading = true;
    int checked = 0;
    while (domain.time() < 2.0) {
      ASSERT_FALSE(domain.step(domain.stable_time_step()).has_value());
      const double length = domain.positions()[1].x() - domain.positions()[0].x();
      const double eps = std::log(length / 10.0);  // the material integrates the rate of deformation
      if (loading && eps < eps_max) loading = false;
      eps_max = std::max(eps_max, eps);
      if (domain.time() < 0.2 || (!loading && domain.time() < 1.15)) continue;  // ramps: not quasi-static
      const double sigma = domain.element_states()[0].points[2].stress[0];     // mid-surface point
      const double expected = reversed_bilinear(eps, eps_max, loading, beta);
      worst = std::max(worst, std::fabs(sigma - expected) / std::max(std::fabs(expected), sigma0));
      ++checked;
    }
    EXPECT_GT(checked, 500);
    std::printf("beta %.0f: %d points, worst relative error %.4f, eps_max %.4f\n", beta, checked, worst, eps_max);
    // Within 1 % of the stress (of sigma_0 near zero crossings): the tolerance; the residue
    // is the lateral inertia of a single element, pulled at 1/500 of its wave transit rate.
    EXPECT_LT(worst, 0.01) << "beta " << beta;
  }
}

namespace {

// A cantilever strip, 100 x 10 x 1 mm, nu = 0 (beam and plate theories agree), clamped at x = 0,
// started with the velocity of the static tip-load deflection shape.
std::string cantilever_deck(int n_along) {
  const double length = 100.0, width = 10.0;
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(60.0) + "\n*NODE\n";
  const int nx = n_along + 1;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < nx; ++i)
      d += ifield(j * nx + i + 1, 8) + field(length * i / n_along, 16) + field(width * j, 16) + field(0.0, 16) + "\n";
  d += "*ELEMENT_SHELL\n";
  for (int i = 0; i < n_along; ++i)
    d += ifield(i + 1, 8) + ifield(1, 8) + ifield(i + 1, 8) + ifield(i + 2, 8) + ifield(nx + i + 2, 8) + ifield(nx + i + 1, 8) + "\n";
  d += "*PART\nstrip\n" + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*SECTION_SHELL\n" + ifield(1) + ifield(2) + field(5.0 / 6.0) + ifield(3) + "\n" + field(1.0) + "\n";
  d += "*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(0.0) + "\n";
  d += "*BOUNDARY_SPC_NODE\n" + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += ifield(nx + 1) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*INITIAL_VELOCITY_NODE\n";
  for (int j = 0; j < 2; ++j)
    for (int i = 1; i < nx; ++i) {
      const double s = static_cast<double>(i) / n_along;
      d += ifield(j * nx + i + 1) + field(0.0) + field(0.0) + field(0.5 * s * s * (3.0 - s)) + "\n";
    }
  return d + "*END\n";
}

}  // namespace

TEST(ShellVerification, CantileverFirstFrequencyAndEnergyConservation) {
  const Model model = build(cantilever_deck(20));
  Domain domain(model);
  // Euler-Bernoulli: f1 = (1.8751^2 / (2 pi L^2)) sqrt(E I / (rho A)), sqrt(E I/(rho A)) = t sqrt(E/(12 rho)).
  const double f1 = 1.8751 * 1.8751 / (2.0 * M_PI * 100.0 * 100.0) * 1.0 * std::sqrt(E / (12.0 * rho));  // 1/ms
  const std::size_t tip = 20;  // node 21, at x = L
  std::vector<double> crossings;
  double previous = 0.0, energy0 = -1.0, worst_energy = 0.0;
  while (domain.time() < 5.0 / f1) {
    ASSERT_FALSE(domain.step(domain.stable_time_step()).has_value());
    const GlobalState& g = domain.global();
    const double energy = g.kinetic + g.internal;
    if (energy0 < 0.0) energy0 = energy;
    worst_energy = std::max(worst_energy, std::fabs(energy - energy0) / energy0);
    const double z = domain.positions()[tip].z();
    if (previous > 0.0 && z <= 0.0) crossings.push_back(domain.time());  // downward zero crossings
    previous = z;
  }
  ASSERT_GE(crossings.size(), 4u);
  std::printf("crossings %zu, energy drift %.2e\n", crossings.size(), worst_energy);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // 20 elements along the span resolve the first mode; 2 % is the tolerance for a
  // reasonable mesh (the one-point shell is a little soft in bending, which lowers f).
  std::printf("f = %.5f 1/ms, theory %.5f\n", 1.0 / period, f1);
  EXPECT_NEAR(1.0 / period / f1, 1.0, 0.02) << "f = " << 1.0 / period << " 1/ms, theory " << f1;
  // No external work: kinetic + internal energy stays within 1 % (central differences conserve a
  // shadow energy; the 1 % is the bound, and drift would show as growth here).
  EXPECT_LT(worst_energy, 0.01);
}

TEST(ShellVerification, MassScalingHoldsTheStepAndAddsTheMassItNeeds) {
  // One 10 x 10 x 1 element: its own step is L / c with c the plate wave speed.
  const double c = std::sqrt(E / (rho * (1 - nu * nu)));
  const double natural = 10.0 / c, mass = rho * 100.0 * 1.0;
  for (double requested : {-2.0 * natural, 0.5 * natural}) {
    double dt2ms = requested;
    std::string deck = tension_deck(0.0);
    const std::string control = "*CONTROL_TERMINATION\n";
    char dt2ms_text[16];
    std::snprintf(dt2ms_text, sizeof dt2ms_text, "%10.3e", dt2ms);
    deck.insert(deck.find(control), "*CONTROL_TIMESTEP\n" + field(0.0) + field(0.9) + field(0.0) + field(0.0) + dt2ms_text + "\n");
    const Model model = build(deck);
    dt2ms = model.mass_scaling_step;  // as the deck's ten columns hold it
    Domain domain(model);
    const double dt = domain.stable_time_step();
    // DT2MS < 0: mass is added until the element's step is |DT2MS|; DT2MS > 0: the element is set
    // to the step DT2MS, here by removing mass. Density scales with the square of the step.
    EXPECT_NEAR(dt, 0.9 * std::fabs(dt2ms), 1e-12 * natural) << dt2ms;
    const double factor = (std::fabs(dt2ms) / natural) * (std::fabs(dt2ms) / natural);
    EXPECT_NEAR(domain.added_mass(), mass * (factor - 1.0), 1e-9 * mass) << dt2ms;
    EXPECT_NEAR(domain.total_mass(), mass * factor, 1e-9 * mass);
  }
}

namespace {

// A 5 x 5 mm plate falling at 1 mm/ms onto a fixed 20 x 20 mm plate, both 1 mm thick, elastic,
// frictionless: contact starts when the mid-surfaces are 1 mm apart (half of each thickness).
//
// TSSFAC 0.8: a single free element's breathing mode has omega = 2 c sqrt(1 + nu) / L, so its
// stable step is L / (c sqrt(1 + nu)) = 0.877 L / c, below LS-DYNA's L / c estimate times 0.9
// (in a mesh the neighbours' mass keeps the estimate safe; alone, the falling plate is not).
std::string impact_deck() {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(3.0) + "\n*CONTROL_TIMESTEP\n" + field(0.0) + field(0.8) +
                  "\n*NODE\n";
  int id = 1;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) d += ifield(id++, 8) + field(10.0 * i, 16) + field(10.0 * j, 16) + field(0.0, 16) + "\n";
  const double corners[4][2] = {{7.5, 7.5}, {12.5, 7.5}, {12.5, 12.5}, {7.5, 12.5}};
  for (const auto& c : corners) d += ifield(id++, 8) + field(c[0], 16) + field(c[1], 16) + field(2.0, 16) + "\n";
  d += "*ELEMENT_SHELL\n";
  const int quads[4][4] = {{1, 2, 5, 4}, {2, 3, 6, 5}, {4, 5, 8, 7}, {5, 6, 9, 8}};
  for (int e = 0; e < 4; ++e)
    d += ifield(e + 1, 8) + ifield(1, 8) + ifield(quads[e][0], 8) + ifield(quads[e][1], 8) + ifield(quads[e][2], 8) + ifield(quads[e][3], 8) + "\n";
  d += ifield(5, 8) + ifield(2, 8) + ifield(10, 8) + ifield(11, 8) + ifield(12, 8) + ifield(13, 8) + "\n";
  d += "*PART\nbase\n" + ifield(1) + ifield(1) + ifield(1) + "\n*PART\nfalling plate\n" + ifield(2) + ifield(1) + ifield(1) + "\n";
  d += "*SECTION_SHELL\n" + ifield(1) + ifield(2) + field(5.0 / 6.0) + ifield(3) + "\n" + field(1.0) + "\n";
  d += "*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + "\n";
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n";
  for (int n = 1; n <= 9; ++n) d += ifield(n);
  d += "\n*SET_NODE_LIST\n" + ifield(2) + "\n" + ifield(10) + ifield(11) + ifield(12) + ifield(13) + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*INITIAL_VELOCITY\n" + ifield(2) + "\n" + field(0.0) + field(0.0) + field(-1.0) + "\n";
  d += "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n" + ifield(0) + "\n\n\n";
  return d + "*END\n";
}

}  // namespace

TEST(ShellVerification, ContactStopsAndReturnsAFallingPlate) {
  const Model model = build(impact_deck());
  ASSERT_EQ(model.contacts.size(), 1u);
  Domain domain(model);
  double lowest = 2.0, energy0 = -1.0, worst_energy = 0.0;
  while (domain.time() < 3.0) {
    const auto failure = domain.step(domain.stable_time_step());
    ASSERT_FALSE(failure.has_value()) << failure->message;
    const GlobalState& g = domain.global();
    const double energy = g.kinetic + g.internal + g.contact;
    if (energy0 < 0.0) energy0 = energy;
    worst_energy = std::max(worst_energy, std::fabs(energy - energy0) / energy0);
    for (int n = 9; n < 13; ++n) lowest = std::min(lowest, domain.positions()[static_cast<std::size_t>(n)].z());
  }
  double vz = 0.0;
  for (int n = 9; n < 13; ++n) vz += 0.25 * domain.velocities()[static_cast<std::size_t>(n)].z();
  const GlobalState& end = domain.global();
  const double final_drift = std::fabs(end.kinetic + end.internal + end.contact - energy0) / energy0;
  std::printf("lowest mid-surface %.5f mm, rebound %.4f mm/ms, energy drift %.2e at most, %.2e after\n", lowest, vz,
              worst_energy, final_drift);
  // The plate stops at the contact distance, 1 mm: the soft-constraint penalty lets it in by
  // v / omega = v dt / 0.32, about 1e-3 mm here, so 1 % of the thickness bounds it.
  EXPECT_GT(lowest, 0.99);
  EXPECT_LT(lowest, 1.0);
  // An elastic, frictionless penalty contact returns the plate with its speed: within 2 %
  // (some energy stays in the plates' own vibration after the impact).
  EXPECT_NEAR(vz, 1.0, 0.02);
  // Kinetic + internal + contact energy: conserved once the plates have parted (1 %); during the
  // impact the trapezoid work of the stiff penalty (omega dt = 0.32) lags the spring's energy by a
  // few per cent, which the 5 % bound on the transient allows.
  EXPECT_LT(final_drift, 0.01);
  EXPECT_LT(worst_energy, 0.05);
}

namespace {

// A square plate, 100 x 100 x 1 mm, simply supported on all edges (w = 0, rotations free),
// started with the velocity of its first mode sin(pi x / a) sin(pi y / a), small (1e-3 mm/ms,
// an amplitude of 3e-4 t) so that the membrane stretching of large deflections stays out of it.
std::string plate_deck(int n) {
  const double a = 100.0;
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(40.0) + "\n*NODE\n";
  auto id = [&](int i, int j) { return j * (n + 1) + i + 1; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) d += ifield(id(i, j), 8) + field(a * i / n, 16) + field(a * j / n, 16) + field(0.0, 16) + "\n";
  d += "*ELEMENT_SHELL\n";
  int e = 1;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      d += ifield(e++, 8) + ifield(1, 8) + ifield(id(i, j), 8) + ifield(id(i + 1, j), 8) + ifield(id(i + 1, j + 1), 8) + ifield(id(i, j + 1), 8) + "\n";
  d += "*PART\nplate\n" + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*SECTION_SHELL\n" + ifield(1) + ifield(2) + field(5.0 / 6.0) + ifield(3) + "\n" + field(1.0) + "\n";
  d += "*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + "\n*BOUNDARY_SPC_NODE\n";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      if (i == 0 || j == 0 || i == n || j == n)  // w held; in-plane held too so that the plate cannot drift
        d += ifield(id(i, j)) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + ifield(0) + ifield(0) + ifield(1) + "\n";
  d += "*INITIAL_VELOCITY_NODE\n";
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i)
      d += ifield(id(i, j)) + field(0.0) + field(0.0) + efield(1e-3 * std::sin(M_PI * i / n) * std::sin(M_PI * j / n)) + "\n";
  return d + "*END\n";
}

// The period of z(t) at `node` from its downward zero crossings over `periods` periods.
struct Vibration {
  double frequency = 0.0, energy_drift = 0.0;
};

Vibration vibrate(const Model& model, std::size_t node, double duration) {
  Domain domain(model);
  std::vector<double> crossings;
  double previous = 0.0, energy0 = -1.0, worst = 0.0;
  while (domain.time() < duration) {
    const auto failure = domain.step(domain.stable_time_step());
    if (failure) ADD_FAILURE() << failure->message;
    if (failure) break;
    const GlobalState& g = domain.global();
    const double energy = g.kinetic + g.internal;
    if (energy0 < 0.0) energy0 = energy;
    worst = std::max(worst, std::fabs(energy - energy0) / energy0);
    const double z = domain.positions()[node].z();
    if (previous > 0.0 && z <= 0.0) crossings.push_back(domain.time());
    previous = z;
  }
  Vibration v;
  v.energy_drift = worst;
  if (crossings.size() >= 2)
    v.frequency = static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
  return v;
}

}  // namespace

TEST(ShellVerification, SimplySupportedPlateFirstFrequency) {
  // f11 = (pi / 2) (2 / a^2) sqrt(D / (rho h)), D = E h^3 / (12 (1 - nu^2)).
  const double D = E / (12.0 * (1.0 - nu * nu));
  const double f11 = 0.5 * M_PI * (2.0 / (100.0 * 100.0)) * std::sqrt(D / rho);
  const Model model = build(plate_deck(20));
  const Vibration v = vibrate(model, (20 / 2) * (20 + 1) + 20 / 2, 4.5 / f11);  // the centre node
  std::printf("plate f11 = %.5f 1/ms, theory %.5f, energy drift %.2e\n", v.frequency, f11, v.energy_drift);
  // 20 x 20 elements: within the 2 % (the one-point element converges from below: -2.0 %
  // at 12 x 12, -0.9 % here).
  EXPECT_NEAR(v.frequency / f11, 1.0, 0.02);
  EXPECT_LT(v.energy_drift, 0.01);
}

TEST(ShellVerification, TimeStepFactorSweepStaysStable) {
  // TSSFAC up to 0.9 (LS-DYNA's default) integrates the cantilever without growth of energy; the
  // frequency does not depend on the step (central differences err by (omega dt)^2 / 24).
  double reference = 0.0;
  for (double tssfac : {0.3, 0.6, 0.9}) {
    std::string deck = cantilever_deck(20);
    const std::string control = "*CONTROL_TERMINATION\n";
    deck.insert(deck.find(control), "*CONTROL_TIMESTEP\n" + field(0.0) + field(tssfac) + "\n");
    const Model model = build(deck);
    const double f1 = 1.8751 * 1.8751 / (2.0 * M_PI * 100.0 * 100.0) * std::sqrt(E / (12.0 * rho));
    const Vibration v = vibrate(model, 20, 3.0 / f1);
    std::printf("TSSFAC %.1f: f = %.5f, energy drift %.2e\n", tssfac, v.frequency, v.energy_drift);
    EXPECT_LT(v.energy_drift, 0.01) << tssfac;
    if (reference == 0.0) reference = v.frequency;
    EXPECT_NEAR(v.frequency / reference, 1.0, 0.002) << tssfac;
  }
}

TEST(ShellVerification, NeighbouringShellsAreNotInContact) {
  // A flat 6 x 6 plate of 1 mm elements, 1.5 mm thick, at rest with single-surface contact. Its
  // nodes touch the segments around them (distance 0) and, with the full thickness, would reach
  // the next ring too: the neighbour exclusion and the thickness cap (half the shortest edge)
  // must both hold for the plate to stay at rest.
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(0.05) + "\n*NODE\n";
  auto id = [](int i, int j) { return j * 7 + i + 1; };
  for (int j = 0; j <= 6; ++j)
    for (int i = 0; i <= 6; ++i) d += ifield(id(i, j), 8) + field(i, 16) + field(j, 16) + field(0.0, 16) + "\n";
  d += "*ELEMENT_SHELL\n";
  int e = 1;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
      d += ifield(e++, 8) + ifield(1, 8) + ifield(id(i, j), 8) + ifield(id(i + 1, j), 8) + ifield(id(i + 1, j + 1), 8) + ifield(id(i, j + 1), 8) + "\n";
  d += "*PART\nplate\n" + ifield(1) + ifield(1) + ifield(1) + "\n*SECTION_SHELL\n" + ifield(1) + ifield(2) + field(1.0) + ifield(3) +
       "\n" + field(1.5) + "\n*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + "\n";
  d += "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n" + ifield(0) + "\n\n\n*END\n";
  const Model model = build(d);
  Domain domain(model);
  while (domain.time() < 0.05) ASSERT_FALSE(domain.step(domain.stable_time_step()).has_value());
  EXPECT_EQ(domain.contacts().at(0).n_active(), 0u);
  EXPECT_EQ(domain.global().kinetic, 0.0);  // nothing moves a plate at rest
}

// The keyword-tour tube (960 shells, self-contact) for 2,500 cycles (2 mm of crush, the first folds in contact) on one thread and on two: the
// element loop, the contact and every sum run in parallel, and the fixed block order of the sums
// makes the results the same to the last bit.
TEST(ShellRun, ResultsDoNotDependOnTheThreadCount) {
  keyword::Diagnostics d;
  const keyword::Deck deck = keyword::read_deck(KEYWORD_TOUR_DECK, d);
  const Model model = build_model(deck, d);
  ASSERT_FALSE(d.has_errors());
  ASSERT_GE(model.n_shells(), 500u);  // large enough for the parallel paths
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    Domain domain(model);
    std::size_t most_in_contact = 0;
    for (int c = 0; c < 2500; ++c) {
      EXPECT_FALSE(domain.step(domain.stable_time_step()).has_value());
      most_in_contact = std::max(most_in_contact, domain.contacts().at(0).n_active());
    }
    return std::make_tuple(domain.positions(), domain.global(), most_in_contact);
  };
  const int before = omp_get_max_threads();
  const auto [x1, g1, contacts1] = run(1);
  const auto [x2, g2, contacts2] = run(2);
  omp_set_num_threads(before);
  ASSERT_EQ(x1.size(), x2.size());
  for (std::size_t n = 0; n < x1.size(); ++n) EXPECT_EQ(x1[n], x2[n]) << "node " << n;
  EXPECT_EQ(g1.kinetic, g2.kinetic);
  EXPECT_EQ(g1.internal, g2.internal);
  EXPECT_EQ(g1.external_work, g2.external_work);
  EXPECT_EQ(g1.contact, g2.contact);
  EXPECT_GT(g1.internal, 0.0);
  EXPECT_EQ(contacts1, contacts2);
  EXPECT_GT(contacts1, 0u) << "the contact should be working by then";
}
