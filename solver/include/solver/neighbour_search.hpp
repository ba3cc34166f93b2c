#pragma once
// Neighbour lists of a particle cloud for reproducing-kernel shape functions: for each particle I,
// every particle J whose kernel support reaches it (|x_I - x_J| inside J's box or ball, J = I
// included), from a uniform cell grid of the largest support. Lists are sorted, so they, and
// everything summed over them, do not depend on the number of threads.
//
// Units: those of the positions. Nothing is kept between calls: a caller rebuilds the lists when
// the particles have moved enough (MC-SPG: every SMSTEP steps or on large deformation).

#include <cstddef>
#include <span>
#include <vector>

#include "solver/rk_shape.hpp"

namespace solver {

/// Compressed rows: the neighbours of particle I are index[offset[I] .. offset[I + 1]).
struct NeighbourLists {
  std::vector<std::size_t> offset;
  std::vector<int> index;
  [[nodiscard]] std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
};

/// Precondition: supports are positive; `support` has one entry per position.
NeighbourLists find_neighbours(std::span<const Vec3> positions, std::span<const Vec3> support, KernelShape shape);

}  // namespace solver
