// Joints realised in a deck and written out: spot welds fused through the nugget, bolts meshed
// once per shape, the same bytes for the same input, failures reported beside the rest, and
// `check` finding a deck that moved since.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <fstream>
#include <map>
#include <numeric>
#include <algorithm>
#include <iterator>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "jointgen/assembly.hpp"
#include "jointgen/assembly_check.hpp"
#include "keyword/reader.hpp"

using namespace jointgen;
namespace fs = std::filesystem;

namespace {

using Point3 = std::array<double, 3>;
Point3 unmoved(const Point3& p) { return p; }

// Two 1 mm sheets of `size` x `size` mm in 2 mm shells, part 1 at z = 0 and part 2 at z = z2,
// each node at move(its position).
void write_plates(const fs::path& file, double z2, double size = 24.0, const std::function<Point3(const Point3&)>& move = unmoved) {
  std::ofstream f(file);
  const int n = static_cast<int>(std::lround(size / 2.0));
  f << "*KEYWORD\n*NODE\n";
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const Point3 x = move({2.0 * i, 2.0 * j, s * z2});
        f << fmt::format("{:8d}{:16.10g}{:16.10g}{:16.10g}\n", 1 + s * 10000 + j * (n + 1) + i, x[0], x[1], x[2]);
      }
  f << "*ELEMENT_SHELL\n";
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = 1 + s * 10000 + j * (n + 1) + i;
        f << fmt::format("{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}\n", 1 + s * 10000 + j * n + i, s + 1, a, a + 1, a + n + 2, a + n + 1);
      }
  f << "*PART\nsheet 1\n         1         1         1\n*PART\nsheet 2\n         2         1         1\n";
  f << "*SECTION_SHELL\n         1         2\n       1.0       1.0       1.0       1.0\n";
  f << "*MAT_PLASTIC_KINEMATIC\n         1  7.85e-03  210000.0       0.3     200.0   20000.0\n*END\n";
}

