// MC-SPG verification through the full model path (deck text, model builder, domain), each test
// with its expected number:
//  - a free-flying block with random velocities keeps its linear momentum to round-off and its
//    angular momentum to the bound the method gives, through kernel updates and broken bonds;
//    between kernel updates its angular momentum about the unsmoothed path to round-off;
//  - a uniaxial-strain column of particles carries the compression wave at the dilatational speed
//    with sigma = rho c v behind it (3 %);
//  - a block squeezed far past FS breaks no bond; pulled the same way, it breaks apart, and the
//    energy balance holds through the separation;
//  - particles attached to a rigid body (*CONSTRAINED_EXTRA_NODES_SET) follow it exactly while
//    it pulls the block;
//  - pulled apart at FS from 0.005 to 0.3 and at 2 and 10 mm/ms, the block keeps its energy
//    balance through separation;
//  - in uniaxial tension the first bond breaks when the plastic strain reaches FS (5 %);
//  - two SPG parts that meet only through a third (a weld's sheets through the nugget) do not
//    bond with each other, however close their particles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Geometry>

#include "keyword/reader.hpp"
#include "solver/domain.hpp"
#include "solver/model_builder.hpp"
#include "../support/deck_text.hpp"
#include "../support/hex_block.hpp"
#include "../support/wave_front.hpp"
#include "../support/fixed_random.hpp"
#include "../support/spg_deck.hpp"

using namespace solver;

namespace {

using test_support::build;
using test_support::efield;
using test_support::field;
using test_support::ifield;

using test_support::Block;

using test_support::part;
using test_support::spg_section;
using test_support::steel;

constexpr double rho = test_support::steel_density, E = test_support::steel_modulus, nu = test_support::steel_poisson;  // mm, ms, g, N, MPa

struct Totals {
  Vec3 momentum = Vec3::Zero(), angular = Vec3::Zero();
  double scale = 0.0, angular_scale = 0.0;  // sum m |v| and sum |x| m |v|
};
Totals totals(const Domain& domain) {
  Totals t;
  const SpgParticles& particles = domain.particles();
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const auto n = static_cast<std::size_t>(particles.nodes()[p]);
    const double m = domain.masses()[n];
    const Vec3& v = particles.momentum_velocity(p);
    t.momentum += m * v;
    t.angular += domain.positions()[n].cross(m * v);
    t.scale += m * v.norm();
    t.angular_scale += domain.positions()[n].norm() * m * v.norm();
  }
  return t;
}

// A 6 x 6 x 6 mm block of particles (1 mm spacing, steel with a 200 MPa yield; SMSTEP `smstep`,
// FS `fs`) flying free: a drift of 5 mm/ms along x, the spin `spin` (rad/ms) about its centre,
// and random velocities of up to `noise` mm/ms per component (the seed fixes them).
std::string free_flying_block(int smstep, double fs, const Vec3& spin, double noise, std::uint32_t seed) {
  const Block block{6, 6, 6, 1.0};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block.mesh([](int, int, int) { return 1; });
  d += part(1, 1, 1) + spg_section(1, 1.5, 0, smstep, fs) + steel(1, 200.0, 2000.0);
  test_support::FixedRandom random(seed);
  d += "*INITIAL_VELOCITY_NODE\n";
  for (int k = 0; k <= 6; ++k)
    for (int j = 0; j <= 6; ++j)
      for (int i = 0; i <= 6; ++i) {
        const Vec3 x(i, j, k);
        const Vec3 v = Vec3(5.0, 0.0, 0.0) + spin.cross(x - Vec3(3.0, 3.0, 3.0)) +
                       noise * Vec3(random.symmetric(), random.symmetric(), random.symmetric());
        d += ifield(block.node(i, j, k)) + efield(v.x()) + efield(v.y()) + efield(v.z()) + "\n";  // ten columns whatever the size
      }
  return d + "*END\n";
}

}  // namespace

TEST(SpgRun, FreeFlyingBlockKeepsItsMomentumThroughKernelUpdatesAndBrokenBonds) {
  // Random velocities of up to 10 mm/ms per component, plus a drift and a spin about the centre,
  // with the low-energy mode control at its default QM (its springs are loaded by the random
  // particle-scale motion). The angular momentum conserved is sum m x^ x v^ about the unsmoothed
  // path (next test), which a kernel update restarts at the positions: right after an update it
  // is sum m x x v^, what totals() measures. At the start it is sum m x x v for the initial
  // velocities (the first path is x^1 = x^0 + dt v^1/2, and the first forces have no moment
  // about x^0).
  Model model = build(free_flying_block(15, 0.005, Vec3(0.0, 0.0, 2.0), 10.0, 2024u));
  Domain domain(model);
  ASSERT_EQ(domain.particles().size(), 343u);
  const Totals start = totals(domain);
  double initial_energy = 0.0;
  for (std::size_t p = 0; p < domain.particles().size(); ++p)
    initial_energy += 0.5 * domain.masses()[static_cast<std::size_t>(domain.particles().nodes()[p])] *
                      domain.particles().momentum_velocity(p).squaredNorm();
  auto step = [&] {
    const auto failure = domain.step(domain.stable_time_step());
    EXPECT_FALSE(failure.has_value()) << failure->message;
    return !failure.has_value();
  };
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(step());
  // On to the end of a step with a kernel update (SMSTEP 15 at most), where the path is at the
  // positions.
  const std::int64_t updates = domain.particles().kernel_updates();
  for (int k = 0; k < 15 && domain.particles().kernel_updates() == updates; ++k) ASSERT_TRUE(step());
  ASSERT_NE(domain.particles().kernel_updates(), updates);
  const Totals end = totals(domain);
  // Linear momentum: the internal forces sum to zero and the increment adds exactly their sum
  // (SpgKernel); the spins add none. Only round-off of the sums is left.
  EXPECT_LT((end.momentum - start.momentum).norm(), 1e-12 * start.scale);
  // Angular momentum: exact between updates (the next test), given back at each update
  // (spg_moment_restoration.hpp): round-off of sums of 343 terms over 2,000 steps.
  EXPECT_LT((end.angular - start.angular).norm(), 1e-12 * start.angular_scale);
  const MomentRestoration& restoration = domain.particles().moment_restoration();
  EXPECT_EQ(restoration.unrestored, 0.0);  // every group had receivers about every axis
  // The spins' kinetic energy is what the dropped moment had taken out of the motion: 1.5e-4 of
  // the energy here, and the same run without them ends that much further from the balance
  // (-7.6e-4 against -6.0e-4, with an angular momentum 1.0e-4 of the scale off). Held to a tenth
  // of the balance's 1 %.
  EXPECT_LT(std::abs(restoration.kinetic_energy), 1e-3 * initial_energy);
  // Energy: kinetic plus internal (plastic work and the mode control's springs included) within
  // 1 % of the start.
  const double energy = domain.global().kinetic + domain.global().internal;
  EXPECT_NEAR(energy / initial_energy, 1.0, 0.01);
  EXPECT_GT(domain.particles().broken_bonds(), 100u);
  EXPECT_GT(domain.particles().kernel_updates(), 100);
}

