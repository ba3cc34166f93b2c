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
#include <cstdlib>
#include <string>

#include "domain_timing.hpp"
#include "keyword/reader.hpp"
#include "solver/domain.hpp"
#include "solver/model_builder.hpp"

namespace {

std::string deck(int n) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n       1.0\n*NODE\n";
  char line[160];
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i + 1; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        std::snprintf(line, sizeof line, "%8d%16.6f%16.6f%16.6f\n", id(i, j, k), 1.0 * i, 1.0 * j, 1.0 * k);
        d += line;
      }
  d += "*ELEMENT_SOLID\n";
  int e = 1;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8d%8d%8d%8d%8d\n", e++, 1, id(i, j, k), id(i + 1, j, k),
                      id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                      id(i, j + 1, k + 1));
        d += line;
      }
  d += "*PART\nblock\n         1         1         1\n";
  d += "*SECTION_SOLID_SPG\n         1        47\n       1.5       1.5       1.5         0         0       0.0        15\n";
  d += "         1       0.5       0.0         3\n";
  d += "*MAT_PIECEWISE_LINEAR_PLASTICITY\n         1   7.85e-3  210000.0       0.3     250.0    1000.0\n";
  std::string bottom, top;
  int count = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i, ++count) {
      std::snprintf(line, sizeof line, "%10d", id(i, j, 0));
      bottom += line;
      std::snprintf(line, sizeof line, "%10d", id(i, j, n));
      top += line;
      if (count % 8 == 7) bottom += "\n", top += "\n";
    }
  if (count % 8) bottom += "\n", top += "\n";
  d += "*SET_NODE_LIST\n         1\n" + bottom + "*SET_NODE_LIST\n         2\n" + top;
  d += "*BOUNDARY_SPC_SET\n         1         0         1         1         1\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n         2         3         0         1     -10.0\n";
  d += "*DEFINE_CURVE\n         1\n                 0.0                 1.0\n               100.0                 1.0\n*END\n";
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 30, only_threads = 0;
  long cycles = 300;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--n") n = std::atoi(argv[i + 1]);
    else if (option == "--cycles") cycles = std::atol(argv[i + 1]);
    else if (option == "--threads") only_threads = std::atoi(argv[i + 1]);
  }
  keyword::Diagnostics d;
  keyword::ReadOptions options;
  options.keep_mesh_text = false;
  const keyword::Deck parsed = keyword::read_deck_text(deck(n), "/tmp/bench_spg_block.k", d, options);
  const solver::Model model = solver::build_model(parsed, d);
  if (d.has_errors()) {
    for (const auto& x : d.all()) std::fprintf(stderr, "%s\n", keyword::to_string(x).c_str());
    return 1;
  }
  // The heap a domain holds, from glibc's allocator statistics around its construction.
  const std::size_t before = mallinfo2().uordblks;
  std::size_t particles = 0, held = 0;
  double neighbours = 0.0;
  {
    solver::Domain domain(model);
    held = mallinfo2().uordblks - before;
    particles = domain.particles().size();
    neighbours = domain.particles().mean_neighbours();
  }
  std::printf("bench_spg_block: %zu particles (%.1f neighbours each, itself included), %ld cycles per run\n", particles,
              neighbours, cycles);
  std::printf("(\"elements us\" is the particle update: deformation gradient, stress, forces)\n");
  if (const int failed = bench::print_thread_table(model, cycles, only_threads, particles, false)) return failed;
  std::printf("memory: %.0f bytes per particle held by the domain (all of its heap, nodes included)\n",
              static_cast<double>(held) / static_cast<double>(particles));
  return 0;
}
