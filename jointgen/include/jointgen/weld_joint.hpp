#pragma once
// One resistance spot weld realised as a meso-scale joint: in each of its two sheets a full disc
// (ring_mesh's butterfly core) whose core is the nugget (MC-SPG of the entry's nugget material and
// its nugget_fs, one part through both sheets), then the heat-affected ring (MC-SPG with the
// entry's FS times its HAZ factor), the SPG ring (the entry's FS) and the solid ring, all but the
// nugget of the sheet's own material. The nugget is fused to both sheets: the two cores share
// their nodes inside the nugget's rim where the sheets touch (the rim stays each sheet's, so the
// sheets' rings share no node and do not bond across the faying surface), or are bridged by
// nugget elements across the gap between them. The weld can thus fail at its interface (the
// nugget's bonds across the faying surface) or pull out (a heat-affected ring tears around it). One meso domain holds it all and
// each sheet's outer band is coupled to that sheet's shells.
//
// Units: the deck's (mm, g/mm^3, MPa). Ownership: returns its text and counts by value.

#include <cstdint>
#include <map>
#include <vector>

#include "database/joint_database.hpp"
#include "jointgen/flange_search.hpp"
#include "jointgen/joint_keywords.hpp"
#include "jointgen/mesh_cache.hpp"

namespace jointgen {

/// As realise_fastener, for a weld entry and exactly two layers. Throws std::runtime_error when
/// the sheets overlap by more than a quarter of the spacing (meshed into each other) or a layer's
/// part has no material.
JointKeywords realise_weld(const database::JointEntry& entry, const std::vector<FlangeLayer>& layers, double spacing,
                           const std::map<std::int64_t, std::int64_t>& material_of_part, std::int64_t id, FreeIds& ids, MeshCache& meshes);

}  // namespace jointgen
