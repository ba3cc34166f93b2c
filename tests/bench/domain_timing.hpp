#pragma once
// The timing loop the solver benchmarks share: a fresh domain per thread count, stepped at its
// stable step, the cost per element-cycle split into element forces, contact and the rest.

#include <chrono>
#include <cstdio>
#include <initializer_list>

#include <omp.h>

#include "solver/domain.hpp"

namespace bench {

/// Prints one row per thread count (1 and 2, or only `only_threads` when > 0) and returns 0, or
/// 3 when a step fails. `elements` divides the cost; the contact column is shown on request.
inline int print_thread_table(const solver::Model& model, long cycles, int only_threads, std::size_t elements,
                              bool with_contact) {
  std::printf("%8s %12s %12s ", "threads", "whole us", "elements us");
  if (with_contact) std::printf("%12s ", "contact us");
  std::printf("%12s %10s\n", "rest us", "speed-up");
  double single = 0.0;
  for (int threads : {1, 2}) {
    if (only_threads > 0 && threads != only_threads) continue;
    omp_set_num_threads(threads);
    solver::Domain domain(model);
    const auto start = std::chrono::steady_clock::now();
    for (long c = 0; c < cycles; ++c)
      if (domain.step(domain.stable_time_step())) return 3;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double per = 1e6 / (static_cast<double>(elements) * static_cast<double>(cycles));
    if (threads == 1) single = seconds;
    std::printf("%8d %12.3f %12.3f ", threads, seconds * per, domain.element_seconds() * per);
    if (with_contact) std::printf("%12.3f ", domain.contact_seconds() * per);
    std::printf("%12.3f ", (seconds - domain.element_seconds() - domain.contact_seconds()) * per);
    if (single > 0.0) std::printf("%10.2f\n", single / seconds);
    else std::printf("%10s\n", "-");  // no one-thread run to compare with
  }
  return 0;
}

}  // namespace bench
