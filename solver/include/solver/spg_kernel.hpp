#pragma once
// The operators of momentum-consistent smoothed particle Galerkin (MC-SPG) on one particle cloud
// at one kernel state. S_IJ = Psi_J(X_I) and G_IJ = grad Psi_J(X_I) are the first-order RK
// functions and their gradients at the particles of the reference configuration X (that of the
// last kernel update):
//   smoothing (gather)   v_I = sum_J S_IJ v^_J                            (Eqs. 2, 6)
//   scatter              F_K = sum_J S_JK f_J, its transpose               (Eqs. 10-11)
//   deformation          f_I = I + sum_J (u_J - u_I) (x) G_IJ, u = x - X      (Eq. 14)
//   velocity gradient    L_I = [sum_J (v_J - v_I) (x) G_IJ] f_I^-1            (gradient at x)
//   internal force       f_J = sum_I P_I G_IJ,  P_I = V_I sigma_I f_I^-T      (direct nodal integration)
// The smoothing reproduces constant and linear fields (a rigid motion or a uniform strain rate is
// its own smoothing). The force is the power conjugate of the gradient (sum_I V_I sigma_I : L_I =
// sum_J v_J . f_J); it sums to zero (partition of unity) and has no moment for symmetric
// stresses (gradient reproduction). The scatter keeps both: sum_K F_K = sum_J f_J and
// sum_K x_K x F_K = sum_J x_J x f_J (linear reproduction), and sum_K v^_K . F_K = sum_J v_J . f_J.
// Angular momentum in the fully discrete cycle: while the operators stay as built, the positions
// are the smoothing of the unsmoothed path, x = S x^ with x^ += dt v^ from the reference (where
// S X = X), and sum x^ x S^T f = sum (S x^) x f = 0: sum m x^ x v^ is constant to round-off. A
// rebuild (a kernel update, a broken bond) restarts the path at the positions, which would drop
// the moment of the particle-scale motion the smoothing took out, sum m (x^ - x) x v^: the
// particles give it back as a rigid spin (spg_moment_restoration.hpp).
//
// The paper writes the smoothing with mass weights, psi_I(X_J) = m_J phi_I(X_J) / sum_K m_K
// phi_I(X_K); read with the RK functions for phi, that reproduces constants only, and a squeezed
// block went wavy by 1 % of the spacing near its surfaces. The RK functions themselves, with their
// transpose for the forces, are the gather/scatter pair with the same conservation.
//
// A particle whose moment matrix is singular (too few neighbours off one plane) keeps itself as
// its only neighbour and has no gradient: it moves as a free mass point and carries no stress
// force (counted by n_singular(); momentum stays conserved).
//
// Units: those of the positions, masses and stresses given. The kernel owns its operators.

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
  /// Operators at reference positions `x` from candidate neighbour lists and their kernel
  /// weights (phi times the neighbour's volume, one per candidate entry; zero drops the pair).
  /// `scale[I]` is the RK basis scale at I (about its support). Particles flagged in
  /// `unsmoothed` (empty: none) keep their gradient but smooth to themselves (S_IJ = delta_IJ):
  /// those that share their node with other elements, whose forces then act on the particle
  /// directly. Preconditions: every list holds its own particle with a positive weight; spans
  /// sized to match.
  void build(std::span<const Vec3> x, const NeighbourLists& candidates, std::span<const double> weight,
             std::span<const double> scale, std::span<const unsigned char> unsmoothed = {});
  /// The common case: candidates found by a cell search, weights phi(|X_I - X_J| / a_J) V_J.
  void build(std::span<const Vec3> x, std::span<const Vec3> support, std::span<const double> volume, KernelShape shape);

  [[nodiscard]] std::size_t size() const { return lists_.offset.empty() ? 0 : lists_.offset.size() - 1; }
  [[nodiscard]] std::size_t n_singular() const { return n_singular_; }
  [[nodiscard]] bool regular(std::size_t i) const { return regular_[i] != 0; }
  /// Neighbours with a nonzero weight, sorted; each list holds its own particle.
  [[nodiscard]] const NeighbourLists& neighbours() const { return lists_; }

  /// Precondition for all: spans of size().
  void smooth(std::span<const Vec3> v, std::span<Vec3> smoothed) const;
  void scatter(std::span<const Vec3> force, std::span<Vec3> scattered) const;
  void deformation_gradient(std::span<const Vec3> displacement, std::span<Mat3> f) const;
  /// Both gradients in one pass over the neighbours (what a cycle needs): f as above and
  /// H_I = sum_J (v_J - v_I) (x) G_IJ, the velocity gradient with respect to the reference
  /// positions (the one at x is L_I = H_I f_I^-1).
  void gradients(std::span<const Vec3> displacement, std::span<const Vec3> smoothed, std::span<Mat3> f,
                 std::span<Mat3> reference_velocity_gradient) const;
  void velocity_gradient(std::span<const Vec3> smoothed, std::span<const Mat3> f_inverse, std::span<Mat3> gradient) const;
  /// f_J = sum_I P_I G_IJ with P_I = V_I sigma_I f_I^-T given (internal forces: M a = f_ext - f).
  void internal_forces(std::span<const Mat3> weighted_stress, std::span<Vec3> force) const;
  /// Gershgorin row sums, per unit modulus, of the stiffness the unsmoothed velocities see,
  /// S^T K S with K the direct-nodal-integration stiffness: b_J = sum_I V_I |G_IJ| sum_K |G_IK|
  /// bounds K's rows, and row J of S^T K S is at most sum_I |S_IJ| b_I r_I, r_I the largest
  /// |S| row sum within two neighbourhoods of I. (lambda + 2 mu) k_J / m_J bounds the squared
  /// highest frequency a particle can take part in. RK functions are not positive: through a
  /// one-sided neighbourhood the smoothing raises the stiffness rather than lowering it.
  void stiffness_bound(std::span<const double> volume, std::span<double> bound) const;
  /// The same bound through the smoothing for any other stiffness K' whose rows are bounded by
  /// `rows` (force per length, per particle): row J of S^T K' S is at most
  /// sum_I |S_IJ| rows_I r_I. Precondition: spans of size().
  void smoothed_bound(std::span<const double> rows, std::span<double> bound) const;

 private:
  [[nodiscard]] Mat3 row_gradient(std::span<const Vec3> field, std::size_t i) const;

  NeighbourLists lists_;
  std::vector<double> s_;  // S_IJ in the order of lists_.index
  std::vector<Vec3> g_;    // G_IJ likewise
  std::vector<double> gradient_norm_, gradient_sum_;  // |G_IJ|, and sum_J |G_IJ| per particle I
  std::vector<double> smoothing_gain_;  // largest sum_J |S_KJ| over K within two neighbourhoods of I
  mutable std::vector<double> stiffness_row_;  // scratch of stiffness_bound()
  // Columns: for particle J, the entries with lists_.index[k] == J, their rows and copies of their
  // S_IJ, G_IJ and |G_IJ| in column order (the scatter, the forces and the bound read them there).
  std::vector<std::size_t> column_offset_;
  std::vector<int> column_row_;
  std::vector<double> s_column_, norm_column_;
  std::vector<Vec3> g_column_;
  std::vector<unsigned char> regular_;
  std::size_t n_singular_ = 0;
};

}  // namespace solver
