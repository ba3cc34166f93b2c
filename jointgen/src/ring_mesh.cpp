#include "jointgen/ring_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <gmsh.h>

namespace jointgen {
namespace {

int layers(double length, double spacing) { return std::max(1, static_cast<int>(std::lround(length / spacing))); }

// gmsh is one global session: initialised for a call, finalised however the call ends.
struct Session {
  Session() {
    gmsh::initialize(0, nullptr, false);  // no arguments, no configuration files
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::model::add("joint ring");
  }
  ~Session() { gmsh::finalize(); }
};

}  // namespace

RingMesh mesh_rings(const RingSizes& s) {
  if (!(s.hole_radius > 0.0 && s.spg_radius > s.hole_radius && s.solid_radius > s.spg_radius && s.thickness > 0.0 && s.spacing > 0.0))
    throw std::runtime_error("joint rings: need 0 < hole radius < SPG radius < solid radius, and a positive thickness and spacing");
  const int inner = layers(s.spg_radius - s.hole_radius, s.spacing), outer = layers(s.solid_radius - s.spg_radius, s.spacing);
  const int through = layers(s.thickness, s.spacing);
  const int quarter = std::max(2, layers(0.5 * M_PI * s.spg_radius, s.spacing));  // elements per quarter turn
  const Session session;
  namespace occ = gmsh::model::occ;
  // Two radial lines at y = 0, the bottom of the sheet, with their element counts.
  gmsh::vectorpair start{{0, occ::addPoint(s.hole_radius, 0.0, -0.5 * s.thickness)}}, out;
  occ::extrude(start, s.spg_radius - s.hole_radius, 0.0, 0.0, out, {inner}, {}, true);
  const int spg_line = out[1].second;
  gmsh::vectorpair mid{out[0]};
  occ::extrude(mid, s.solid_radius - s.spg_radius, 0.0, 0.0, out, {outer}, {}, true);
  const int solid_line = out[1].second;
  // Through the thickness: the two radial-thickness faces.
  std::map<int, int> ring_of_surface;
  gmsh::vectorpair faces;
  for (const auto& [line, ring] : {std::pair{spg_line, 0}, std::pair{solid_line, 1}}) {
    occ::extrude({{1, line}}, 0.0, 0.0, s.thickness, out, {through}, {}, true);
    for (const auto& dt : out)
      if (dt.first == 2) faces.push_back(dt), ring_of_surface[dt.second] = ring;
  }
  // Four quarter turns about z, each from the faces the last one ended on.
  std::map<int, int> ring_of_volume;
  for (int q = 0; q < 4; ++q) {
    gmsh::vectorpair next;
    for (const auto& face : faces) {
      // gmsh returns the end face first, then the volume, then the sides.
      occ::revolve({face}, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5 * M_PI, out, {quarter}, {}, true);
      if (out.size() < 2 || out[0].first != 2 || out[1].first != 3) throw std::runtime_error("joint rings: unexpected result of gmsh's revolve");
      next.push_back(out[0]), ring_of_surface[out[0].second] = ring_of_surface[face.second];
      ring_of_volume[out[1].second] = ring_of_surface[face.second];
    }
    faces = next;
  }
  occ::synchronize();
  gmsh::model::mesh::generate(3);
  gmsh::model::mesh::removeDuplicateNodes();
  // Nodes, then the hexahedra of each volume.
  std::vector<std::size_t> tags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(tags, coordinates, parametric);
  RingMesh m;
  std::map<std::size_t, int> index;
  for (std::size_t k = 0; k < tags.size(); ++k) {
    index[tags[k]] = static_cast<int>(m.nodes.size());
    m.nodes.push_back({coordinates[3 * k], coordinates[3 * k + 1], coordinates[3 * k + 2]});
  }
  for (const auto& [volume, ring] : ring_of_volume) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elements, nodes;
    gmsh::model::mesh::getElements(types, elements, nodes, 3, volume);
    for (std::size_t t = 0; t < types.size(); ++t) {
      if (types[t] != 5) throw std::runtime_error("joint rings: gmsh made an element that is not a hexahedron (type " + std::to_string(types[t]) + ")");
      for (std::size_t e = 0; e < elements[t].size(); ++e) {
        std::array<int, 8> hex;
        for (std::size_t k = 0; k < 8; ++k) hex[k] = index.at(nodes[t][8 * e + k]);
        m.hexahedra.push_back(hex), m.ring.push_back(ring);
      }
    }
  }
  // Positive volume in *ELEMENT_SOLID order: gmsh's order is the same up to orientation.
  for (auto& hex : m.hexahedra) {
    auto at = [&](int k) { return m.nodes[static_cast<std::size_t>(hex[static_cast<std::size_t>(k)])]; };
    auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
    const auto a = sub(at(1), at(0)), b = sub(at(3), at(0)), c = sub(at(4), at(0));
    const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    if (det < 0.0) std::swap(hex[1], hex[3]), std::swap(hex[5], hex[7]);
  }
  return m;
}

}  // namespace jointgen
