#include "solver/spg_mode_control.hpp"

#include <algorithm>

namespace solver {
namespace {

// The modulus of a simple cubic lattice of equal springs k to all 26 neighbours at spacing h:
// C_11 = (k / 2 h^3) sum_b L_b^2 n_x^4 = (2 + 4 + 8/3) k / (2 h) = 4.33 k / h.
constexpr double lattice_modulus_per_spring = 13.0 / 3.0;

}  // namespace

void SpgModeControl::rebuild(const NeighbourLists& bonds, std::span<const unsigned char> regular,
                             std::span<const double> stiffness_scale, std::span<const Vec3> initial,
                             std::span<const Mat3> at_update) {
  const std::size_t n = regular.size();
  std::vector<std::uint64_t> key;
  for (std::size_t i = 0; i < n; ++i) {
    if (!regular[i] || !(stiffness_scale[i] > 0.0)) continue;
    for (std::size_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(bonds.index[k]);
      if (j == i || !regular[j] || !(stiffness_scale[j] > 0.0)) continue;
      key.push_back(static_cast<std::uint64_t>(std::min(i, j)) << 32 | static_cast<std::uint64_t>(std::max(i, j)));
    }
  }
  std::sort(key.begin(), key.end());
  key.erase(std::unique(key.begin(), key.end()), key.end());
  // After the first build pairs only leave: one that left (its bond broke, or one of its
  // particles fell singular) and came back would bring a mismatch whose energy was never stored,
  // energy from nothing (a torn sheet gained 1.2 % of the work that way). One walk along both
  // sorted lists keeps the pairs still there, with their last energies.
  std::vector<double> last;
  if (built_) {
    std::vector<std::uint64_t> kept;
    std::size_t old = 0;
    for (const std::uint64_t pair : key) {
      while (old < key_.size() && key_[old] < pair) ++old;
      if (old < key_.size() && key_[old] == pair) kept.push_back(pair), last.push_back(last_energy_[old]);
    }
    key.swap(kept);
  } else {
    last.assign(key.size(), 0.0);
  }
  built_ = true;
  stiffness_.resize(key.size()), through_i_.resize(key.size()), through_j_.resize(key.size());
  row_bound_.assign(n, 0.0);
  for (std::size_t k = 0; k < key.size(); ++k) {
    const auto i = static_cast<std::size_t>(key[k] >> 32), j = static_cast<std::size_t>(key[k] & 0xffffffffu);
    stiffness_[k] = 0.5 * (stiffness_scale[i] + stiffness_scale[j]) / lattice_modulus_per_spring;
    row_bound_[i] += 2.0 * stiffness_[k], row_bound_[j] += 2.0 * stiffness_[k];
    const Vec3 start = initial[j] - initial[i];
    through_i_[k] = at_update[i] * start, through_j_[k] = at_update[j] * start;
  }
  key_.swap(key), last_energy_.swap(last);
}

void SpgModeControl::add_stiffness_action(std::span<const Vec3> x, std::span<const Mat3> df, std::span<const Vec3> u,
                                          std::span<Vec3> force, std::span<Mat3> pseudo_stress) const {
  for (std::size_t k = 0; k < key_.size(); ++k) {
    const auto i = static_cast<std::size_t>(key_[k] >> 32), j = static_cast<std::size_t>(key_[k] & 0xffffffffu);
    const Vec3 bond = x[j] - x[i], described = 0.5 * (through_i_[k] + through_j_[k]);
    const double length = bond.norm(), described_length = described.norm();
    if (!(length > 0.0) || !(described_length > 0.0)) continue;
    const Vec3 along = bond / length, n = described / described_length;
    // The change of q = |x_J - x_I| - |F_IJ (X_J - X_I)|, linear in u (through df = f(u) - I).
    const double dq = along.dot(u[j] - u[i]) - 0.5 * n.dot(df[i] * through_i_[k] + df[j] * through_j_[k]);
    const double tension = stiffness_[k] * dq;
    force[j] += tension * along, force[i] -= tension * along;
    pseudo_stress[i] -= (0.5 * tension) * n * through_i_[k].transpose();
    pseudo_stress[j] -= (0.5 * tension) * n * through_j_[k].transpose();
  }
}

double SpgModeControl::add_forces(std::span<const Vec3> x, std::span<const Mat3> f, std::span<Vec3> force,
                                  std::span<Mat3> pseudo_stress) {
  double change = 0.0;
  // In pair order, serially: the same sums for any number of threads (a pair writes two rows).
  for (std::size_t k = 0; k < key_.size(); ++k) {
    const auto i = static_cast<std::size_t>(key_[k] >> 32), j = static_cast<std::size_t>(key_[k] & 0xffffffffu);
    const Vec3 bond = x[j] - x[i];
    const Vec3 described = 0.5 * (f[i] * through_i_[k] + f[j] * through_j_[k]);  // F_IJ (X_J - X_I)
    const double length = bond.norm(), described_length = described.norm();
    if (!(length > 0.0) || !(described_length > 0.0)) continue;
    const double q = length - described_length, tension = stiffness_[k] * q;
    const Vec3 on_j = (tension / length) * bond;  // internal convention: a long bond pulls j back
    force[j] += on_j, force[i] -= on_j;
    // d(described_length) / dx through F_I = f_I F_I^r: (n (x) F_I^r start) G_IK at each K of I's row.
    const Vec3 n = described / described_length;
    pseudo_stress[i] -= (0.5 * tension) * n * through_i_[k].transpose();
    pseudo_stress[j] -= (0.5 * tension) * n * through_j_[k].transpose();
    const double energy = 0.5 * tension * q;
    change += energy - last_energy_[k];
    last_energy_[k] = energy;
  }
  return change;
}

}  // namespace solver
