// The meso rings of a sheet around a joint, meshed with gmsh: structured hexahedra, counted and
// weighed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "jointgen/ring_mesh.hpp"

using namespace jointgen;

namespace {
double hexahedron_volume(const RingMesh& m, std::size_t e) {
  auto x = [&](int k) { return m.nodes[static_cast<std::size_t>(m.hexahedra[e][static_cast<std::size_t>(k)])]; };
  auto tet = [&](int a, int b, int c) {
    const auto p = x(0), q = x(a), r = x(b), s = x(c);
    const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]},
                 w[3] = {s[0] - p[0], s[1] - p[1], s[2] - p[2]};
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
  };
  return tet(1, 2, 6) + tet(2, 3, 6) + tet(3, 7, 6) + tet(7, 4, 6) + tet(4, 5, 6) + tet(5, 1, 6);
}
}  // namespace

// The meso rings of one sheet: M6 bolt's hole (3.3 mm), SPG ring to 6.5 mm, solid ring to 9.5 mm,
// a 1 mm sheet at 0.5 mm spacing. Every element a hexahedron of positive volume; the counts of the
// structured rings; the volume that of the polygonal annulus the nodes span (the circles are
// chords between nodes): pi (R^2 - r^2) t sin(2 pi / n) n / (2 pi) for n elements round.
TEST(RingMesh, StructuredHexahedraInTwoRings) {
  DiscSizes sizes;
  sizes.radii = {3.3, 6.5, 9.5};
  sizes.thickness = 1.0, sizes.spacing = 0.5, sizes.round_radius = 6.5;
  const RingMesh m = mesh_disc(sizes);
  const int inner = 6, outer = 6, through = 2, round = 4 * 20;  // lround(3.2/0.5), lround(3/0.5), 1/0.5, 4 lround(pi 6.5 / 2 / 0.5)
  EXPECT_EQ(m.hexahedra.size(), static_cast<std::size_t>((inner + outer) * through * round));
  EXPECT_EQ(m.nodes.size(), static_cast<std::size_t>((inner + outer + 1) * (through + 1) * round));
  double volume[2] = {0.0, 0.0};
  for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
    const double v = hexahedron_volume(m, e);  // six tetrahedra about its diagonal 0-6
    EXPECT_GT(v, 0.0);
    volume[m.ring[e]] += v;
  }
  const double chord = std::sin(2.0 * M_PI / round) * round / (2.0 * M_PI);
  EXPECT_NEAR(volume[0], M_PI * (6.5 * 6.5 - 3.3 * 3.3) * 1.0 * chord, 1e-9);
  EXPECT_NEAR(volume[1], M_PI * (9.5 * 9.5 - 6.5 * 6.5) * 1.0 * chord, 1e-9);
}


// A weld's disc: the nugget core (a butterfly block) and three rings. Every element a hexahedron
// of positive volume; each ring's volume that of its polygonal annulus (n chords round), the core's
// that of the n-gon, since the square and its four sectors tile it exactly.
TEST(RingMesh, WeldDiscHasACoreBlockAndRings) {
  DiscSizes sizes;
  sizes.radii = {3.0, 4.0, 5.5, 8.0};
  sizes.core = true, sizes.thickness = 1.2, sizes.spacing = 0.4, sizes.round_radius = 5.5;
  const RingMesh m = mesh_disc(sizes);
  const int round = 4 * 22;  // 4 lround(pi 5.5 / 2 / 0.4)
  const double t = 1.2, polygon = std::sin(2.0 * M_PI / round) * round / 2.0;  // area of the n-gon over r^2
  double volume[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
    const double v = hexahedron_volume(m, e);
    ASSERT_GT(v, 0.0) << "hexahedron " << e;
    volume[m.ring[e]] += v;
  }
  EXPECT_NEAR(volume[0], polygon * 3.0 * 3.0 * t, 1e-9);
  EXPECT_NEAR(volume[1], polygon * (4.0 * 4.0 - 3.0 * 3.0) * t, 1e-9);
  EXPECT_NEAR(volume[2], polygon * (5.5 * 5.5 - 4.0 * 4.0) * t, 1e-9);
  EXPECT_NEAR(volume[3], polygon * (8.0 * 8.0 - 5.5 * 5.5) * t, 1e-9);
  // Structured: the rings' element counts, layers radially x round x through the thickness.
  std::size_t count[4] = {0, 0, 0, 0};
  for (int r : m.ring) ++count[r];
  EXPECT_EQ(count[1], static_cast<std::size_t>(3 * round * 3));  // lround(1/0.4) = lround(2.5) = 3 radially
  EXPECT_EQ(count[3], static_cast<std::size_t>(6 * round * 3));  // lround(2.5/0.4) = 6, lround(1.2/0.4) = 3
}

// Two discs of the same radii and spacing but different thickness have the same nodes in the
// plane: a weld's two sheets are fused node to node through the nugget.
TEST(RingMesh, DiscsOfTheSameRadiiMatchInThePlane) {
  DiscSizes a;
  a.radii = {2.5, 3.5, 6.0};
  a.core = true, a.thickness = 1.0, a.spacing = 0.5;
  DiscSizes b = a;
  b.thickness = 1.6;
  const RingMesh ma = mesh_disc(a), mb = mesh_disc(b);
  auto bottom = [](const RingMesh& m, double z) {
    std::vector<std::array<long, 2>> keys;
    for (const auto& p : m.nodes)
      if (std::fabs(p[2] - z) < 1e-9) keys.push_back({std::lround(p[0] * 1e6), std::lround(p[1] * 1e6)});
    std::sort(keys.begin(), keys.end());
    return keys;
  };
  const auto ka = bottom(ma, -0.5), kb = bottom(mb, -0.8);
  EXPECT_FALSE(ka.empty());
  EXPECT_EQ(ka, kb);
}
