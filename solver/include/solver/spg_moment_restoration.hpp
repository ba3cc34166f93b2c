#pragma once
// The angular momentum an MC-SPG kernel update would drop, given back.
//
// Between kernel updates the fully discrete cycle keeps sum m x^ x v^ to round-off, x^ the
// unsmoothed path (x^ += dt v^ from the last update's reference, the positions being S x^;
// spg_kernel.hpp). An update builds the new operators at the positions, where the path must
// restart (the new S reproduces only its own reference, so S' x^' = x forces x^' = x), and the
// moment of the path's lead over the positions, dL = sum m (x^ - x) x v^, the particle-scale
// motion the smoothing took out of the positions, would be lost with it.
//
// The restoration adds to the unsmoothed velocities the smallest change, in the kinetic-energy
// norm, that keeps the linear momentum and gives dL back: a rigid spin dv_I = w x (x_I - c) of the
// receiving particles about their centre of mass c, with J w = dL, J their inertia tensor about
// c (Lagrange's conditions for min sum m |dv|^2 / 2 under sum m dv = 0, sum m x x dv = dL). It
// is done per connected group of the old kernel (particles that the smoothing coupled), so that
// what one fragment's smoothing dropped goes back to that fragment. A spin is a rigid motion: the
// smoothing reproduces it, it strains nothing, and the linear momentum is unchanged. Its kinetic
// energy (w . L_c to first order, L_c the group's spin about c) is what the dropped moment had
// taken out of the motion: on a spinning block with random velocities it is 1.5e-4 of the energy,
// and the same run without the spins ends that much further from its energy balance
// (tests/verification/test_spg_verification.cpp). It is returned for the record.
//
// Receivers are the particles with no component held by a constraint or a rigid body (their
// velocity is the constraint's). A group whose receivers cannot take a spin about every axis
// (fewer than three of them off one line) keeps what it cannot take; the return says how much.

#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "solver/neighbour_search.hpp"

namespace solver {

using Vec3 = Eigen::Vector3d;

struct MomentRestoration {
  double kinetic_energy = 0.0;  ///< the spins' kinetic energy added (mass length^2 / time^2)
  double unrestored = 0.0;      ///< |dL| of the groups that could not take it back
};

/// `neighbours`: the kernel whose path ends here (its lists define the groups; each list holds
/// its own particle). `x`: positions, `path`: the unsmoothed path x^, `mass`: the particles',
/// `receives`: nonzero where a particle may take the spin; `v_hat`: the unsmoothed velocities,
/// changed in place. Precondition: all spans of the lists' size; masses positive.
MomentRestoration restore_dropped_moment(const NeighbourLists& neighbours, std::span<const Vec3> x, std::span<const Vec3> path,
                                         std::span<const double> mass, std::span<const unsigned char> receives,
                                         std::span<Vec3> v_hat);

}  // namespace solver
