#pragma once
// OpenMP helpers shared by the domain and the contact: when a loop is worth a parallel region,
// and sums whose result does not depend on the number of threads.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

#include <omp.h>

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

/// The same kind of sum over items whose cost is uneven and changes slowly (elements, where the
/// plastic ones cluster): the fixed blocks are split over the threads in contiguous runs of equal
/// cost, as each block cost in the previous call. Which thread runs a block changes; the blocks
/// and the order of the sums do not, so the result is still independent of the thread count.
/// One instance per loop: it keeps that loop's block costs.
class BalancedBlocks {
 public:
  template <class Partial, class Body>
  Partial reduce(std::size_t n, Body&& body) {
    constexpr std::size_t block = 256;
    const std::size_t n_blocks = (n + block - 1) / block;
    if (cost_.size() != n_blocks) cost_.assign(n_blocks, 1.0);
    prefix_.resize(n_blocks + 1);
    prefix_[0] = 0.0;
    for (std::size_t b = 0; b < n_blocks; ++b) prefix_[b + 1] = prefix_[b] + cost_[b];
    std::vector<Partial> partial(n_blocks, Partial{});
#pragma omp parallel if (parallel_worthwhile(static_cast<std::ptrdiff_t>(n)))
    {
      // Each thread takes the blocks whose cost midpoints fall in its share of the total.
      const auto threads = static_cast<double>(omp_get_num_threads()), t = static_cast<double>(omp_get_thread_num());
      const double total = prefix_.back();
      auto first_block = [&](double share) {
        return static_cast<std::size_t>(std::lower_bound(prefix_.begin() + 1, prefix_.end(), share * total) - (prefix_.begin() + 1));
      };
      const std::size_t first = t == 0.0 ? 0 : first_block(t / threads);
      const std::size_t last = t + 1.0 == threads ? n_blocks : first_block((t + 1.0) / threads);
      for (std::size_t b = first; b < last; ++b) {
        const auto start = std::chrono::steady_clock::now();
        Partial& p = partial[b];
        for (std::size_t i = b * block, end = std::min(n, i + block); i < end; ++i) body(i, p);
        cost_[b] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() + 1e-9;
      }
    }
    Partial total{};
    for (const Partial& p : partial) total += p;
    return total;
  }

 private:
  std::vector<double> cost_;    // seconds per block in the last call (1 before the first)
  std::vector<double> prefix_;  // running sums of cost_
};

}  // namespace solver