// The angular momentum the fully discrete MC-SPG cycle conserves exactly. Between kernel updates
// the operators are fixed, and the particles' positions are the smoothing of an unsmoothed path:
// x = S x^ with x^ += dt v^ (at an update x^ starts at x, the new reference, where S X = X). The
// forces on the unsmoothed velocities are S^T f with f moment-free about x (SpgKernel), so
// sum x^ x S^T f = sum (S x^) x f = sum x x f = 0, and x^ moves with v^ itself: the moment of the
// momentum about the unsmoothed path, sum m x^ x v^, is constant to round-off between updates.
// An update restarts the path at the positions and gives back, as a rigid spin of the
// unsmoothed velocities, the moment of the path's lead over them, sum m (x^ - x) x v^ (the
// particle-scale part of the motion that the smoothing takes out of the positions): the moment
// about the path is then the same before and after, and constant through the whole run. With a
// kernel that is never updated nothing is given back; with random velocities, kernel updates,
// broken bonds and the mode control's springs, each update gives back its share. In a step that
// ends with an update the velocities the path moved with are not those seen after the step (the
// spin came after the positions): the path is then taken at the positions, where it restarts.
TEST(SpgRun, AngularMomentumIsExactAlongTheUnsmoothedPathThroughKernelUpdates) {
  struct Case {
    int smstep, steps;
    double fs, noise;  // the random part of the initial velocities, mm/ms per component
  };
  // The first never updates its kernel: its motion stays below the deformation that would.
  for (const Case c : {Case{1000000, 300, 1e10, 2.0}, Case{15, 1500, 0.005, 10.0}}) {
    SCOPED_TRACE(c.smstep);
    const Model model = build(free_flying_block(c.smstep, c.fs, Vec3(0.5, -1.0, 2.0), c.noise, 7u));
    Domain domain(model);
    const SpgParticles& particles = domain.particles();
    const std::size_t n = particles.size();
    auto node = [&](std::size_t p) { return static_cast<std::size_t>(particles.nodes()[p]); };
    auto moment = [&](const std::vector<Vec3>& path) {
      Vec3 sum = Vec3::Zero();
      for (std::size_t p = 0; p < n; ++p) sum += path[p].cross(domain.masses()[node(p)] * particles.momentum_velocity(p));
      return sum;
    };
    // The path starts at the first kernel's reference, the initial positions.
    std::vector<Vec3> path(n);
    for (std::size_t p = 0; p < n; ++p) path[p] = domain.positions()[node(p)];
    const Totals start = totals(domain);
    std::int64_t updates = particles.kernel_updates();
    double worst = 0.0;
    for (int step = 0; step < c.steps; ++step) {
      const double dt = domain.stable_time_step();
      const auto failure = domain.step(dt);
      ASSERT_FALSE(failure.has_value()) << failure->message;
      if (particles.kernel_updates() != updates) {  // a new reference: the path restarts there
        updates = particles.kernel_updates();
        for (std::size_t p = 0; p < n; ++p) path[p] = domain.positions()[node(p)];
      } else {
        for (std::size_t p = 0; p < n; ++p) path[p] += dt * particles.momentum_velocity(p);
      }
      worst = std::max(worst, (moment(path) - start.angular).norm());
    }
    // Round-off of sums of a few hundred terms over the run, relative to sum |x| m |v|.
    EXPECT_LT(worst, 1e-12 * start.angular_scale);
    if (c.smstep > c.steps) {
      EXPECT_EQ(particles.kernel_updates(), 1);  // the first kernel's build only
      EXPECT_EQ(particles.moment_restoration().kinetic_energy, 0.0);
    } else {
      EXPECT_GT(particles.kernel_updates(), 100);
      EXPECT_GT(particles.broken_bonds(), 100u);
      EXPECT_NE(particles.moment_restoration().kinetic_energy, 0.0);  // the updates did give some back
    }
  }
}

