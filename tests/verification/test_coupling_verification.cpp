// The two-scale coupling through the full model path (deck text with the *TWOSCALE_ keywords,
// model builder, TwoScaleSystem), each test with its expected number. The assembly: a square
// plate of shells with a block of hexahedra immersed in its middle, the meshes not matching (the
// block's nodes fall between the shells' nodes), the block's rim coupled automatically.
//  - membrane patch test: the plate stretched equibiaxially carries sigma = E eps / (1 - nu) and
//    so does every hexahedron of the block;
//  - pure bending: the hexahedra's stress is linear through the thickness with the shells' slope;
//  - rigid rotation of the whole assembly about an in-plane axis strains nothing;
//  - a free-flying assembly keeps its linear momentum (the impulse in transit counted) to
//    round-off and its energy within the bound the one-step lag allows;
//  - subcycle ratios 1, 2, 5 and 10 converge to the ratio-1 answer with energy_ratio within 1 %.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "solver/two_scale_system.hpp"
#include "../support/deck_text.hpp"

using namespace solver;

namespace {

using test_support::build;
using test_support::efield;
using test_support::field;
using test_support::ifield;

constexpr double E = 210000.0, nu = 0.3, rho = 7.85e-3;

// The assembly's geometry and what the deck adds to it.
struct Assembly {
  int plate_cells = 6;               // per side
  double cell = 2.0, thickness = 1.0;  // the plate: 12 x 12 mm, mid-surface z = 0
  int block_cells = 10, block_layers = 2;
  double h = 0.5, hz = 0.5;          // the block: 5 x 5 x 1 mm from (3.3, 3.3, -0.5)
  Vec3 corner{3.3, 3.3, -0.5};
  double end_time = 0.01;
  int fixed_substeps = 0;            // NSFIX
  bool turning_offsets = true;       // IROT
  bool rigid_core = false;           // the block's middle 4 x 4 columns a *MAT_RIGID part (3)
  // Initial velocity and angular velocity of a node at x (both scales).
  std::function<Vec3(const Vec3&)> velocity = [](const Vec3&) { return Vec3::Zero(); };
  std::function<Vec3(const Vec3&)> spin = [](const Vec3&) { return Vec3::Zero(); };
  std::string loads;                 // boundary conditions, curves

  [[nodiscard]] int plate_node(int i, int j) const { return j * (plate_cells + 1) + i + 1; }
  [[nodiscard]] Vec3 plate_x(int i, int j) const { return {i * cell, j * cell, 0.0}; }
  [[nodiscard]] int block_node(int i, int j, int k) const { return 10001 + (k * (block_cells + 1) + j) * (block_cells + 1) + i; }
  [[nodiscard]] Vec3 block_x(int i, int j, int k) const { return corner + Vec3(i * h, j * h, k * hz); }

