#pragma once
// One rigid fastener (bolt or flow-drill screw) realised as a meso-scale joint: for each sheet the
// flange search found, the SPG and solid rings of its patch (ring_mesh) placed in the sheet's
// local frame, made of the sheet's own material; a rigid shank through the sheets with the holes'
// surfaces tied to it; one meso domain holding them and, per sheet, a coupling of the patch's
// outer band to that sheet's shells. Written as keyword text that `twoscale run` executes after
// the user's deck.
//
// Units: the deck's (mm). Ownership: returns its text and counts by value.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "database/joint_database.hpp"
#include "jointgen/flange_search.hpp"

namespace jointgen {

/// The first free ids of the deck the joint goes into (each joint takes what it needs from here).
struct FreeIds {
  std::int64_t node = 1, element = 1, part = 1, section = 1, material = 1, set = 1, domain = 1;
};

struct FastenerJoint {
  std::string keywords;  ///< the joint's keywords, ready to follow the deck
  std::size_t nodes = 0, hexahedra = 0, coupling_points = 0;
};

/// Places `entry` (a bolt or a screw) at the layers `layers` (ordered along the axis, from
/// FlangeSearch) with particle spacing `spacing`; `material_of_part` maps a shell part id to its
/// *MAT id, `id` names the joint (its meso domain and coupling ids). Takes its ids from `ids` and
/// advances them. Precondition: the entry has a fastener; two or more layers.
FastenerJoint realise_fastener(const database::JointEntry& entry, const std::vector<FlangeLayer>& layers, double spacing,
                               const std::map<std::int64_t, std::int64_t>& material_of_part, std::int64_t id, FreeIds& ids);

}  // namespace jointgen