// The uniaxial-strain column of the hexahedron test (tests/verification/test_shell_verification.cpp)
// made of particles: 1 x 1 x 150 mm, every particle held in x and y, the bottom in z, the top
// pushed down at 1 mm/ms. The compression wave runs at the dilatational speed c_d = 6001 mm/ms
// with sigma_zz = -rho c_d v = -47.1 MPa behind it; at 15 microseconds its front is at z = 60.
// The smoothing spreads the front over the kernel support and starts it about 1.5 spacings
// behind the driven end (1.6 mm at 30 mm of travel, 1.9 mm at 60): the column is long enough
// that this offset stays below the 3 % asked of the arrival.
TEST(SpgRun, UniaxialStrainWaveRunsAtTheDilatationalSpeedWithRhoCV) {
  const Block block{1, 1, 150, 1.0};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block.mesh([](int, int, int) { return 1; });
  d += part(1, 1, 1) + spg_section(1, 1.5, 0, 15, 1e10) + "*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + "\n";
  std::string all, bottom, top;
  for (int i = 1; i <= block.nodes(); ++i) all += ifield(i) + (i % 8 == 0 ? "\n" : "");
  for (int c = 1; c <= 4; ++c) bottom += ifield(c), top += ifield(block.nodes() - 4 + c);
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n" + all + (all.back() == '\n' ? "" : "\n");
  d += "*SET_NODE_LIST\n" + ifield(2) + "\n" + bottom + "\n*SET_NODE_LIST\n" + ifield(3) + "\n" + top + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(0) + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(2) + ifield(0) + ifield(0) + ifield(0) + ifield(1) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(3) + ifield(3) + ifield(0) + ifield(1) + field(-1.0) + "\n";
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(1.0, 20) + "\n" + field(10.0, 20) + field(1.0, 20) + "\n*END\n";
  const Model model = build(d);
  Domain domain(model);
  ASSERT_EQ(domain.particles().size(), 604u);
  while (domain.time() < 15e-3 - 1e-12) {
    const auto failure = domain.step(std::min(domain.stable_time_step(), 15e-3 - domain.time()));
    ASSERT_FALSE(failure.has_value()) << failure->message;
  }
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double c_d = std::sqrt((lambda + 2 * mu) / rho), expected = -rho * c_d * 1.0;
  // sigma_zz per layer z = 0..150 (the mean of its four particles).
  std::vector<double> szz(151, 0.0);
  const SpgParticles& particles = domain.particles();
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const auto layer = static_cast<std::size_t>(std::lround(model.position[static_cast<std::size_t>(particles.nodes()[p])].z()));
    szz[layer] += particles.point(p).stress[2] / 4.0;
  }
  double behind = 0.0, ahead = 0.0;
  for (std::size_t k = 80; k < 140; ++k) behind += szz[k] / 60.0;
  for (std::size_t k = 0; k < 50; ++k) ahead = std::max(ahead, std::fabs(szz[k]));
  // The mean over 60 mm behind the front: rho c v within 3 %; nothing 10 mm ahead of it (3 %).
  EXPECT_NEAR(behind / expected, 1.0, 0.03) << behind << " against " << expected;
  EXPECT_LT(ahead, 0.03 * std::fabs(expected));
  // The front where the layers' stress first reaches half of rho c v from the undisturbed end:
  // the distance it has run against c_d t, within 3 %.
  const double front = test_support::front_position(szz, 0.5 * expected);
  EXPECT_NEAR((150.0 - front) / (c_d * 15e-3), 1.0, 0.03) << "front at z = " << front;
}

namespace {

struct SqueezeResult {
  std::size_t broken_bonds = 0, failed_particles = 0;
  double largest_plastic_strain = 0.0, energy_ratio = 0.0, worst_energy_ratio = 1.0;
  double peak_force = 0.0, final_force = 0.0;  // |z reaction| at the top end: the largest, and at the end
  std::vector<Vec3> positions;  // of every node at the end
  std::vector<int> lost_bonds;  // per particle: bonds at the start less those at the end
  std::vector<double> initial_z;  // per particle
  std::vector<bool> upper;      // per particle: in the upper part
};

// A 4 x 4 x 8 mm particle block (1 mm spacing, steel with a 200 MPa yield, FS `fs`), its end
// layers z = 0 and z = 8 driven along z at `speed` towards each other (`sign` = -1) or apart
// (+1) for 0.25 ms (12.5 % of its length at 2 mm/ms), free in x and y everywhere (frictionless
// platens), so that squeezing is a uniform uniaxial compression. With `upper_fs` > 0 the element
// layers from `upper_from` up (z > upper_from) are a second SPG part of that FS, sharing the
// nodes of the plane between with the first.
SqueezeResult squeeze(double sign, double fs = 0.01, double speed = 2.0, double upper_fs = 0.0, double end = 0.25, int upper_from = 4,
                      bool tension_needs_mean_stress = true) {
  const Block block{4, 4, 8, 1.0};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" +
                  block.mesh([&](int, int, int k) { return upper_fs > 0.0 && k >= upper_from ? 2 : 1; });
  d += part(1, 1, 1) + spg_section(1, 1.5, 0, 15, fs) + steel(1, 200.0, 2000.0);
  if (upper_fs > 0.0) d += part(2, 2, 1) + spg_section(2, 1.5, 0, 15, upper_fs);
  std::string bottom, top;
  int count = 0;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i, ++count) {
      const std::string sep = count % 8 == 7 ? "\n" : "";
      bottom += ifield(block.node(i, j, 0)) + sep, top += ifield(block.node(i, j, 8)) + sep;
    }
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n" + bottom + "\n*SET_NODE_LIST\n" + ifield(2) + "\n" + top + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(1) + ifield(3) + ifield(0) + ifield(1) + field(-speed * sign) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(2) + ifield(3) + ifield(0) + ifield(1) + field(speed * sign) + "\n";
  // The speed ramps up over 0.02 ms: a sudden start would leave its O(dt) error of the reaction's
  // work in the energy balance.
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(0.0, 20) + "\n" + field(0.02, 20) + field(1.0, 20) + "\n" +
       field(10.0, 20) + field(1.0, 20) + "\n*END\n";
  Model model = build(d);
  for (SpgSection& section : model.spg_sections) section.tension_needs_mean_stress = tension_needs_mean_stress;
  Domain domain(model);
  SqueezeResult r;
  const SpgParticles& at_start = domain.particles();
  const int lower_part = at_start.part(0);  // node 1 is at z = 0
  for (std::size_t p = 0; p < at_start.size(); ++p) {
    r.lost_bonds.push_back(at_start.intact_bonds(p));
    r.initial_z.push_back(model.position[static_cast<std::size_t>(at_start.nodes()[p])].z());
    r.upper.push_back(at_start.part(p) != lower_part);
  }
  while (domain.time() < end - 1e-12) {
    const auto failure = domain.step(std::min(domain.stable_time_step(), end - domain.time()));
    if (failure) ADD_FAILURE() << failure->message;
    if (failure) return r;
    for (const Reaction& reaction : domain.reactions())
      if (reaction.set == 2) r.final_force = std::abs(reaction.force.z()), r.peak_force = std::max(r.peak_force, r.final_force);
    const GlobalState& g = domain.global();
    if (g.external_work > 1.0) {  // past the first steps, where the balance is a ratio of small numbers
      r.energy_ratio = (g.kinetic + g.internal) / g.external_work;  // the hourglass energy is in the internal
      r.worst_energy_ratio = std::fabs(r.energy_ratio - 1.0) > std::fabs(r.worst_energy_ratio - 1.0) ? r.energy_ratio : r.worst_energy_ratio;
    }
  }
  const SpgParticles& particles = domain.particles();
  r.broken_bonds = particles.broken_bonds();
  r.failed_particles = particles.n_failed();
  for (std::size_t p = 0; p < particles.size(); ++p) {
    r.largest_plastic_strain = std::max(r.largest_plastic_strain, particles.point(p).plastic_strain);
    r.lost_bonds[p] -= particles.intact_bonds(p);
  }
  r.positions.assign(domain.positions().begin(), domain.positions().end());
  return r;
}

}  // namespace

