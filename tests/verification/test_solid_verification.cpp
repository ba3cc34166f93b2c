// Meso-scale solids through the full model path (deck text, model builder, domain), each test
// with its expected number:
//  - a uniaxial-strain column of hexahedra carries the compression wave at the dilatational speed
//    with sigma = rho c v behind it (3 %), with and without bulk viscosity;
//  - a coarse Taylor bar (hexahedra hitting a wall at 100 mm/ms) keeps its energy balance and its
//    hourglass energy below a tenth of the internal energy, with the viscous and the stiffness
//    hourglass control;
//  - rigid bodies: a torque-free spin keeps energy and angular momentum and carries an extra node,
//    *MAT_RIGID constraints fix what they name, a prescribed rigid motion moves and turns the body.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "keyword/reader.hpp"
#include "solver/domain.hpp"
#include "solver/model_builder.hpp"
#include "../support/deck_text.hpp"
#include "../support/hex_block.hpp"
#include "../support/wave_front.hpp"

using namespace solver;

namespace {

using test_support::build;
using test_support::efield;
using test_support::field;
using test_support::ifield;

struct TaylorResult {
  double initial = 0.0;       // the kinetic energy of the start
  double after_impact = 0.0;  // kinetic plus internal energy 1 microsecond in
  double kinetic = 0.0, internal = 0.0, hourglass = 0.0, largest_plastic_strain = 0.0;  // at the end
};

// A 4 x 4 x 16 mm steel bar of 2 mm hexahedra (2 x 2 x 8: coarse on purpose) moving at 100 mm/ms
// onto a frictionless wall at z = 0 (its bottom nodes held in z from the start, the rest with the
// initial velocity), MAT_PLASTIC_KINEMATIC with a 200 MPa yield, `hourglass` the *HOURGLASS
// card's IHQ with QM = 0.1; 0.04 ms (about fifteen wave transits of the bar's length).
TaylorResult taylor_bar(int hourglass) {
  const test_support::Block bar{2, 2, 8, 2.0};
  const double v0 = 100.0;
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(0.04) + "\n" + bar.mesh([](int, int, int) { return 1; });
  d += "*PART\nbar\n" + ifield(1) + ifield(1) + ifield(1) + ifield(0) + ifield(1) + "\n*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  d += "*HOURGLASS\n" + ifield(1) + ifield(hourglass) + field(0.1) + "\n";
  d += "*MAT_PLASTIC_KINEMATIC\n" + ifield(1) + field(7.85e-3) + field(210000.0) + field(0.3) + field(200.0) + field(2000.0) + "\n";
  d += "*INITIAL_VELOCITY_NODE\n";
  std::string bottom;
  for (int k = 0; k <= bar.nz; ++k)
    for (int j = 0; j <= bar.ny; ++j)
      for (int i = 0; i <= bar.nx; ++i)
        if (k == 0) bottom += ifield(bar.node(i, j, k));
        else d += ifield(bar.node(i, j, k)) + field(0.0) + field(0.0) + field(-v0) + "\n";
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n" + bottom.substr(0, 80) + "\n" + bottom.substr(80) + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(0) + ifield(0) + ifield(1) + "\n*END\n";
  const Model model = build(d);
  Domain domain(model);
  TaylorResult r;
  while (domain.time() < 0.04 - 1e-12) {
    const auto failure = domain.step(std::min(domain.stable_time_step(), 0.04 - domain.time()));
    if (failure) ADD_FAILURE() << failure->message;
    if (failure) return r;
    const GlobalState& g = domain.global();
    if (r.initial == 0.0) r.initial = g.kinetic;
    if (r.after_impact == 0.0 && domain.time() >= 1e-3) r.after_impact = g.kinetic + g.internal;
  }
  r.kinetic = domain.global().kinetic, r.internal = domain.global().internal, r.hourglass = domain.global().hourglass;
  for (const HexState& s : domain.solid_states()) r.largest_plastic_strain = std::max(r.largest_plastic_strain, s.point.plastic_strain);
  return r;
}

}  // namespace

