#include "jointgen/ring_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <gmsh.h>

namespace jointgen {
namespace {

int layers(double length, double spacing) { return std::max(1, static_cast<int>(std::lround(length / spacing))); }

// gmsh is one global session: initialised for a call, finalised however the call ends.
struct Session {
  Session() {
    gmsh::initialize(0, nullptr, false);  // no arguments, no configuration files
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::model::add("joint disc");
  }
  ~Session() { gmsh::finalize(); }
};

// Six tetrahedra about the diagonal 0-6: positive for a hexahedron in *ELEMENT_SOLID order.
double signed_volume(const RingMesh& m, const std::array<int, 8>& hex) {
  auto x = [&](int k) { return m.nodes[static_cast<std::size_t>(hex[static_cast<std::size_t>(k)])]; };
  auto tet = [&](int a, int b, int c) {
    const auto p = x(0), q = x(a), r = x(b), s = x(c);
    const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]},
                 w[3] = {s[0] - p[0], s[1] - p[1], s[2] - p[2]};
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
  };
  return tet(1, 2, 6) + tet(2, 3, 6) + tet(3, 7, 6) + tet(7, 4, 6) + tet(4, 5, 6) + tet(5, 1, 6);
}

RingMesh mesh_disc_with_gmsh(const DiscSizes& s) {
  const std::size_t n = s.radii.size();
  bool increasing = n >= (s.core ? 1u : 2u) && s.radii[0] > 0.0;
  for (std::size_t i = 1; i < n; ++i) increasing = increasing && s.radii[i] > s.radii[i - 1];
  if (!increasing || !(s.thickness > 0.0 && s.spacing > 0.0))
    throw std::runtime_error("joint disc: needs increasing positive radii (two or more around a hole), a positive thickness and spacing");
  const int through = layers(s.thickness, s.spacing);
  const int quarter = std::max(2, layers(0.5 * M_PI * (s.round_radius > 0.0 ? s.round_radius : s.radii[0]), s.spacing));
  const double z0 = -0.5 * s.thickness;
  const Session session;
  namespace occ = gmsh::model::occ;
  const int centre = occ::addPoint(0.0, 0.0, z0);
  auto polar = [&](double r, int q) { return occ::addPoint(r * std::cos(0.5 * M_PI * q), r * std::sin(0.5 * M_PI * q), z0); };
  // Points at the four quarter angles of every radius; arcs between them; radial lines outwards.
  std::vector<std::array<int, 4>> point(n), arc(n), radial(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int q = 0; q < 4; ++q) point[i][static_cast<std::size_t>(q)] = polar(s.radii[i], q);
  std::map<int, int> points_on_curve;  // transfinite node count per curve
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t q = 0; q < 4; ++q) {
      arc[i][q] = occ::addCircleArc(point[i][q], centre, point[i][(q + 1) % 4]);
      points_on_curve[arc[i][q]] = quarter + 1;
      if (i + 1 < n) {
        radial[i][q] = occ::addLine(point[i][q], point[i + 1][q]);
        points_on_curve[radial[i][q]] = layers(s.radii[i + 1] - s.radii[i], s.spacing) + 1;
      }
    }
  std::vector<std::pair<int, int>> faces;  // (surface, ring)
  auto face = [&](std::vector<int> curves, int ring) { faces.emplace_back(occ::addPlaneSurface({occ::addCurveLoop(curves)}), ring); };
  const int first_ring = s.core ? 1 : 0;
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (std::size_t q = 0; q < 4; ++q)
      face({arc[i][q], radial[i][(q + 1) % 4], -arc[i + 1][q], -radial[i][q]}, first_ring + static_cast<int>(i));
  if (s.core) {
    // The butterfly: a square with its corners on the quarter lines at half the core's radius, and
    // four sectors between its edges and the core's circle.
    const double half = 0.5 * s.radii[0];
    std::array<int, 4> corner{}, edge{}, spoke{};
    for (int q = 0; q < 4; ++q) corner[static_cast<std::size_t>(q)] = polar(half, q);
    for (std::size_t q = 0; q < 4; ++q) {
      edge[q] = occ::addLine(corner[q], corner[(q + 1) % 4]);
      spoke[q] = occ::addLine(corner[q], point[0][q]);
      points_on_curve[edge[q]] = quarter + 1;
      points_on_curve[spoke[q]] = layers(s.radii[0] - half, s.spacing) + 1;
    }
    face({edge[0], edge[1], edge[2], edge[3]}, 0);
    for (std::size_t q = 0; q < 4; ++q) face({edge[q], spoke[(q + 1) % 4], -arc[0][q], -spoke[q]}, 0);
  }
  // Through the thickness, one face at a time (gmsh returns the top face, then the volume).
  std::map<int, int> ring_of_volume;
  for (const auto& [surface, ring] : faces) {
    gmsh::vectorpair out;
    occ::extrude({{2, surface}}, 0.0, 0.0, s.thickness, out, {through}, {}, true);
    if (out.size() < 2 || out[1].first != 3) throw std::runtime_error("joint disc: unexpected result of gmsh's extrude");
    ring_of_volume[out[1].second] = ring;
  }
  occ::synchronize();
  for (const auto& [curve, count] : points_on_curve) gmsh::model::mesh::setTransfiniteCurve(curve, count);
  for (const auto& [surface, ring] : faces) {
    gmsh::model::mesh::setTransfiniteSurface(surface);
    gmsh::model::mesh::setRecombine(2, surface);
  }
  gmsh::model::mesh::generate(3);
  gmsh::model::mesh::removeDuplicateNodes();
  // The hexahedra of each volume, and the nodes they use (not the arcs' centre point).
  std::vector<std::size_t> tags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(tags, coordinates, parametric);
  std::map<std::size_t, std::size_t> position;
  for (std::size_t k = 0; k < tags.size(); ++k) position[tags[k]] = k;
  RingMesh m;
  std::map<std::size_t, int> index;
  auto node = [&](std::size_t tag) {
    auto [it, added] = index.emplace(tag, static_cast<int>(m.nodes.size()));
    if (added) {
      const std::size_t k = position.at(tag);
      m.nodes.push_back({coordinates[3 * k], coordinates[3 * k + 1], coordinates[3 * k + 2]});
    }
    return it->second;
  };
  for (const auto& [volume, ring] : ring_of_volume) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elements, nodes;
    gmsh::model::mesh::getElements(types, elements, nodes, 3, volume);
    for (std::size_t t = 0; t < types.size(); ++t) {
      if (types[t] != 5) throw std::runtime_error("joint disc: gmsh made an element that is not a hexahedron (type " + std::to_string(types[t]) + ")");
      for (std::size_t e = 0; e < elements[t].size(); ++e) {
        std::array<int, 8> hex;
        for (std::size_t k = 0; k < 8; ++k) hex[k] = node(nodes[t][8 * e + k]);
        m.hexahedra.push_back(hex), m.ring.push_back(ring);
      }
    }
  }
  // Positive volume in *ELEMENT_SOLID order: gmsh's order is the same up to orientation.
  for (auto& hex : m.hexahedra)
    if (signed_volume(m, hex) < 0.0) std::swap(hex[1], hex[3]), std::swap(hex[5], hex[7]);
  return m;
}

}  // namespace

RingMesh mesh_disc(const DiscSizes& s) {
  try {
    return mesh_disc_with_gmsh(s);
  } catch (const std::string& message) {  // gmsh throws its errors as strings
    throw std::runtime_error("gmsh: " + message);
  }
}

}  // namespace jointgen