// Eq. (17): bonds break only in tension. Squeezed to a plastic strain ten times FS, the block
// keeps every bond; pulled the same way it breaks apart at FS, and the torn block carries no
// tension: at the end the pulled end's force is below 1 % of its peak (measured 2e-15 N against
// 3.2 kN: the pieces fly apart). What the pair's mean stress is for: with the bond's stretch
// alone as "in tension" the squeezed block loses 2,000 bonds, those across the load that its
// lateral expansion lengthens.
TEST(SpgRun, CompressionPastFsBreaksNoBondAndTensionBreaksThemWithTheEnergyKept) {
  const SqueezeResult compression = squeeze(-1.0), tension = squeeze(1.0);
  EXPECT_GT(compression.largest_plastic_strain, 10 * 0.01);
  EXPECT_EQ(compression.broken_bonds, 0u);
  const SqueezeResult by_stretch_alone = squeeze(-1.0, 0.01, 2.0, 0.0, 0.25, 4, false);
  EXPECT_GT(by_stretch_alone.broken_bonds, 1000u);
  EXPECT_GT(tension.broken_bonds, 100u);  // 338 break, and the block is in two by 0.03 ms
  EXPECT_LT(tension.final_force, 0.01 * tension.peak_force) << "peak " << tension.peak_force;
  // External work against kinetic and internal energy, through the whole run: within
  // 1 %. Measured: compression within 2e-4; tension 0.998 before the bonds break and 0.994 after
  // (0.4 % of the work goes in the 0.01 ms of the separation).
  EXPECT_NEAR(compression.worst_energy_ratio, 1.0, 0.01);
  EXPECT_NEAR(tension.worst_energy_ratio, 1.0, 0.01);
}

// Two SPG parts that share their nodes are one body: the block pulled with its upper half a
// second part (FS 0.5 there, 1.0 below: no bond breaks before 0.1 ms) moves as the one-part block
// to round-off: the same bonds across the mid-plane, the same volumes at its particles.
TEST(SpgRun, TwoSpgPartsSharingNodesActAsOneBody) {
  const SqueezeResult one = squeeze(1.0, 1.0, 2.0, 0.0, 0.1), two = squeeze(1.0, 1.0, 2.0, 0.5, 0.1);
  ASSERT_EQ(one.positions.size(), two.positions.size());
  EXPECT_EQ(two.broken_bonds, 0u);
  double worst = 0.0;
  for (std::size_t n = 0; n < one.positions.size(); ++n) worst = std::max(worst, (one.positions[n] - two.positions[n]).norm());
  EXPECT_LT(worst, 1e-12 * 8.0);  // the block's length
}