// The coarse bar mushrooms at the wall, where one-point hexahedra are most prone to hourglass
// modes. The wall does no work (its nodes do not move along z): kinetic and internal energy (the
// hourglass energy is part of the internal) stay what they were. The instant impact costs the
// balance 2.4 % in the first steps (the first layer takes 1.5 % strain per step, far past yield
// in one elastic predictor): held to 3 %; from 1 microsecond on it is kept to 0.5 % (measured
// 0.1 %). The hourglass control may take no more than a tenth of the internal energy, the usual
// acceptance limit for one-point elements (measured: 8.7 % viscous, 0.5 % stiffness).
TEST(SolidRun, CoarseTaylorBarKeepsItsEnergyAndBoundedHourglassEnergy) {
  for (const int ihq : {1, 4}) {
    const TaylorResult r = taylor_bar(ihq);
    EXPECT_GT(r.largest_plastic_strain, 0.15) << "IHQ " << ihq;  // it does mushroom
    EXPECT_NEAR((r.kinetic + r.internal) / r.initial, 1.0, 0.03) << "IHQ " << ihq;
    EXPECT_NEAR((r.kinetic + r.internal) / r.after_impact, 1.0, 0.005) << "IHQ " << ihq;
    EXPECT_LT(r.hourglass, 0.1 * r.internal) << "IHQ " << ihq;
  }
}

// A column of 60 one-millimetre hexahedra (steel, elastic), held laterally so that the strain is
// uniaxial, fixed at z = 0 and pushed at z = 60 mm with 1 mm/ms from t = 0: a compression wave
// runs down at the dilatational speed c_d = sqrt((lambda + 2 mu) / rho) = 6001 mm/ms with
// sigma_zz = -rho c_d v behind it (47.1 MPa). At 5 microseconds the front is 30 mm in.
// `bulk_viscosity` is the *CONTROL_BULK_VISCOSITY card (empty: LS-DYNA's defaults).
std::vector<double> column_stress_after_5us(const std::string& bulk_viscosity) {
  const double v0 = 1.0, rho_s = 7.85e-3, E_s = 210000.0, nu_s = 0.3;
  const int n = 60;
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + bulk_viscosity + "*NODE\n";
  for (int k = 0; k <= n; ++k)
    for (int c = 0; c < 4; ++c)
      d += ifield(4 * k + c + 1, 8) + field(c == 1 || c == 2 ? 1.0 : 0.0, 16) + field(c >= 2 ? 1.0 : 0.0, 16) + field(k, 16) + "\n";
  d += "*ELEMENT_SOLID\n";
  for (int k = 0; k < n; ++k) {
    d += ifield(k + 1, 8) + ifield(1, 8);
    for (int face = 0; face < 2; ++face)
      for (int c = 0; c < 4; ++c) d += ifield(4 * (k + face) + c + 1, 8);
    d += "\n";
  }
  d += "*PART\ncolumn\n" + ifield(1) + ifield(1) + ifield(1) + "\n*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  d += "*MAT_ELASTIC\n" + ifield(1) + field(rho_s) + field(E_s) + field(nu_s) + "\n";
  std::string all, bottom, top;
  for (int i = 1; i <= 4 * (n + 1); ++i) all += ifield(i) + (i % 8 == 0 ? "\n" : "");
  for (int c = 1; c <= 4; ++c) bottom += ifield(c), top += ifield(4 * n + c);
  d += "*SET_NODE_LIST\n" + ifield(1) + "\n" + all + (all.back() == '\n' ? "" : "\n");
  d += "*SET_NODE_LIST\n" + ifield(2) + "\n" + bottom + "\n*SET_NODE_LIST\n" + ifield(3) + "\n" + top + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(0) + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(2) + ifield(0) + ifield(0) + ifield(0) + ifield(1) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(3) + ifield(3) + ifield(0) + ifield(1) + field(-v0) + "\n";
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(1.0, 20) + "\n" + field(10.0, 20) + field(1.0, 20) + "\n*END\n";
  const Model model = build(d);
  EXPECT_EQ(model.n_solids(), 60u);
  Domain domain(model);
  while (domain.time() < 5e-3 - 1e-12) {
    const double dt = std::min(domain.stable_time_step(), 5e-3 - domain.time());
    EXPECT_FALSE(domain.step(dt).has_value());
  }
  std::vector<double> szz;
  for (const HexState& h : domain.solid_states()) szz.push_back(h.point.stress[2]);
  return szz;
}

