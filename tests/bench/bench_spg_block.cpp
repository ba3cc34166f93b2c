// Benchmark of the MC-SPG particles: a steel block of N x N x N hexahedra of 1 mm whose (N + 1)^3
// nodes are particles (ELFORM 47, DX = 1.5, cubic spline, Lagrangian kernel, SMSTEP 15, FS 0.5),
// compressed at 10 mm/ms from its top face, the bottom face fixed. Prints the cost per
// particle-cycle on 1 and 2 threads, split into the particle update (deformation gradient, stress,
// forces) and the rest (scatter, smoothing, kernel updates, time integration), and the heap the
// domain holds per particle, measured.
//
//   bench_spg_block [--n N] [--cycles C] [--threads T]   (default N = 30: 29,791 particles; C = 300)

#include <malloc.h>

#include <cstdio>
#include <string>

#include "compressed_block.hpp"
#include "domain_timing.hpp"
#include "solver/domain.hpp"

int main(int argc, char** argv) {
  const bench::BlockOptions o = bench::block_options(argc, argv, {30, 0, 300});
  const int n = o.n, only_threads = o.only_threads;
  const long cycles = o.cycles;
  solver::Model model;
  const std::string section =  // DX 1.5, ISPLINE 0, KERNEL 0, SMSTEP 15; IDAM 1, FS 0.5, ITB 3
      "*SECTION_SOLID_SPG\n         1        47\n       1.5       1.5       1.5         0         0       0.0        15\n"
      "         1       0.5       0.0         3\n";
  if (!bench::build_block(bench::compressed_block_deck(n, section), model)) return 1;
  // The heap a domain holds, from glibc's allocator statistics around its construction.
  const std::size_t before = mallinfo2().uordblks;
  std::size_t particles = 0, held = 0;
  double neighbours = 0.0, step = 0.0, over_bounds = 0.0;  // the particles' step over that of their row bounds alone
  {
    solver::Domain domain(model);
    held = mallinfo2().uordblks - before;
    particles = domain.particles().size();
    neighbours = domain.particles().mean_neighbours();
    step = domain.stable_time_step();
    over_bounds = domain.particles().stable_time_step() / domain.particles().row_bound_time_step();
  }
  std::printf("bench_spg_block: %zu particles (%.1f neighbours each, itself included), %ld cycles per run\n", particles,
              neighbours, cycles);
  std::printf("(\"elements us\" is the particle update: deformation gradient, stress, forces)\n");
  if (const int failed = bench::print_thread_table(model, cycles, only_threads, particles, false)) return failed;
  std::printf("memory: %.0f bytes per particle held by the domain (all of its heap, nodes included)\n",
              static_cast<double>(held) / static_cast<double>(particles));
  std::printf("stable step at the start: %.4g ms (TSSFAC included; %.2f times the row bounds' own)\n", step, over_bounds);
  return 0;
}