// A pair across two SPG parts breaks at the smaller of their FS. Pulled apart, the block breaks
// between its last two layers (z = 7 and 8, next to the driven end). With the top element layer a
// second part, its particles (z = 8) are that part's and the pairs between z = 7 and 8 cross the
// parts: at FS 10 in both nothing breaks by 0.1 ms; with the top part at FS 0.01 the crossing
// pairs break, and only they (the lower part's own pairs keep their FS 10).
TEST(SpgRun, APairAcrossTwoPartsBreaksAtTheSmallerFs) {
  const SqueezeResult strong = squeeze(1.0, 10.0, 2.0, 10.0, 0.1, 7), weak_top = squeeze(1.0, 10.0, 2.0, 0.01, 0.1, 7);
  EXPECT_EQ(strong.broken_bonds, 0u);
  ASSERT_GT(weak_top.broken_bonds, 0u);
  EXPECT_LT(weak_top.largest_plastic_strain, 1.0);  // far below the lower part's FS
  int crossing = 0;
  for (std::size_t p = 0; p < weak_top.upper.size(); ++p) {
    const bool top = weak_top.upper[p];
    EXPECT_EQ(top, weak_top.initial_z[p] > 7.5) << "particle at z = " << weak_top.initial_z[p];
    if (!top && weak_top.initial_z[p] < 6.5) {
      EXPECT_EQ(weak_top.lost_bonds[p], 0) << "lower-part particle at z = " << weak_top.initial_z[p] << " lost a bond inside its part";
    }
    if (!top && weak_top.initial_z[p] > 6.5) crossing += weak_top.lost_bonds[p];
  }
  // Each broken pair joins a z = 7 particle of the lower part and a z = 8 particle of the top one.
  EXPECT_EQ(static_cast<std::size_t>(crossing), weak_top.broken_bonds);
}

// A 4 x 4 x 4 mm particle block whose top layer is attached to a rigid plate (one *MAT_RIGID
// hexahedron above it) by *CONSTRAINED_EXTRA_NODES_SET, the bottom layer held; the plate is
// driven up at 2 mm/ms and turned about z at 0.05 rad/ms for 0.1 ms. The attached particles move
// with the plate to round-off (their distance to a plate corner keeps), the block stretches
// under them, and every particle stays regular.
TEST(SpgRun, ParticlesAttachedToARigidBodyFollowIt) {
  const Block block{4, 4, 4, 1.0};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block.mesh([](int, int, int) { return 1; });
  const int plate = block.nodes();  // the plate's nodes follow the block's: 1 mm above it, 4 x 4 mm
  d += "*NODE\n";
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 4; ++c)
      d += ifield(plate + 4 * k + c + 1, 8) + field(c == 1 || c == 2 ? 4.0 : 0.0, 16) + field(c >= 2 ? 4.0 : 0.0, 16) +
           field(5.0 + k, 16) + "\n";
  d += "*ELEMENT_SOLID\n" + ifield(1000, 8) + ifield(2, 8);
  for (int c = 1; c <= 8; ++c) d += ifield(plate + c, 8);
  d += "\n" + part(1, 1, 1) + spg_section(1, 1.5, 0, 15, 0.5) + steel(1, 200.0, 2000.0);
  d += part(2, 2, 2) + "*SECTION_SOLID\n" + ifield(2) + ifield(1) + "\n*MAT_RIGID\n" + ifield(2) + field(rho) + field(E) + field(nu) + "\n";
  std::string bottom, top;
  int count = 0;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i, ++count) {
      const std::string sep = count % 8 == 7 ? "\n" : "";
      bottom += ifield(block.node(i, j, 0)) + sep, top += ifield(block.node(i, j, 4)) + sep;
    }
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n" + bottom + "\n*SET_NODE_LIST\n" + ifield(2) + "\n" + top + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*CONSTRAINED_EXTRA_NODES_SET\n" + ifield(2) + ifield(2) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n" + ifield(2) + ifield(3) + ifield(0) + ifield(1) + field(2.0) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n" + ifield(2) + ifield(7) + ifield(0) + ifield(1) + field(0.05) + "\n";
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(1.0, 20) + "\n" + field(10.0, 20) + field(1.0, 20) + "\n*END\n";
  const Model model = build(d);
  ASSERT_EQ(model.rigid_bodies.size(), 1u);
  ASSERT_EQ(model.rigid_bodies[0].nodes.size(), 8u + 25u);
  Domain domain(model);
  ASSERT_EQ(domain.particles().size(), 125u);
  const auto& x = domain.positions();
  std::vector<double> reach;  // each attached particle's distance to the plate's first corner
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) reach.push_back((x[static_cast<std::size_t>(block.node(i, j, 4) - 1)] - x[static_cast<std::size_t>(plate)]).norm());
  while (domain.time() < 0.1 - 1e-12) {
    const auto failure = domain.step(std::min(domain.stable_time_step(), 0.1 - domain.time()));
    ASSERT_FALSE(failure.has_value()) << failure->message;
  }
  std::size_t k = 0;
  double top_z = 0.0, middle_z = 0.0;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i, ++k) {
      const Vec3& at = x[static_cast<std::size_t>(block.node(i, j, 4) - 1)];
      EXPECT_NEAR((at - x[static_cast<std::size_t>(plate)]).norm(), reach[k], 1e-9) << "particle at node " << block.node(i, j, 4);
      top_z += at.z() / 25.0;
      middle_z += x[static_cast<std::size_t>(block.node(i, j, 2) - 1)].z() / 25.0;
    }
  EXPECT_NEAR(top_z, 4.0 + 0.2, 1e-9);  // 2 mm/ms for 0.1 ms
  EXPECT_GT(middle_z, 2.0 + 0.05);      // the block stretches under the plate
  EXPECT_LT(middle_z, 2.0 + 0.15);
  EXPECT_EQ(domain.particles().n_failed(), 0u);
}

// Numerical stability through failure: the block pulled apart with FS from nearly brittle to
// ductile and at 2 and 10 mm/ms. Every run ends without a numerical failure, and the energy
// balance stays within 3 % through separation (measured: 0.988 to 1.023, the worst at FS 0.3 and
// 10 mm/ms, where 61 particles end as free mass points).
TEST(SpgRun, PulledApartAtAnyFsAndSpeedTheBlockKeepsItsEnergyBalance) {
  for (const double fs : {0.005, 0.05, 0.3})
    for (const double speed : {2.0, 10.0}) {
      const SqueezeResult r = squeeze(1.0, fs, speed);
      EXPECT_NEAR(r.worst_energy_ratio, 1.0, 0.03) << "FS " << fs << ", " << speed << " mm/ms";
      if (fs < 0.1) {
        EXPECT_GT(r.broken_bonds, 100u) << "FS " << fs << ", " << speed << " mm/ms";  // it separates
      }
    }
}

