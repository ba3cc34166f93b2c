// The Belytschko-Lin-Tsay shell against closed-form answers at the element level: quadrature
// exactness, rigid motions free of strain, the membrane patch test on a distorted quad (constant
// strain reproduced exactly, nodal forces equal to the boundary tractions), pure bending energy,
// the hourglass modes under the stiffness and viscous forms, and the critical time step.

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "solver/shell_bt.hpp"

using namespace solver;

namespace {

constexpr double E = 210000.0, nu = 0.3, rho = 7.85e-3, t = 1.2;

ShellSection section(int nip = 5) {
  ShellSection s;
  s.thickness = t;
  s.points = thickness_points(nip, ThicknessRule::gauss);
  return s;
}

// A distorted, flat quad in the xy plane (no edge parallel to another).
std::array<Vec3, 4> distorted_quad() {
  return {Vec3(0.0, 0.0, 0.0), Vec3(10.0, 1.0, 0.0), Vec3(12.0, 9.0, 0.0), Vec3(-1.0, 7.0, 0.0)};
}

}  // namespace

TEST(ThicknessPoints, IntegratePolynomialsExactly) {
  for (int n = 1; n <= 10; ++n) {
    const ThicknessPoints p = thickness_points(n, ThicknessRule::gauss);
    ASSERT_EQ(p.zeta.size(), static_cast<std::size_t>(n));
    for (int k = 0; k <= 2 * n - 1; ++k) {  // Gauss with n points is exact to degree 2n - 1
      double sum = 0.0;
      for (int g = 0; g < n; ++g) sum += p.weight[static_cast<std::size_t>(g)] * std::pow(p.zeta[static_cast<std::size_t>(g)], k);
      EXPECT_NEAR(sum, k % 2 ? 0.0 : 2.0 / (k + 1), 1e-14) << n << " points, degree " << k;
    }
  }
  for (int n = 3; n <= 5; ++n) {  // Lobatto: exact to degree 2n - 3, and samples the surfaces
    const ThicknessPoints p = thickness_points(n, ThicknessRule::lobatto);
    EXPECT_EQ(p.zeta.front(), -1.0);
    EXPECT_EQ(p.zeta.back(), 1.0);
    for (int k = 0; k <= 2 * n - 3; ++k) {
      double sum = 0.0;
      for (std::size_t g = 0; g < p.zeta.size(); ++g) sum += p.weight[g] * std::pow(p.zeta[g], k);
      EXPECT_NEAR(sum, k % 2 ? 0.0 : 2.0 / (k + 1), 1e-14);
    }
  }
  EXPECT_TRUE(thickness_points(11, ThicknessRule::gauss).zeta.empty());
}

TEST(ShellBT, RigidMotionsProduceNoForces) {
  const Material m = ElasticMaterial{rho, E, nu};
  const ShellSection s = section();
  // A tilted element spinning about an axis through a corner, and translating.
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  ShellNodes n;
  const auto x0 = distorted_quad();
  const Vec3 omega(0.3, -0.2, 0.5), translation(5.0, -2.0, 1.0);
  for (std::size_t i = 0; i < 4; ++i) {
    n.x[i] = tilt * x0[i];
    n.v[i] = translation + omega.cross(n.x[i]);
    n.w[i] = omega;
  }
  ShellElementState state = initial_state(s);
  ShellForces f;
  shell_bt_forces(n, 1e-3, material_law(m), s, state, f);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(f.force[i].norm(), 1e-9);
    EXPECT_LT(f.moment[i].norm(), 1e-9);
  }
  EXPECT_NEAR(f.internal_power, 0.0, 1e-12);
}

