#include "solver/spg_moment_restoration.hpp"

#include <numeric>
#include <vector>

#include <Eigen/Eigenvalues>

namespace solver {
namespace {

// Below this ratio of its smallest to its largest principal moment the receivers' inertia does
// not describe a spin about every axis (all of them on one line, or one particle).
constexpr double degenerate_inertia = 1e-9;

struct Group {
  Vec3 dropped = Vec3::Zero();  // sum m (x^ - x) x v^
  Vec3 first_moment = Vec3::Zero();
  double mass = 0.0;  // of the receivers
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Vec3 spin = Vec3::Zero(), centre = Vec3::Zero();
};

// Union-find roots over the kernel's neighbour lists: particles the smoothing coupled.
std::vector<std::size_t> groups_of(const NeighbourLists& neighbours) {
  const std::size_t n = neighbours.offset.size() - 1;
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = neighbours.offset[i]; k < neighbours.offset[i + 1]; ++k) {
      const std::size_t a = root(i), b = root(static_cast<std::size_t>(neighbours.index[k]));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  for (std::size_t i = 0; i < n; ++i) parent[i] = root(i);
  return parent;
}

}  // namespace

MomentRestoration restore_dropped_moment(const NeighbourLists& neighbours, std::span<const Vec3> x, std::span<const Vec3> path,
                                         std::span<const double> mass, std::span<const unsigned char> receives,
                                         std::span<Vec3> v_hat) {
  MomentRestoration result;
  const std::size_t n = x.size();
  if (n == 0) return result;
  const std::vector<std::size_t> group = groups_of(neighbours);
  std::vector<Group> groups(n);  // indexed by root; sums in particle order: the same for any thread count
  for (std::size_t i = 0; i < n; ++i) {
    Group& g = groups[group[i]];
    g.dropped += (path[i] - x[i]).cross(mass[i] * v_hat[i]);
    if (receives[i]) g.mass += mass[i], g.first_moment += mass[i] * x[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    Group& g = groups[group[i]];
    if (g.mass > 0.0) g.centre = g.first_moment / g.mass;
    if (!receives[i]) continue;
    const Vec3 r = x[i] - g.centre;
    g.inertia += mass[i] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (group[i] != i) continue;
    Group& g = groups[i];
    if (g.dropped.squaredNorm() == 0.0) continue;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(g.inertia);
    const Vec3 moments = principal.eigenvalues();  // ascending
    if (g.mass <= 0.0 || !(moments(0) > degenerate_inertia * moments(2))) {
      result.unrestored += g.dropped.norm();
      continue;
    }
    g.spin = principal.eigenvectors() * (principal.eigenvectors().transpose() * g.dropped).cwiseQuotient(moments);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Group& g = groups[group[i]];
    if (!receives[i] || g.spin.squaredNorm() == 0.0) continue;
    const Vec3 change = g.spin.cross(x[i] - g.centre);
    result.kinetic_energy += mass[i] * (v_hat[i].dot(change) + 0.5 * change.squaredNorm());
    v_hat[i] += change;
  }
  return result;
}

}  // namespace solver
