// bench_jointgen: how long jointgen takes to realise many bolts in a big shell deck, and the memory.
//
// Writes (into a temporary folder, or --dir) two overlapping plates of --shells shells in all
// (2.5 mm quads, 1 mm sheets, mid-surfaces 1 mm apart: 200,000 by default, two 316 x 316 grids)
// and realises --bolts M6 bolts on a 24 mm grid over the overlap (1,000 by default) at
// --resolution (coarse by default), through the same path as `jointgen import`: read the deck,
// build the flange search, realise each bolt, write OUT; with --shared-meshes each distinct joint
// mesh is written once and every bolt includes it through *INCLUDE_TRANSFORM. Then reads OUT back
// as the solver does (every include followed, transformed, no mesh text kept). Prints the time of
// each phase, the cost per bolt, the meshes made and reused, the bytes written and the peak
// resident memory (VmHWM), and checks that every bolt was realised with its two sheets and that
// the deck read back holds their nodes (exit 1 otherwise).
//
//   bench_jointgen [--shells N] [--bolts B] [--resolution coarse|medium|fine] [--shared-meshes] [--dir DIR] [--keep-files]
//
// The ctests `bench_jointgen_smoke(_shared)` run 2,000 shells and 4 bolts so that the checks run on every push.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "database/joint_database.hpp"
#include "jointgen/assembly.hpp"
#include "keyword/reader.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

long peak_resident_kib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

std::uintmax_t bytes_under(const fs::path& p) {
  std::uintmax_t sum = 0;
  if (fs::is_regular_file(p)) return fs::file_size(p);
  for (const auto& e : fs::recursive_directory_iterator(p))
    if (e.is_regular_file()) sum += e.file_size();
  return sum;
}

// Two square plates of n x n shells (h = 2.5 mm), the upper shifted by one shell in x and y.
void write_plates(const fs::path& file, int n) {
  std::string text = "*KEYWORD\n*NODE\n";
  const double h = 2.5;
  auto node = [&](int s, int i, int j) { return 1 + s * (n + 1) * (n + 1) + j * (n + 1) + i; };
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) fmt::format_to(std::back_inserter(text), "{:8d}{:16.8g}{:16.8g}{:16.8g}\n", node(s, i, j), (i + s) * h, (j + s) * h, 1.0 * s);
  text += "*ELEMENT_SHELL\n";
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        fmt::format_to(std::back_inserter(text), "{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}\n", 1 + s * n * n + j * n + i, s + 1, node(s, i, j), node(s, i + 1, j),
                       node(s, i + 1, j + 1), node(s, i, j + 1));
  text += "*PART\nlower plate\n         1         1         1\n*PART\nupper plate\n         2         1         1\n";
  text += "*SECTION_SHELL\n         1         2\n       1.0       1.0       1.0       1.0\n";
  text += "*MAT_PLASTIC_KINEMATIC\n         1  7.85e-03  210000.0       0.3     200.0   20000.0\n*END\n";
  std::ofstream(file) << text;
}

}  // namespace