  [[nodiscard]] std::string deck() const {
    std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(end_time) + "\n";
    d += "*CONTROL_SHELL\n" + field(20.0) + ifield(0) + ifield(-1) + ifield(1) + "\n";
    if (fixed_substeps > 0) d += "*CONTROL_TWOSCALE\n" + field(0.0) + ifield(1000) + ifield(fixed_substeps) + "\n";
    d += "*NODE\n";
    std::string velocities = "*INITIAL_VELOCITY_NODE\n";
    auto node = [&](int id, const Vec3& x) {
      d += ifield(id, 8) + field(x.x(), 16) + field(x.y(), 16) + field(x.z(), 16) + "\n";
      const Vec3 v = velocity(x), w = spin(x);
      velocities += ifield(id) + efield(v.x()) + efield(v.y()) + efield(v.z()) + efield(w.x()) + efield(w.y()) + efield(w.z()) + "\n";
    };
    for (int j = 0; j <= plate_cells; ++j)
      for (int i = 0; i <= plate_cells; ++i) node(plate_node(i, j), plate_x(i, j));
    for (int k = 0; k <= block_layers; ++k)
      for (int j = 0; j <= block_cells; ++j)
        for (int i = 0; i <= block_cells; ++i) node(block_node(i, j, k), block_x(i, j, k));
    d += "*ELEMENT_SHELL\n";
    int id = 1;
    for (int j = 0; j < plate_cells; ++j)
      for (int i = 0; i < plate_cells; ++i)
        d += ifield(id++, 8) + ifield(1, 8) + ifield(plate_node(i, j), 8) + ifield(plate_node(i + 1, j), 8) +
             ifield(plate_node(i + 1, j + 1), 8) + ifield(plate_node(i, j + 1), 8) + "\n";
    d += "*ELEMENT_SOLID\n";
    id = 1;
    for (int k = 0; k < block_layers; ++k)
      for (int j = 0; j < block_cells; ++j)
        for (int i = 0; i < block_cells; ++i) {
          const bool core = rigid_core && i >= 3 && i < 7 && j >= 3 && j < 7;
          d += ifield(id++, 8) + ifield(core ? 3 : 2, 8);
          for (int face = 0; face < 2; ++face)
            d += ifield(block_node(i, j, k + face), 8) + ifield(block_node(i + 1, j, k + face), 8) +
                 ifield(block_node(i + 1, j + 1, k + face), 8) + ifield(block_node(i, j + 1, k + face), 8);
          d += "\n";
        }
    d += velocities;
    d += "*PART\nplate\n" + ifield(1) + ifield(1) + ifield(1) + "\n";
    d += "*SECTION_SHELL\n" + ifield(1) + ifield(2) + field(1.0) + ifield(5) + "\n" + field(thickness) + field(thickness) +
         field(thickness) + field(thickness) + "\n";
    d += "*PART\nblock\n" + ifield(2) + ifield(2) + ifield(1) + "\n*SECTION_SOLID\n" + ifield(2) + ifield(1) + "\n";
    d += "*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + "\n";
    if (rigid_core)
      d += "*PART\ncore\n" + ifield(3) + ifield(2) + ifield(2) + "\n*MAT_RIGID\n" + ifield(2) + field(rho) + field(E) + field(nu) + "\n";
    d += "*SET_PART_LIST\n" + ifield(1) + "\n" + ifield(1) + "\n*SET_PART_LIST\n" + ifield(2) + "\n" + ifield(2) +
         (rigid_core ? ifield(3) : std::string()) + "\n";
    d += "*TWOSCALE_MESO_DOMAIN\n" + ifield(1) + ifield(2) + "\n";
    d += "*TWOSCALE_COUPLING_SHELL\n" + ifield(1) + ifield(1) + ifield(1) + ifield(0) + field(0.0) + ifield(turning_offsets) + "\n";
    d += loads + "*END\n";
    return d;
  }
};

// Every plate node held in z and in its rotations, and moving in x and y with the velocity
// field v(x) (a constant curve scaled per node).
std::string plate_driven(const Assembly& a, const std::function<Vec3(const Vec3&)>& v, bool hold_rotations) {
  std::string d = "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(1.0, 20) + "\n" + field(1.0, 20) + field(1.0, 20) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
  for (int j = 0; j <= a.plate_cells; ++j)
    for (int i = 0; i <= a.plate_cells; ++i)
      for (int c = 0; c < 2; ++c)
        d += ifield(a.plate_node(i, j)) + ifield(c + 1) + ifield(0) + ifield(1) + field(v(a.plate_x(i, j))[c]) + "\n";
  d += "*BOUNDARY_SPC_NODE\n";
  for (int j = 0; j <= a.plate_cells; ++j)
    for (int i = 0; i <= a.plate_cells; ++i)
      d += ifield(a.plate_node(i, j)) + ifield(0) + ifield(0) + ifield(0) + ifield(1) + ifield(hold_rotations) + ifield(hold_rotations) +
           ifield(hold_rotations) + "\n";
  return d;
}

// Every plate node moving with the velocity v(x) and turning with w(x) (all six components
// prescribed, a constant curve scaled per node).
std::string plate_moved(const Assembly& a, const std::function<Vec3(const Vec3&)>& v, const std::function<Vec3(const Vec3&)>& w) {
  std::string d = "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(1.0, 20) + "\n" + field(1.0, 20) + field(1.0, 20) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
  for (int j = 0; j <= a.plate_cells; ++j)
    for (int i = 0; i <= a.plate_cells; ++i)
      for (int c = 0; c < 6; ++c) {
        const Vec3 x = a.plate_x(i, j);
        d += ifield(a.plate_node(i, j)) + ifield(c < 3 ? c + 1 : c + 2) + ifield(0) + ifield(1) + efield(c < 3 ? v(x)[c] : w(x)[c - 3]) + "\n";
      }
  return d;
}

// Runs the system to the deck's end time; a numerical failure fails the test.
bool run_to_end(TwoScaleSystem& system, double end_time, const std::function<void()>& after_step = {}) {
  while (system.time() < end_time * (1 - 1e-12)) {
    const double dt = std::min(system.stable_time_step(), end_time - system.time());
    if (auto failure = system.step(dt)) {
      ADD_FAILURE() << failure->message;
      return false;
    }
    if (after_step) after_step();
  }
  return true;
}

}  // namespace

