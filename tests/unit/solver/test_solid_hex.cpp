// The one-point hexahedron against closed-form answers at the element level: its volume and
// volume gradient on a distorted (non-planar-faced) hexahedron against 2 x 2 x 2 Gauss
// integration, the mean gradient reproducing linear fields, hourglass vectors orthogonal to them,
// the patch test (a linear velocity field gives the exact stress and no hourglass force), the
// Jaumann rate turning a stress with a rigid rotation, the hourglass modes under the viscous and
// stiffness forms, energy conservation in free motion, the time step of a cube, and a strip of
// layers in bending.

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "solver/solid_hex.hpp"

using namespace solver;

namespace {

constexpr double E = 210000.0, nu = 0.3, rho = 7.85e-3;  // mm, ms, g, N, MPa

// A hexahedron with no two faces parallel and non-planar faces.
std::array<Vec3, 8> distorted_hex() {
  return {Vec3(0.0, 0.0, 0.0),  Vec3(10.5, 0.4, -0.3), Vec3(11.0, 9.6, 0.5), Vec3(-0.6, 10.2, 0.2),
          Vec3(0.3, -0.2, 9.7), Vec3(10.1, 0.5, 10.4), Vec3(10.7, 10.3, 9.8), Vec3(0.4, 9.5, 10.6)};
}
std::array<Vec3, 8> cube(double side) {
  std::array<Vec3, 8> x;
  const double s[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (std::size_t i = 0; i < 8; ++i) x[i] = side * Vec3(s[i][0], s[i][1], s[i][2]);
  return x;
}

// Independent volume: det J of the trilinear map at 2 x 2 x 2 Gauss points.
double gauss_volume(const std::array<Vec3, 8>& x) {
  const double sx[8] = {-1, 1, 1, -1, -1, 1, 1, -1}, sy[8] = {-1, -1, 1, 1, -1, -1, 1, 1}, sz[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
  const double g = 1.0 / std::sqrt(3.0);
  double v = 0.0;
  for (double a : {-g, g})
    for (double b : {-g, g})
      for (double c : {-g, g}) {
        Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
        for (std::size_t n = 0; n < 8; ++n)
          J += x[n] * (0.125 * Eigen::RowVector3d(sx[n] * (1 + sy[n] * b) * (1 + sz[n] * c), sy[n] * (1 + sx[n] * a) * (1 + sz[n] * c),
                                                  sz[n] * (1 + sx[n] * a) * (1 + sy[n] * b)));
        v += J.determinant();
      }
  return v;
}

MaterialLaw elastic() { return material_law(ElasticMaterial{rho, E, nu}); }

// QM = 0.1 in the given form and no bulk viscosity: the tests below look at one thing at a time.
SolidSection no_bulk_viscosity(HourglassForm form) { return SolidSection{Hourglass{form, 0.1}, 0.0, 0.0}; }

}  // namespace

TEST(SolidHex, VolumeAndItsGradientAreExact) {
  const auto x = distorted_hex();
  EXPECT_NEAR(hex_volume(cube(2.0)), 8.0, 1e-12);
  EXPECT_NEAR(hex_volume(x), gauss_volume(x), 1e-10 * gauss_volume(x));
  // b_I = dV/dx_I, against central differences of the Gauss volume.
  const auto b = hex_volume_gradient(x);
  for (std::size_t i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) {
      auto plus = x, minus = x;
      plus[i][k] += 1e-5, minus[i][k] -= 1e-5;
      EXPECT_NEAR(b[i][k], (gauss_volume(plus) - gauss_volume(minus)) / 2e-5, 1e-6) << i << " " << k;
    }
  // The mean gradient reproduces linear fields: sum_I b_I = 0 and sum_I x_I (x) b_I = V I.
  Vec3 sum = Vec3::Zero();
  Eigen::Matrix3d xb = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < 8; ++i) sum += b[i], xb += x[i] * b[i].transpose();
  EXPECT_LT(sum.norm(), 1e-11);
  EXPECT_LT((xb - hex_volume(x) * Eigen::Matrix3d::Identity()).norm(), 1e-10 * hex_volume(x));
}

TEST(SolidHex, HourglassVectorsAreOrthogonalToLinearFields) {
  const auto x = distorted_hex();
  const auto gamma = hex_hourglass_vectors(x);
  for (const auto& g : gamma) {
    double constant = 0.0;
    Vec3 linear = Vec3::Zero();
    for (std::size_t i = 0; i < 8; ++i) constant += g[i], linear += g[i] * x[i];
    EXPECT_NEAR(constant, 0.0, 1e-12);
    EXPECT_LT(linear.norm(), 1e-11);
  }
}

TEST(SolidHex, PatchTestLinearVelocityGivesTheExactStress) {
  // v = G x + v0 on the distorted hex: the strain increment is sym(G) dt exactly, the stress
  // Hooke's law of it, no hourglass force, and the nodal forces are sigma b_I.
  const auto x = distorted_hex();
  Eigen::Matrix3d G;
  G << 1e-2, 2e-3, -1e-3, 4e-3, -5e-3, 3e-3, -2e-3, 1e-3, 7e-3;
  HexNodes n;
  n.x = x;
  for (std::size_t i = 0; i < 8; ++i) n.v[i] = G * x[i] + Vec3(0.3, -0.2, 0.1);
  const MaterialLaw law = elastic();
  HexState state;
  HexForces f;
  const double dt = 1e-3;
  for (HourglassForm form : {HourglassForm::viscous, HourglassForm::stiffness}) {
    state = HexState{};
    hex_forces(n, dt, law, no_bulk_viscosity(form), state, f);
    const Eigen::Matrix3d d = 0.5 * (G + G.transpose()) * dt;
    const double lambda = law.lambda, mu = law.shear_modulus;
    const Eigen::Matrix3d expected = lambda * d.trace() * Eigen::Matrix3d::Identity() + 2.0 * mu * d;
    const auto& s = state.point.stress;
    const double tolerance = 1e-10 * expected.norm();
    EXPECT_NEAR(s[0], expected(0, 0), tolerance);
    EXPECT_NEAR(s[1], expected(1, 1), tolerance);
    EXPECT_NEAR(s[2], expected(2, 2), tolerance);
    EXPECT_NEAR(s[3], expected(0, 1), tolerance);
    EXPECT_NEAR(s[4], expected(1, 2), tolerance);
    EXPECT_NEAR(s[5], expected(2, 0), tolerance);
    EXPECT_NEAR(f.hourglass_power, 0.0, 1e-12 * std::fabs(f.internal_power));
    const auto b = hex_volume_gradient(x);
    Eigen::Matrix3d sigma;
    sigma << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
    for (std::size_t i = 0; i < 8; ++i) EXPECT_LT((f.force[i] - sigma * b[i]).norm(), 1e-9 * (sigma * b[i]).norm() + 1e-12);
  }
}

TEST(SolidHex, JaumannRateTurnsTheStressWithARigidRotation) {
  // A unit cube holding sigma_xx = 100 MPa spins a quarter turn about z (v = omega x r): no
  // strain, and the stress turns into sigma_yy = 100 MPa. The explicit Jaumann update stretches
  // the stress by (omega dt)^2 per step: 0.25 % over 1000 steps, well inside the 1 % asked.
  const MaterialLaw law = elastic();
  HexNodes n;
  n.x = cube(1.0);
  HexState state;
  state.point.stress = {100.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double omega = 1.0, steps = 1000, dt = 0.5 * M_PI / omega / steps;
  HexForces f;
  for (int k = 0; k < steps; ++k) {
    const Vec3 centre = 0.125 * (n.x[0] + n.x[1] + n.x[2] + n.x[3] + n.x[4] + n.x[5] + n.x[6] + n.x[7]);
    for (std::size_t i = 0; i < 8; ++i) n.v[i] = Vec3(0, 0, omega).cross(n.x[i] - centre);
    hex_forces(n, dt, law, no_bulk_viscosity(HourglassForm::viscous), state, f);
    const Eigen::AngleAxisd turn(omega * dt, Vec3::UnitZ());  // move the nodes rigidly
    for (std::size_t i = 0; i < 8; ++i) n.x[i] = centre + turn * (n.x[i] - centre);
  }
  const auto& s = state.point.stress;
  EXPECT_NEAR(s[1], 100.0, 1.0);
  EXPECT_NEAR(s[0], 0.0, 1.0);
  EXPECT_NEAR(s[3], 0.0, 1.0);
}

namespace {

// A free cube of side L (lumped mass rho L^3 / 8 per node) started in the hourglass mode
// v_I = Gamma_1,I v0 e_x: on a cube gamma = Gamma, sum gamma^2 = 8, so the mode coordinate obeys
// m a'' = -8 k a (stiffness form) or m a'' = -8 c a' (viscous form).
struct ModeRun {
  double quarter_period = 0.0, energy_ratio = 0.0, hourglass_energy = 0.0, initial = 0.0;
};
ModeRun run_hourglass_mode(HourglassForm form, double L, double horizon, double dt) {
  const MaterialLaw law = elastic();
  const double mass = rho * L * L * L / 8.0;
  HexNodes n;
  n.x = cube(L);
  const auto gamma = hex_hourglass_vectors(n.x);
  const double v0 = 1e-3;
  for (std::size_t i = 0; i < 8; ++i) n.v[i] = gamma[0][i] * v0 * Vec3::UnitX();
  ModeRun run;
  for (const Vec3& v : n.v) run.initial += 0.5 * mass * v.squaredNorm();
  HexState state;
  HexForces f;
  for (double t = 0.0; t < horizon - 0.5 * dt; t += dt) {
    hex_forces(n, dt, law, no_bulk_viscosity(form), state, f);
    run.hourglass_energy += f.hourglass_power;
    const double before = n.v[0].x();
    for (std::size_t i = 0; i < 8; ++i) n.v[i] -= dt / mass * f.force[i], n.x[i] += dt * n.v[i];
    const double after = n.v[0].x();
    if (run.quarter_period == 0.0 && before > 0.0 && after <= 0.0) run.quarter_period = t + dt * before / (before - after);
  }
  double kinetic = 0.0;
  for (const Vec3& v : n.v) kinetic += 0.5 * mass * v.squaredNorm();
  run.energy_ratio = kinetic / run.initial;
  return run;
}

}  // namespace

TEST(SolidHex, HourglassModeOscillatesOrDecaysAtItsRate) {
  const MaterialLaw law = elastic();
  const double L = 2.0, V = L * L * L, mass = rho * V / 8.0;
  // Stiffness: k = QM (lambda + 2 mu) sum b.b / (8 V), sum b.b = 8 x 3 (L^2 / 4)^2 on a cube.
  const double bb = 8.0 * 3.0 * std::pow(L * L / 4.0, 2);
  const double k = 0.1 * (law.lambda + 2.0 * law.shear_modulus) * bb / (8.0 * V);
  const double omega = std::sqrt(8.0 * k / mass), period = 2.0 * M_PI / omega;
  const ModeRun stiff = run_hourglass_mode(HourglassForm::stiffness, L, 0.6 * period, period / 20000.0);
  EXPECT_NEAR(stiff.quarter_period / (0.25 * period), 1.0, 1e-3);  // (omega dt)^2 / 24 off at most
  // Viscous: c = QM rho c_d V^(2/3) / 4, decay rate lambda = 8 c / m; after lambda t = 1 the
  // kinetic energy is e^-2 of the initial and the rest was dissipated as hourglass energy.
  const double c = 0.25 * 0.1 * rho * law.dilatational_wave_speed * std::cbrt(V * V), rate = 8.0 * c / mass;
  const ModeRun viscous = run_hourglass_mode(HourglassForm::viscous, L, 1.0 / rate, 1e-3 / rate);
  EXPECT_NEAR(viscous.energy_ratio / std::exp(-2.0), 1.0, 2e-3);
  EXPECT_NEAR(viscous.energy_ratio + viscous.hourglass_energy / viscous.initial, 1.0, 1e-3);
  EXPECT_EQ(viscous.quarter_period, 0.0);  // never reverses
}

TEST(SolidHex, FreeMotionConservesEnergy) {
  // The distorted hex, elastic, stiffness hourglass, every mode moving at once: kinetic energy
  // across the step (m v^{n-1/2} . v^{n+1/2} / 2, what the leapfrog conserves) plus the stored
  // energy stays the initial kinetic energy. The balance is exact for a linear system; the
  // element is not (its shape changes), and the error grows with the amplitude: 1.3e-6 at
  // 1e-3 mm/ms, 1.3e-7 at the 1e-4 mm/ms used here (strains of 2e-5).
  const MaterialLaw law = elastic();
  HexNodes n;
  n.x = distorted_hex();
  const double mass = rho * hex_volume(n.x) / 8.0;
  for (std::size_t i = 0; i < 8; ++i) n.v[i] = 1e-4 * Vec3(std::sin(1.0 + i), std::cos(2.0 * i), std::sin(3.0 * i + 0.5));
  double initial = 0.0;
  for (const Vec3& v : n.v) initial += 0.5 * mass * v.squaredNorm();
  const double dt = 0.3 * hex_time_step(n.x, law);
  HexState state;
  HexForces f;
  double internal = 0.0, worst = 0.0;
  for (int step = 0; step < 4000; ++step) {
    hex_forces(n, dt, law, no_bulk_viscosity(HourglassForm::stiffness), state, f);
    internal += f.internal_power;
    double kinetic = 0.0;
    for (std::size_t i = 0; i < 8; ++i) {
      const Vec3 before = n.v[i];
      n.v[i] -= dt / mass * f.force[i];
      n.x[i] += dt * n.v[i];
      kinetic += 0.5 * mass * before.dot(n.v[i]);
    }
    if (step > 0) worst = std::max(worst, std::fabs(kinetic + internal - initial) / initial);
  }
  EXPECT_GT(internal, 0.1 * initial);
  EXPECT_LT(worst, 1e-6);
}

TEST(SolidHex, BulkViscosityResistsCompressionOnly) {
  // A cube of side 2 squeezed uniformly, v = -r x: e_kk = -3 r. The bulk viscosity adds the
  // pressure q = rho l (Q1 l e_kk^2 - Q2 c e_kk) with l = V^(1/3) to the forces, dissipates
  // q |e_kk| V dt, and nothing at all in expansion.
  const MaterialLaw law = elastic();
  const double r = 5.0, dt = 1e-5;
  for (double sign : {1.0, -1.0}) {
    HexNodes n;
    n.x = cube(2.0);
    for (std::size_t i = 0; i < 8; ++i) n.v[i] = -sign * r * (n.x[i] - Vec3::Constant(1.0));
    HexState with, without;
    HexForces f_with, f_without;
    hex_forces(n, dt, law, SolidSection{}, with, f_with);  // LS-DYNA's Q1 = 1.5, Q2 = 0.06
    hex_forces(n, dt, law, no_bulk_viscosity(HourglassForm::viscous), without, f_without);
    const double rate = -sign * 3.0 * r, l = 2.0, V = 8.0;
    const double q = rate < 0.0 ? rho * l * (1.5 * l * rate * rate - 0.06 * law.dilatational_wave_speed * rate) : 0.0;
    EXPECT_NEAR(f_with.internal_power - f_without.internal_power, -q * rate * V * dt, 1e-9 * std::fabs(q * rate * V * dt) + 1e-15);
    const auto b = hex_volume_gradient(n.x);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_LT((f_with.force[i] - f_without.force[i] + q * b[i]).norm(), 1e-9 * (q + 1.0));
    EXPECT_EQ(with.volumetric_rate, rate);
  }
}

TEST(SolidHex, TimeStepOfACubeIsItsSideOverTheWaveSpeed) {
  const MaterialLaw law = elastic();
  EXPECT_NEAR(hex_time_step(cube(3.0), law), 3.0 / law.dilatational_wave_speed, 1e-15);
  // sqrt((lambda + 2 mu) / rho) for steel: 6001 m/s = 6001 mm/ms.
  EXPECT_NEAR(law.dilatational_wave_speed, 6001.0, 1.0);
  // With bulk viscosity at rest: l / (Q + sqrt(Q^2 + c^2)), Q = 0.06 c, 5.8 % shorter.
  const double c = law.dilatational_wave_speed;
  EXPECT_NEAR(hex_time_step(cube(3.0), 27.0, law, SolidSection{}, 0.0), 3.0 / (0.06 * c + std::sqrt(0.0036 * c * c + c * c)), 1e-15);
}

TEST(SolidHex, LayeredStripBendsWithOneLessOneOverLayersSquaredOfTheBeamOrAllOfItAtTheBendingQm) {
  // A strip L x W x t in n layers of one element each, bent to a curvature kappa (u_x = -kappa
  // x z, u_z = kappa x^2 / 2; nu = 0, so no anticlastic strain): each layer's one point sees the
  // strain at its centre height, -kappa z_c, and no shear, so the stack stores sum_layers
  // E (kappa z_c)^2 V_layer / 2 = (1 - 1/n^2) of the beam's E I kappa^2 L / 2; with the viscous
  // hourglass form the layers' own bending (an hourglass mode) stores nothing. Thin sheets in
  // two or three layers of these elements (the joint database's coarse and medium rings) are
  // therefore 25 % and 11 % softer in bending than a shell. Exact up to the second-order terms
  // of the one step (1e-9 measured): 1e-6.
  const double L = 2.0, W = 1.5, t = 1.0, kappa = 1e-4;
  const MaterialLaw law = material_law(ElasticMaterial{rho, E, 0.0});
  const double beam = 0.5 * E * (W * t * t * t / 12.0) * kappa * kappa * L;
  for (int layers : {1, 2, 3, 4}) {
    const double layer = t / layers, dt = 1e-6;
    double energy = 0.0, corrected = 0.0;
    for (int k = 0; k < layers; ++k) {
      HexNodes n;
      n.x = cube(1.0);
      for (std::size_t i = 0; i < 8; ++i) {
        n.x[i] = Vec3(L * n.x[i].x(), W * n.x[i].y(), -0.5 * t + layer * (k + n.x[i].z()));
        const Vec3 u(-kappa * n.x[i].x() * n.x[i].z(), 0.0, 0.5 * kappa * n.x[i].x() * n.x[i].x());
        n.v[i] = u / dt;  // the whole bending in one step: the stress work is the stored energy
      }
      HexState state;
      HexForces f;
      hex_forces(n, dt, law, no_bulk_viscosity(HourglassForm::viscous), state, f);
      energy += (f.internal_power - f.hourglass_power);  // the viscous part is the rate's, not stored
      // The stiffness form at the QM that gives the layer's own bending its beam stiffness,
      // QM = E V^2 / (6 L^2 (lambda + 2 mu) sum b.b) (L the length along the bending; the
      // single-scale reference's hexahedra use it, examples/single_joint/make_single_scale.py):
      // its mode xi zeta stores E V (kappa t_layer)^2 / 24, the missing 1/n^2, and the stack the
      // beam's.
      double bb = 0.0;
      for (const Vec3& b : hex_volume_gradient(n.x)) bb += b.squaredNorm();
      const double volume = hex_volume(n.x);
      const double qm = E * volume * volume / (6.0 * L * L * (law.lambda + 2.0 * law.shear_modulus) * bb);
      HexState stiff;
      hex_forces(n, dt, law, SolidSection{Hourglass{HourglassForm::stiffness, qm}, 0.0, 0.0}, stiff, f);
      corrected += f.internal_power;
    }
    EXPECT_NEAR(energy / beam, 1.0 - 1.0 / (layers * layers), 1e-6) << layers << " layers";
    EXPECT_NEAR(corrected / beam, 1.0, 1e-6) << layers << " layers, stiffness form";
  }
}
