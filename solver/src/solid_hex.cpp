#include "solver/solid_hex.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <Eigen/Geometry>

namespace solver {

namespace {

// The corners of the reference cube [-1, 1]^3 in *ELEMENT_SOLID order.
constexpr double sx[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
constexpr double sy[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
constexpr double sz[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

// V = sum c_IJK x_I y_J z_K with c_IJK = integral over the cube of det[grad N_I, grad N_J,
// grad N_K]: the integrand has degree two in each coordinate, so 2 x 2 x 2 Gauss points give it
// exactly. c changes sign when two indices swap, so dV/dx_I = sum_{J<K} c_IJK (x_J x x_K): the 28
// cross products of node pairs, shared by all nodes, and a short sum per node. Computed once.
struct VolumeTerm {
  std::uint8_t pair;  // index of (J, K), J < K, into the 28 pairs
  double c;
};
struct VolumeForm {
  static constexpr std::size_t most_terms = 12;  // 9 per node for the trilinear hexahedron
  std::array<std::array<std::uint8_t, 2>, 28> pairs;
  std::array<std::array<VolumeTerm, most_terms>, 8> terms;  // per node I, in fixed storage
  std::array<std::size_t, 8> n_terms{};
};
const VolumeForm& volume_form() {
  static const VolumeForm form = [] {
    const double g = 1.0 / std::sqrt(3.0);
    double c[8][8][8] = {};
    for (double xi : {-g, g})
      for (double eta : {-g, g})
        for (double zeta : {-g, g}) {
          Vec3 grad[8];
          for (int n = 0; n < 8; ++n)
            grad[n] = 0.125 * Vec3(sx[n] * (1 + sy[n] * eta) * (1 + sz[n] * zeta), sy[n] * (1 + sx[n] * xi) * (1 + sz[n] * zeta),
                                   sz[n] * (1 + sx[n] * xi) * (1 + sy[n] * eta));
          for (int i = 0; i < 8; ++i)
            for (int j = 0; j < 8; ++j)
              for (int k = 0; k < 8; ++k) c[i][j][k] += grad[i].dot(grad[j].cross(grad[k]));  // unit weights
        }
    VolumeForm f;
    std::uint8_t p = 0;
    for (std::uint8_t j = 0; j < 8; ++j)
      for (std::uint8_t k = j + 1; k < 8; ++k, ++p) {
        f.pairs[p] = {j, k};
        for (int i = 0; i < 8; ++i)
          if (std::fabs(c[i][j][k]) > 1e-14) {
            const auto node = static_cast<std::size_t>(i);
            if (f.n_terms[node] == VolumeForm::most_terms) throw std::logic_error("hexahedron volume form: too many terms");
            f.terms[node][f.n_terms[node]++] = {p, c[i][j][k]};
          }
      }
    return f;
  }();
  return form;
}

using Tensor = Eigen::Matrix3d;

std::array<double, 6> voigt(const Tensor& t) { return {t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(2, 0)}; }

// sigma : d for symmetric tensors in the (xx, yy, zz, xy, yz, zx) components.
double contract(const std::array<double, 6>& s, const std::array<double, 6>& d) {
  return s[0] * d[0] + s[1] * d[1] + s[2] * d[2] + 2.0 * (s[3] * d[3] + s[4] * d[4] + s[5] * d[5]);
}

}  // namespace

std::array<Vec3, 8> hex_volume_gradient(const std::array<Vec3, 8>& x) {
  const VolumeForm& form = volume_form();
  // Relative to node 1: b_I does not depend on the origin, and smaller numbers lose less.
  std::array<Vec3, 8> r;
  for (std::size_t i = 0; i < 8; ++i) r[i] = x[i] - x[0];
  std::array<Vec3, 28> cross;
  for (std::size_t p = 0; p < 28; ++p) cross[p] = r[form.pairs[p][0]].cross(r[form.pairs[p][1]]);
  std::array<Vec3, 8> b;
  for (std::size_t i = 0; i < 8; ++i) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t t = 0; t < form.n_terms[i]; ++t) sum += form.terms[i][t].c * cross[form.terms[i][t].pair];
    b[i] = sum;
  }
  return b;
}

double hex_volume(const std::array<Vec3, 8>& x) {
  const auto b = hex_volume_gradient(x);
  double v = 0.0;
  for (std::size_t i = 0; i < 8; ++i) v += x[i].dot(b[i]);
  return v / 3.0;
}

namespace {

std::array<std::array<double, 8>, 4> hourglass_vectors(const std::array<Vec3, 8>& x, const std::array<Vec3, 8>& b, double volume) {
  std::array<std::array<double, 8>, 4> gamma;
  for (int a = 0; a < 4; ++a) {
    double base[8];
    for (int n = 0; n < 8; ++n)
      base[n] = a == 0 ? sx[n] * sy[n] : a == 1 ? sy[n] * sz[n] : a == 2 ? sz[n] * sx[n] : sx[n] * sy[n] * sz[n];
    Vec3 moment = Vec3::Zero();  // sum_J x_J Gamma_J
    for (std::size_t n = 0; n < 8; ++n) moment += base[n] * x[n];
    for (std::size_t n = 0; n < 8; ++n) gamma[static_cast<std::size_t>(a)][n] = base[n] - b[n].dot(moment) / volume;
  }
  return gamma;
}

}  // namespace

std::array<std::array<double, 8>, 4> hex_hourglass_vectors(const std::array<Vec3, 8>& x) {
  const auto b = hex_volume_gradient(x);
  double volume = 0.0;
  for (std::size_t i = 0; i < 8; ++i) volume += x[i].dot(b[i]);
  return hourglass_vectors(x, b, volume / 3.0);
}

Eigen::Matrix3d symmetric_tensor(const std::array<double, 6>& s) {
  Tensor t;
  t << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  return t;
}

double jaumann_update(const MaterialLaw& law, const Eigen::Matrix3d& L, double dt, SolidPointState& p) {
  const Tensor D = 0.5 * (L + L.transpose()), W = 0.5 * (L - L.transpose());
  // Jaumann: the stress and back stress turn with the material's spin over the step.
  // W s - s W = W s + (W s)^T for a symmetric s and an antisymmetric W: one product each.
  const Tensor sigma = symmetric_tensor(p.stress), alpha = symmetric_tensor(p.back_stress);
  const Tensor spun_stress = W * sigma, spun_back_stress = W * alpha;
  p.stress = voigt(sigma + dt * (spun_stress + spun_stress.transpose()));
  p.back_stress = voigt(alpha + dt * (spun_back_stress + spun_back_stress.transpose()));
  const std::array<double, 6> before = p.stress;
  const std::array<double, 6> increment = voigt(dt * D);
  update_solid(law, increment, p);
  std::array<double, 6> mid;
  for (std::size_t k = 0; k < 6; ++k) mid[k] = 0.5 * (before[k] + p.stress[k]);
  return contract(mid, increment);  // the spin does no work
}

void hex_forces(const HexNodes& nodes, double dt, const MaterialLaw& law, const SolidSection& section, HexState& state,
                HexForces& out) {
  const Hourglass& hourglass = section.hourglass;
  for (auto& f : out.force) f.setZero();
  out.internal_power = out.hourglass_power = 0.0;
  const auto b = hex_volume_gradient(nodes.x);
  double volume = 0.0;
  for (std::size_t i = 0; i < 8; ++i) volume += nodes.x[i].dot(b[i]);
  volume /= 3.0;
  out.volume = volume;
  if (!(volume > 0.0)) return;

  // Velocity gradient L = sum_I v_I (x) b_I / V; its symmetric part is the strain rate.
  Tensor L = Tensor::Zero();
  for (std::size_t i = 0; i < 8; ++i) L += nodes.v[i] * b[i].transpose();
  L /= volume;
  SolidPointState& p = state.point;
  out.internal_power = volume * jaumann_update(law, L, dt, p);
  // Bulk viscosity: a pressure against fast compression, not part of the stored stress; its work
  // is dissipated (counted in the internal energy, as LS-DYNA does).
  const double rate = L.trace();
  state.volumetric_rate = rate;
  const double l = std::cbrt(volume);  // the element's length for the bulk viscosity and the hourglass scale
  double q = 0.0;
  if (rate < 0.0) {
    q = law.density * l * (section.bulk_quadratic * l * rate * rate - section.bulk_linear * law.dilatational_wave_speed * rate);
    out.internal_power -= q * rate * volume * dt;
  }
  const Tensor s = symmetric_tensor(p.stress) - q * Tensor::Identity();
  for (std::size_t i = 0; i < 8; ++i) out.force[i] = s * b[i];

  // Hourglass: rates of the four modes, resisted by the viscous or the stiffness form.
  const auto gamma = hourglass_vectors(nodes.x, b, volume);
  double power = 0.0;
  if (hourglass.form == HourglassForm::viscous) {
    const double a = 0.25 * hourglass.qm * law.density * law.dilatational_wave_speed * l * l;
    for (std::size_t m = 0; m < 4; ++m) {
      Vec3 mode_rate = Vec3::Zero();
      for (std::size_t i = 0; i < 8; ++i) mode_rate += gamma[m][i] * nodes.v[i];
      for (std::size_t i = 0; i < 8; ++i) out.force[i] += a * gamma[m][i] * mode_rate;
      power += a * mode_rate.squaredNorm() * dt;  // dissipated
    }
  } else {
    double bb = 0.0;
    for (const Vec3& bi : b) bb += bi.squaredNorm();
    const double k = hourglass.qm * (law.lambda + 2.0 * law.shear_modulus) * bb / (8.0 * volume);
    for (std::size_t m = 0; m < 4; ++m) {
      Vec3 mode_rate = Vec3::Zero();
      for (std::size_t i = 0; i < 8; ++i) mode_rate += gamma[m][i] * nodes.v[i];
      const Vec3 previous = state.hourglass[m];
      state.hourglass[m] += k * dt * mode_rate;
      for (std::size_t i = 0; i < 8; ++i) out.force[i] += gamma[m][i] * state.hourglass[m];
      power += 0.5 * (previous + state.hourglass[m]).dot(mode_rate) * dt;  // stored
    }
  }
  out.hourglass_power = power;
  out.internal_power += power;
}

double hex_time_step(const std::array<Vec3, 8>& x, const MaterialLaw& law) {
  return hex_time_step(x, hex_volume(x), law, SolidSection{Hourglass{}, 0.0, 0.0}, 0.0);
}

double hex_time_step(const std::array<Vec3, 8>& x, double volume, const MaterialLaw& law, const SolidSection& section,
                     double volumetric_rate) {
  static constexpr int faces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  double largest_squared = 0.0;  // (2 x face area)^2: one square root for all six faces
  for (const auto& f : faces) {
    const Vec3 d1 = x[static_cast<std::size_t>(f[2])] - x[static_cast<std::size_t>(f[0])];
    const Vec3 d2 = x[static_cast<std::size_t>(f[3])] - x[static_cast<std::size_t>(f[1])];
    largest_squared = std::max(largest_squared, d1.cross(d2).squaredNorm());
  }
  const double largest = 0.5 * std::sqrt(largest_squared);
  const double l = volume / largest, c = law.dilatational_wave_speed;
  const double Q = section.bulk_linear * c + (volumetric_rate < 0.0 ? section.bulk_quadratic * l * -volumetric_rate : 0.0);
  return l / (Q + std::sqrt(Q * Q + c * c));
}

}  // namespace solver