// Equibiaxial stretch at 0.01 /ms to a strain of 1e-3, quasi-static (the inertia of the
// homogeneous motion, rho (eps_dot x)^2, is 1e-8 of the stress): the plane-stress answer
// sigma = E eps / (1 - nu) = 300 MPa in the shells and, through the coupling, in every
// hexahedron (the block's top and bottom are free, its rim follows the shells' thinning). The
// hexahedra start in the same homogeneous motion, their thickness rate -2 nu / (1 - nu) eps_dot.
TEST(ShellCoupling, MembraneStretchGivesTheShellStressInEveryHexahedron) {
  const double rate = 0.01;
  Assembly a;
  a.end_time = 0.1;
  a.velocity = [&](const Vec3& x) { return Vec3(rate * x.x(), rate * x.y(), -2.0 * nu / (1.0 - nu) * rate * x.z()); };
  a.loads = plate_driven(a, [&](const Vec3& x) { return Vec3(rate * x.x(), rate * x.y(), 0.0); }, true);
  const Model model = build(a.deck());
  TwoScaleSystem system(model);
  ASSERT_EQ(system.couplings().size(), 1u);
  // The rim of the block: 4 sides x 10 cells x 3 node layers (corner columns once).
  EXPECT_EQ(system.couplings()[0].points().size(), 40u * 3u);
  ASSERT_TRUE(run_to_end(system, a.end_time));
  // Stresses are those of each domain's last force evaluation: the macro domain's at the start
  // of its last step (Domain::global().time), a meso domain's at the end of its window (its
  // forces there are the next exchange's); every node moves at a constant velocity, so the
  // strain then is ln(1 + rate t).
  auto sigma = [&](double t) { return E * std::log1p(rate * t) / (1.0 - nu); };
  const double shell_expected = sigma(system.macro().global().time), expected = sigma(system.meso_domain(0).time());
  // The elements take each strain increment on the configuration at the step's start: a
  // relative error of about rate dt / 2 = 2e-6 (dt 3e-4 ms); 1e-5 holds it.
  for (const ShellElementState& s : system.macro().element_states())
    for (const ShellPointState& p : s.points) {
      EXPECT_NEAR(p.stress[0], shell_expected, 1e-5 * shell_expected);
      EXPECT_NEAR(p.stress[1], shell_expected, 1e-5 * shell_expected);
    }
  double worst = 0.0;
  for (const HexState& s : system.meso_domain(0).solid_states()) {
    worst = std::max({worst, std::fabs(s.point.stress[0] / expected - 1.0), std::fabs(s.point.stress[1] / expected - 1.0),
                      std::fabs(s.point.stress[2] / expected)});
  }
  // The rim's thickness is the shells' carried over the window at their last rate, exact for
  // this constant rate, so the block deforms homogeneously: what is left is the elements' own
  // first-order error in the configuration (as the shells', 2e-6); 1e-5 holds it. (With the rim
  // taking the thickness a window late, sigma_zz rang at 1 % of sigma in a ten times shorter
  // stretch: rho c times the thickness rate the rim missed in the first window.)
  EXPECT_LT(worst, 1e-5) << "largest relative deviation of a hexahedron's stress from " << expected << " MPa";
  std::printf("[ membrane ] sigma expected %.3f MPa, worst hexahedron deviation %.2e\n", expected, worst);
}

