// Whole-run benchmark of the shell solver: a square steel tube (40 x 40 mm, 1 mm wall, BT shells
// with NIP = 5, bilinear plasticity, single-surface contact) crushed at 10 mm/ms, meshed finely
// enough for at least 50,000 shells. Runs a fixed number of cycles on 1 and 2 threads and prints
// the cost per element-cycle split into element forces, contact and the rest, and the speed-up.
//
//   bench_shell_crush [--size H] [--cycles N] [--threads T]
//     (default H = 0.68 mm: 52,156 shells; N = 400; T: 1 and 2, or only T)

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "domain_timing.hpp"
#include "keyword/reader.hpp"
#include "solver/model_builder.hpp"
#include "solver/domain.hpp"

namespace {

std::string deck(double h) {
  const double side = 40.0, length = 150.0;
  const int per_side = static_cast<int>(std::round(side / h)), around = 4 * per_side;
  const int rows = static_cast<int>(std::round(length / h));
  const double step = side / per_side, dz = length / rows;
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n       3.0\n*NODE\n";
  char line[128];
  for (int k = 0; k <= rows; ++k)
    for (int j = 0; j < around; ++j) {
      const int s = j / per_side, t = j % per_side;
      double x = 0, y = 0;
      if (s == 0) x = -side / 2 + t * step, y = -side / 2;
      if (s == 1) x = side / 2, y = -side / 2 + t * step;
      if (s == 2) x = side / 2 - t * step, y = side / 2;
      if (s == 3) x = -side / 2, y = side / 2 - t * step;
      std::snprintf(line, sizeof line, "%8d%16.6f%16.6f%16.6f\n", k * around + j + 1, x, y, k * dz);
      d += line;
    }
  d += "*ELEMENT_SHELL\n";
  int e = 1;
  for (int k = 0; k < rows; ++k)
    for (int j = 0; j < around; ++j) {
      const int a = k * around + j + 1, b = k * around + (j + 1) % around + 1;
      std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8d\n", e++, 1, a, b, b + around, a + around);
      d += line;
    }
  d += "*PART\ntube\n         1         1         1\n";
  d += "*SECTION_SHELL\n         1         2    0.8333         5\n       1.0\n";
  d += "*MAT_PLASTIC_KINEMATIC\n         1   7.85e-3  210000.0       0.3     200.0    2000.0       1.0\n";
  d += "*SET_NODE_LIST\n         1\n";
  std::string bottom, top;
  for (int j = 0; j < around; ++j) {
    std::snprintf(line, sizeof line, "%10d", j + 1);
    bottom += line;
    std::snprintf(line, sizeof line, "%10d", rows * around + j + 1);
    top += line;
    if (j % 8 == 7) bottom += "\n", top += "\n";
  }
  d += bottom + (around % 8 ? "\n" : "") + "*SET_NODE_LIST\n         2\n" + top + (around % 8 ? "\n" : "");
  d += "*BOUNDARY_SPC_SET\n         1         0         1         1         1         1         1         1\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n         2         3         0         1     -10.0\n";
  d += "*DEFINE_CURVE\n         1\n                 0.0                 1.0\n               100.0                 1.0\n";
  d += "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n         0\n\n\n*END\n";
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  double h = 0.68;
  long cycles = 400;
  int only_threads = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--size") h = std::atof(argv[i + 1]);
    else if (option == "--cycles") cycles = std::atol(argv[i + 1]);
    else if (option == "--threads") only_threads = std::atoi(argv[i + 1]);
  }
  keyword::Diagnostics d;
  keyword::ReadOptions options;
  options.keep_mesh_text = false;
  const keyword::Deck parsed = keyword::read_deck_text(deck(h), "/tmp/bench_shell_crush.k", d, options);
  keyword::Diagnostics md;
  const solver::Model model = solver::build_model(parsed, md);
  if (d.has_errors() || md.has_errors()) {
    for (const auto& x : md.all()) std::fprintf(stderr, "%s\n", keyword::to_string(x).c_str());
    return 1;
  }
  std::printf("bench_shell_crush: %zu shells, %zu nodes, NIP 5, contact on, %ld cycles per run\n", model.n_shells(),
              model.n_nodes(), cycles);
  if (const int failed = bench::print_thread_table(model, cycles, only_threads, model.n_shells(), true)) return failed;
  return 0;
}