TEST(ShellBT, MembranePatchTestOnADistortedQuad) {
  const Material m = ElasticMaterial{rho, E, nu};
  const ShellSection s = section(3);
  // Velocity linear in x and y: constant strain rate d = sym(L).
  const double L[2][2] = {{2e-3, 5e-4}, {-3e-4, -1e-3}};
  ShellNodes n;
  n.x = distorted_quad();
  for (std::size_t i = 0; i < 4; ++i) {
    const double x = n.x[i].x(), y = n.x[i].y();
    n.v[i] = Vec3(L[0][0] * x + L[0][1] * y, L[1][0] * x + L[1][1] * y, 0.0);
    n.w[i].setZero();
  }
  const double dt = 0.1;
  ShellElementState state = initial_state(s);
  ShellForces f;
  shell_bt_forces(n, dt, material_law(m), s, state, f);
  // Expected stress: plane-stress Hooke's law of the strain increment, at every point.
  const double exx = L[0][0] * dt, eyy = L[1][1] * dt, exy = 0.5 * (L[0][1] + L[1][0]) * dt;
  const double c = E / (1 - nu * nu);
  const double sxx = c * (exx + nu * eyy), syy = c * (eyy + nu * exx), sxy = E / (1 + nu) * exy;
  // The frame's e1 runs along side 1-2: rotate the expected stress into it.
  const double angle = std::atan2(n.x[1].y() - n.x[0].y(), n.x[1].x() - n.x[0].x());
  const double ca = std::cos(angle), sa = std::sin(angle);
  const double lxx = ca * ca * sxx + sa * sa * syy + 2 * ca * sa * sxy;
  const double lyy = sa * sa * sxx + ca * ca * syy - 2 * ca * sa * sxy;
  const double lxy = -ca * sa * sxx + ca * sa * syy + (ca * ca - sa * sa) * sxy;
  for (const ShellPointState& p : state.points) {
    EXPECT_NEAR(p.stress[0], lxx, 1e-9 * std::fabs(sxx));
    EXPECT_NEAR(p.stress[1], lyy, 1e-9 * std::fabs(sxx));
    EXPECT_NEAR(p.stress[2], lxy, 1e-9 * std::fabs(sxx));
  }
  // Nodal forces equal the tractions of the constant stress on the two sides meeting at the node:
  // f_I = t/2 [sigma (n L)_{I-1,I} + sigma (n L)_{I,I+1}] with (n L) = (dy, -dx) along the side.
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3& next = n.x[(i + 1) % 4];
    const Vec3& prev = n.x[(i + 3) % 4];
    const double ny = next.y() - prev.y(), nx = -(next.x() - prev.x());
    const Vec3 expected(0.5 * t * (sxx * ny + sxy * nx), 0.5 * t * (sxy * ny + syy * nx), 0.0);
    EXPECT_LT((f.force[i] - expected).norm(), 1e-9 * expected.norm()) << "node " << i + 1;
    EXPECT_LT(f.moment[i].norm(), 1e-12);
  }
  EXPECT_LT((f.force[0] + f.force[1] + f.force[2] + f.force[3]).norm(), 1e-9);  // equilibrium
  EXPECT_NEAR(f.hourglass_power, 0.0, 1e-15);  // a linear field excites no hourglass mode
}

TEST(ShellBT, PureBendingStoresTheEnergyOfThePlateStiffness) {
  const Material m = ElasticMaterial{rho, E, nu};
  ShellSection s = section(2);  // two Gauss points integrate z^2 exactly
  s.update_thickness = true;
  ShellNodes n;
  n.x = {Vec3(0, 0, 0), Vec3(8, 0, 0), Vec3(8, 5, 0), Vec3(0, 5, 0)};
  const double curvature_rate = 2e-4;  // d(theta_y)/dx: bending about y
  for (std::size_t i = 0; i < 4; ++i) {
    n.v[i].setZero();
    n.w[i] = Vec3(0.0, curvature_rate * (n.x[i].x() - 4.0), 0.0);  // zero mean: no transverse shear
  }
  const double dt = 0.5;
  ShellElementState state = initial_state(s);
  ShellForces f;
  shell_bt_forces(n, dt, material_law(m), s, state, f);
  // Energy of the step from zero: 1/2 D kappa^2 A with D = E t^3 / (12 (1 - nu^2)).
  const double D = E * t * t * t / (12 * (1 - nu * nu));
  const double kappa = curvature_rate * dt;
  EXPECT_NEAR(f.internal_power, 0.5 * D * kappa * kappa * 40.0, 1e-9 * D * kappa * kappa * 40.0);
  EXPECT_NEAR(state.transverse_shear[0], 0.0, 1e-12);
  // The outer point's stress: E/(1-nu^2) z kappa.
  const double z = 0.5 * t * s.points.zeta.back();
  EXPECT_NEAR(state.points.back().stress[0], E / (1 - nu * nu) * z * kappa, 1e-9);
  // Plane stress with eps_yy = 0: eps_zz = -nu / (1 - nu) z kappa, thinning on the stretched
  // side and thickening on the other as much; the mean thickness stays.
  EXPECT_NEAR(state.thickness, t, 1e-15 * t);
  EXPECT_NEAR(state.thickness_strain_slope, -nu / (1 - nu) * kappa * 0.5 * t, 1e-12 * kappa * t);
}

