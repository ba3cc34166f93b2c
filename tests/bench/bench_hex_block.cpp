// Benchmark of the meso scale's hexahedra: a steel block of N x N x N one-point hexahedra
// (MAT_024, viscous hourglass, bulk viscosity) compressed at 10 mm/ms from its top face, the
// bottom face fixed. Prints the cost per hex element-cycle on 1 and 2 threads, split into element
// forces and the rest, and the memory the domain holds per element.
//
//   bench_hex_block [--n N] [--cycles C] [--threads T]   (default N = 40: 64,000 hexahedra; C = 200)

#include <cstdio>
#include <cstdlib>
#include <string>

#include "domain_timing.hpp"
#include "keyword/reader.hpp"
#include "solver/domain.hpp"
#include "solver/model_builder.hpp"

namespace {

std::string deck(int n) {
  const double h = 1.0;  // mm
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n       1.0\n*NODE\n";
  char line[160];
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i + 1; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        std::snprintf(line, sizeof line, "%8d%16.6f%16.6f%16.6f\n", id(i, j, k), i * h, j * h, k * h);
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
  d += "*PART\nblock\n         1         1         1\n*SECTION_SOLID\n         1         1\n";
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
  int n = 40, only_threads = 0;
  long cycles = 200;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--n") n = std::atoi(argv[i + 1]);
    else if (option == "--cycles") cycles = std::atol(argv[i + 1]);
    else if (option == "--threads") only_threads = std::atoi(argv[i + 1]);
  }
  keyword::Diagnostics d;
  keyword::ReadOptions options;
  options.keep_mesh_text = false;
  const keyword::Deck parsed = keyword::read_deck_text(deck(n), "/tmp/bench_hex_block.k", d, options);
  const solver::Model model = solver::build_model(parsed, d);
  if (d.has_errors()) {
    for (const auto& x : d.all()) std::fprintf(stderr, "%s\n", keyword::to_string(x).c_str());
    return 1;
  }
  std::printf("bench_hex_block: %zu hexahedra, %zu nodes, %ld cycles per run\n", model.n_solids(), model.n_nodes(), cycles);
  if (const int failed = bench::print_thread_table(model, cycles, only_threads, model.n_solids(), false)) return failed;
  // What the domain keeps per element: the element state and force buffer, and the nodes' share.
  const double per_element = static_cast<double>(sizeof(solver::HexState) + sizeof(solver::HexForces) + 2 * sizeof(double)) +
                             static_cast<double>(model.n_nodes()) / static_cast<double>(model.n_solids()) * (14 * sizeof(solver::Vec3) + 4 * sizeof(double));
  std::printf("memory: about %.0f bytes per hexahedron in the domain\n", per_element);
  return 0;
}
