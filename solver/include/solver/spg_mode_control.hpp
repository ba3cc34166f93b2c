#pragma once
// Control of the particles' low-energy modes: the part of the particles' motion that their
// deformation gradients do not describe, resisted by springs along the bonds.
//
// Direct nodal integration sees a field only through the gradient at each particle, and an
// alternating (odd-even) displacement of the particles leaves those gradients unchanged: a mode
// without stiffness, which the RK smoothing shrinks but keeps (its smoothing is the same pattern,
// scaled). Under compression the stress's geometric stiffness of that mode is negative, and the
// mode grows: a particle strip squeezed past yield folds up and loses its load (tests/verification
// has it), and the bearing zone in front of a bolt collapsed the same way before any bond broke,
// which set the single joint's peak force and made it fall with the particle spacing.
//
// For each intact bond (I, J) between two regular particles the control compares the bond's
// length |x_J - x_I| with the length the particles' mean total deformation gradient gives it,
// d_IJ = |F_IJ (X_J - X_I)|, F_IJ = (F_I + F_J) / 2 (X the positions at the start), and stores
// W = sum k_IJ q_IJ^2 / 2 with q_IJ = |x_J - x_I| - d_IJ. F is exact for affine motion (a rigid
// motion, a uniform strain), and the mean of the two ends is exact for a quadratic displacement
// on a symmetric neighbourhood too, so that W loads only what the gradients cannot see. The
// forces are W's exact gradient: along each bond, k q (its central part), and through the
// deformation gradients, F_I = f_I F_I^r with f_I = I + sum_K (u_K - u_I) (x) G_IK the kernel's
// incremental gradient (linear in the positions) and F^r the total one at the last kernel
// update, the pseudo-stress P_I = -sum_J k q (n (x) z_I) / 2, z_I = F_I^r (X_J - X_I) (fixed
// between kernel updates: taken at each rebuild), n = F_IJ (X_J - X_I) / d_IJ, whose forces
// sum_I P_I G_IK the kernel's DNI operator gives with the stresses'. Being a
// gradient, the forces conserve energy (W is what they store; a constant reference length
// instead, dragged along by F, pumped energy into a vibrating block until it blew up); being
// those of a W invariant to rigid motion, they keep linear and angular momentum. The stiffness
// is that of a cubic lattice of springs to all 26 neighbours whose own modulus is QM times the
// particles' lambda + 2 mu (the part's *HOURGLASS QM, 0.1 by default):
// k_IJ = QM (lambda + 2 mu) h / 4.33, h the particle spacing. W is counted as hourglass energy.
//
// Units: the model's. Owns its pair list, the pairs' stiffnesses, their bond vectors through F^r
// and their last energies.

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "solver/neighbour_search.hpp"

namespace solver {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

class SpgModeControl {
 public:
  /// At a kernel update: the pairs of the bonds in `bonds` (each row holds its own particle; a
  /// pair is taken once whichever of its two rows holds it) between particles flagged in
  /// `regular`, with k_IJ = (a_I + a_J) / 2 / 4.33 from `stiffness_scale` (QM (lambda + 2 mu) h
  /// per particle, force per length; a pair with a zero scale at either end is left out), and
  /// their bond vectors at the start, from `initial`, through the total deformation gradients
  /// `at_update` of this update (all per particle). A pair the control had before keeps its last
  /// energy (a rebuild releases nothing); after the first rebuild no pair enters.
  void rebuild(const NeighbourLists& bonds, std::span<const unsigned char> regular, std::span<const double> stiffness_scale,
               std::span<const Vec3> initial, std::span<const Mat3> at_update);

  /// For positions `x` and the kernel's incremental deformation gradients `f` since the last
  /// rebuild (per particle): adds the springs' central forces to `force` (internal convention:
  /// M a = -f) and their pseudo-stress to `pseudo_stress` (to go through the kernel's DNI
  /// operator with the weighted stresses). Returns the change of W since the last call over the
  /// pairs of both (a pair a rebuild dropped keeps what it stored in the count: the work done on
  /// it).
  double add_forces(std::span<const Vec3> x, std::span<const Mat3> f, std::span<Vec3> force, std::span<Mat3> pseudo_stress);

  /// The springs' stiffness at the last rebuild (W's Gauss-Newton Hessian, k dq dq^T) acting on
  /// displacements `u`, with `df` = f(u) - I their incremental gradients and `x` the positions
  /// at the rebuild: adds the central forces to `force` and the pseudo-stress to `pseudo_stress`
  /// as add_forces() does with dq for q. For the step's estimate of the highest frequency.
  /// Precondition: spans of the particles.
  void add_stiffness_action(std::span<const Vec3> x, std::span<const Mat3> df, std::span<const Vec3> u, std::span<Vec3> force,
                            std::span<Mat3> pseudo_stress) const;

  /// Per particle, the sum over its pairs of twice their stiffness: a bound on its rows of the
  /// springs' stiffness matrix (force per length), for the stable step.
  [[nodiscard]] std::span<const double> row_bounds() const { return row_bound_; }
  [[nodiscard]] std::size_t pairs() const { return key_.size(); }

 private:
  std::vector<std::uint64_t> key_;  // i << 32 | j with i < j, sorted
  std::vector<double> stiffness_;
  std::vector<Vec3> through_i_, through_j_;  // F_I^r (X_J - X_I) and F_J^r (X_J - X_I)
  std::vector<double> last_energy_;  // k q^2 / 2 at the last call
  std::vector<double> row_bound_;
  bool built_ = false;  // pairs enter at the first rebuild only
};

}  // namespace solver