struct Workspace {
  fs::path dir;
  Workspace() {
    dir = fs::temp_directory_path() / ("jointgen_assembly_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Workspace() { fs::remove_all(dir); }
};

const database::JointDatabase& joint_database() {
  static const database::JointDatabase db = [] {
    std::vector<database::DatabaseProblem> problems;
    auto loaded = database::JointDatabase::load(database::JointDatabase::default_folder(), problems);
    EXPECT_TRUE(problems.empty());
    return loaded;
  }();
  return db;
}

keyword::Deck read(const fs::path& file) {
  keyword::Diagnostics d;
  keyword::Deck deck = keyword::read_deck(file, d);
  EXPECT_FALSE(d.has_errors()) << file;
  return deck;
}

// Realises `connections` in `deck_file`, writes `out`, returns the records.
std::vector<ConnectionRecord> realise(const fs::path& deck_file, const fs::path& out, const std::vector<Connection>& connections,
                                      std::size_t* meshed = nullptr, std::size_t* reused = nullptr, bool shared_meshes = false) {
  const keyword::Deck deck = read(deck_file);
  std::vector<std::string> problems;
  AssemblyOptions options;
  options.resolution = database::Resolution::coarse;
  options.shared_meshes = shared_meshes;
  Assembly assembly(deck, deck_file, joint_database(), options, out, problems);
  for (const Connection& c : connections) assembly.add(c);
  assembly.write();
  if (meshed) *meshed = assembly.meshes().meshed();
  if (reused) *reused = assembly.meshes().reused();
  return assembly.records();
}

Connection at(database::JointFamily family, std::string size, double x, double y, double z) {
  Connection c;
  c.family = family, c.size = std::move(size), c.at = {x, y, z};
  return c;
}

// The solids of the deck written, by part: node ids per element, and the deck's node positions.
struct Solids {
  std::map<std::int64_t, std::vector<std::array<std::int64_t, 8>>> by_part;
  std::map<std::int64_t, std::array<double, 3>> x;
};
Solids solids(const keyword::Deck& deck) {
  Solids s;
  const auto& m = deck.mesh();
  for (std::size_t n = 0; n < m.nodes.id.size(); ++n) s.x[m.nodes.id[n]] = {m.nodes.xyz[3 * n], m.nodes.xyz[3 * n + 1], m.nodes.xyz[3 * n + 2]};
  for (std::size_t e = 0; e < m.solids.id.size(); ++e) {
    std::array<std::int64_t, 8> hex;
    for (std::size_t k = 0; k < 8; ++k) hex[k] = m.solids.nodes[8 * e + k];
    s.by_part[m.solids.part[e]].push_back(hex);
  }
  return s;
}

// The nugget: the one part whose nodes all lie within `radius` of the axis through (cx, cy).
std::int64_t nugget_part(const Solids& s, double cx, double cy, double radius) {
  std::int64_t found = 0;
  int count = 0;
  for (const auto& [part, hexes] : s.by_part) {
    double r = 0.0;
    for (const auto& h : hexes)
      for (std::int64_t n : h) r = std::max(r, std::hypot(s.x.at(n)[0] - cx, s.x.at(n)[1] - cy));
    if (r < radius + 1e-6) found = part, ++count;
  }
  EXPECT_EQ(count, 1);
  return found;
}

// Elements sharing a node are connected; the number of connected pieces.
std::size_t pieces(const std::vector<std::array<std::int64_t, 8>>& hexes) {
  std::vector<std::size_t> parent(hexes.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<std::size_t(std::size_t)> root = [&](std::size_t k) { return parent[k] == k ? k : parent[k] = root(parent[k]); };
  std::map<std::int64_t, std::size_t> first;
  for (std::size_t e = 0; e < hexes.size(); ++e)
    for (std::int64_t n : hexes[e]) {
      auto [it, added] = first.emplace(n, e);
      if (!added) parent[root(e)] = root(it->second);
    }
  std::set<std::size_t> roots;
  for (std::size_t e = 0; e < hexes.size(); ++e) roots.insert(root(e));
  return roots.size();
}

double z_extent(const Solids& s, const std::vector<std::array<std::int64_t, 8>>& hexes, bool top) {
  double z = top ? -1e30 : 1e30;
  for (const auto& h : hexes)
    for (std::int64_t n : h) z = top ? std::max(z, s.x.at(n)[2]) : std::min(z, s.x.at(n)[2]);
  return z;
}

}  // namespace

// A 6 mm spot weld between touching sheets (mid-surfaces 1 mm apart, 1 mm thick): the nugget is
// one connected piece of hexahedra through both sheets, from the lower sheet's bottom (z = -0.5)
// to the upper one's top (z = 1.5), the two sheets' cores sharing their nodes at z = 0.5.
TEST(Assembly, SpotWeldNuggetIsFusedThroughBothSheets) {
  Workspace w;
  write_plates(w.dir / "plates.k", 1.0);
  const auto records = realise(w.dir / "plates.k", w.dir / "welded.k", {at(database::JointFamily::weld, "6", 12.0, 12.0, 0.5)});
  ASSERT_EQ(records[0].status, "realized") << records[0].detail;
  EXPECT_EQ(records[0].layers, (std::vector<std::int64_t>{1, 2}));
  const Solids s = solids(read(w.dir / "welded.k"));
  const auto& nugget = s.by_part.at(nugget_part(s, 12.0, 12.0, 3.0));
  EXPECT_EQ(pieces(nugget), 1u);
  EXPECT_NEAR(z_extent(s, nugget, false), -0.5, 1e-6);
  EXPECT_NEAR(z_extent(s, nugget, true), 1.5, 1e-6);
  // Three sheet parts per sheet (heat-affected, SPG, solid) plus the nugget: 7 parts. Outside the
  // nugget the two sheets share no node: their SPG rings must not be one body bonded across the
  // faying surface (z = 0.5).
  EXPECT_EQ(s.by_part.size(), 7u);
  const std::int64_t nugget_id = nugget_part(s, 12.0, 12.0, 3.0);
  std::set<std::int64_t> lower, upper;
  for (const auto& [part, hexes] : s.by_part) {
    if (part == nugget_id) continue;
    const bool below = z_extent(s, hexes, true) < 0.5 + 1e-6;
    for (const auto& h : hexes) (below ? lower : upper).insert(h.begin(), h.end());
  }
  std::vector<std::int64_t> shared;
  std::set_intersection(lower.begin(), lower.end(), upper.begin(), upper.end(), std::back_inserter(shared));
  EXPECT_FALSE(lower.empty());
  EXPECT_TRUE(shared.empty()) << shared.size() << " nodes shared by the two sheets' rings";
}

// The same weld between sheets 0.5 mm apart (z2 = 1.5): nugget hexahedra bridge the gap, so the
// nugget is still one piece, from -0.5 to 2.0.
TEST(Assembly, SpotWeldNuggetBridgesAGapBetweenTheSheets) {
  Workspace w;
  write_plates(w.dir / "plates.k", 1.5);
  const auto records = realise(w.dir / "plates.k", w.dir / "welded.k", {at(database::JointFamily::weld, "6", 12.0, 12.0, 0.75)});
  ASSERT_EQ(records[0].status, "realized") << records[0].detail;
  const Solids s = solids(read(w.dir / "welded.k"));
  const auto& nugget = s.by_part.at(nugget_part(s, 12.0, 12.0, 3.0));
  EXPECT_EQ(pieces(nugget), 1u);
  EXPECT_NEAR(z_extent(s, nugget, false), -0.5, 1e-6);
  EXPECT_NEAR(z_extent(s, nugget, true), 2.0, 1e-6);
}

// Four M6 bolts in 48 x 48 mm sheets: gmsh meshes the sheet's rings and the shank once (the two
// sheets have the same thickness), every other use comes from the cache (2 made, 10 reused); the
// ids of the joints follow each other above the deck's; a second run writes the same bytes.
TEST(Assembly, IdenticalBoltsAreMeshedOnceAndWrittenDeterministically) {
  Workspace w;
  write_plates(w.dir / "plates.k", 1.0, 48.0);
  std::vector<Connection> bolts;
  for (double x : {12.0, 36.0})
    for (double y : {12.0, 36.0}) bolts.push_back(at(database::JointFamily::bolt, "M6", x, y, 0.5));
  std::size_t meshed = 0, reused = 0;
  const auto records = realise(w.dir / "plates.k", w.dir / "a.k", bolts, &meshed, &reused);
  EXPECT_EQ(meshed, 2u);
  EXPECT_EQ(reused, 10u);
  for (std::size_t k = 0; k < records.size(); ++k) {
    EXPECT_EQ(records[k].status, "realized") << records[k].detail;
    EXPECT_EQ(records[k].id, static_cast<std::int64_t>(k + 1));
    EXPECT_GT(records[k].first_node, 10000 + 25 * 25) << "above the deck's node ids";
    if (k) {
      EXPECT_EQ(records[k].first_node, records[k - 1].last_node + 1);
    }
  }
  realise(w.dir / "plates.k", w.dir / "b.k", bolts);
  auto text = [](const fs::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
  };
  for (int id = 1; id <= 4; ++id) {
    const std::string name = "joint_" + std::to_string(id) + ".k";
    EXPECT_EQ(text(w.dir / "a.joints" / name), text(w.dir / "b.joints" / name)) << name;
  }
  std::string a = text(w.dir / "a.k"), b = text(w.dir / "b.k");
  for (std::size_t p; (p = b.find("b.joints")) != std::string::npos;) b.replace(p, 8, "a.joints");
  EXPECT_EQ(a, b);
}

// A connection with no flange pair under it fails and says why; the others are still written,
// and the report lists both; a taken id fails.
TEST(Assembly, FailedConnectionsAreReportedAndTheRestWritten) {
  Workspace w;
  write_plates(w.dir / "plates.k", 1.0);
  Connection outside = at(database::JointFamily::bolt, "M6", 100.0, 100.0, 0.5), good = at(database::JointFamily::bolt, "M6", 12.0, 12.0, 0.5);
  Connection twice = good;
  good.id = 7, twice.id = 7;
  const auto records = realise(w.dir / "plates.k", w.dir / "out.k", {outside, good, twice});
  EXPECT_EQ(records[0].status, "failed");
  EXPECT_FALSE(records[0].detail.empty());
  EXPECT_EQ(records[1].status, "realized");
  EXPECT_EQ(records[2].status, "failed");
  EXPECT_NE(records[2].detail.find("id 7 is taken"), std::string::npos) << records[2].detail;
  const ConnectionReport report = read_report_json(report_json_path(w.dir / "out.k"));
  EXPECT_EQ(report.count("realized"), 1u);
  EXPECT_EQ(report.count("failed"), 2u);
  EXPECT_TRUE(fs::exists(w.dir / "out.joints" / "joint_7.k"));
  EXPECT_FALSE(fs::exists(w.dir / "out.joints.tmp"));
}

// check: a freshly written deck holds; after the user's upper sheet moved 10 mm away, the joint no
// longer finds its two sheets and check says so.
TEST(Assembly, CheckFindsADeckThatMovedSince) {
  Workspace w;
  write_plates(w.dir / "plates.k", 1.0);
  realise(w.dir / "plates.k", w.dir / "out.k", {at(database::JointFamily::bolt, "M6", 12.0, 12.0, 0.5)});
  CheckResult fresh = check_assembly(w.dir / "out.k", joint_database());
  EXPECT_TRUE(fresh.input_errors.empty());
  EXPECT_TRUE(fresh.problems.empty()) << fresh.problems.front();
  EXPECT_EQ(fresh.joints_checked, 1u);
  write_plates(w.dir / "plates.k", 11.0);
  CheckResult moved = check_assembly(w.dir / "out.k", joint_database());
  ASSERT_EQ(moved.problems.size(), 1u);
  EXPECT_NE(moved.problems[0].find("bolt M6 1"), std::string::npos) << moved.problems[0];
}

// Shared meshes give the same model as joints written in full: in plates tilted off every axis
// (the joints' frames a general rotation), two M6 bolts, a screw and a weld written both ways
// and read back through *INCLUDE_TRANSFORM. The same node and solid ids, the same connectivity
// and parts (exactly), every node within 2e-6 mm (the 1e-6 mm within which two meshes are one,
// MeshLibrary::kSameNode: the bolts' sheets, found in a deck of 10 digits, differ by round-off;
// plus the layouts' rounding of their coordinates, 1e-7 mm at these 70 mm), the same other
// keywords; one mesh file for the two bolts, and `check` finds nothing wrong with either.
TEST(Assembly, SharedMeshesGiveTheSameModelAsJointsWrittenInFull) {
  Workspace w;
  // 35 degrees about (1, 2, 2) / 3, through (5, -3, 7).
  const double angle = 35.0 * 3.14159265358979323846 / 180.0, c = std::cos(angle), sn = std::sin(angle);
  const Point3 a{1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0};
  auto tilt = [&](const Point3& p) {
    const double dot = a[0] * p[0] + a[1] * p[1] + a[2] * p[2];
    const Point3 cross{a[1] * p[2] - a[2] * p[1], a[2] * p[0] - a[0] * p[2], a[0] * p[1] - a[1] * p[0]};
    Point3 x;
    for (std::size_t k = 0; k < 3; ++k) x[k] = p[k] * c + cross[k] * sn + a[k] * dot * (1.0 - c) + Point3{5.0, -3.0, 7.0}[k];
    return x;
  };
  write_plates(w.dir / "plates.k", 1.0, 48.0, tilt);
  auto joint = [&](database::JointFamily family, const char* size, double x, double y) {
    const Point3 p = tilt({x, y, 0.5});
    return at(family, size, p[0], p[1], p[2]);
  };
  const std::vector<Connection> joints{joint(database::JointFamily::bolt, "M6", 12.0, 12.0), joint(database::JointFamily::screw, "M5", 36.0, 12.0),
                                       joint(database::JointFamily::weld, "6", 12.0, 36.0), joint(database::JointFamily::bolt, "M6", 36.0, 36.0)};
  const auto full = realise(w.dir / "plates.k", w.dir / "full.k", joints);
  const auto shared = realise(w.dir / "plates.k", w.dir / "shared.k", joints, nullptr, nullptr, true);
  for (const auto& r : full) ASSERT_EQ(r.status, "realized") << r.detail;
  for (const auto& r : shared) ASSERT_EQ(r.status, "realized") << r.detail;
  EXPECT_EQ(shared[0].mesh, shared[3].mesh) << "the two bolts share their mesh";
  std::set<std::string> files;
  for (const auto& r : shared) files.insert(r.mesh);
  EXPECT_EQ(files.size(), 3u);
  EXPECT_TRUE(full[0].mesh.empty());

  const keyword::Deck a_deck = read(w.dir / "full.k"), b_deck = read(w.dir / "shared.k");
  const auto& am = a_deck.mesh();
  const auto& bm = b_deck.mesh();
  ASSERT_EQ(am.nodes.id.size(), bm.nodes.id.size());
  std::map<std::int64_t, std::size_t> b_node;
  for (std::size_t n = 0; n < bm.nodes.id.size(); ++n) b_node[bm.nodes.id[n]] = n;
  double worst = 0.0;
  for (std::size_t n = 0; n < am.nodes.id.size(); ++n) {
    const auto it = b_node.find(am.nodes.id[n]);
    ASSERT_NE(it, b_node.end()) << "node " << am.nodes.id[n];
    for (std::size_t k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(am.nodes.xyz[3 * n + k] - bm.nodes.xyz[3 * it->second + k]));
  }
  EXPECT_LT(worst, 2e-6);
  ASSERT_EQ(am.solids.id.size(), bm.solids.id.size());
  std::map<std::int64_t, std::pair<std::int64_t, std::vector<std::int64_t>>> a_solid, b_solid;
  for (std::size_t e = 0; e < am.solids.id.size(); ++e)
    a_solid[am.solids.id[e]] = {am.solids.part[e], {am.solids.nodes.begin() + 8 * e, am.solids.nodes.begin() + 8 * e + 8}};
  for (std::size_t e = 0; e < bm.solids.id.size(); ++e)
    b_solid[bm.solids.id[e]] = {bm.solids.part[e], {bm.solids.nodes.begin() + 8 * e, bm.solids.nodes.begin() + 8 * e + 8}};
  EXPECT_TRUE(a_solid == b_solid);
  auto keywords = [](const keyword::Deck& d) {
    std::multiset<std::string> names;
    for (const keyword::KeywordBlock& b : d.blocks())
      if (b.name != "DEFINE_TRANSFORMATION" && b.name != "INCLUDE_TRANSFORM" && b.name != "INCLUDE_PATH_RELATIVE" && b.name != "NODE" &&
          b.name != "ELEMENT_SOLID" && b.name != "KEYWORD" && b.name != "END" && b.name != "INCLUDE")
        names.insert(b.name);
    return names;
  };
  EXPECT_TRUE(keywords(a_deck) == keywords(b_deck));
  for (const char* out : {"full.k", "shared.k"}) {
    const CheckResult checked = check_assembly(w.dir / out, joint_database());
    EXPECT_TRUE(checked.input_errors.empty()) << out << ": " << checked.input_errors.front();
    EXPECT_TRUE(checked.problems.empty()) << out << ": " << checked.problems.front();
    EXPECT_EQ(checked.joints_checked, 4u);
  }
}