// Eqs. (15)-(17) alone set where and when bonds start to break. A 4 x 4 x 16 mm bar pulled apart
// at 2 mm/ms each end, its four element layers at each end a grip part of FS 10 and the middle
// eight FS 0.1: the middle strains uniformly (its particles' plastic strain within 5 % of one
// another when the first bond breaks), so its first bond must break when the middle's plastic
// strain, from its length, reaches FS: within 5 % (measured 0.1 % above), and in a pair of middle
// particles or across the middle's end (a pair across two parts breaks at the smaller FS). The grips keep the bar's driven end layers out of it: there direct nodal integration
// puts part of the end traction on the next layers (docs/verification.md), and the plastic strain
// is 1.6 times the middle's.
TEST(SpgRun, InUniaxialTensionTheFirstBondBreaksWhenThePlasticStrainReachesFs) {
  constexpr int nz = 16, grip = 4;
  constexpr double fs = 0.1, yield = 200.0, tangent = 2000.0;
  const Block block{4, 4, nz, 1.0};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" +
                  block.mesh([&](int, int, int k) { return k < grip || k >= nz - grip ? 2 : 1; });
  d += part(1, 1, 1) + spg_section(1, 1.5, 0, 15, fs) + steel(1, yield, tangent);
  d += part(2, 2, 1) + spg_section(2, 1.5, 0, 15, 10.0);
  std::string bottom, top;
  int count = 0;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i, ++count) {
      const std::string sep = count % 8 == 7 ? "\n" : "";
      bottom += ifield(block.node(i, j, 0)) + sep, top += ifield(block.node(i, j, nz)) + sep;
    }
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n" + bottom + "\n*SET_NODE_LIST\n" + ifield(2) + "\n" + top + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(1) + ifield(3) + ifield(0) + ifield(1) + field(-2.0) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(2) + ifield(3) + ifield(0) + ifield(1) + field(2.0) + "\n";
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(0.0, 20) + "\n" + field(0.02, 20) + field(1.0, 20) + "\n" +
       field(10.0, 20) + field(1.0, 20) + "\n*END\n";
  const Model model = build(d);
  Domain domain(model);
  const SpgParticles& particles = domain.particles();
  std::vector<int> bonds_at_start(particles.size());
  for (std::size_t p = 0; p < particles.size(); ++p) bonds_at_start[p] = particles.intact_bonds(p);
  auto node = [&](int k) { return static_cast<std::size_t>(block.node(0, 0, k) - 1); };
  while (particles.broken_bonds() == 0 && domain.time() < 0.6) {
    const auto failure = domain.step(domain.stable_time_step());
    ASSERT_FALSE(failure.has_value()) << failure->message;
  }
  ASSERT_GT(particles.broken_bonds(), 0u) << "no bond broke by 0.6 ms";
  // The middle's plastic strain from its length: log strain less the elastic sigma / E of the
  // bilinear answer.
  const auto& x = domain.positions();
  const double strain = std::log((x[node(nz - grip)].z() - x[node(grip)].z()) / (nz - 2 * grip));
  const double hardening = E * tangent / (E - tangent), sigma = (yield + hardening * strain) / (1.0 + hardening / E);
  EXPECT_NEAR((strain - sigma / E) / fs, 1.0, 0.05) << "the first bond broke at t = " << domain.time();
  double lowest = 1e9, highest = 0.0;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const double z = model.position[static_cast<std::size_t>(particles.nodes()[p])].z();
    if (z > grip && z < nz - grip) {
      lowest = std::min(lowest, particles.point(p).plastic_strain), highest = std::max(highest, particles.point(p).plastic_strain);
    }
    // Only pairs with a middle particle break: bonds reach one spacing, so a grip particle can
    // lose one only in the grip's first layer (z = 3 or 13), to the middle (the smaller FS).
    if (particles.intact_bonds(p) < bonds_at_start[p]) {
      EXPECT_GE(z, grip - 1) << "a grip particle lost a bond within its grip";
      EXPECT_LE(z, nz - grip + 1) << "a grip particle lost a bond within its grip";
    }
  }
  EXPECT_LT(highest / lowest, 1.05) << lowest << " to " << highest;
}

