#include "solver/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "solver/parallel.hpp"

namespace solver {

namespace {

bool reaches(const Vec3& d, const Vec3& a, KernelShape shape) {
  if (shape == KernelShape::spherical) return d.squaredNorm() < a.x() * a.x();
  return std::fabs(d.x()) < a.x() && std::fabs(d.y()) < a.y() && std::fabs(d.z()) < a.z();
}

}  // namespace

NeighbourLists find_neighbours(std::span<const Vec3> x, std::span<const Vec3> support, KernelShape shape) {
  const std::size_t n = x.size();
  NeighbourLists lists;
  lists.offset.assign(n + 1, 0);
  if (n == 0) return lists;
  // Cells as large as the largest support: a particle's neighbours lie in its own cell and the
  // 26 around it.
  Vec3 low = x[0], high = x[0];
  double cell = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    low = low.cwiseMin(x[i]), high = high.cwiseMax(x[i]);
    cell = std::max(cell, shape == KernelShape::spherical ? support[i].x() : support[i].maxCoeff());
  }
  auto index = [&](const Vec3& p, int axis) { return static_cast<std::int64_t>(std::floor((p[axis] - low[axis]) / cell)); };
  const std::int64_t nx = index(high, 0) + 1, ny = index(high, 1) + 1, nz = index(high, 2) + 1;
  auto key = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return static_cast<std::size_t>((k * ny + j) * nx + i); };
  // Particles by cell (a counting sort).
  std::vector<std::size_t> cell_offset(static_cast<std::size_t>(nx * ny * nz) + 1, 0);
  std::vector<std::size_t> cell_of(n);
  for (std::size_t i = 0; i < n; ++i) cell_of[i] = key(index(x[i], 0), index(x[i], 1), index(x[i], 2)), ++cell_offset[cell_of[i] + 1];
  for (std::size_t c = 0; c + 1 < cell_offset.size(); ++c) cell_offset[c + 1] += cell_offset[c];
  std::vector<int> by_cell(n);
  std::vector<std::size_t> fill(cell_offset.begin(), cell_offset.end() - 1);
  for (std::size_t i = 0; i < n; ++i) by_cell[fill[cell_of[i]]++] = static_cast<int>(i);
  // Each particle's list, in parallel (each writes its own), sorted; then joined in order.
  std::vector<std::vector<int>> found(n);
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (parallel_worthwhile(count))
  for (std::ptrdiff_t p = 0; p < count; ++p) {
    const auto i = static_cast<std::size_t>(p);
    const std::int64_t ci = index(x[i], 0), cj = index(x[i], 1), ck = index(x[i], 2);
    std::vector<int>& list = found[i];
    for (std::int64_t k = std::max<std::int64_t>(ck - 1, 0); k <= std::min(ck + 1, nz - 1); ++k)
      for (std::int64_t j = std::max<std::int64_t>(cj - 1, 0); j <= std::min(cj + 1, ny - 1); ++j)
        for (std::int64_t c = std::max<std::int64_t>(ci - 1, 0); c <= std::min(ci + 1, nx - 1); ++c) {
          const std::size_t cell_key = key(c, j, k);
          for (std::size_t at = cell_offset[cell_key]; at < cell_offset[cell_key + 1]; ++at) {
            const auto other = static_cast<std::size_t>(by_cell[at]);
            if (reaches(x[i] - x[other], support[other], shape)) list.push_back(static_cast<int>(other));
          }
        }
    std::sort(list.begin(), list.end());
  }
  for (std::size_t i = 0; i < n; ++i) lists.offset[i + 1] = lists.offset[i] + found[i].size();
  lists.index.reserve(lists.offset[n]);
  for (const auto& list : found) lists.index.insert(lists.index.end(), list.begin(), list.end());
  return lists;
}

}  // namespace solver