// Cylindrical bending of the plate at a curvature rate of 0.01 /mm/ms to 1e-3 /mm (every plate
// node moved: w = kappa x^2 / 2 about the centre line x = 6, the fibres turned by -kappa x): the
// shells carry sigma_xx = -E kappa z / (1 - nu^2), and the block, driven only at its rim, takes
// the same slope through its four layers of hexahedra, the rim's cells included. Two things
// make the rim right (measured worst deviation at the rim / three cells in, of the surface
// stress): the mid-surface's bow between the shells' nodes (with the flat facet only: 14 % /
// 0.7 %) and the fibres' Poisson thinning that varies with z (with the mean thickness only:
// 3.2 % / 1.4 %); with both, 0.6 % / 0.3 %, the hexahedra's own error. 2 % is the bound
// on the boundary layer.
TEST(ShellCoupling, PureBendingGivesTheShellSlopeThroughTheBlock) {
  const double rate = 0.01, centre = 6.0;
  Assembly a;
  a.end_time = 0.1;
  a.block_layers = 4, a.hz = 0.25;
  a.velocity = [&](const Vec3& x) { const double s = x.x() - centre; return Vec3(-rate * s * x.z(), 0.0, 0.5 * rate * s * s); };
  a.spin = [&](const Vec3& x) { return Vec3(0.0, -rate * (x.x() - centre), 0.0); };
  a.loads = plate_moved(a, a.velocity, a.spin);
  const Model model = build(a.deck());
  TwoScaleSystem system(model);
  ASSERT_TRUE(run_to_end(system, a.end_time));
  const double slope = -E * rate * system.meso_domain(0).time() / (1.0 - nu * nu);  // d sigma_xx / dz, at the meso stresses' time
  // The shells' own slope, from their thickness points (zeta in [-1, 1] over t = 1).
  const ThicknessPoints points = thickness_points(5, ThicknessRule::gauss);
  const ShellElementState& shell = system.macro().element_states()[14];
  double fit = 0.0, norm = 0.0;
  for (std::size_t k = 0; k < points.zeta.size(); ++k) {
    const double z = 0.5 * points.zeta[k];
    fit += shell.points[k].stress[0] * z, norm += z * z;
  }
  const double shell_slope = fit / norm;
  EXPECT_NEAR(shell_slope, -E * rate * system.macro().global().time / (1.0 - nu * nu), 1e-3 * std::fabs(slope));
  double worst = 0.0;
  const auto& hexes = system.meso_domain(0).solid_states();
  for (int k = 0; k < a.block_layers; ++k)
    for (int j = 0; j < a.block_cells; ++j)
      for (int i = 0; i < a.block_cells; ++i) {
        const double z = a.corner.z() + (k + 0.5) * a.hz;
        const double sigma = hexes[static_cast<std::size_t>((k * a.block_cells + j) * a.block_cells + i)].point.stress[0];
        worst = std::max(worst, std::fabs(sigma - slope * z) / std::fabs(slope * 0.5));
      }
  std::printf("[ bending ] slope %.1f MPa/mm (shells %.1f), worst hexahedron deviation %.2e of the surface stress\n", slope,
              shell_slope, worst);
  EXPECT_LT(worst, 0.02);
}