// Three SPG parts: A = [0,1]^3 and C = [1,2] x [0,1]^2, whose faces at x = 1 touch with their own
// (coincident) nodes, and B = [0,2] x [0,1] x [1,2] on top, sharing A's and C's top corner nodes
// at x = 0 and 2. One body (they share nodes through B), so A and C particles bond with B's; but
// A and C share no node, so no bond joins them, as a weld's two sheets do not bond across the
// faying surface beside the nugget that joins them.
TEST(SpgRun, PartsThatMeetOnlyThroughAThirdDoNotBond) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n*NODE\n";
  auto node = [&](int id, double x, double y, double z) {
    d += ifield(id, 8) + field(x, 16) + field(y, 16) + field(z, 16) + "\n";
  };
  const double cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 4; ++c) node(1 + 4 * k + c, cx[c], cy[c], k), node(11 + 4 * k + c, 1 + cx[c], cy[c], k);
  for (int c = 0; c < 4; ++c) node(21 + c, 2 * cx[c], cy[c], 2);
  d += "*ELEMENT_SOLID\n";
  d += ifield(1, 8) + ifield(1, 8) + ifield(1, 8) + ifield(2, 8) + ifield(3, 8) + ifield(4, 8) + ifield(5, 8) + ifield(6, 8) + ifield(7, 8) + ifield(8, 8) + "\n";
  d += ifield(2, 8) + ifield(2, 8) + ifield(11, 8) + ifield(12, 8) + ifield(13, 8) + ifield(14, 8) + ifield(15, 8) + ifield(16, 8) + ifield(17, 8) + ifield(18, 8) + "\n";
  // B: bottom (0,0,1) A's 5, (2,0,1) C's 16, (2,1,1) C's 17, (0,1,1) A's 8; top new.
  d += ifield(3, 8) + ifield(3, 8) + ifield(5, 8) + ifield(16, 8) + ifield(17, 8) + ifield(8, 8) + ifield(21, 8) + ifield(22, 8) + ifield(23, 8) + ifield(24, 8) + "\n";
  for (int p = 1; p <= 3; ++p) d += part(p, p, 1) + spg_section(p, 1.5, 0, 15, 1.0);
  d += steel(1, 200.0, 2000.0) + "*END\n";
  const Model model = build(d);
  Domain domain(model);
  const SpgParticles& particles = domain.particles();
  auto part_id = [&](std::size_t p) { return model.parts[static_cast<std::size_t>(particles.part(p))].id; };
  const NeighbourLists& bonds = particles.bonds();
  int a_to_b = 0, c_to_b = 0;
  for (std::size_t p = 0; p < particles.size(); ++p)
    for (std::size_t k = bonds.offset[p]; k < bonds.offset[p + 1]; ++k) {
      const auto q = static_cast<std::size_t>(bonds.index[k]);
      const std::int64_t from = part_id(p), to = part_id(q);
      EXPECT_FALSE((from == 1 && to == 2) || (from == 2 && to == 1)) << "nodes " << model.node_id[static_cast<std::size_t>(particles.nodes()[p])]
                                                                      << " and " << model.node_id[static_cast<std::size_t>(particles.nodes()[q])];
      a_to_b += from == 1 && to == 3, c_to_b += from == 2 && to == 3;
    }
  EXPECT_GT(a_to_b, 0);
  EXPECT_GT(c_to_b, 0);
}

namespace {

struct TearResult {
  double first_step = 0.0, smallest_step = 0.0;  // the stable step at the start, and its smallest
  double smallest_stable_step = 0.0;             // the smallest before the shortening after a fall (Domain::last_stable_step)
  double added_mass = 0.0, mass = 0.0;           // hold_particle_step's, and the plate's
  double worst_energy_ratio = 1.0, peak_force = 0.0;
  std::size_t broken_bonds = 0;
  bool budget_reached = false;
};

// An 8 x 1 x 8 mm sheet of particles (0.5 mm spacing, three through the thickness as in a
// joint's ring; FS 0.05), its bottom edge held and its top edge pulled up at `speed` over
// x <= 6 mm (`pulled_columns` columns of particles from x = 0: 12): the sheet tears from under the
// pulled part towards the free corner, a crack front of one-sided neighbourhoods moving through
// it for 0.3 ms. hold_particle_step(floor, budget) with floor > 0.
TearResult tear(double floor, double budget, int pulled_columns = 12, double speed = 2.0) {
  const Block block{16, 2, 16, 0.5};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block.mesh([](int, int, int) { return 1; });
  d += part(1, 1, 1) + spg_section(1, 1.5, 0, 15, 0.05) + steel(1, 200.0, 2000.0);
  std::string bottom, top;
  int held = 0, pulled = 0;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 16; ++i) {
      bottom += ifield(block.node(i, j, 0)) + (++held % 8 == 0 ? "\n" : "");
      if (i <= pulled_columns) top += ifield(block.node(i, j, 16)) + (++pulled % 8 == 0 ? "\n" : "");
    }
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n" + bottom + "\n*SET_NODE_LIST\n" + ifield(2) + "\n" + top + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(2) + ifield(3) + ifield(0) + ifield(1) + field(speed) + "\n";
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(0.0, 20) + "\n" + field(0.02, 20) + field(1.0, 20) + "\n" +
       field(10.0, 20) + field(1.0, 20) + "\n*END\n";
  const Model model = build(d);
  Domain domain(model);
  if (floor > 0.0) domain.hold_particle_step(floor, budget);
  TearResult r;
  r.mass = domain.total_mass();
  r.first_step = r.smallest_step = r.smallest_stable_step = domain.stable_time_step();
  while (domain.time() < 0.3 - 1e-12) {
    const double stable = domain.stable_time_step();
    r.smallest_step = std::min(r.smallest_step, stable);
    r.smallest_stable_step = std::min(r.smallest_stable_step, domain.last_stable_step());
    if (const auto failure = domain.step(std::min(stable, 0.3 - domain.time()))) {
      ADD_FAILURE() << failure->message;
      return r;
    }
    for (const Reaction& reaction : domain.reactions())
      if (reaction.set == 2) r.peak_force = std::max(r.peak_force, std::abs(reaction.force.z()));
    const GlobalState& g = domain.global();
    if (g.external_work > 1.0) {
      const double ratio = (g.kinetic + g.internal) / g.external_work;
      if (std::fabs(ratio - 1.0) > std::fabs(r.worst_energy_ratio - 1.0)) r.worst_energy_ratio = ratio;
    }
  }
  r.added_mass = domain.added_mass(), r.budget_reached = domain.particle_mass_budget_reached();
  r.broken_bonds = domain.particles().broken_bonds();
  return r;
}

}  // namespace

