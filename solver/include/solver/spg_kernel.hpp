#pragma once
// The operators of momentum-consistent smoothed particle Galerkin (MC-SPG) on one particle cloud
// at one kernel state, as the paper's Eqs. (2)-(11) and method notes section 1.4 give them:
//   S_IJ = Psi_J(x_I), G_IJ = grad Psi_J(x_I)  (first-order RK, weights the particle volumes),
//   smoothing         v_bar_I = sum_J S_IJ v_J,
//   velocity gradient L_I = sum_J (v_bar_J - v_bar_I) (x) G_IJ,
//   internal force    f_bar_J = sum_I V_I sigma_I G_IJ, then f_K = sum_J S_JK f_bar_J,
// the force being the exact power conjugate of the gradient (sum_I V_I sigma_I : L_I =
// sum_K v_K . f_K). With the RK reproduction properties the forces conserve linear and angular
// momentum for any symmetric stresses.
//
// A particle whose moment matrix is singular (too few neighbours off one plane) keeps itself as
// its only smoothing neighbour and has no gradient: it moves as a free mass point and carries no
// stress force (counted by n_singular(); momentum stays conserved).
//
// Units: those of the positions, stresses and volumes given. The kernel owns its operators.

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "solver/neighbour_search.hpp"
#include "solver/rk_shape.hpp"

namespace solver {

using Mat3 = Eigen::Matrix3d;

class SpgKernel {
 public:
  /// Neighbour lists and operators for particles at `x` with kernel supports `support` and
  /// volumes `volume`. Precondition: the three spans have the same length, supports positive.
  void build(std::span<const Vec3> x, std::span<const Vec3> support, std::span<const double> volume, KernelShape shape);

  [[nodiscard]] std::size_t size() const { return lists_.offset.empty() ? 0 : lists_.offset.size() - 1; }
  [[nodiscard]] std::size_t n_singular() const { return n_singular_; }
  [[nodiscard]] const NeighbourLists& neighbours() const { return lists_; }

  /// v_bar = S v. Precondition: spans of size().
  void smooth(std::span<const Vec3> v, std::span<Vec3> smoothed) const;
  /// L_I = sum_J (v_bar_J - v_bar_I) (x) G_IJ from smoothed velocities.
  void velocity_gradient(std::span<const Vec3> smoothed, std::span<Mat3> gradient) const;
  /// f_K = sum_J S_JK sum_I V_I sigma_I G_IJ (internal forces: M a = f_ext - f_int).
  void internal_forces(std::span<const Mat3> stress, std::span<const double> volume, std::span<Vec3> force) const;

 private:
  NeighbourLists lists_;
  std::vector<double> s_;  // S_IJ in the order of lists_.index
  std::vector<Vec3> g_;    // G_IJ likewise
  std::size_t n_singular_ = 0;
};

}  // namespace solver
