#include "solver/material.hpp"

#include <cmath>
#include <limits>

namespace solver {

double density(const Material& m) {
  return std::visit([](const auto& x) { return x.density; }, m);
}
double young_modulus(const Material& m) {
  return std::visit([](const auto& x) { return x.young; }, m);
}
double poisson_ratio(const Material& m) {
  return std::visit([](const auto& x) { return x.poisson; }, m);
}

namespace {

// Yield stress at effective plastic strain p, the hardening slope there and where that slope ends
// (infinity on the last segment, which extends, and for a linear law).
double yield_at(const MaterialLaw& law, double p, double& slope, double& segment_end) {
  segment_end = std::numeric_limits<double>::infinity();
  const std::size_t n = law.curve_strain.size();
  if (n == 0) {
    slope = law.linear_hardening;
    return law.initial_yield + slope * p;
  }
  if (n == 1) {
    slope = 0.0;
    return law.curve_stress[0];
  }
  const double* strain = law.curve_strain.data();
  const double* stress = law.curve_stress.data();
  std::size_t i = 1;
  while (i + 1 < n && p > strain[i]) ++i;  // curves are short: a scan beats a search
  if (i + 1 < n) segment_end = strain[i];
  slope = (stress[i] - stress[i - 1]) / (strain[i] - strain[i - 1]);
  return stress[i - 1] + slope * (p - strain[i - 1]);
}

// The plastic strain increment dp of a radial return from the trial equivalent stress q:
// q - (3G + H_k) dp = yield(p_n + dp). Exact in one step within a segment of the yield curve
// (yield, hardening and segment_end at p_n), Newton across segments when it crosses into the
// next. `hardening` comes back as the slope at p_n + dp.
double plastic_increment(const MaterialLaw& law, double q, double p_n, double yield, double& hardening,
                         double segment_end) {
  const double G3 = 3.0 * law.shear_modulus;
  double dp = (q - yield) / (G3 + law.kinematic + hardening);
  if (p_n + dp > segment_end) {
    for (int iteration = 0; iteration < 20; ++iteration) {
      const double y = yield_at(law, p_n + dp, hardening, segment_end);
      const double residual = q - (G3 + law.kinematic) * dp - y;
      if (std::fabs(residual) <= 1e-12 * q) break;
      dp += residual / (G3 + law.kinematic + hardening);
    }
  }
  return dp;
}

// The 3D radial return for a given thickness increment dzz: the in-plane stress, the back stress,
// the plastic strain increment and sigma_zz with its slope in dzz.
struct Return3D {
  std::array<double, 3> stress;
  std::array<double, 4> back_stress;
  double plastic_increment;
  double sigma_zz;
  double dsigma_zz;  // d sigma_zz / d d_zz, for Newton's method
};

Return3D radial_return(const MaterialLaw& law, const std::array<double, 3>& d, double dzz, const ShellPointState& s) {
  const double G = law.shear_modulus, lambda = law.lambda;
  const double trace = d[0] + d[1] + dzz;
  // Trial stress (xx, yy, zz, xy); sigma_zz^n = 0.
  const double txx = s.stress[0] + lambda * trace + 2.0 * G * d[0];
  const double tyy = s.stress[1] + lambda * trace + 2.0 * G * d[1];
  const double tzz = lambda * trace + 2.0 * G * dzz;
  const double txy = s.stress[2] + 2.0 * G * d[2];
  const double p = (txx + tyy + tzz) * (1.0 / 3.0);
  const double xi[4] = {txx - p - s.back_stress[0], tyy - p - s.back_stress[1], tzz - p - s.back_stress[2],
                        txy - s.back_stress[3]};
  const double q2 = 1.5 * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2] + 2.0 * xi[3] * xi[3]);
  double hardening = 0.0, segment_end = 0.0;
  const double yield = yield_at(law, s.plastic_strain, hardening, segment_end);
  Return3D r{{txx, tyy, txy}, s.back_stress, 0.0, tzz, lambda + 2.0 * G};
  if (q2 <= yield * yield) return r;
  const double q = std::sqrt(q2), inv_q = 1.0 / q;
  const double dp = plastic_increment(law, q, s.plastic_strain, yield, hardening, segment_end);
  const double c = 3.0 * G * dp * inv_q;  // s = s_trial - c xi
  const double kinematic = law.kinematic * dp * inv_q;  // alpha += H_k dp xi / q
  r.stress = {txx - c * xi[0], tyy - c * xi[1], txy - c * xi[3]};
  r.sigma_zz = tzz - c * xi[2];
  for (int j = 0; j < 4; ++j) r.back_stress[static_cast<std::size_t>(j)] += kinematic * xi[j];
  r.plastic_increment = dp;
  // With d xi_zz / d d_zz = 4G/3, d q / d d_zz = 3G xi_zz / q and d dp / d q = 1 / (3G + H).
  const double total = 3.0 * G + law.kinematic + hardening;
  const double dc_dq = 3.0 * G * (1.0 / total - dp * inv_q) * inv_q;
  r.dsigma_zz = lambda + 2.0 * G - c * 4.0 * G / 3.0 - xi[2] * dc_dq * 3.0 * G * xi[2] * inv_q;
  return r;
}

}  // namespace