TEST(ShellBT, TimeStepIsTheSideOverThePlateWaveSpeed) {
  const Material m = ElasticMaterial{rho, E, nu};
  const std::array<Vec3, 4> square{Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 4, 0), Vec3(0, 4, 0)};
  const double c = std::sqrt(E / (rho * (1 - nu * nu)));
  EXPECT_NEAR(shell_bt_time_step(square, material_law(m)), 4.0 / c, 1e-15);
  // A triangle (N3 = N4): L_s = 2 A / longest side.
  const std::array<Vec3, 4> triangle{Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 3, 0), Vec3(0, 3, 0)};
  EXPECT_NEAR(shell_bt_time_step(triangle, material_law(m)), 2.0 * 6.0 / 5.0 / c, 1e-15);
}

TEST(ShellBT, InvertedElementIsReported) {
  const Material m = ElasticMaterial{rho, E, nu};
  const ShellSection s = section();
  ShellNodes n;
  n.x = {Vec3(0, 0, 0), Vec3(0, 4, 0), Vec3(4, 4, 0), Vec3(4, 0, 0)};  // clockwise seen from +z ...
  n.x = {n.x[0], n.x[2], n.x[1], n.x[3]};                             // ... and now self-crossing
  for (std::size_t i = 0; i < 4; ++i) n.v[i].setZero(), n.w[i].setZero();
  ShellElementState state = initial_state(s);
  ShellForces f;
  shell_bt_forces(n, 1e-3, material_law(m), s, state, f);
  EXPECT_LE(f.area, 0.0);
}

TEST(ShellBT, RigidRotationOfAWarpedElementStoresNoHourglassEnergy) {
  // A warped quad (corners alternately 1 mm out of plane) spinning about x: without the warping
  // terms the membrane hourglass rates would not vanish.
  const Material m = ElasticMaterial{rho, E, nu};
  const ShellSection s = section();
  ShellNodes n;
  n.x = {Vec3(0, 0, 0), Vec3(10, 0, 1), Vec3(11, 9, 0), Vec3(-1, 10, 1)};
  const Vec3 omega(0.4, 0.0, 0.0);
  for (std::size_t i = 0; i < 4; ++i) n.v[i] = omega.cross(n.x[i]), n.w[i] = omega;
  ShellElementState state = initial_state(s);
  ShellForces f;
  for (HourglassForm form : {HourglassForm::stiffness, HourglassForm::viscous}) {
    ShellSection s_form = s;
    s_form.hourglass.form = form;
    ShellElementState state = initial_state(s_form);
    ShellForces f;
    shell_bt_forces(n, 1e-3, material_law(m), s_form, state, f);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_LT(f.force[i].norm(), 1e-9) << i;
      EXPECT_LT(f.moment[i].norm(), 1e-9) << i;
    }
    EXPECT_NEAR(f.hourglass_power, 0.0, 1e-12);
    for (double q : state.hourglass) EXPECT_NEAR(q, 0.0, 1e-12);
  }
}