// The whole assembly turning about an in-plane axis through the plate's centre at 0.1 rad/ms for
// 1 ms (0.1 rad). What a rigid rotation may leave: the centrifugal stress rho w^2 L^2 = 6e-3 MPa,
// and the central difference's own error, each step moving the nodes on the tangent and
// stretching the body by (w dt)^2 / 2, at most E n (w dt)^2 / 2 after n steps. And the block must
// turn with the plate: its nodes no farther from where the rotation carries them than the
// plate's own nodes are (the scheme's phase error, 1.6e-4 mm here). With fixed offsets
// (IROT = 0) the block keeps its orientation: its top and bottom are off by at least
// zeta theta = 0.05 mm (the second run shows it).
struct RotationResult {
  double stress = 0.0;         // largest stress component, both scales
  double stress_bound = 0.0;   // E n (w dt)^2 / 2
  double off = 0.0;            // largest distance of a block node from its rotated place
  double plate_off = 0.0;      // the same for the plate's nodes
};

RotationResult rotate_assembly(bool turning_offsets) {
  const Vec3 omega(0.1, 0.0, 0.0), centre(6.0, 6.0, 0.0);
  Assembly a;
  a.end_time = 1.0;
  a.turning_offsets = turning_offsets;
  a.velocity = [&](const Vec3& x) { return Vec3(omega.cross(x - centre)); };
  a.spin = [&](const Vec3&) { return omega; };
  const Model model = build(a.deck());
  TwoScaleSystem system(model);
  RotationResult r;
  double drift = 0.0;  // sum of (w dt)^2 / 2 over the steps
  if (!run_to_end(system, a.end_time, [&] {
        const double turn = omega.norm() * system.macro().global().dt;
        drift += 0.5 * turn * turn;
      }))
    return r;
  for (const HexState& s : system.meso_domain(0).solid_states())
    for (double c : s.point.stress) r.stress = std::max(r.stress, std::fabs(c));
  for (const ShellElementState& s : system.macro().element_states())
    for (const ShellPointState& p : s.points)
      for (double c : p.stress) r.stress = std::max(r.stress, std::fabs(c));
  r.stress_bound = E * drift;
  const Eigen::AngleAxisd turn(omega.norm() * system.time(), omega.normalized());
  const Model& block = system.split().meso[0].model;
  for (std::size_t n = 0; n < block.n_nodes(); ++n)
    r.off = std::max(r.off, (system.meso_domain(0).positions()[n] - (centre + turn * (block.position[n] - centre))).norm());
  const Model& plate = system.split().macro.model;
  for (std::size_t n = 0; n < plate.n_nodes(); ++n)
    r.plate_off = std::max(r.plate_off, (system.macro().positions()[n] - (centre + turn * (plate.position[n] - centre))).norm());
  return r;
}

TEST(ShellCoupling, RigidRotationStrainsNothing) {
  const RotationResult turning = rotate_assembly(true);
  std::printf("[ rotation ] largest stress component %.3f MPa (bound %.3f), block nodes off their place by %.2e mm, "
              "plate nodes by %.2e mm\n", turning.stress, turning.stress_bound, turning.off, turning.plate_off);
  EXPECT_LT(turning.stress, turning.stress_bound);
  EXPECT_LT(turning.off, 2.0 * turning.plate_off);
  const RotationResult fixed = rotate_assembly(false);
  std::printf("[ rotation ] with fixed offsets (IROT = 0): block nodes off by %.3f mm\n", fixed.off);
  EXPECT_GT(fixed.off, 0.5 * 0.1);
}

