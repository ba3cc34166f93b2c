#pragma once
// The deck and the command line the meso-scale benchmarks share: a steel block of n x n x n
// elements of 1 mm (MAT_024, 250 MPa yield) compressed at 10 mm/ms from its top face, the bottom
// face fixed. `section` is the part's section card(s), SECID 1: *SECTION_SOLID for hexahedra,
// *SECTION_SOLID_SPG for particles.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "keyword/reader.hpp"
#include "solver/model_builder.hpp"

namespace bench {

inline std::string compressed_block_deck(int n, const std::string& section) {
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
  d += "*PART\nblock\n         1         1         1\n" + section;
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

struct BlockOptions {
  int n = 0, only_threads = 0;
  long cycles = 0;
};

/// --n N --cycles C --threads T, over the defaults given.
inline BlockOptions block_options(int argc, char** argv, BlockOptions defaults) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--n") defaults.n = std::atoi(argv[i + 1]);
    else if (option == "--cycles") defaults.cycles = std::atol(argv[i + 1]);
    else if (option == "--threads") defaults.only_threads = std::atoi(argv[i + 1]);
  }
  return defaults;
}

/// The model of `deck`, or none (the problems printed) when it does not build.
inline bool build_block(const std::string& deck, solver::Model& model) {
  keyword::Diagnostics d;
  keyword::ReadOptions options;
  options.keep_mesh_text = false;
  const keyword::Deck parsed = keyword::read_deck_text(deck, "compressed_block.k", d, options);
  model = solver::build_model(parsed, d);
  if (!d.has_errors()) return true;
  for (const auto& x : d.all()) std::fprintf(stderr, "%s\n", keyword::to_string(x).c_str());
  return false;
}

}  // namespace bench