namespace {

// One free square element (side L, lumped masses rho t A / 4, rotary inertia m t^2 / 12) started
// in a pure hourglass mode h = (1, -1, 1, -1) and advanced by central differences. The mode has no
// strain, so the hourglass control is all that resists it: with modal stiffness C the coordinate
// a of u_i = h_i a obeys m a'' = -4 r C a (stiffness form) or m a'' = -4 QM sqrt(C m) a'
// (viscous form), where C is the full-stiffness coefficient of the mode.
enum class Mode { membrane, transverse, bending };
struct ModeRun {
  double quarter_period = 0.0;   ///< first time the modal velocity crosses zero
  double energy_ratio = 0.0;     ///< kinetic energy at `horizon` over the initial
  double hourglass_energy = 0.0; ///< integrated hourglass power at `horizon`
  double initial_energy = 0.0;
};
ModeRun run_mode(Mode mode, HourglassForm form, double horizon, double dt) {
  const double L = 10.0;
  const Material m = ElasticMaterial{rho, E, nu};
  ShellSection s = section(3);
  s.hourglass = {form, 0.1};
  const double mass = rho * t * L * L / 4.0, inertia = mass * t * t / 12.0;
  const double h[4] = {1.0, -1.0, 1.0, -1.0};
  ShellNodes n;
  n.x = {Vec3(0, 0, 0), Vec3(L, 0, 0), Vec3(L, L, 0), Vec3(0, L, 0)};
  const Vec3 direction = mode == Mode::membrane ? Vec3::UnitX() : mode == Mode::transverse ? Vec3::UnitZ() : Vec3::UnitX();
  const double v0 = mode == Mode::bending ? 1e-3 : 1e-2;  // small: the geometry hardly changes
  for (std::size_t i = 0; i < 4; ++i) {
    n.v[i].setZero(), n.w[i].setZero();
    (mode == Mode::bending ? n.w[i] : n.v[i]) = h[i] * v0 * direction;
  }
  auto kinetic = [&] {
    double k = 0.0;
    for (std::size_t i = 0; i < 4; ++i) k += 0.5 * mass * n.v[i].squaredNorm() + 0.5 * inertia * n.w[i].squaredNorm();
    return k;
  };
  ModeRun run;
  run.initial_energy = kinetic();
  ShellElementState state = initial_state(s);
  ShellForces f;
  for (double time = 0.0; time < horizon - 0.5 * dt; time += dt) {
    shell_bt_forces(n, dt, material_law(m), s, state, f);
    run.hourglass_energy += f.hourglass_power;
    const double modal_before = h[0] * (mode == Mode::bending ? n.w[0] : n.v[0]).dot(direction);
    for (std::size_t i = 0; i < 4; ++i) {
      n.v[i] -= dt / mass * f.force[i];
      n.w[i] -= dt / inertia * f.moment[i];
      n.x[i] += dt * n.v[i];
    }
    const double modal_after = h[0] * (mode == Mode::bending ? n.w[0] : n.v[0]).dot(direction);
    if (run.quarter_period == 0.0 && modal_before > 0.0 && modal_after <= 0.0)
      run.quarter_period = time + dt * modal_before / (modal_before - modal_after);
  }
  run.energy_ratio = kinetic() / run.initial_energy;
  return run;
}

// Full-stiffness modal coefficients of the square element (BtB = 2 / L^2) and the modal mass.
double mode_stiffness(Mode mode) {
  const double L = 10.0, A = L * L, BtB = 2.0 / (L * L), G = E / (2.0 * (1.0 + nu));
  switch (mode) {
    case Mode::membrane: return E * t * A * BtB / 8.0;
    case Mode::transverse: return 5.0 / 6.0 * G * t * t * t * BtB / 12.0;
    case Mode::bending: return E * t * t * t * A * BtB / 192.0;
  }
  return 0.0;
}
double mode_mass(Mode mode) {
  const double mass = rho * t * 100.0 / 4.0;
  return mode == Mode::bending ? mass * t * t / 12.0 : mass;
}

}  // namespace

TEST(ShellBT, StiffnessHourglassOscillatesAtTheModalFrequency) {
  // omega = 2 sqrt(r C / m) with r = QM / 10; the quarter period found by central differences with
  // 1/20000 of a period per step is within (omega dt)^2 / 24 of the exact one, far inside 0.1 %.
  for (Mode mode : {Mode::membrane, Mode::transverse, Mode::bending}) {
    const double omega = 2.0 * std::sqrt(0.01 * mode_stiffness(mode) / mode_mass(mode));
    const double period = 2.0 * M_PI / omega;
    const ModeRun run = run_mode(mode, HourglassForm::stiffness, 0.6 * period, period / 20000.0);
    EXPECT_NEAR(run.quarter_period / (0.25 * period), 1.0, 1e-3) << static_cast<int>(mode);
    // Stored, not dissipated: kinetic + hourglass energy stays the initial kinetic energy, up to
    // the half-step offset of the velocities (omega dt / 2 = 1.6e-4).
    EXPECT_NEAR((run.energy_ratio * run.initial_energy + run.hourglass_energy) / run.initial_energy, 1.0, 1e-3);
  }
}