// A free-flying assembly, 2,000 macro steps: a drift of 1 mm/ms, a spin about the normal and
// the plate's first bending mode (1 mm/ms at the centre, the block moving with it), no support.
// The linear momentum of the macro domain (with the points' mass), the meso domain (without it)
// and the impulse in transit between them is kept to round-off. The energy is not exactly kept:
// the exchange puts the window's impulse difference a step ahead, which damps the interface
// (first order in the macro step); the test prints it and bounds it.
TEST(ShellCoupling, FreeFlyingAssemblyKeepsItsMomentum) {
  Assembly a;
  const double k = M_PI / 12.0;
  a.velocity = [&](const Vec3& x) {
    return Vec3(1.0 - 0.1 * (x.y() - 6.0), 0.1 * (x.x() - 6.0), std::sin(k * x.x()) * std::sin(k * x.y()));
  };
  a.spin = [&](const Vec3& x) {
    return x.z() == 0.0 ? Vec3(k * std::sin(k * x.x()) * std::cos(k * x.y()), -k * std::cos(k * x.x()) * std::sin(k * x.y()), 0.1)
                        : Vec3::Zero();
  };
  const Model model = build(a.deck());
  TwoScaleSystem system(model);
  auto momentum = [&] {
    Vec3 p = system.impulse_in_transit();
    for (const Domain* d : {&system.macro(), &std::as_const(system).meso_domain(0)})
      for (std::size_t n = 0; n < d->velocities().size(); ++n) p += d->masses()[n] * d->velocities()[n];
    return p;
  };
  const Vec3 start = momentum();
  double initial_energy = -1.0, worst_energy = 0.0, worst_momentum = 0.0;
  for (int step = 0; step < 2000; ++step) {
    if (auto failure = system.step(system.stable_time_step())) FAIL() << failure->message;
    worst_momentum = std::max(worst_momentum, (momentum() - start).norm() / start.norm());
    const GlobalState g = system.global();
    if (initial_energy < 0.0) initial_energy = g.kinetic + g.internal;
    worst_energy = std::max(worst_energy, std::fabs(g.kinetic + g.internal - initial_energy) / initial_energy);
  }
  std::printf("[ free flight ] momentum drift %.2e of |P|, energy drift %.2e of the initial energy\n", worst_momentum, worst_energy);
  EXPECT_LT(worst_momentum, 1e-12);
  EXPECT_LT(worst_energy, 0.01);  // measured 0.4 %, all of it the interface's work mismatch
}

// A 24 mm plate of 4 mm shells, held at one edge and pulled at the other (ramped to 1 mm/ms in
// 2 microseconds), with a block of 0.25 mm hexahedra (20 x 20 x 4) in its middle: the meso step
// is a twentieth of the shells'. Run with 1, 2, 5 and 10 substeps per macro step (NSFIX) to
// 0.02 ms (the wave crosses the plate four times); the coupling's own bound caps the macro step
// at about five meso steps here, so ratio 10 takes ten substeps of half the meso step. Measured
// per run: the held edge's reaction history (the SPC reactions every macro step, compared on a
// common time grid) and the energy ratio.
struct SweepRun {
  std::vector<double> time, reaction;
  double worst_ratio = 0.0;  // largest |energy_ratio - 1| after the first microsecond
  double macro_step = 0.0;  // the largest
  double drilling = 0.0;    // the largest |w . z| of a plate node (rad/ms): the pull is in the plane
};

