#pragma once
// First-order reproducing-kernel (RK) shape functions in 3D with the cubic B-spline kernel: the
// approximation MC-SPG evaluates at its particles (direct nodal integration). Linear basis
// shifted to the evaluation point and scaled by the support, so that the 4 x 4 moment matrix
// stays of order one:
//   M(x) = sum_I H_I H_I^T phi_I w_I,  H_I = [1, (x - x_I) / s],  b = M^-1 [1, 0, 0, 0]^T,
//   Psi_I(x) = b^T H_I phi_I w_I,  and its exact gradient (not the synchronized approximation).
// With a regular moment matrix the functions reproduce constants and linear fields exactly, and
// their gradients reproduce the constant gradients: what the momentum consistency of MC-SPG needs.
//
// Units: lengths in any unit (supports in the same). Nothing is owned: the caller passes views.

#include <span>

#include <Eigen/Core>

namespace solver {

using Vec3 = Eigen::Vector3d;

/// The cubic B-spline of LS-DYNA's SPG kernel in the normalised distance z = r / a: 2/3 at 0,
/// zero from z = 1 on, twice continuously differentiable. The normalisation cancels in the RK
/// construction. Precondition: z >= 0.
double cubic_spline(double z);
double cubic_spline_slope(double z);  ///< d phi / d z

/// LS-DYNA ISPLINE: 0 a box (product of one-dimensional splines, support a_x, a_y, a_z), 2 a ball
/// (radius a_x).
enum class KernelShape { cubical, spherical };

/// The kernel phi of a particle with support `a` at offset d = x - x_I (a ball uses a.x()).
double kernel_value(const Vec3& d, const Vec3& a, KernelShape shape);

struct RkPoint {
  bool regular = false;  ///< false: the moment matrix is singular (too few or coplanar neighbours)
  double reciprocal_condition = 0.0;  ///< estimate of 1 / cond(M), 0 when singular
  int in_support = 0;     ///< neighbours with a nonzero kernel at the point
};

/// Shape functions `psi[I]` and gradients `gradient[I]` at `x` of the particles at `positions[I]`
/// with kernel supports `support[I]` and weights `weight[I]` (the particle volume, or 1).
/// Preconditions: all spans have the same length; supports are positive. When the moment matrix
/// is singular (`regular` false) psi and gradient are set to zero, never to NaN.
RkPoint rk_shape_functions(const Vec3& x, std::span<const Vec3> positions, std::span<const Vec3> support,
                           std::span<const double> weight, KernelShape shape, std::span<double> psi,
                           std::span<Vec3> gradient);

/// The same construction from kernel weights the caller has already evaluated (`weight[I]` =
/// phi_I w_I, zero for particles out of reach) with the synchronized ("implicit") gradient
///   grad Psi_I(x) = -(M^-1 e_k)^T H_I phi_I w_I / s,  k = 1..3,
/// which needs no kernel derivative and reproduces the gradients of constants and linear fields
/// exactly, as the exact gradient does. This is what a Lagrangian kernel needs: its weights are
/// functions of the initial configuration, not of x. `scale` is the basis scale s (about the
/// support). A moment matrix with 1 / cond below 1e-4 counts as singular here (see the source).
/// Preconditions: spans of one length, scale > 0.
RkPoint rk_shape_functions_from_weights(const Vec3& x, std::span<const Vec3> positions, std::span<const double> weight,
                                        double scale, std::span<double> psi, std::span<Vec3> gradient);

}  // namespace solver
