#include "solver/spg_kernel.hpp"

#include <algorithm>
#include <cmath>

#include "solver/parallel.hpp"

namespace solver {

void SpgKernel::build(std::span<const Vec3> x, const NeighbourLists& candidates, std::span<const double> weight,
                      std::span<const double> scale, std::span<const unsigned char> unsmoothed) {
  const std::size_t n = x.size();
  // Keep the pairs with a weight: the operators' sparsity.
  lists_.offset.assign(n + 1, 0);
  lists_.index.clear();
  std::vector<double> kept_weight;
  kept_weight.reserve(candidates.index.size());
  lists_.index.reserve(candidates.index.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = candidates.offset[i]; k < candidates.offset[i + 1]; ++k)
      if (weight[k] > 0.0) lists_.index.push_back(candidates.index[k]), kept_weight.push_back(weight[k]);
    lists_.offset[i + 1] = lists_.index.size();
  }
  s_.assign(lists_.index.size(), 0.0);
  g_.assign(lists_.index.size(), Vec3::Zero());
  regular_.assign(n, 1);
  const std::size_t singular = block_reduce<std::size_t>(n, [&](std::size_t i, std::size_t& count) {
    const std::size_t first = lists_.offset[i], m = lists_.offset[i + 1] - first;
    thread_local std::vector<Vec3> at;
    at.resize(m);
    for (std::size_t k = 0; k < m; ++k) at[k] = x[static_cast<std::size_t>(lists_.index[first + k])];
    const RkPoint point = rk_shape_functions_from_weights(x[i], at, std::span(kept_weight).subspan(first, m), scale[i],
                                                          std::span(s_).subspan(first, m), std::span(g_).subspan(first, m));
    if (!point.regular) ++count, regular_[i] = 0;  // itself alone, no gradient (see the header)
    if (!point.regular || (!unsmoothed.empty() && unsmoothed[i]))
      for (std::size_t k = 0; k < m; ++k) s_[first + k] = lists_.index[first + k] == static_cast<int>(i) ? 1.0 : 0.0;
  });
  n_singular_ = singular;
  // |G_IJ| and its row sums, for the stiffness bound of the time step.
  gradient_norm_.resize(g_.size());
  gradient_sum_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k)
      gradient_norm_[k] = g_[k].norm(), gradient_sum_[i] += gradient_norm_[k];
  // The smoothing's gain for the stiffness bound: the absolute row sums r_K of S, and for each
  // particle the largest r_K within two neighbourhoods (the reach of one row of S^T K S).
  std::vector<double> row_sum(n, 0.0), near(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) row_sum[i] += std::abs(s_[k]);
  smoothing_gain_ = row_sum;
  for (int ring = 0; ring < 2; ++ring) {
    for (std::size_t i = 0; i < n; ++i) {
      double largest = 0.0;
      for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k)
        largest = std::max(largest, smoothing_gain_[static_cast<std::size_t>(lists_.index[k])]);
      near[i] = largest;
    }
    smoothing_gain_.swap(near);
  }
  // The columns, by a counting sort of the entries over their particle.
  column_offset_.assign(n + 1, 0);
  for (int j : lists_.index) ++column_offset_[static_cast<std::size_t>(j) + 1];
  for (std::size_t j = 0; j < n; ++j) column_offset_[j + 1] += column_offset_[j];
  const std::size_t entries = lists_.index.size();
  column_row_.resize(entries), s_column_.resize(entries), norm_column_.resize(entries), g_column_.resize(entries);
  std::vector<std::size_t> fill(column_offset_.begin(), column_offset_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) {
      const std::size_t at = fill[static_cast<std::size_t>(lists_.index[k])]++;
      column_row_[at] = static_cast<int>(i);
      s_column_[at] = s_[k], g_column_[at] = g_[k], norm_column_[at] = gradient_norm_[k];
    }
}

