// The particles' stable step against the measured stability limit of central differences.
//
// A block of particles whose positions are perturbed by up to 10 % of their spacing, elastic,
// with random velocities, at fixed steps: the largest at which the energy stays bounded over 600
// cycles, found by bisection, is the measured limit of central differences. The Lanczos
// estimate of the highest frequency (spg_particles_step.cpp) gives it; the step the domain takes
// (TSSFAC 1) is below it by the safety factor's square root, and above the step of Gershgorin's
// row bounds alone, which is 3 to 4 times below the limit on this block.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "solver/domain.hpp"
#include "solver/model_builder.hpp"
#include "../support/deck_text.hpp"
#include "../support/fixed_random.hpp"
#include "../support/hex_block.hpp"
#include "../support/spg_deck.hpp"

using namespace solver;

namespace {

using test_support::efield;
using test_support::field;
using test_support::ifield;

std::string coordinate(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%16.9f", x);
  return buffer;
}

// An n^3-cell block (1 mm spacing) of elastic steel particles, its nodes moved by up to
// `jitter` mm per component, velocities of up to 2 mm/ms per component; TSSFAC 1, no kernel
// update within the run (SMSTEP and the deformation trigger out of reach), QM as given.
std::string perturbed_block(int n, double jitter, double qm) {
  const test_support::Block block{n, n, n, 1.0};
  test_support::FixedRandom random(11u);
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n*CONTROL_TIMESTEP\n" + field(0.0) + field(1.0) + "\n*NODE\n";
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        d += ifield(block.node(i, j, k), 8) + coordinate(i + jitter * random.symmetric()) + coordinate(j + jitter * random.symmetric()) +
             coordinate(k + jitter * random.symmetric()) + "\n";
  const std::string mesh = block.mesh([](int, int, int) { return 1; });
  d += mesh.substr(mesh.find("*ELEMENT_SOLID"));
  d += "*PART\nblock\n" + ifield(1) + ifield(1) + ifield(1) + ifield(0) + ifield(1) + "\n";
  d += test_support::spg_section(1, 1.5, 0, 1000000, 1e10) + test_support::steel(1, 1e5, 2000.0);
  d += "*HOURGLASS\n" + ifield(1) + ifield(0) + field(qm) + "\n";
  d += "*INITIAL_VELOCITY_NODE\n";
  for (int id = 1; id <= block.nodes(); ++id)
    d += ifield(id) + efield(2.0 * random.symmetric()) + efield(2.0 * random.symmetric()) + efield(2.0 * random.symmetric()) + "\n";
  return d + "*END\n";
}

// Whether `cycles` steps of `dt` keep the energy within a factor of 10 of the initial kinetic
// energy (an unstable mode grows by a factor of more than 1.5 per step beyond 1.05 times the
// limit, so 600 cycles leave no doubt either way; just above the limit the growth is slow, which
// puts the bisection's answer up to a few per cent below it).
bool stays_bounded(const Model& model, double dt, int cycles) {
  Domain domain(model);
  double initial = -1.0;
  for (int c = 0; c < cycles; ++c) {
    if (domain.step(dt)) return false;
    const GlobalState& g = domain.global();
    if (initial < 0.0) initial = g.kinetic;
    if (!(g.kinetic + g.internal <= 10.0 * initial)) return false;
  }
  return true;
}

// The largest multiple of `dt` that stays bounded, to 1 %.
double measured_limit(const Model& model, double dt) {
  double stable = 0.25, unstable = 8.0;
  EXPECT_TRUE(stays_bounded(model, stable * dt, 600));
  EXPECT_FALSE(stays_bounded(model, unstable * dt, 600));
  while (unstable - stable > 0.01) {
    const double mid = 0.5 * (stable + unstable);
    (stays_bounded(model, mid * dt, 600) ? stable : unstable) = mid;
  }
  return stable;
}

}  // namespace

TEST(SpgStableStep, TheHighestFrequencyEstimateIsTheMeasuredLimitAndTheStepIsBelowIt) {
  for (const double qm : {0.0, 0.1, 1.0}) {
    SCOPED_TRACE("QM " + std::to_string(qm));
    const Model model = test_support::build(perturbed_block(6, 0.1, qm));
    Domain domain(model);
    const double taken = domain.stable_time_step();
    const FrequencyEstimate& estimate = domain.particles().frequency_estimate();
    const double estimated = 2.0 / std::sqrt(estimate.squared());
    const double gershgorin = domain.particles().row_bound_time_step();  // the row bounds' own step (TSSFAC 1)
    const double limit = measured_limit(model, estimated);
    std::printf("[ step ] QM %.1f: stable up to %.3f times the estimate's step; the step taken is %.3f of it, Gershgorin's %.3f\n", qm,
                limit, taken / estimated, gershgorin / estimated);
    // The estimate is the limit: within the bisection's few per cent below it, and not above it
    // by more than its 1 % resolution.
    EXPECT_GE(limit, 0.97);
    EXPECT_LE(limit, 1.01);
    // The step taken is below the limit, and above Gershgorin's.
    EXPECT_LT(taken, estimated);
    EXPECT_GT(taken, 1.2 * gershgorin);
  }
}
