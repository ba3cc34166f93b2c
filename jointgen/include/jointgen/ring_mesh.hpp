#pragma once
// The meso patch of one sheet around a joint: structured hexahedra in rings about the joint's
// axis, through the sheet's thickness. A fastener's patch has a hole and two rings (MC-SPG from the
// hole to spg_radius, solid hexahedra from there to solid_radius); a weld's patch is a full disc
// whose core (the nugget) is a butterfly block (a square and four sectors) with rings around it.
// Meshed with gmsh's OpenCASCADE kernel through its C++ API (no GUI, no command-line arguments):
// the disc's quarter sectors are transfinite quadrilaterals, extruded through the thickness in
// layers, so every element is a hexahedron and neighbouring rings meet node to node.
//
// Local frame: the axis is z through the origin, the sheet from z = -t/2 to t/2; every quarter of
// the disc is meshed alike, so two discs of the same radii and spacing have the same nodes in the
// plane. Units: mm. Ownership: returns its mesh by value; gmsh is initialised and finalised
// inside each call.

#include <array>
#include <vector>

namespace jointgen {

struct RingMesh {
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::array<int, 8>> hexahedra;  ///< node indices in *ELEMENT_SOLID order, positive volume
  std::vector<int> ring;                      ///< per hexahedron: which ring (see mesh_disc)
};

struct DiscSizes {
  std::vector<double> radii;  ///< ring boundaries outwards: radii[0] is the hole's (or the core's) radius
  bool core = false;          ///< false: a hole inside radii[0]; true: a core block fills it
  double thickness = 0.0;
  double spacing = 0.5;       ///< target element size: radial, through the thickness, and round
  double round_radius = 0.0;  ///< where the element size round is `spacing` (0: radii[0])
};

/// Rings numbered from the inside: with a core, ring 0 is the core and ring k (k >= 1) lies between
/// radii[k-1] and radii[k]; without, ring k lies between radii[k] and radii[k+1].
/// Precondition: radii increasing, radii[0] > 0, two or more radii without a core, thickness > 0,
/// spacing > 0. Throws std::runtime_error when gmsh fails.
RingMesh mesh_disc(const DiscSizes& sizes);

}  // namespace jointgen