int main(int argc, char** argv) {
  long shells = 200000, bolts = 1000;
  std::string resolution_name = "coarse";
  fs::path dir;
  bool keep = false, shared = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const char* next = a + 1 < argc ? argv[a + 1] : nullptr;
    if (arg == "--shells" && next) shells = std::atol(argv[++a]);
    else if (arg == "--bolts" && next) bolts = std::atol(argv[++a]);
    else if (arg == "--resolution" && next) resolution_name = argv[++a];
    else if (arg == "--dir" && next) dir = argv[++a];
    else if (arg == "--keep-files") keep = true;
    else if (arg == "--shared-meshes") shared = true;
    else {
      std::fprintf(stderr, "usage: bench_jointgen [--shells N] [--bolts B] [--resolution coarse|medium|fine] [--shared-meshes] [--dir DIR] "
                           "[--keep-files]\n");
      return 2;
    }
  }
  const auto resolution = database::resolution_from_string(resolution_name);
  const int n = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(shells) / 2.0)));
  const int per_row = static_cast<int>(std::floor((n - 1) * 2.5 - 2.0 * 12.0) / 24.0) + 1;  // bolts 24 mm apart, 12 mm from the edges
  if (!resolution || n < 10 || bolts < 1 || static_cast<long>(per_row) * per_row < bolts) {
    std::fprintf(stderr, "bench_jointgen: %ld bolts do not fit in %ld shells on a 24 mm grid (or a bad option)\n", bolts, shells);
    return 2;
  }
  if (dir.empty()) dir = fs::temp_directory_path() / ("bench_jointgen_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path deck_file = dir / "plates.k", out = dir / "bolted.k";
  write_plates(deck_file, n);

  std::vector<database::DatabaseProblem> problems;
  const database::JointDatabase joints = database::JointDatabase::load(database::JointDatabase::default_folder(), problems);
  const auto t0 = Clock::now();
  keyword::Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck(deck_file, diagnostics);
  const double read = seconds_since(t0);
  const auto t1 = Clock::now();
  jointgen::AssemblyOptions options;
  options.resolution = *resolution;
  options.shared_meshes = shared;
  std::vector<std::string> shell_problems;
  jointgen::Assembly assembly(deck, deck_file, joints, options, out, shell_problems);
  const double search = seconds_since(t1);
  const auto t2 = Clock::now();
  long realized = 0;
  for (long b = 0; b < bolts; ++b) {
    jointgen::Connection c;
    c.family = database::JointFamily::bolt, c.size = "M6";
    c.at = {3.5 + 12.0 + 24.0 * static_cast<double>(b % per_row), 3.5 + 12.0 + 24.0 * static_cast<double>(b / per_row), 0.5};
    const jointgen::ConnectionRecord& r = assembly.add(c);
    realized += r.status == "realized" && r.layers == std::vector<std::int64_t>{1, 2};
    if (r.status != "realized") std::fprintf(stderr, "bolt %ld: %s\n", b + 1, r.detail.c_str());
  }
  const double realise = seconds_since(t2);
  const auto t3 = Clock::now();
  assembly.write();
  const double write = seconds_since(t3), total = seconds_since(t0);
  const std::uintmax_t bytes = bytes_under(out) + bytes_under(dir / "bolted.joints");
  const long peak = peak_resident_kib();  // before the read back, which holds the whole model
  const auto t4 = Clock::now();
  keyword::Diagnostics read_back_diagnostics;
  keyword::ReadOptions as_the_solver;
  as_the_solver.keep_mesh_text = false;
  const keyword::Deck joined = keyword::read_deck(out, read_back_diagnostics, as_the_solver);
  const double read_back = seconds_since(t4);
  const std::size_t joint_nodes = joined.mesh().nodes.id.size() - deck.mesh().nodes.id.size();
  const bool read_ok = !read_back_diagnostics.has_errors() && joined.mesh().solids.id.size() > 0;
  std::printf("bench_jointgen: %zu shells, %ld M6 bolts (%s, %g mm%s), %ld realized\n", deck.mesh().shells.id.size(), bolts, resolution_name.c_str(),
              joints.find(database::JointFamily::bolt, "M6")->spacing_at(*resolution), shared ? ", shared meshes" : "", realized);
  std::printf("  read deck %.3f s, flange search set-up %.3f s, realise %.3f s (%.2f ms per bolt), write %.3f s; total %.3f s\n", read, search, realise,
              1e3 * realise / static_cast<double>(bolts), write, total);
  std::printf("  gmsh meshes made %zu, reused %zu; mesh files %zu; written %.1f MB; peak resident memory %.0f MB\n", assembly.meshes().meshed(),
              assembly.meshes().reused(), assembly.mesh_files(), static_cast<double>(bytes) / 1e6, static_cast<double>(peak) / 1024.0);
  std::printf("  read back as the solver reads it: %.3f s, %zu joint nodes, %zu solids%s\n", read_back, joint_nodes, joined.mesh().solids.id.size(),
              read_ok ? "" : " (ERRORS)");
  for (const auto& d : read_back_diagnostics.all())
    if (d.severity == keyword::Severity::error) std::fprintf(stderr, "%s\n", keyword::to_string(d).c_str());
  if (!keep) fs::remove_all(dir);
  return realized == bolts && read_ok ? 0 : 1;
}