TEST(SolidRun, UniaxialStrainWaveRunsAtTheDilatationalSpeedWithRhoCV) {
  const double rho_s = 7.85e-3, E_s = 210000.0, nu_s = 0.3;
  const double lambda = E_s * nu_s / ((1 + nu_s) * (1 - 2 * nu_s)), mu = E_s / (2 * (1 + nu_s));
  const double c_d = std::sqrt((lambda + 2 * mu) / rho_s), expected = -rho_s * c_d * 1.0;
  double overshoot[2] = {0.0, 0.0};
  int run = 0;
  for (const std::string& bulk : {std::string(), "*CONTROL_BULK_VISCOSITY\n" + field(0.0) + field(0.0) + "\n"}) {
    const std::vector<double> szz = column_stress_after_5us(bulk);
    // Element k spans z = k..k+1; the front is at z = 60 - c_d t = 30.
    double behind = 0.0, ahead = 0.0;
    for (std::size_t k = 35; k < 55; ++k) behind += szz[k] / 20.0;
    for (std::size_t k = 25; k < 60; ++k) overshoot[run] = std::max(overshoot[run], szz[k] / expected);
    for (std::size_t k = 0; k < 25; ++k) ahead = std::max(ahead, std::fabs(szz[k]));
    // The mean over 20 mm behind the front, past the discrete front's ringing: 3 %.
    EXPECT_NEAR(behind / expected, 1.0, 0.03) << behind << " against " << expected;
    // Ahead of the front (5 mm and more from it) nothing has arrived yet: the lumped-mass front
    // has a precursor of a few elements, below 3 % of the stress there.
    EXPECT_LT(ahead, 0.03 * std::fabs(expected));
    // The front: where the stress, read at the element centres and interpolated between them,
    // first reaches half of rho c v coming up from the undisturbed end. The distance it has run,
    // against c_d t: within 3 % (the discrete front starts about one step late).
    const double front = 0.5 + test_support::front_position(szz, 0.5 * expected);  // element k's centre is at k + 0.5
    EXPECT_NEAR((60.0 - front) / (c_d * 5e-3), 1.0, 0.03) << "front at z = " << front;
    ++run;
  }
  // The bulk viscosity damps the ringing behind the front: the peak is 0.5 % over rho c v with
  // LS-DYNA's Q1 = 1.5, Q2 = 0.06, and 25 % over without it (Gibbs ringing of the lumped mesh).
  EXPECT_LT(overshoot[0], 1.05);
  EXPECT_GT(overshoot[1], 1.15);
}

