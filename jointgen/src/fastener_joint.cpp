#include "jointgen/fastener_joint.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "jointgen/ring_mesh.hpp"

namespace jointgen {
namespace {

using Vec = std::array<double, 3>;

Vec add(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec scale(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
Vec cross(const Vec& a, const Vec& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
Vec unit(const Vec& a) { return scale(1.0 / std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), a); }

std::string fields(const char* format, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, values...);
  return buffer;
}
std::string line(const char* format, auto... values) { return fields(format, values...) + "\n"; }
std::string ids(const std::vector<std::int64_t>& list) {  // eight per card
  std::string out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    out += fields("%10lld", static_cast<long long>(list[k]));
    if (k % 8 == 7 || k + 1 == list.size()) out += "\n";
  }
  return out;
}

// A ring mesh written at `origin` in the frame (u, v, axis): its nodes and hexahedra, the
// elements of ring 0 to `part0` and of ring 1 to `part1`. Returns the node ids by mesh index.
std::vector<std::int64_t> write_rings(const RingMesh& m, const Vec& origin, const Vec& u, const Vec& v, const Vec& axis,
                                      std::int64_t part0, std::int64_t part1, FreeIds& free, std::string& nodes, std::string& elements) {
  std::vector<std::int64_t> id(m.nodes.size());
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const auto& p = m.nodes[k];
    const Vec x = add(origin, add(scale(p[0], u), add(scale(p[1], v), scale(p[2], axis))));
    id[k] = free.node++;
    nodes += line("%8lld%16.9g%16.9g%16.9g", static_cast<long long>(id[k]), x[0], x[1], x[2]);
  }
  for (std::size_t e = 0; e < m.hexahedra.size(); ++e) {
    elements += fields("%8lld%8lld", static_cast<long long>(free.element++), static_cast<long long>(m.ring[e] == 0 ? part0 : part1));
    for (int n : m.hexahedra[e]) elements += fields("%8lld", static_cast<long long>(id[static_cast<std::size_t>(n)]));
    elements += "\n";
  }
  return id;
}

}  // namespace

