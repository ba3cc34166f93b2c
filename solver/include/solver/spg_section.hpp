#pragma once
// *SECTION_SOLID_SPG (ELFORM = 47) as the solver reads it: a part whose solid mesh is turned into
// momentum-consistent SPG particles (ITB = 3), one per node.
//
// Units: dilations are multiples of the particle spacing; strains dimensionless.

#include <Eigen/Core>

#include "solver/rk_shape.hpp"

namespace solver {

struct SpgSection {
  /// DX, DY, DZ: the kernel support in each direction, in multiples of the local particle
  /// spacing (the longest edge of the elements at the particle). LS-DYNA asks for 1.4-1.8.
  Eigen::Vector3d dilation = Eigen::Vector3d::Constant(1.5);
  KernelShape shape = KernelShape::cubical;  ///< ISPLINE 0 (box) or 2 (ball)
  // KERNEL 0 (updated Lagrangian) and 2 (pseudo-Lagrangian) are one kernel, the neighbours of
  // the start with the weights of their initial distances, and differ in SMSTEP's default only;
  // KERNEL 1 (Eulerian) is refused by the model builder.
  int update_interval = 15;        ///< SMSTEP: steps between kernel updates (default 15; 30 for KERNEL 2)
  double failure_strain = 1e10;    ///< FS with IDAM = 1: mean effective plastic strain that breaks a bond
  double stretch = 1e10;           ///< STRETCH: bond stretch ratio that breaks a bond in tension
  // Two bond rules beyond Eqs. 15-17, not on the LS-DYNA card (spg_particles.hpp says why each
  // is there; the verification tests turn each off to show what it is for):
  bool tension_needs_mean_stress = true;  ///< "in tension" also asks the pair's mean stress to be >= 0
  double torn_fraction = 0.4;  ///< a particle left with fewer of the bonds it started with loses them all
};

}  // namespace solver
