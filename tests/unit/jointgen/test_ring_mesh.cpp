// The meso rings of a sheet around a joint, meshed with gmsh: structured hexahedra, counted and
// weighed.

#include <gtest/gtest.h>

#include <cmath>

#include "jointgen/ring_mesh.hpp"

using namespace jointgen;

// The meso rings of one sheet: M6 bolt's hole (3.3 mm), SPG ring to 6.5 mm, solid ring to 9.5 mm,
// a 1 mm sheet at 0.5 mm spacing. Every element a hexahedron of positive volume; the counts of the
// structured rings; the volume that of the polygonal annulus the nodes span (the circles are
// chords between nodes): pi (R^2 - r^2) t sin(2 pi / n) n / (2 pi) for n elements round.
TEST(RingMesh, StructuredHexahedraInTwoRings) {
  RingSizes sizes;
  sizes.hole_radius = 3.3, sizes.spg_radius = 6.5, sizes.solid_radius = 9.5, sizes.thickness = 1.0, sizes.spacing = 0.5;
  const RingMesh m = mesh_rings(sizes);
  const int inner = 6, outer = 6, through = 2, round = 4 * 20;  // lround(3.2/0.5), lround(3/0.5), 1/0.5, 4 lround(pi 6.5 / 2 / 0.5)
  EXPECT_EQ(m.hexahedra.size(), static_cast<std::size_t>((inner + outer) * through * round));
  EXPECT_EQ(m.nodes.size(), static_cast<std::size_t>((inner + outer + 1) * (through + 1) * round));
  double volume[2] = {0.0, 0.0};
  for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
    // Volume of a hexahedron as six tetrahedra about its diagonal 0-6.
    auto x = [&](int k) { return m.nodes[static_cast<std::size_t>(m.hexahedra[e][static_cast<std::size_t>(k)])]; };
    auto tet = [&](int a, int b, int c) {
      const auto p = x(0), q = x(a), r = x(b), s = x(c);
      const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]},
                   w[3] = {s[0] - p[0], s[1] - p[1], s[2] - p[2]};
      return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
    };
    const double v = tet(1, 2, 6) + tet(2, 3, 6) + tet(3, 7, 6) + tet(7, 4, 6) + tet(4, 5, 6) + tet(5, 1, 6);
    EXPECT_GT(v, 0.0);
    volume[m.ring[e]] += v;
  }
  const double chord = std::sin(2.0 * M_PI / round) * round / (2.0 * M_PI);
  EXPECT_NEAR(volume[0], M_PI * (6.5 * 6.5 - 3.3 * 3.3) * 1.0 * chord, 1e-9);
  EXPECT_NEAR(volume[1], M_PI * (9.5 * 9.5 - 6.5 * 6.5) * 1.0 * chord, 1e-9);
}