FastenerJoint realise_fastener(const database::JointEntry& entry, const std::vector<FlangeLayer>& layers, double spacing,
                               const std::map<std::int64_t, std::int64_t>& material_of_part, std::int64_t id, FreeIds& free) {
  if (!entry.fastener || layers.size() < 2) throw std::logic_error("realise_fastener: needs a fastener entry and two layers or more");
  const database::Fastener& f = *entry.fastener;
  const database::Patch& patch = entry.patch;
  FastenerJoint joint;
  // The joint's frame: the mean of the layers' normals, and two directions across it.
  Vec axis{0.0, 0.0, 0.0};
  for (const FlangeLayer& l : layers) axis = add(axis, l.normal);
  axis = unit(axis);
  const Vec u = unit(std::fabs(axis[0]) < 0.9 ? cross(axis, Vec{1.0, 0.0, 0.0}) : cross(axis, Vec{0.0, 1.0, 0.0}));
  const Vec v = cross(axis, u);
  const double hole = 0.5 * f.hole_diameter;
  std::string nodes = "*NODE\n", elements = "*ELEMENT_SOLID\n", parts, sets;
  const std::int64_t spg_section = free.section++, solid_section = free.section++, rigid_material = free.material++;
  const std::int64_t bolt_part = free.part++;
  std::vector<std::int64_t> meso_parts{bolt_part}, hole_nodes;
  const std::string title = entry.name() + " joint " + std::to_string(id);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const FlangeLayer& layer = layers[k];
    auto mid = material_of_part.find(layer.part);
    if (mid == material_of_part.end()) throw std::runtime_error("shell part " + std::to_string(layer.part) + " has no *PART with a material");
    const std::int64_t spg_part = free.part++, solid_part = free.part++;
    meso_parts.push_back(spg_part), meso_parts.push_back(solid_part);
    parts += "*PART\n" + title + ", sheet " + std::to_string(k + 1) + " (part " + std::to_string(layer.part) + "), MC-SPG ring\n" +
             line("%10lld%10lld%10lld", static_cast<long long>(spg_part), static_cast<long long>(spg_section), static_cast<long long>(mid->second));
    parts += "*PART\n" + title + ", sheet " + std::to_string(k + 1) + ", solid ring\n" +
             line("%10lld%10lld%10lld", static_cast<long long>(solid_part), static_cast<long long>(solid_section), static_cast<long long>(mid->second));
    const RingMesh rings = mesh_rings({hole, patch.spg_radius, patch.solid_radius, layer.thickness, spacing});
    const std::vector<std::int64_t> id_of = write_rings(rings, layer.point, u, v, axis, spg_part, solid_part, free, nodes, elements);
    joint.nodes += rings.nodes.size(), joint.hexahedra += rings.hexahedra.size();
    // The hole's surface, tied to the shank; the outer band, coupled to this sheet's shells.
    std::vector<std::int64_t> band;
    for (std::size_t n = 0; n < rings.nodes.size(); ++n) {
      const double r = std::hypot(rings.nodes[n][0], rings.nodes[n][1]);
      if (r < hole + 1e-6 * hole) hole_nodes.push_back(id_of[n]);
      if (r > patch.solid_radius - patch.coupling_band - 1e-6 * patch.solid_radius) band.push_back(id_of[n]);
    }
    joint.coupling_points += band.size();
    const std::int64_t band_set = free.set++, host_set = free.set++;
    sets += "*SET_NODE_LIST\n" + line("%10lld", static_cast<long long>(band_set)) + ids(band);
    sets += "*SET_PART_LIST\n" + line("%10lld", static_cast<long long>(host_set)) + ids({layer.part});
    sets += "$      CID       DID      SSID      NSID       TOL      IROT      ITHK\n*TWOSCALE_COUPLING_SHELL\n" +
            line("%10lld%10lld%10lld%10lld%10.4g%10d%10d", static_cast<long long>(100 * id + static_cast<std::int64_t>(k) + 1),
                 static_cast<long long>(id), static_cast<long long>(host_set), static_cast<long long>(band_set), 0.0, 1, 1);
  }
  // The rigid shank through all sheets, from the lowest sheet's bottom to the highest's top.
  const double bottom = layers.front().distance - 0.5 * layers.front().thickness, top = layers.back().distance + 0.5 * layers.back().thickness;
  const Vec centre = add(layers.front().point, scale(0.5 * (top + bottom) - layers.front().distance, axis));
  const RingMesh shank = mesh_rings({0.4 * hole, 0.7 * hole, hole, top - bottom, spacing});
  write_rings(shank, centre, u, v, axis, bolt_part, bolt_part, free, nodes, elements);
  joint.nodes += shank.nodes.size(), joint.hexahedra += shank.hexahedra.size();
  parts += "*PART\n" + title + ", rigid " + std::string(database::to_string(entry.family)) + "\n" +
           line("%10lld%10lld%10lld", static_cast<long long>(bolt_part), static_cast<long long>(solid_section), static_cast<long long>(rigid_material));
  std::string text = "$ " + title + " (" + entry.description + ")\n" + nodes + elements + parts;
  text += "*SECTION_SOLID_SPG\n" + line("%10lld%10d", static_cast<long long>(spg_section), 47) +
          "$       DX        DY        DZ   ISPLINE    KERNEL         -    SMSTEP\n" +
          line("%10.4g%10.4g%10.4g%10d%10d%10.4g%10d", entry.spg.dx, entry.spg.dx, entry.spg.dx, 0, entry.spg.kernel, 0.0, 15) +
          "$     IDAM        FS   STRETCH       ITB\n" + line("%10d%10.4g%10.4g%10d", 1, entry.spg.fs, 0.0, 3);
  text += "*SECTION_SOLID\n" + line("%10lld%10d", static_cast<long long>(solid_section), 1);
  // A rigid fastener: its density gives the mass; E and nu only its contact stiffness.
  text += "*MAT_RIGID\n" + line("%10lld%10.4g%10.6g%10.4g", static_cast<long long>(rigid_material), f.density, 210000.0, 0.3);
  const std::int64_t hole_set = free.set++, domain_parts = free.set++;
  text += "*SET_NODE_LIST\n" + line("%10lld", static_cast<long long>(hole_set)) + ids(hole_nodes);
  text += "*CONSTRAINED_EXTRA_NODES_SET\n" + line("%10lld%10lld", static_cast<long long>(bolt_part), static_cast<long long>(hole_set));
  text += "*SET_PART_LIST\n" + line("%10lld", static_cast<long long>(domain_parts)) + ids(meso_parts);
  text += "$      DID      PSID\n*TWOSCALE_MESO_DOMAIN\n" + line("%10lld%10lld", static_cast<long long>(id), static_cast<long long>(domain_parts));
  text += sets;
  joint.keywords = text;
  ++free.domain;
  return joint;
}

}  // namespace jointgen