MaterialLaw material_law(const Material& material) {
  MaterialLaw law;
  std::visit([&](const auto& m) { law.density = m.density, law.young = m.young, law.poisson = m.poisson; }, material);
  const double E = law.young, nu = law.poisson;
  law.shear_modulus = E / (2.0 * (1.0 + nu));
  law.plane_modulus = E / (1.0 - nu * nu);
  law.plate_wave_speed = std::sqrt(law.plane_modulus / law.density);
  law.thickness_ratio = -nu / (1.0 - nu);
  law.lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  law.dilatational_wave_speed = std::sqrt((law.lambda + 2.0 * law.shear_modulus) / law.density);
  if (const auto* p = std::get_if<PlasticKinematicMaterial>(&material)) {
    // Bilinear: the isotropic part beta E_p as a linear yield law, the rest kinematic, with the
    // plastic modulus E_p = E E_t / (E - E_t).
    const double plastic_modulus = E * p->tangent / (E - p->tangent);
    law.elastic = false;
    law.kinematic = (1.0 - p->beta) * plastic_modulus;
    law.initial_yield = p->yield_stress;
    law.linear_hardening = p->beta * plastic_modulus;
  } else if (const auto* c = std::get_if<PiecewiseLinearMaterial>(&material)) {
    law.elastic = false;
    law.curve_strain = c->plastic_strain;
    law.curve_stress = c->yield_stress;
    law.initial_yield = c->yield_stress.front();
  }
  // Below 1e-6 sigma_y, sigma_zz is far below anything the stress resolves.
  law.sigma_zz_tolerance = 1e-6 * law.initial_yield;
  return law;
}

double update_plane_stress(const MaterialLaw& law, const std::array<double, 3>& d, ShellPointState& s) {
  // The elastic plane-stress trial: the whole update while the point stays elastic.
  const double dzz_elastic = law.thickness_ratio * (d[0] + d[1]);
  const double sxx = s.stress[0] + law.plane_modulus * (d[0] + law.poisson * d[1]);
  const double syy = s.stress[1] + law.plane_modulus * (d[1] + law.poisson * d[0]);
  const double sxy = s.stress[2] + 2.0 * law.shear_modulus * d[2];
  if (law.elastic) {
    s.stress = {sxx, syy, sxy};
    return dzz_elastic;
  }
  // Yield check on the trial relative stress xi = sigma - alpha (sigma_zz = 0).
  const double* a = s.back_stress.data();
  const double xx = sxx - a[0], yy = syy - a[1], zz = -a[2], p = (xx + yy + zz) * (1.0 / 3.0);
  const double q2 = 1.5 * ((xx - p) * (xx - p) + (yy - p) * (yy - p) + (zz - p) * (zz - p) + 2.0 * (sxy - a[3]) * (sxy - a[3]));
  double slope = 0.0, segment_end = 0.0;
  const double yield = yield_at(law, s.plastic_strain, slope, segment_end);
  if (q2 <= yield * yield) {
    s.stress = {sxx, syy, sxy};
    return dzz_elastic;
  }
  // Plastic: Newton's method on d_zz for sigma_zz = 0 with the slope of the 3D return. sigma_zz
  // grows monotonically with d_zz.
  double dzz = dzz_elastic;
  Return3D r = radial_return(law, d, dzz, s);
  for (int iteration = 0; iteration < 25 && std::fabs(r.sigma_zz) > law.sigma_zz_tolerance; ++iteration) {
    dzz -= r.sigma_zz / r.dsigma_zz;
    r = radial_return(law, d, dzz, s);
  }
  s.stress = r.stress;
  s.back_stress = r.back_stress;
  s.plastic_strain += r.plastic_increment;
  return dzz;
}

void update_solid(const MaterialLaw& law, const std::array<double, 6>& d, SolidPointState& s) {
  const double G = law.shear_modulus, trace = d[0] + d[1] + d[2];
  std::array<double, 6> trial = s.stress;
  for (std::size_t k = 0; k < 3; ++k) trial[k] += law.lambda * trace + 2.0 * G * d[k];
  for (std::size_t k = 3; k < 6; ++k) trial[k] += 2.0 * G * d[k];
  if (law.elastic) {
    s.stress = trial;
    return;
  }
  // Relative deviatoric stress xi = dev(trial) - alpha and its equivalent stress q.
  const double p = (trial[0] + trial[1] + trial[2]) / 3.0;
  std::array<double, 6> xi;
  for (std::size_t k = 0; k < 6; ++k) xi[k] = trial[k] - (k < 3 ? p : 0.0) - s.back_stress[k];
  const double q2 = 1.5 * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2] + 2.0 * (xi[3] * xi[3] + xi[4] * xi[4] + xi[5] * xi[5]));
  double hardening = 0.0, segment_end = 0.0;
  const double yield = yield_at(law, s.plastic_strain, hardening, segment_end);
  if (q2 <= yield * yield) {
    s.stress = trial;
    return;
  }
  const double q = std::sqrt(q2);
  const double dp = plastic_increment(law, q, s.plastic_strain, yield, hardening, segment_end);
  const double c = 3.0 * G * dp / q, kinematic = law.kinematic * dp / q;  // along xi / q
  for (std::size_t k = 0; k < 6; ++k) {
    s.stress[k] = trial[k] - c * xi[k];
    s.back_stress[k] += kinematic * xi[k];
  }
  s.plastic_strain += dp;
}

}  // namespace solver