// A *MAT_RIGID hexahedron (2 x 1 x 0.5 mm, steel) with an extra node attached by
// *CONSTRAINED_EXTRA_NODES_SET, spinning free of torque about an axis near its major one: its
// kinetic energy and angular momentum stay what they were (to the (w dt)^2 of the midpoint turn
// and of reading node velocities as secants), and the extra node keeps its distance to the block.
TEST(RigidRun, TorqueFreeRigidBlockKeepsEnergyMomentumAndItsAttachedNode) {
  const double corners[8][3] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 0.5}, {2, 0, 0.5}, {2, 1, 0.5}, {0, 1, 0.5}};
  const Vec3 centre(1.0, 0.5, 0.25), omega(0.2, 0.1, 5.0), extra(3.0, 2.0, 1.0);  // rad/ms
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n*NODE\n";
  for (int i = 0; i < 8; ++i) d += ifield(i + 1, 8) + field(corners[i][0], 16) + field(corners[i][1], 16) + field(corners[i][2], 16) + "\n";
  d += ifield(9, 8) + field(extra.x(), 16) + field(extra.y(), 16) + field(extra.z(), 16) + "\n";
  d += "*ELEMENT_SOLID\n" + ifield(1, 8) + ifield(1, 8);
  for (int i = 1; i <= 8; ++i) d += ifield(i, 8);
  d += "\n*PART\nbolt\n" + ifield(1) + ifield(1) + ifield(1) + "\n*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  d += "*MAT_RIGID\n" + ifield(1) + field(7.85e-3) + field(210000.0) + field(0.3) + "\n";
  d += "*SET_NODE_LIST\n" + ifield(5) + "\n" + ifield(9) + "\n*CONSTRAINED_EXTRA_NODES_SET\n" + ifield(1) + ifield(5) + "\n";
  d += "*INITIAL_VELOCITY_NODE\n";
  for (int i = 0; i < 9; ++i) {
    const Vec3 x = i < 8 ? Vec3(corners[i][0], corners[i][1], corners[i][2]) : extra;
    const Vec3 v = omega.cross(x - centre);
    d += ifield(i + 1) + efield(v.x()) + efield(v.y()) + efield(v.z()) + efield(omega.x()) + efield(omega.y()) + efield(omega.z()) + "\n";
  }
  d += "*END\n";
  const Model model = build(d);
  ASSERT_EQ(model.rigid_bodies.size(), 1u);
  ASSERT_EQ(model.rigid_bodies[0].nodes.size(), 9u);
  Domain domain(model);
  const double dt = 1e-4;
  ASSERT_FALSE(domain.step(dt).has_value());
  const double energy = domain.global().kinetic;
  const Vec3 momentum = domain.global().angular_momentum;
  const double reach = (domain.positions()[8] - domain.positions()[0]).norm();
  for (int step = 0; step < 20000; ++step) ASSERT_FALSE(domain.step(dt).has_value());  // 2 ms, 1.6 turns
  EXPECT_NEAR(domain.global().kinetic / energy, 1.0, 1e-5);
  EXPECT_LT((domain.global().angular_momentum - momentum).norm(), 1e-5 * momentum.norm());
  EXPECT_NEAR((domain.positions()[8] - domain.positions()[0]).norm(), reach, 1e-9);
  EXPECT_EQ(domain.global().internal, 0.0);  // a rigid element does no work
}

