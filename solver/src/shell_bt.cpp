#include "solver/shell_bt.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace solver {

ThicknessPoints thickness_points(int n, ThicknessRule rule) {
  if (rule == ThicknessRule::lobatto) {
    switch (n) {
      case 3: return {{-1.0, 0.0, 1.0}, {1.0 / 3.0, 4.0 / 3.0, 1.0 / 3.0}};
      case 4: return {{-1.0, -0.4472135954999579, 0.4472135954999579, 1.0}, {1.0 / 6.0, 5.0 / 6.0, 5.0 / 6.0, 1.0 / 6.0}};
      case 5: return {{-1.0, -0.6546536707079771, 0.0, 0.6546536707079771, 1.0}, {0.1, 49.0 / 90.0, 32.0 / 45.0, 49.0 / 90.0, 0.1}};
      default: return {};
    }
  }
  if (n < 1 || n > 10) return {};
  // Gauss-Legendre by Newton iteration on P_n: exact to round-off for every count LS-DYNA offers.
  ThicknessPoints p;
  p.zeta.resize(static_cast<std::size_t>(n));
  p.weight.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5)), derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1, p1 = pk;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::fabs(step) < 1e-16) break;
    }
    p.zeta[static_cast<std::size_t>(n - 1 - i)] = x;
    p.weight[static_cast<std::size_t>(n - 1 - i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  if (n == 1) p.zeta = {0.0}, p.weight = {2.0};  // the iteration's start is the root already; be exact
  return p;
}

ShellElementState initial_state(const ShellSection& section) {
  ShellElementState s;
  s.points.resize(section.points.zeta.size());
  s.thickness = section.thickness;
  return s;
}

double shell_area(const std::array<Vec3, 4>& x) { return 0.5 * (x[2] - x[0]).cross(x[3] - x[1]).norm(); }

double shell_bt_time_step(const std::array<Vec3, 4>& x, const MaterialLaw& law) {
  double longest_squared = 0.0;
  for (std::size_t i = 0; i < 4; ++i) longest_squared = std::max(longest_squared, (x[(i + 1) % 4] - x[i]).squaredNorm());
  const bool triangle = (x[2] - x[3]).squaredNorm() == 0.0;
  return (triangle ? 2.0 : 1.0) * shell_area(x) / (std::sqrt(longest_squared) * law.plate_wave_speed);
}

void shell_bt_forces(const ShellNodes& nodes, double dt, const MaterialLaw& law, const ShellSection& section,
                     ShellElementState& state, ShellForces& out) {
  const auto& x = nodes.x;
  // Co-rotational frame: e3 normal to the diagonals, e1 along side 1-2 projected on the plane.
  Vec3 e3 = (x[2] - x[0]).cross(x[3] - x[1]);
  const double twice_area_3d = e3.norm();
  out.area = 0.5 * twice_area_3d;
  for (auto& f : out.force) f.setZero();
  for (auto& m : out.moment) m.setZero();
  out.internal_power = out.hourglass_power = 0.0;
  if (!(twice_area_3d > 0.0)) return;
  e3 /= twice_area_3d;
  Vec3 e1 = (x[1] - x[0]) - (x[1] - x[0]).dot(e3) * e3;
  e1.normalize();
  const Vec3 e2 = e3.cross(e1);
  Eigen::Matrix3d R;
  R.row(0) = e1, R.row(1) = e2, R.row(2) = e3;

  double xh[4], yh[4], zh[4];
  Vec3 vh[4], wh[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3 local = R * (x[i] - x[0]);
    xh[i] = local.x(), yh[i] = local.y(), zh[i] = local.z();
    vh[i] = R * nodes.v[i];
    wh[i] = R * nodes.w[i];
  }
  const double A = 0.5 * ((xh[2] - xh[0]) * (yh[3] - yh[1]) + (xh[1] - xh[3]) * (yh[2] - yh[0]));
  out.area = A;
  if (!(A > 0.0)) return;
  const double inv2A = 0.5 / A;
  const double B1[4] = {inv2A * (yh[1] - yh[3]), inv2A * (yh[2] - yh[0]), inv2A * (yh[3] - yh[1]), inv2A * (yh[0] - yh[2])};
  const double B2[4] = {inv2A * (xh[3] - xh[1]), inv2A * (xh[0] - xh[2]), inv2A * (xh[1] - xh[3]), inv2A * (xh[2] - xh[0])};

  // Mid-surface strain rates, curvature rates, transverse shear rates (engineering shear).
  double dx = 0, dy = 0, gxy = 0, kx = 0, ky = 0, kxy = 0, gxz = 0, gyz = 0;
  for (int i = 0; i < 4; ++i) {
    dx += B1[i] * vh[i].x();
    dy += B2[i] * vh[i].y();
    gxy += B2[i] * vh[i].x() + B1[i] * vh[i].y();
    kx += B1[i] * wh[i].y();
    ky -= B2[i] * wh[i].x();
    kxy += B2[i] * wh[i].y() - B1[i] * wh[i].x();
    gxz += B1[i] * vh[i].z() + 0.25 * wh[i].y();
    gyz += B2[i] * vh[i].z() - 0.25 * wh[i].x();
  }

  const double t = state.thickness;
  const double E = law.young, G = law.shear_modulus;
  const double kappa = section.shear_factor;
  // Through-thickness integration of the resultants: N = sum sigma w t/2, M = -sum z sigma w t/2.
  double N[3] = {0, 0, 0}, M[3] = {0, 0, 0}, power = 0.0, thickness_strain = 0.0;
  double slope_moment = 0.0, slope_norm = 0.0;  // least-squares fit of the points' thickness strains in zeta
  const auto& zeta = section.points.zeta;
  const auto& weight = section.points.weight;
  for (std::size_t g = 0; g < zeta.size(); ++g) {
    const double z = 0.5 * zeta[g] * t, w = 0.5 * weight[g] * t;
    const std::array<double, 3> increment{dt * (dx + z * kx), dt * (dy + z * ky), 0.5 * dt * (gxy + z * kxy)};
    ShellPointState& p = state.points[g];
    const std::array<double, 3> before = p.stress;
    const double thinning = update_plane_stress(law, increment, p);
    thickness_strain += 0.5 * weight[g] * thinning;
    slope_moment += weight[g] * zeta[g] * thinning, slope_norm += weight[g] * zeta[g] * zeta[g];
    // Stress power by the midpoint rule: sigma_mid : d eps.
    power += w * (0.5 * (before[0] + p.stress[0]) * increment[0] + 0.5 * (before[1] + p.stress[1]) * increment[1] +
                  (before[2] + p.stress[2]) * increment[2]);
    for (int k = 0; k < 3; ++k) {
      N[k] += w * p.stress[static_cast<std::size_t>(k)];
      M[k] -= z * w * p.stress[static_cast<std::size_t>(k)];
    }
  }
  const std::array<double, 2> shear_before = state.transverse_shear;
  state.transverse_shear[0] += G * gxz * dt;
  state.transverse_shear[1] += G * gyz * dt;
  const double Qxz = kappa * t * state.transverse_shear[0], Qyz = kappa * t * state.transverse_shear[1];
  power += kappa * t * dt * (0.5 * (shear_before[0] + state.transverse_shear[0]) * gxz +
                             0.5 * (shear_before[1] + state.transverse_shear[1]) * gyz);

  Vec3 fh[4], mh[4];
  for (int i = 0; i < 4; ++i) {
    fh[i] = Vec3(A * (B1[i] * N[0] + B2[i] * N[2]), A * (B2[i] * N[1] + B1[i] * N[2]), A * (B1[i] * Qxz + B2[i] * Qyz));
    mh[i] = Vec3(A * (B2[i] * M[1] + B1[i] * M[2] - 0.25 * Qyz), A * (-B1[i] * M[0] - B2[i] * M[2] + 0.25 * Qxz), 0.0);
  }

  // Hourglass: the mode h = (1, -1, 1, -1) made orthogonal to linear fields, resisted in the
  // co-rotational frame by the Belytschko-Tsay viscous or stiffness form.
  const double h[4] = {1.0, -1.0, 1.0, -1.0};
  double hx = 0, hy = 0, BtB = 0;
  for (int i = 0; i < 4; ++i) hx += h[i] * xh[i], hy += h[i] * yh[i], BtB += B1[i] * B1[i] + B2[i] * B2[i];
  double gamma[4];
  for (int i = 0; i < 4; ++i) gamma[i] = h[i] - hx * B1[i] - hy * B2[i];
  double rate[5] = {0, 0, 0, 0, 0};  // bending x, y; w; membrane x, y
  double z_gamma = 0.0, sum_wx = 0.0, sum_wy = 0.0;  // warping of the element, sums of rotations
  for (int i = 0; i < 4; ++i) {
    rate[0] += gamma[i] * wh[i].x();
    rate[1] += gamma[i] * wh[i].y();
    rate[2] += gamma[i] * vh[i].z();
    rate[3] += gamma[i] * vh[i].x();
    rate[4] += gamma[i] * vh[i].y();
    z_gamma += gamma[i] * zh[i];
    sum_wx += wh[i].x(), sum_wy += wh[i].y();
  }
  // A warped element (z_gamma != 0) turns a rigid rotation into membrane hourglass rates; the
  // rotation terms take them out again (Belytschko-Wong-Chiang).
  rate[3] -= 0.25 * z_gamma * sum_wy;
  rate[4] += 0.25 * z_gamma * sum_wx;
  // Mode coefficients at full stiffness (r = 1): bending x, y; transverse w; membrane x, y.
  const double c_bending = E * t * t * t * A * BtB / 192.0;
  const double c_transverse = kappa * G * t * t * t * BtB / 12.0;
  const double c_membrane = E * t * A * BtB / 8.0;
  const double full[5] = {c_bending, c_bending, c_transverse, c_membrane, c_membrane};
  double hourglass_power = 0.0;
  std::array<double, 5> Q;
  if (section.hourglass.form == HourglassForm::stiffness) {
    const double r = 0.1 * section.hourglass.qm;
    for (std::size_t k = 0; k < 5; ++k) {
      const double before = state.hourglass[k];
      state.hourglass[k] += r * full[k] * rate[k] * dt;
      hourglass_power += 0.5 * (before + state.hourglass[k]) * rate[k] * dt;
    }
    Q = state.hourglass;
  } else {
    // c_k = QM sqrt(C_k m_k) with m = rho t A / 4 (rotary inertia m t^2 / 12 for bending), in
    // closed form: two square roots instead of five.
    const double rho = law.density, root = std::sqrt(E * rho * BtB);
    const double c_membrane_viscous = t * A * root / std::sqrt(32.0);
    const double c_bending_viscous = t * t * t * A * root / 96.0;
    const double c_transverse_viscous = t * std::sqrt(kappa * G * rho * t * t * A * BtB / 48.0);
    const double viscous[5] = {c_bending_viscous, c_bending_viscous, c_transverse_viscous, c_membrane_viscous,
                               c_membrane_viscous};
    for (std::size_t k = 0; k < 5; ++k) {
      Q[k] = section.hourglass.qm * viscous[k] * rate[k];
      hourglass_power += Q[k] * rate[k] * dt;  // dissipated, never negative
    }
  }
  // The forces are the rates' duals, warping terms included, so that their power is Q . q_dot.
  const Vec3 warping_moment(0.25 * z_gamma * Q[4], -0.25 * z_gamma * Q[3], 0.0);
  for (int i = 0; i < 4; ++i) {
    fh[i] += gamma[i] * Vec3(Q[3], Q[4], Q[2]);
    mh[i] += gamma[i] * Vec3(Q[0], Q[1], 0.0) + warping_moment;
  }

  for (std::size_t i = 0; i < 4; ++i) {
    out.force[i] = R.transpose() * fh[i];
    out.moment[i] = R.transpose() * mh[i];
  }
  out.internal_power = A * power + hourglass_power;
  out.hourglass_power = hourglass_power;
  if (section.update_thickness) {
    state.thickness = t * (1.0 + thickness_strain);  // mean over the points
    if (slope_norm > 0.0) state.thickness_strain_slope += slope_moment / slope_norm;
  }
}

}  // namespace solver