SweepRun pulled_plate(int substeps) {
  Assembly a;
  a.plate_cells = 6, a.cell = 4.0;
  a.block_cells = 20, a.block_layers = 4, a.h = 0.25, a.hz = 0.25;
  a.corner = Vec3(9.3, 9.3, -0.5);
  a.end_time = 0.02;
  a.fixed_substeps = substeps;
  std::string d = "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(0.0, 20) + "\n" + field(0.002, 20) + field(1.0, 20) + "\n" +
                  field(1.0, 20) + field(1.0, 20) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
  for (int j = 0; j <= a.plate_cells; ++j) d += ifield(a.plate_node(a.plate_cells, j)) + ifield(1) + ifield(0) + ifield(1) + field(1.0) + "\n";
  d += "*BOUNDARY_SPC_NODE\n";
  for (int j = 0; j <= a.plate_cells; ++j) d += ifield(a.plate_node(0, j)) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + "\n";
  a.loads = d;
  const Model model = build(a.deck());
  TwoScaleSystem system(model);
  SweepRun r;
  double initial = -1.0;
  run_to_end(system, a.end_time, [&] {
    const GlobalState g = system.global();
    if (initial < 0.0) initial = g.kinetic + g.internal;
    const double ratio = (g.kinetic + g.internal + g.contact) / (initial + g.external_work);
    if (g.time > 1e-3) r.worst_ratio = std::max(r.worst_ratio, std::fabs(ratio - 1.0));
    r.time.push_back(g.time);
    r.reaction.push_back(system.macro().reactions().back().force.x());
    r.macro_step = std::max(r.macro_step, g.dt);
    for (const Vec3& w : system.macro().angular_velocities()) r.drilling = std::max(r.drilling, std::fabs(w.z()));
  });
  return r;
}

TEST(ShellCoupling, SubcycleRatiosConvergeToTheSingleStepAnswer) {
  const SweepRun reference = pulled_plate(1);
  double peak = 0.0;
  for (double f : reference.reaction) peak = std::max(peak, std::fabs(f));
  auto at = [](const SweepRun& run, double t) {  // linear in time between the run's samples
    auto it = std::lower_bound(run.time.begin(), run.time.end(), t);
    if (it == run.time.begin()) return run.reaction.front();
    if (it == run.time.end()) return run.reaction.back();
    const auto k = static_cast<std::size_t>(it - run.time.begin());
    const double s = (t - run.time[k - 1]) / (run.time[k] - run.time[k - 1]);
    return run.reaction[k - 1] + s * (run.reaction[k] - run.reaction[k - 1]);
  };
  std::printf("[ sweep ] ratio 1: macro step %.3g, energy ratio within %.2e of 1, peak reaction %.1f N, drilling %.2e rad/ms\n",
              reference.macro_step, reference.worst_ratio, peak, reference.drilling);
  EXPECT_LT(reference.worst_ratio, 0.01);
  // The shells have no drilling stiffness: the coupling must not turn them about their normal
  // (its moments come from the offsets and the bending rotations only). The plate strains at
  // about 1 / 24 per ms; a drilling rate a millionth of that is round-off.
  EXPECT_LT(reference.drilling, 1e-6 / 24.0);
  double previous = 0.0;
  for (int substeps : {2, 5, 10}) {
    const SweepRun run = pulled_plate(substeps);
    double sum = 0.0, norm = 0.0;
    for (double t = 2e-3; t <= 0.0199; t += 1e-4) {
      const double d = at(run, t) - at(reference, t);
      sum += d * d, norm += at(reference, t) * at(reference, t);
    }
    const double error = std::sqrt(sum / norm);
    std::printf("[ sweep ] ratio %d: macro step %.3g, energy ratio within %.2e of 1, reaction history off by %.2e (L2)\n", substeps,
                run.macro_step, run.worst_ratio, error);
    EXPECT_LT(run.worst_ratio, 0.01);
    EXPECT_LT(error, 0.01);      // the ratio-N answer is the ratio-1 answer to 1 %
    EXPECT_GT(error, previous);  // and closer the fewer the substeps
    previous = error;
  }
}

// The automatic search couples the block's outer rim only: with a rigid core in the block (as a
// fastener sits in a joint's patch), the hexahedra's faces against the core are inside the
// domain, though shells lie under them. Same 120 points as without the core.
TEST(ShellCoupling, AutomaticPointsAreTheOuterRimOnly) {
  Assembly a;
  a.rigid_core = true;
  const Model model = build(a.deck());
  const TwoScaleSystem system(model);
  ASSERT_EQ(system.couplings().size(), 1u);
  EXPECT_EQ(system.couplings()[0].points().size(), 40u * 3u);
}
