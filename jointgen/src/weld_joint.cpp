#include "jointgen/weld_joint.hpp"

#include <cmath>
#include <stdexcept>

#include "joint_writer.hpp"

namespace jointgen {
namespace {

// Where a node lies in the plane of the disc, to the micrometre: the key that matches the two
// sheets' nodes (their discs have the same in-plane mesh).
std::pair<long, long> in_plane(const std::array<double, 3>& p) { return {std::lround(p[0] * 1e6), std::lround(p[1] * 1e6)}; }

}  // namespace

JointKeywords realise_weld(const database::JointEntry& entry, const std::vector<FlangeLayer>& layers, double spacing,
                           const std::map<std::int64_t, std::int64_t>& material_of_part, std::int64_t id, FreeIds& ids, MeshCache& meshes) {
  if (!entry.weld || !entry.material || layers.size() != 2) throw std::logic_error("realise_weld: needs a weld entry with its material and two layers");
  const database::Weld& weld = *entry.weld;
  const database::Material& nugget_material = *entry.material;
  const double nugget = 0.5 * weld.nugget_diameter, haz = nugget + weld.haz_width;
  const database::Patch& patch = entry.patch;
  if (!(haz < patch.spg_radius)) throw std::runtime_error(entry.name() + ": the heat-affected ring must end inside the SPG radius");
  // The gap between the first sheet's face and the second's, along the axis.
  const double gap = (layers[1].distance - 0.5 * layers[1].thickness) - (layers[0].distance + 0.5 * layers[0].thickness);
  if (gap < -0.25 * spacing)
    throw std::runtime_error("the sheets of parts " + std::to_string(layers[0].part) + " and " + std::to_string(layers[1].part) + " overlap by " +
                             std::to_string(-gap) + " mm: their shells are closer than half their thicknesses");
  JointKeywords joint;
  joint.first = ids;
  const JointFrame frame = JointFrame::of_layers(layers);
  JointWriter w(ids);
  const std::string title = entry.name() + " joint " + std::to_string(id);
  w.comment(title + " (" + entry.description + ")");
  const std::int64_t spg_section = w.spg_section(entry.spg, entry.spg.fs);
  const std::int64_t haz_section = w.spg_section(entry.spg, entry.spg.fs * weld.haz_failure_factor);
  const std::int64_t solid_section = w.solid_section();
  // The nugget is MC-SPG too, one part through both sheets: it can fail at the faying surface
  // (interfacial failure, bonds across it break at the nugget's FS) while the heat-affected rings
  // can tear around it (pull-out, at FS times the HAZ factor); the loading decides which first.
  const std::int64_t nugget_section = w.spg_section(entry.spg, weld.nugget_fs > 0.0 ? weld.nugget_fs : entry.spg.fs);
  const std::int64_t nugget_mid = w.material(nugget_material), nugget_part = ids.part++;
  w.part(nugget_part, title + ", nugget (MC-SPG)", nugget_section, nugget_mid);
  std::vector<std::int64_t> meso_parts{nugget_part};
  std::vector<std::vector<std::int64_t>> sheet_parts;  // the nugget in neither: it is both sheets
  std::vector<JointWriter::Band> bands;
  // The first sheet's top core face (its node ids by in-plane position), the quads on it, and
  // the second sheet's disc with its bottom core face taken from there (fused) or bridged.
  std::map<std::pair<long, long>, std::int64_t> first_top;
  std::vector<std::array<std::pair<long, long>, 4>> top_quads;
  const std::size_t bridge_layers = gap < 0.25 * spacing ? 0 : static_cast<std::size_t>(std::max(1L, std::lround(gap / spacing)));
  for (std::size_t k = 0; k < 2; ++k) {
    const FlangeLayer& layer = layers[k];
    auto mid = material_of_part.find(layer.part);
    if (mid == material_of_part.end()) throw std::runtime_error("shell part " + std::to_string(layer.part) + " has no *PART with a material");
    const std::int64_t haz_part = ids.part++, spg_part = ids.part++, solid_part = ids.part++;
    meso_parts.insert(meso_parts.end(), {haz_part, spg_part, solid_part});
    sheet_parts.push_back({haz_part, spg_part, solid_part});
    const std::string sheet = title + ", sheet " + std::to_string(k + 1) + " (part " + std::to_string(layer.part) + ")";
    w.part(haz_part, sheet + ", heat-affected ring (MC-SPG)", haz_section, mid->second);
    w.part(spg_part, sheet + ", MC-SPG ring", spg_section, mid->second);
    w.part(solid_part, sheet + ", solid ring", solid_section, mid->second);
    const RingMesh& disc = meshes.disc({{nugget, haz, patch.spg_radius, patch.solid_radius}, true, layer.thickness, spacing, patch.spg_radius});
    const double z = layer.distance - layers[0].distance, half = 0.5 * layer.thickness, tol = 1e-6 * patch.solid_radius;
    // Node ids: new ones, except the second sheet's bottom core face when fused to the first's top.
    std::vector<std::int64_t> id_of(disc.nodes.size());
    for (std::size_t n = 0; n < disc.nodes.size(); ++n) {
      const auto& p = disc.nodes[n];
      // Fused inside the nugget only: its rim stays each sheet's own, so that the sheets' SPG
      // rings share no node (they would be one SPG body bonded across the faying surface).
      const double r = std::hypot(p[0], p[1]);
      const bool core = r < nugget + tol, inside = r < nugget - tol;
      const auto fused = first_top.find(in_plane(p));
      if (k == 1 && bridge_layers == 0 && inside && p[2] < -half + tol) {
        if (fused == first_top.end()) throw std::runtime_error("weld: the sheets' nugget meshes do not match in the plane");
        id_of[n] = fused->second;
      } else {
        id_of[n] = w.node({p[0], p[1], p[2] + z});
      }
      if (k == 0 && core && p[2] > half - tol) first_top[in_plane(p)] = id_of[n];
    }
    const std::vector<std::int64_t> part_of_ring{nugget_part, haz_part, spg_part, solid_part};
    std::map<std::pair<long, long>, std::int64_t> second_bottom;
    for (std::size_t e = 0; e < disc.hexahedra.size(); ++e) {
      std::array<std::int64_t, 8> n;
      for (std::size_t c = 0; c < 8; ++c) n[c] = id_of[static_cast<std::size_t>(disc.hexahedra[e][c])];
      w.hexahedron(part_of_ring[static_cast<std::size_t>(disc.ring[e])], n);
      const auto& hex = disc.hexahedra[e];
      if (k == 0 && disc.ring[e] == 0 && disc.nodes[static_cast<std::size_t>(hex[4])][2] > half - tol)
        top_quads.push_back({in_plane(disc.nodes[static_cast<std::size_t>(hex[4])]), in_plane(disc.nodes[static_cast<std::size_t>(hex[5])]),
                             in_plane(disc.nodes[static_cast<std::size_t>(hex[6])]), in_plane(disc.nodes[static_cast<std::size_t>(hex[7])])});
    }
    if (k == 1 && bridge_layers > 0) {
      // Nugget hexahedra across the gap, layer by layer from the first sheet's top to the second's bottom.
      for (std::size_t n = 0; n < disc.nodes.size(); ++n) {
        const auto& p = disc.nodes[n];
        if (std::hypot(p[0], p[1]) < nugget + tol && p[2] < -half + tol) second_bottom[in_plane(p)] = id_of[n];
      }
      const double z_from = 0.5 * layers[0].thickness, z_to = z - half;
      std::map<std::pair<long, long>, std::int64_t> below = first_top;
      for (std::size_t l = 1; l <= bridge_layers; ++l) {
        std::map<std::pair<long, long>, std::int64_t> above;
        if (l == bridge_layers) above = second_bottom;
        else
          for (const auto& [key, unused] : first_top)
            above[key] = w.node({key.first * 1e-6, key.second * 1e-6, z_from + (z_to - z_from) * static_cast<double>(l) / bridge_layers});
        for (const auto& q : top_quads)
          w.hexahedron(nugget_part, {below.at(q[0]), below.at(q[1]), below.at(q[2]), below.at(q[3]), above.at(q[0]), above.at(q[1]), above.at(q[2]), above.at(q[3])});
        below = std::move(above);
      }
    }
    std::vector<std::int64_t> band;
    for (std::size_t n = 0; n < disc.nodes.size(); ++n)
      if (std::hypot(disc.nodes[n][0], disc.nodes[n][1]) > patch.solid_radius - patch.coupling_band - tol) band.push_back(id_of[n]);
    bands.emplace_back(layer.part, std::move(band));
  }
  // The sheets outside the nugget touch each other (pressed together beside a weld in shear,
  // apart in peel).
  w.sheet_contacts(sheet_parts, entry.attachment.friction);
  w.finish(id, meso_parts, bands, frame, joint);
  return joint;
}

}  // namespace jointgen
