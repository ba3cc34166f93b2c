#pragma once
// One rigid fastener (bolt or flow-drill screw) realised as a meso-scale joint: for each sheet the
// flange search found, the SPG and solid rings of its patch placed in the sheet's local frame,
// made of the sheet's own material (or the entry's, when it gives one); a rigid shank through the sheets; one meso domain holding
// them and, per sheet, a coupling of the patch's outer band to that sheet's shells.
//
// How the fastener holds the sheets:
// - bolt with attachment.hole = "contact": through contact (*TWOSCALE_FASTENER_CONTACT): the
//   sheets' meso nodes within the head's or nut's radius (and a spacing) against the analytic
//   shank (its diameter in the entry's clearance hole), head and nut (bearing on the outer faces
//   of the first and last sheet; none with head_contact = false), friction attachment.friction.
//   The rigid bolt's mesh is its shank from the head's outer face to the nut's;
// - bolt with hole = "tied": the hole's surface of every sheet tied to the shank (head and nut
//   not modelled), the rigid shank meshed in the hole;
// - screw with hole = "contact": the top sheet (first along the axis) through contact, its hole
//   the entry's clearance_diameter, the head bearing on it; the bottom sheet (last) tied along
//   its pilot hole over the thread engagement length (the only tie);
// - screw with hole = "tied": the top sheet tied under the head, on its face away from the other
//   sheets, and the bottom sheet tied along the thread as above.
//
// Units: the deck's (mm). Ownership: returns its text and counts by value.

#include <cstdint>
#include <map>
#include <vector>

#include "database/joint_database.hpp"
#include "jointgen/flange_search.hpp"
#include "jointgen/joint_keywords.hpp"
#include "jointgen/mesh_cache.hpp"

namespace jointgen {

/// Places `entry` (a bolt or a screw) at the layers `layers` (ordered along the axis, from
/// FlangeSearch) with particle spacing `spacing`; `material_of_part` maps a shell part id to its
/// *MAT id, `id` names the joint (its meso domain; its couplings are 100 id + sheet). Takes its
/// ids from `ids` and advances them; meshes come from `meshes`. Precondition: the entry has a
/// fastener; two or more layers; every layer's part is in material_of_part (else throws
/// std::runtime_error).
JointKeywords realise_fastener(const database::JointEntry& entry, const std::vector<FlangeLayer>& layers, double spacing,
                               const std::map<std::int64_t, std::int64_t>& material_of_part, std::int64_t id, FreeIds& ids,
                               MeshCache& meshes);

}  // namespace jointgen
