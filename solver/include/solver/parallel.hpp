#pragma once
// OpenMP helpers shared by the domain and the contact: when a loop is worth a parallel region,
// and sums whose result does not depend on the number of threads.

#include <cstddef>
#include <vector>

namespace solver {

/// Whether a loop over `n` items is worth a parallel region: below a few hundred items the
/// start-up of the threads costs more than the work (and a busy machine makes it far worse).
inline bool parallel_worthwhile(std::ptrdiff_t n) { return n >= 500; }

/// Accumulates `body(i, partial)` over i in [0, n) in parallel and returns the total. The items
/// are summed in fixed blocks, in order, and the blocks in order, so the result is the same to the
/// last bit whatever the number of threads. `Partial` needs a value-initialised zero and +=.
template <class Partial, class Body>
Partial block_reduce(std::size_t n, Body&& body) {
  constexpr std::size_t block = 256;  // fixed: the sums may not depend on the thread count
  const std::size_t n_blocks = (n + block - 1) / block;
  std::vector<Partial> partial(n_blocks, Partial{});
  const auto count = static_cast<std::ptrdiff_t>(n_blocks);
#pragma omp parallel for schedule(static) if (parallel_worthwhile(static_cast<std::ptrdiff_t>(n)))
  for (std::ptrdiff_t b = 0; b < count; ++b) {
    const auto first = static_cast<std::size_t>(b) * block;
    const std::size_t last = first + block < n ? first + block : n;
    Partial& p = partial[static_cast<std::size_t>(b)];
    for (std::size_t i = first; i < last; ++i) body(i, p);
  }
  Partial total{};
  for (const Partial& p : partial) total += p;
  return total;
}

}  // namespace solver