// Torn particles set the step: those left with a one-sided neighbourhood have steep gradients
// and a stiffness bound many times the intact lattice's, and the Lanczos estimate's sharper step
// holds only where the lattice is whole (the sheet pulled at 10 mm/ms: its step falls to 0.056
// of the first without help). Held at 0.3 of the first step (hold_particle_step, a budget of 5 %
// of the plate's mass; the same step as half of the first step of the row bounds alone), the
// torn plate's stable step never falls below it; the energy balance holds within 1 % (the added
// mass's kinetic energy counted as work), and the tear is the same: peak force within 2 %, broken
// bonds within 5 %. With a budget a tenth of what that took, the budget stops the scaling, and
// no more than it is added. Measured: 0.93 % of the mass added, the same peak (2,199 N without,
// 2,201 held) and bonds (383), energy ratio 0.9991 without, 0.9990 held.
TEST(SpgRun, TornParticlesHoldTheStepWithMassWithinTheBudget) {
  const TearResult free = tear(0.0, 0.0, 12, 10.0), held = tear(0.3, 0.05, 12, 10.0);
  std::printf("[ held step ] without: smallest step %.3g of the first, %zu bonds broken, peak %.1f N, energy ratio %.4f; held at 0.3: "
              "smallest %.3g (%.3g after a fall), added mass %.3g %% of the plate's, %zu bonds broken, peak %.1f N, energy ratio %.4f\n",
              free.smallest_step / free.first_step, free.broken_bonds, free.peak_force, free.worst_energy_ratio,
              held.smallest_stable_step / held.first_step, held.smallest_step / held.first_step, 100.0 * held.added_mass / held.mass, held.broken_bonds, held.peak_force,
              held.worst_energy_ratio);
  EXPECT_LT(free.smallest_step, 0.3 * free.first_step);  // what there is to hold
  EXPECT_GE(held.smallest_stable_step, 0.3 * held.first_step * (1.0 - 1e-9));
  // The first step after a fall is shorter (Domain::stable_time_step), by no more than the kick
  // over the mean of it and a previous step of at most the first needs: s (s + 1) / 2 = 0.3^2.
  EXPECT_GE(held.smallest_step, 0.5 * (std::sqrt(1.0 + 8.0 * 0.09) - 1.0) * held.first_step * (1.0 - 1e-9));
  EXPECT_GT(held.added_mass, 0.0);
  EXPECT_LE(held.added_mass, 0.05 * held.mass);
  EXPECT_FALSE(held.budget_reached);
  EXPECT_NEAR(free.worst_energy_ratio, 1.0, 0.01);
  EXPECT_NEAR(held.worst_energy_ratio, 1.0, 0.01);
  EXPECT_NEAR(held.peak_force, free.peak_force, 0.02 * free.peak_force);
  EXPECT_NEAR(static_cast<double>(held.broken_bonds), static_cast<double>(free.broken_bonds), 0.05 * static_cast<double>(free.broken_bonds));
  const double small = 0.1 * held.added_mass / held.mass;
  const TearResult capped = tear(0.3, small, 12, 10.0);
  EXPECT_TRUE(capped.budget_reached);
  EXPECT_LE(capped.added_mass, small * capped.mass * (1.0 + 1e-12));
  EXPECT_LT(capped.smallest_step, 0.3 * capped.first_step);
}

// The held components of a particle are not smoothed, in the smoothing nor in its transpose:
// the sheet above pulled over its first 2 mm only (4 of its 16 columns), a corner torn off it
// (over 100 bonds), keeps its energy balance within 1 % all the way (0.06 % measured). With the
// constrained particles' forces spread by the scatter like the others', the internal forces did
// work on velocities the pulled particles did not have, and the sheet gained 1.7 % of the work
// before a bond broke; with the mode control's pairs let back in when a particle that had fallen
// singular was regular again, their energy came from nothing and it gained 1.2 %.
TEST(SpgRun, APartlyPulledEdgeKeepsTheEnergyBalance) {
  const TearResult r = tear(0.0, 0.0, 4);
  std::printf("[ energy ] %zu bonds broken, worst energy ratio %.4f\n", r.broken_bonds, r.worst_energy_ratio);
  EXPECT_GT(r.broken_bonds, 100u);
  EXPECT_NEAR(r.worst_energy_ratio, 1.0, 0.01);
}

// *CONTROL_TWOSCALE MSFAC and MSMAX read into the model; out-of-range values are named at their
// fields.
TEST(SpgRun, TheStepFloorAndItsBudgetAreReadAndCheckedAtTheirFields) {
  const std::string mesh = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + Block{1, 1, 1, 1.0}.mesh([](int, int, int) { return 1; }) + part(1, 1, 1) +
                           spg_section(1, 1.5, 0, 15, 0.05) + steel(1, 200.0, 2000.0);
  auto control = [](double msfac, double msmax) {
    return "*CONTROL_TWOSCALE\n" + field(0.0) + ifield(1000) + ifield(0) + ifield(0) + field(msfac) + field(msmax) + "\n";
  };
  const Model model = build(mesh + control(0.5, 0.02) + "*END\n");
  EXPECT_DOUBLE_EQ(model.two_scale.particle_step_floor, 0.5);
  EXPECT_DOUBLE_EQ(model.two_scale.particle_mass_budget, 0.02);
  for (const auto& [msfac, msmax, named] : {std::tuple{1.0, 0.01, "msfac"}, std::tuple{-0.1, 0.01, "msfac"}, std::tuple{0.5, -0.01, "msmax"}}) {
    bool found = false;
    for (const auto& d : test_support::build_errors(mesh + control(msfac, msmax) + "*END\n")) found |= d.field == named;
    EXPECT_TRUE(found) << "MSFAC " << msfac << ", MSMAX " << msmax << ": no error at " << named;
  }
}