void SpgKernel::build(std::span<const Vec3> x, std::span<const Vec3> support, std::span<const double> volume, KernelShape shape) {
  const NeighbourLists candidates = find_neighbours(x, support, shape);
  std::vector<double> weight(candidates.index.size()), scale(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double sum = 0.0;
    for (std::size_t k = candidates.offset[i]; k < candidates.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(candidates.index[k]);
      weight[k] = kernel_value(x[i] - x[j], support[j], shape) * volume[j];
      sum += support[j].sum() / 3.0;
    }
    scale[i] = sum / static_cast<double>(candidates.count(i));
  }
  build(x, candidates, weight, scale);
}

// Each operator is a gather over rows or over columns: every particle writes only its own entry,
// so the loops run in parallel and give the same sums for any number of threads.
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

void SpgKernel::scatter(std::span<const Vec3> force, std::span<Vec3> scattered) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto k = static_cast<std::size_t>(p);
    Vec3 sum = Vec3::Zero();
    for (std::size_t c = column_offset_[k]; c < column_offset_[k + 1]; ++c)
      sum += s_column_[c] * force[static_cast<std::size_t>(column_row_[c])];
    scattered[k] = sum;
  }
}

// sum_J (a_J - a_I) (x) G_IJ over the row of particle I.
Mat3 SpgKernel::row_gradient(std::span<const Vec3> field, std::size_t i) const {
  Mat3 sum = Mat3::Zero();
  for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k)
    sum += (field[static_cast<std::size_t>(lists_.index[k])] - field[i]) * g_[k].transpose();
  return sum;
}

void SpgKernel::deformation_gradient(std::span<const Vec3> displacement, std::span<Mat3> f) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p) f[static_cast<std::size_t>(p)] = Mat3::Identity() + row_gradient(displacement, static_cast<std::size_t>(p));
}

// The row's indices and gradients are read once from memory for both (the second pass hits cache).
void SpgKernel::gradients(std::span<const Vec3> displacement, std::span<const Vec3> smoothed, std::span<Mat3> f,
                          std::span<Mat3> reference_velocity_gradient) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto i = static_cast<std::size_t>(p);
    f[i] = Mat3::Identity() + row_gradient(displacement, i);
    reference_velocity_gradient[i] = row_gradient(smoothed, i);
  }
}

void SpgKernel::velocity_gradient(std::span<const Vec3> smoothed, std::span<const Mat3> f_inverse, std::span<Mat3> gradient) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p)
    gradient[static_cast<std::size_t>(p)] = row_gradient(smoothed, static_cast<std::size_t>(p)) * f_inverse[static_cast<std::size_t>(p)];
}

void SpgKernel::internal_forces(std::span<const Mat3> weighted_stress, std::span<Vec3> force) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto j = static_cast<std::size_t>(p);
    Vec3 sum = Vec3::Zero();
    for (std::size_t c = column_offset_[j]; c < column_offset_[j + 1]; ++c)
      sum += weighted_stress[static_cast<std::size_t>(column_row_[c])] * g_column_[c];
    force[j] = sum;
  }
}

void SpgKernel::stiffness_bound(std::span<const double> volume, std::span<double> bound) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
  stiffness_row_.resize(size());
  // b_J = sum_I V_I |G_IJ| sum_K |G_IK| >= sum_K |K_JK|, then through the smoothing.
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto j = static_cast<std::size_t>(p);
    double sum = 0.0;
    for (std::size_t c = column_offset_[j]; c < column_offset_[j + 1]; ++c) {
      const auto i = static_cast<std::size_t>(column_row_[c]);
      sum += volume[i] * gradient_sum_[i] * norm_column_[c];
    }
    stiffness_row_[j] = sum;
  }
  smoothed_bound(stiffness_row_, bound);
}

void SpgKernel::smoothed_bound(std::span<const double> rows, std::span<double> bound) const {
  const auto n = static_cast<std::ptrdiff_t>(size());
  // Row J of |S^T K S| <= sum_I |S_IJ| rows_I r_max(I).
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n))
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto j = static_cast<std::size_t>(p);
    double sum = 0.0;
    for (std::size_t c = column_offset_[j]; c < column_offset_[j + 1]; ++c) {
      const auto i = static_cast<std::size_t>(column_row_[c]);
      sum += std::abs(s_column_[c]) * (rows[i] * smoothing_gain_[i]);
    }
    bound[j] = sum;
  }
}

}  // namespace solver