TEST(ShellBT, ViscousHourglassDampsTheModeAtItsRate) {
  // The modal velocity decays as exp(-lambda t), lambda = 4 QM sqrt(C / m): after lambda t = 1 the
  // kinetic energy is e^-2 of the initial, and all of the loss is hourglass energy. Steps of
  // 1/1000 of the decay time give a discrete decay within 0.1 % of the exponential.
  for (Mode mode : {Mode::membrane, Mode::transverse, Mode::bending}) {
    const double lambda = 4.0 * 0.1 * std::sqrt(mode_stiffness(mode) / mode_mass(mode));
    const ModeRun run = run_mode(mode, HourglassForm::viscous, 1.0 / lambda, 1e-3 / lambda);
    EXPECT_NEAR(run.energy_ratio / std::exp(-2.0), 1.0, 2e-3) << static_cast<int>(mode);
    EXPECT_EQ(run.quarter_period, 0.0);  // pure damping: the modal velocity never reverses
    EXPECT_NEAR((run.energy_ratio * run.initial_energy + run.hourglass_energy) / run.initial_energy, 1.0, 1e-3);
  }
}

TEST(ShellBT, WarpedElementConservesEnergyInFreeMotion) {
  // A warped element (corners 0.5 mm alternately out of plane) set moving in every mode at once,
  // elastic, with the stiffness hourglass (which stores energy, so nothing is lost to hide an
  // error): kinetic plus internal energy stays the initial kinetic energy. The hourglass rates
  // of a warped element involve the rotations, so the hourglass moments must carry the dual
  // terms, or the forces do work that the rates do not count.
  const Material m = ElasticMaterial{rho, E, nu};
  ShellSection s = section(3);
  s.hourglass = {HourglassForm::stiffness, 0.1};
  const MaterialLaw law = material_law(m);
  ShellNodes n;
  n.x = {Vec3(0, 0, 0.5), Vec3(10, 0, -0.5), Vec3(10, 10, 0.5), Vec3(0, 10, -0.5)};
  // Lumped as the domain lumps it: the rotary inertia scaled to m max(t^2 / 12, A / 8).
  const double mass = rho * t * 100.0 / 4.0, inertia = mass * 100.0 / 8.0;
  // Fixed, mixed velocities (mm/ms, rad/ms): far below anything that distorts the element.
  const double v[4][6] = {{1e-3, -2e-3, 3e-3, 1e-4, -2e-4, 0.0},
                          {-2e-3, 1e-3, -1e-3, -3e-4, 1e-4, 1e-4},
                          {3e-3, 2e-3, 2e-3, 2e-4, 3e-4, -1e-4},
                          {-1e-3, -3e-3, -2e-3, -1e-4, -2e-4, 2e-4}};
  for (std::size_t i = 0; i < 4; ++i) {
    n.v[i] = Vec3(v[i][0], v[i][1], v[i][2]);
    n.w[i] = Vec3(v[i][3], v[i][4], v[i][5]);
  }
  double initial = 0.0;
  for (std::size_t i = 0; i < 4; ++i) initial += 0.5 * mass * n.v[i].squaredNorm() + 0.5 * inertia * n.w[i].squaredNorm();
  const double dt = 0.3 * shell_bt_time_step(n.x, law);
  ShellElementState state = initial_state(s);
  ShellForces f;
  double internal = 0.0, worst = 0.0;
  for (int step = 0; step < 4000; ++step) {
    shell_bt_forces(n, dt, law, s, state, f);
    internal += f.internal_power;
    // The leapfrog conserves m v^{n-1/2} . v^{n+1/2} / 2 plus the stored energy at t^n (exactly,
    // for a linear system): the kinetic energy across the step.
    double kinetic = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec3 v_before = n.v[i], w_before = n.w[i];
      n.v[i] -= dt / mass * f.force[i];
      n.w[i] -= dt / inertia * f.moment[i];
      n.x[i] += dt * n.v[i];
      kinetic += 0.5 * mass * v_before.dot(n.v[i]) + 0.5 * inertia * w_before.dot(n.w[i]);
    }
    if (step > 0) worst = std::max(worst, std::fabs(kinetic + internal - initial) / initial);
  }
  EXPECT_GT(internal, 0.1 * initial);  // the modes did exchange energy with the element
  // Small motions, so the element is all but linear: the balance holds to 1e-6. Without the
  // dual terms of the warping it is off by half a percent.
  EXPECT_LT(worst, 1e-6);
}
