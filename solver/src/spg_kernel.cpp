#include "solver/spg_kernel.hpp"

#include <algorithm>

#include "solver/parallel.hpp"

namespace solver {

void SpgKernel::build(std::span<const Vec3> x, std::span<const Vec3> support, std::span<const double> volume, KernelShape shape) {
  lists_ = find_neighbours(x, support, shape);
  const std::size_t n = x.size();
  s_.assign(lists_.index.size(), 0.0);
  g_.assign(lists_.index.size(), Vec3::Zero());
  struct Count {
    std::size_t singular = 0;
    Count& operator+=(const Count& o) {
      singular += o.singular;
      return *this;
    }
  };
  const Count count = block_reduce<Count>(n, [&](std::size_t i, Count& c) {
    const std::size_t first = lists_.offset[i], m = lists_.offset[i + 1] - first;
    std::vector<Vec3> at(m), a(m);
    std::vector<double> w(m);
    for (std::size_t k = 0; k < m; ++k) {
      const auto j = static_cast<std::size_t>(lists_.index[first + k]);
      at[k] = x[j], a[k] = support[j], w[k] = volume[j];
    }
    const RkPoint point = rk_shape_functions(x[i], at, a, w, shape, std::span(s_).subspan(first, m),
                                             std::span(g_).subspan(first, m));
    if (!point.regular) {  // itself alone, no gradient (see the header)
      ++c.singular;
      for (std::size_t k = 0; k < m; ++k) s_[first + k] = lists_.index[first + k] == static_cast<int>(i) ? 1.0 : 0.0;
    }
  });
  n_singular_ = count.singular;
}

void SpgKernel::smooth(std::span<const Vec3> v, std::span<Vec3> smoothed) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto i = static_cast<std::size_t>(p);
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) sum += s_[k] * v[static_cast<std::size_t>(lists_.index[k])];
    smoothed[i] = sum;
  }
}

void SpgKernel::velocity_gradient(std::span<const Vec3> smoothed, std::span<Mat3> gradient) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto i = static_cast<std::size_t>(p);
    Mat3 L = Mat3::Zero();
    for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k)
      L += (smoothed[static_cast<std::size_t>(lists_.index[k])] - smoothed[i]) * g_[k].transpose();
    gradient[i] = L;
  }
}

void SpgKernel::internal_forces(std::span<const Mat3> stress, std::span<const double> volume, std::span<Vec3> force) const {
  const std::size_t n = size();
  // Both scatters go from the pairs (I, J) to J, then from (J, K) to K. Done serially in pair
  // order, they are the same for any number of threads (a parallel scatter would race).
  std::vector<Vec3> f_bar(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Mat3 weighted = volume[i] * stress[i];
    for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) f_bar[static_cast<std::size_t>(lists_.index[k])] += weighted * g_[k];
  }
  std::fill(force.begin(), force.end(), Vec3::Zero());
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = lists_.offset[j]; k < lists_.offset[j + 1]; ++k) force[static_cast<std::size_t>(lists_.index[k])] += s_[k] * f_bar[j];
}

}  // namespace solver
