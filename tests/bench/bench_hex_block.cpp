// Benchmark of the meso scale's hexahedra: a steel block of N x N x N one-point hexahedra
// (MAT_024, viscous hourglass, bulk viscosity) compressed at 10 mm/ms from its top face, the
// bottom face fixed. Prints the cost per hex element-cycle on 1 and 2 threads, split into element
// forces and the rest, and the memory the domain holds per element.
//
//   bench_hex_block [--n N] [--cycles C] [--threads T]   (default N = 40: 64,000 hexahedra; C = 200)

#include <cstdio>

#include "compressed_block.hpp"
#include "domain_timing.hpp"
#include "solver/domain.hpp"

int main(int argc, char** argv) {
  const bench::BlockOptions o = bench::block_options(argc, argv, {40, 0, 200});
  const int n = o.n, only_threads = o.only_threads;
  const long cycles = o.cycles;
  solver::Model model;
  if (!bench::build_block(bench::compressed_block_deck(n, "*SECTION_SOLID\n         1         1\n"), model)) return 1;
  std::printf("bench_hex_block: %zu hexahedra, %zu nodes, %ld cycles per run\n", model.n_solids(), model.n_nodes(), cycles);
  if (const int failed = bench::print_thread_table(model, cycles, only_threads, model.n_solids(), false)) return failed;
  // What the domain keeps per element: the element state and force buffer, and the nodes' share.
  const double per_element = static_cast<double>(sizeof(solver::HexState) + sizeof(solver::HexForces) + 2 * sizeof(double)) +
                             static_cast<double>(model.n_nodes()) / static_cast<double>(model.n_solids()) * (14 * sizeof(solver::Vec3) + 4 * sizeof(double));
  std::printf("memory: about %.0f bytes per hexahedron in the domain\n", per_element);
  return 0;
}
