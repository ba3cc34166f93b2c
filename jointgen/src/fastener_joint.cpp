#include "jointgen/fastener_joint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "joint_writer.hpp"

namespace jointgen {

JointKeywords realise_fastener(const database::JointEntry& entry, const std::vector<FlangeLayer>& layers, double spacing,
                               const std::map<std::int64_t, std::int64_t>& material_of_part, std::int64_t id, FreeIds& ids,
                               MeshCache& meshes) {
  if (!entry.fastener || layers.size() < 2) throw std::logic_error("realise_fastener: needs a fastener entry and two layers or more");
  const database::Fastener& f = *entry.fastener;
  const database::Patch& patch = entry.patch;
  const bool screw = entry.family == database::JointFamily::screw;
  // With attachment.hole = "contact" the fastener touches the sheets through its shank, head and
  // nut (*TWOSCALE_FASTENER_CONTACT; a screw's bottom sheet stays tied along its thread);
  // otherwise it holds them by ties (see the header).
  const bool contact = entry.attachment.hole == database::Attachment::Hole::contact;
  JointKeywords joint;
  joint.first = ids;
  // The joint's frame: the mean of the layers' normals, and two directions across it.
  const JointFrame frame = JointFrame::of_layers(layers);
  const double hole = 0.5 * f.hole_diameter, head = 0.5 * f.head_diameter;
  JointWriter w(ids);
  const std::string title = entry.name() + " joint " + std::to_string(id);
  w.comment(title + " (" + entry.description + ")");
  const std::int64_t spg_section = w.spg_section(entry.spg, entry.spg.fs), solid_section = w.solid_section();
  // The sheets' meso parts are of the host part's material, unless the entry gives its own.
  const std::int64_t own_material = entry.material ? w.material(*entry.material) : 0;
  const std::int64_t rigid_material = ids.material++, fastener_part = ids.part++;
  std::vector<std::int64_t> meso_parts{fastener_part}, tied, touching;
  std::vector<std::vector<std::int64_t>> sheet_parts;
  const double reach = std::max(head, 0.5 * f.nut_diameter);  // beyond it no node can touch the fastener
  std::vector<JointWriter::Band> bands;  // per sheet: host part, band nodes
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const FlangeLayer& layer = layers[k];
    auto mid = material_of_part.find(layer.part);
    if (mid == material_of_part.end()) throw std::runtime_error("shell part " + std::to_string(layer.part) + " has no *PART with a material");
    const std::int64_t spg_part = ids.part++, solid_part = ids.part++;
    meso_parts.push_back(spg_part), meso_parts.push_back(solid_part);
    sheet_parts.push_back({spg_part, solid_part});
    const std::string sheet = title + ", sheet " + std::to_string(k + 1) + " (part " + std::to_string(layer.part) + ")";
    const std::int64_t sheet_material = entry.material ? own_material : mid->second;
    w.part(spg_part, sheet + ", MC-SPG ring", spg_section, sheet_material);
    w.part(solid_part, sheet + ", solid ring", solid_section, sheet_material);
    const bool top = k == 0, bottom = k + 1 == layers.size();
    // A screw in contact passes the top sheet through its clearance hole and threads the others.
    const double inner = screw && contact && top && f.clearance_diameter > 0.0 ? 0.5 * f.clearance_diameter : hole;
    const RingMesh& rings = meshes.disc({{inner, patch.spg_radius, patch.solid_radius}, false, layer.thickness, spacing, patch.spg_radius});
    // The sheet's mid-surface lies at its distance along the axis from the first one's.
    const double z = layer.distance - layers.front().distance;
    const std::vector<std::int64_t> id_of = w.place(rings, z, {spg_part, solid_part});
    // What holds the sheet (see the header), and the outer band coupled to its shells.
    const double tol = 1e-6 * patch.solid_radius, half = 0.5 * layer.thickness;
    std::vector<std::int64_t> band;
    for (std::size_t n = 0; n < rings.nodes.size(); ++n) {
      const auto& p = rings.nodes[n];
      const double r = std::hypot(p[0], p[1]);
      const bool on_hole = r < inner + tol;
      bool held = on_hole && !contact;
      // The first sheet's face away from the others is at -t/2 (the axis points through the stack).
      const bool threaded = bottom && on_hole && p[2] < -half + entry.attachment.thread_engagement + tol;
      if (screw) held = contact ? threaded : (top && r <= head + tol && p[2] < -half + tol) || threaded;
      if (held) tied.push_back(id_of[n]);
      // A screw's threaded sheets lie inside its shank's radius: only its top sheet touches it.
      if (contact && !held && (!screw || top) && r <= reach + spacing) touching.push_back(id_of[n]);
      if (r > patch.solid_radius - patch.coupling_band - tol) band.push_back(id_of[n]);
    }
    bands.emplace_back(layer.part, std::move(band));
  }
  // Along the axis from the first sheet's mid-surface: the head bears on the first sheet's outer
  // face, the nut on the last's.
  const double head_face = -0.5 * layers.front().thickness;
  const double nut_face = layers.back().distance - layers.front().distance + 0.5 * layers.back().thickness;
  if (contact) {
    // The rigid fastener of its shank's radius from the head's outer face to the nut's (a screw's
    // tip a shank radius beyond the last sheet): its mass and what ParaView shows, coarse (rigid
    // elements compute nothing); the contact takes the card's analytic shape.
    const double shank_radius = 0.5 * f.shank_diameter, start = head_face - f.head_height;
    const double end = nut_face + (screw ? shank_radius : f.nut_height);
    const double coarse = std::max(spacing, 0.25 * shank_radius);
    const RingMesh& shank = meshes.disc({{0.4 * shank_radius, 0.7 * shank_radius, shank_radius}, false, end - start, coarse, 0.7 * shank_radius});
    w.place(shank, 0.5 * (start + end), {fastener_part, fastener_part});
  } else {
    // The rigid shank through all sheets, from the first sheet's outer face to the last's.
    const RingMesh& shank = meshes.disc({{0.4 * hole, 0.7 * hole, hole}, false, nut_face - head_face, spacing, 0.7 * hole});
    w.place(shank, 0.5 * (head_face + nut_face), {fastener_part, fastener_part});
  }
  w.part(fastener_part, title + ", rigid " + std::string(database::to_string(entry.family)), solid_section, rigid_material);
  // A rigid fastener: its density gives the mass; E and nu only a contact stiffness.
  w.keyword("MAT_RIGID");
  w.card("{:10d}{:10.4g}{:10.6g}{:10.4g}", rigid_material, f.density, 210000.0, 0.3);
  if (!tied.empty()) {
    const std::int64_t tied_set = w.set("NODE", tied);
    w.keyword("CONSTRAINED_EXTRA_NODES_SET");
    w.card("{:10d}{:10d}", fastener_part, tied_set);
  }
  if (contact) {
    const std::int64_t touching_set = w.set("NODE", touching);
    const Vec at = frame.place({0.0, 0.0, 0.0});
    w.keyword("TWOSCALE_FASTENER_CONTACT");
    w.card("$      PID      NSID      FRIC       SFS   PRELOAD      TPRE");
    w.card("{:10d}{:10d}{:10.4g}{:10.4g}{:10.6g}{:10.4g}", fastener_part, touching_set, entry.attachment.friction, 1.0,
           entry.attachment.preload, entry.attachment.preload > 0.0 ? entry.attachment.preload_time : 0.0);
    w.card("$       XC        YC        ZC        AX        AY        AZ");
    w.card("{:10.6g}{:10.6g}{:10.6g}{:10.6g}{:10.6g}{:10.6g}", at[0], at[1], at[2], frame.axis[0], frame.axis[1], frame.axis[2]);
    w.card("$       RS       ZS1       ZS2        RH        ZH        RN        ZN        RE");
    const double bears = entry.attachment.head_contact ? 0.5 : 0.0;  // the bearing faces' radii, or none
    w.card("{:10.6g}{:10.6g}{:10.6g}{:10.6g}{:10.6g}{:10.6g}{:10.6g}{:10.6g}", 0.5 * f.shank_diameter, head_face - f.head_height,
           nut_face + (screw ? 0.5 * f.shank_diameter : f.nut_height), bears * f.bearing_diameter, head_face, bears * f.nut_bearing_diameter,
           nut_face, entry.attachment.head_contact ? f.edge_radius : 0.0);
  }
  w.sheet_contacts(sheet_parts, entry.attachment.friction);
  w.finish(id, meso_parts, bands, frame, joint);
  return joint;
}

}  // namespace jointgen
