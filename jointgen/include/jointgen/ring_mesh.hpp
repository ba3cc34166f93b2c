#pragma once
// The meso patch of one sheet around a joint: structured hexahedra in two rings about the joint's
// axis, the SPG ring from the hole to spg_radius and the solid ring from there to solid_radius,
// through the sheet's thickness. Meshed with gmsh's OpenCASCADE kernel through its C++ API (no
// GUI, no command-line arguments): the radial lines extruded through the thickness and revolved
// about the axis in four quarters, all with layers and recombined, so every element is a
// hexahedron and the rings meet node to node.
//
// Local frame: the axis is z through the origin, the sheet from z = -t/2 to t/2. Units: mm.
// Ownership: returns its mesh by value; gmsh is initialised and finalised inside each call.

#include <array>
#include <vector>

namespace jointgen {

struct RingMesh {
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::array<int, 8>> hexahedra;  ///< node indices in *ELEMENT_SOLID order, positive volume
  std::vector<int> ring;                      ///< per hexahedron: 0 the SPG ring, 1 the solid ring
};

struct RingSizes {
  double hole_radius = 0.0, spg_radius = 0.0, solid_radius = 0.0, thickness = 0.0;
  double spacing = 0.5;  ///< target element size: radial, through the thickness, along the circle at spg_radius
};

/// Precondition: 0 < hole_radius < spg_radius < solid_radius, thickness > 0, spacing > 0.
/// Throws std::runtime_error when gmsh fails.
RingMesh mesh_rings(const RingSizes& sizes);

}  // namespace jointgen