// *MAT_RIGID CON1 = 3 (z fixed) and CON2 = 4 (rotations about x and y fixed): a block started
// with a velocity (1, 0, 2) mm/ms and a spin (0.3, 0.2, 5) rad/ms keeps only what is free: its
// centre moves along x alone and it turns about z at 5 rad/ms, so that after 1 ms a corner's arm
// is the start's turned by 5 rad (to round-off: a spin about a principal axis is exact).
TEST(RigidRun, MaterialConstraintsFixSomeTranslationsAndRotations) {
  const double corners[8][3] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 0.5}, {2, 0, 0.5}, {2, 1, 0.5}, {0, 1, 0.5}};
  const Vec3 centre(1.0, 0.5, 0.25), omega(0.3, 0.2, 5.0), velocity(1.0, 0.0, 2.0);
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n*NODE\n";
  for (int i = 0; i < 8; ++i) d += ifield(i + 1, 8) + field(corners[i][0], 16) + field(corners[i][1], 16) + field(corners[i][2], 16) + "\n";
  d += "*ELEMENT_SOLID\n" + ifield(1, 8) + ifield(1, 8);
  for (int i = 1; i <= 8; ++i) d += ifield(i, 8);
  d += "\n*PART\nbolt\n" + ifield(1) + ifield(1) + ifield(1) + "\n*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  d += "*MAT_RIGID\n" + ifield(1) + field(7.85e-3) + field(210000.0) + field(0.3) + "\n" + field(1.0) + field(3.0) + field(4.0) + "\n";
  d += "*INITIAL_VELOCITY_NODE\n";
  for (int i = 0; i < 8; ++i) {
    const Vec3 v = velocity + omega.cross(Vec3(corners[i][0], corners[i][1], corners[i][2]) - centre);
    d += ifield(i + 1) + efield(v.x()) + efield(v.y()) + efield(v.z()) + efield(omega.x()) + efield(omega.y()) + efield(omega.z()) + "\n";
  }
  d += "*END\n";
  const Model model = build(d);
  ASSERT_EQ(model.rigid_bodies.size(), 1u);
  EXPECT_EQ(model.rigid_bodies[0].fixed, 0x4 | 0x8 | 0x10);
  Domain domain(model);
  const double dt = 1e-4;
  for (int step = 0; step < 10000; ++step) ASSERT_FALSE(domain.step(dt).has_value());
  const auto& x = domain.positions();
  Vec3 now = Vec3::Zero();
  for (const Vec3& p : x) now += p / 8.0;
  EXPECT_NEAR(now.x(), centre.x() + 1.0, 1e-9);
  EXPECT_NEAR(now.y(), centre.y(), 1e-9);
  EXPECT_NEAR(now.z(), centre.z(), 1e-12);
  const Vec3 arm = x[0] - now, expected = Eigen::AngleAxisd(5.0, Vec3::UnitZ()) * (Vec3(0, 0, 0) - centre);
  EXPECT_LT((arm - expected).norm(), 1e-9) << arm.transpose() << " against " << expected.transpose();
}

// *BOUNDARY_PRESCRIBED_MOTION_RIGID: a rigid cube driven at 2 mm/ms along x and spun at
// 0.5 rad/ms about z. After 1 ms its centre has moved 2 mm and a corner has turned 0.5 rad
// about it: to round-off for the translation, to the (w dt)^2 of the midpoint turn for the angle.
TEST(RigidRun, PrescribedRigidMotionMovesAndTurnsTheBody) {
  const double corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n*NODE\n";
  for (int i = 0; i < 8; ++i) d += ifield(i + 1, 8) + field(corners[i][0], 16) + field(corners[i][1], 16) + field(corners[i][2], 16) + "\n";
  d += "*ELEMENT_SOLID\n" + ifield(1, 8) + ifield(1, 8);
  for (int i = 1; i <= 8; ++i) d += ifield(i, 8);
  d += "\n*PART\nbolt\n" + ifield(1) + ifield(1) + ifield(1) + "\n*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  d += "*MAT_RIGID\n" + ifield(1) + field(7.85e-3) + field(210000.0) + field(0.3) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n" + ifield(1) + ifield(1) + ifield(0) + ifield(1) + field(2.0) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n" + ifield(1) + ifield(7) + ifield(0) + ifield(1) + field(0.5) + "\n";
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(1.0, 20) + "\n" + field(10.0, 20) + field(1.0, 20) + "\n*END\n";
  const Model model = build(d);
  ASSERT_EQ(model.prescribed.size(), 2u);
  EXPECT_EQ(model.prescribed[0].rigid_body, 0);
  Domain domain(model);
  const double dt = 1e-3;
  for (int step = 0; step < 1000; ++step) ASSERT_FALSE(domain.step(dt).has_value());
  const auto& x = domain.positions();
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : x) centre += p / 8.0;
  EXPECT_NEAR(centre.x(), 0.5 + 2.0, 1e-9);
  EXPECT_NEAR(centre.y(), 0.5, 1e-9);
  const Vec3 arm = x[0] - centre;  // corner 1 started at (-0.5, -0.5) from the centre
  const double angle = std::atan2(arm.y(), arm.x()) - std::atan2(-0.5, -0.5);
  EXPECT_NEAR(angle, 0.5, 1e-6);
}
