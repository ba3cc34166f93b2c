// SpgKernel::correct_integration: a variationally consistent correction of the DNI gradients
// (after Chen, Hillman and Rueter's VCI), in a form that keeps every row's consistency so that
// MC-SPG's conservation is untouched.
//
// Direct nodal integration fails the integration constraint sum_I V_I G_IJ = a_J at boundaries:
// on a regular lattice the first three layers under a uniform stress take 0.85, 0.30 and -0.15
// of the boundary force instead of 1, 0, 0, and a pulled bar necks next to every SPG boundary.
// With d_IJ = x_J - x_I and the row's moment matrix M_I = sum_J w_IJ q_IJ q_IJ^T, q = (1, d),
// the correction is
//   dG_IJ = w_IJ r_IJ(xi),   r_IJ(xi) = xi_J - q_IJ^T M_I^-1 sum_K w_IK q_IK xi_K^T,
// the residual of the w-weighted linear fit of a vector field xi over I's neighbours: the normal
// equations of that fit are exactly sum_J dG_IJ = 0 and sum_J d_IJ dG_IJ^T = 0. The constraint
// sum_I V_I dG_IJ = a_J - sum_I V_I G_IJ is then linear in xi, A xi = b, with A symmetric and
// positive semi-definite (a sum of weighted projections) whose null space, the linear fields,
// changes nothing; the three components of xi solve it independently.

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "solver/parallel.hpp"
#include "solver/spg_kernel.hpp"

namespace solver {
namespace {

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;
using Mat43 = Eigen::Matrix<double, 4, 3>;

// Relative regularisation: A + eps diag(A). The volumes follow the continuity equation and the
// areas the element faces, so b is consistent with A's range only to their difference; this keeps
// the solution bounded where it is not (at 1e-3 the constraint error falls 50-fold on a
// disordered cloud, against 1e5-fold unregularised on a regular lattice).
constexpr double regularisation = 1e-3;

}  // namespace

SpgKernel::IntegrationCorrection SpgKernel::correct_integration(std::span<const Vec3> x, std::span<const double> volume,
                                                                std::span<const Vec3> boundary_area,
                                                                std::span<const unsigned char> unconstrained, std::span<Vec3> xi,
                                                                int max_iterations) {
  const std::size_t n = size(), entries = g_.size();
  IntegrationCorrection result;
  if (n == 0) return result;
  auto q = [&](std::size_t i, std::size_t k) {
    const Vec3 d = x[static_cast<std::size_t>(lists_.index[k])] - x[i];
    return Vec4(1.0, d.x(), d.y(), d.z());
  };
  // Rows and columns of the unconstrained and the singular particles take no part: their
  // neighbourhoods are one-sided or empty, where a fit of xi is poorly conditioned.
  std::vector<unsigned char> free(n, 0);  // xi_J held at zero, no constraint at J, row I left as it is
  for (std::size_t j = 0; j < n; ++j) free[j] = !regular_[j] || (!unconstrained.empty() && unconstrained[j]);
  // Per corrected row, the inverse moment matrix of its weights.
  std::vector<Mat4> moment_inverse(n, Mat4::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    if (free[i]) continue;
    Mat4 M = Mat4::Zero();
    for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) M += weight_[k] * q(i, k) * q(i, k).transpose();
    moment_inverse[i] = M.inverse();
  }
  // The residuals r_IK of the fit of xi, per entry (rows in parallel), then A xi per column.
  std::vector<Vec3> residual(entries);
  auto residuals = [&](std::span<const Vec3> field) {
    const auto rows = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (parallel_worthwhile(rows))
    for (std::ptrdiff_t p = 0; p < rows; ++p) {
      const auto i = static_cast<std::size_t>(p);
      if (free[i]) {
        for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) residual[k].setZero();
        continue;
      }
      Mat43 moments = Mat43::Zero();
      for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(lists_.index[k]);
        if (!free[j]) moments += weight_[k] * q(i, k) * field[j].transpose();
      }
      const Mat43 fit = moment_inverse[i] * moments;
      for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(lists_.index[k]);
        residual[k] = (free[j] ? Vec3::Zero() : field[j]) - fit.transpose() * q(i, k);
      }
    }
  };
  std::vector<double> diagonal(n, 0.0);  // of A, the Jacobi preconditioner
  double mean_diagonal = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (free[i]) continue;
    for (std::size_t k = lists_.offset[i]; k < lists_.offset[i + 1]; ++k) {
      const Vec4 qk = q(i, k);
      const double term = volume[i] * weight_[k] * (1.0 - weight_[k] * qk.dot(moment_inverse[i] * qk));
      diagonal[static_cast<std::size_t>(lists_.index[k])] += term;
      mean_diagonal += term / static_cast<double>(n);
    }
  }
  // Floored: a column whose rows fit it almost exactly would otherwise get a huge preconditioner.
  for (double& value : diagonal) value = std::max(value, 1e-3 * mean_diagonal);
  auto apply = [&](std::span<const Vec3> field, std::span<Vec3> out) {
    residuals(field);
    const auto columns = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (parallel_worthwhile(columns))
    for (std::ptrdiff_t p = 0; p < columns; ++p) {
      const auto j = static_cast<std::size_t>(p);
      Vec3 sum = Vec3::Zero();
      if (!free[j]) {
        for (std::size_t c = column_offset_[j]; c < column_offset_[j + 1]; ++c) {
          const std::size_t k = column_entry_[c];
          sum += volume[static_cast<std::size_t>(column_row_[c])] * weight_[k] * residual[k];
        }
        sum += regularisation * diagonal[j] * field[j];
      }
      out[j] = sum;
    }
  };
  // b = a - sum_I V_I G_IJ at the constrained columns.
  std::vector<Vec3> b(n, Vec3::Zero());
  for (std::size_t j = 0; j < n; ++j) {
    if (free[j]) continue;
    Vec3 column = Vec3::Zero();
    for (std::size_t c = column_offset_[j]; c < column_offset_[j + 1]; ++c)
      column += volume[static_cast<std::size_t>(column_row_[c])] * g_column_[c];
    b[j] = boundary_area[j] - column;
    result.error_before = std::max(result.error_before, b[j].norm());
  }
  // Preconditioned conjugate gradients, the three components side by side.
  std::vector<Vec3> r(n), z(n), d(n), Ad(n);
  for (std::size_t j = 0; j < n; ++j)
    if (free[j]) xi[j].setZero();
  apply(xi, Ad);
  Vec3 rz = Vec3::Zero(), areas = Vec3::Zero();
  for (std::size_t j = 0; j < n; ++j) {
    r[j] = b[j] - Ad[j];
    z[j] = diagonal[j] > 0.0 && !free[j] ? Vec3(r[j] / diagonal[j]) : Vec3::Zero();
    d[j] = z[j], rz += r[j].cwiseProduct(z[j]), areas += boundary_area[j].cwiseProduct(boundary_area[j]);
  }
  // Done when the residual is 1e-4 of the boundary areas (squared here), per component: a warm
  // start after a small change of shape may need no iteration at all.
  const Vec3 tolerance = 1e-8 * areas;
  for (; result.iterations < max_iterations; ++result.iterations) {
    Vec3 rr = Vec3::Zero();
    for (std::size_t j = 0; j < n; ++j) rr += r[j].cwiseProduct(r[j]);
    if ((rr.array() <= tolerance.array()).all()) break;
    apply(d, Ad);
    Vec3 dAd = Vec3::Zero();
    for (std::size_t j = 0; j < n; ++j) dAd += d[j].cwiseProduct(Ad[j]);
    const Vec3 alpha = (dAd.array() > 0.0).select(rz.cwiseQuotient(dAd), Vec3::Zero());
    Vec3 rz_next = Vec3::Zero();
    for (std::size_t j = 0; j < n; ++j) {
      xi[j] += alpha.cwiseProduct(d[j]);
      r[j] -= alpha.cwiseProduct(Ad[j]);
      z[j] = diagonal[j] > 0.0 && !free[j] ? Vec3(r[j] / diagonal[j]) : Vec3::Zero();
      rz_next += r[j].cwiseProduct(z[j]);
    }
    const Vec3 beta = (rz.array() > 0.0).select(rz_next.cwiseQuotient(rz), Vec3::Zero());
    for (std::size_t j = 0; j < n; ++j) d[j] = z[j] + beta.cwiseProduct(d[j]);
    rz = rz_next;
  }
  // The correction, and what is derived from the gradients.
  residuals(xi);
  for (std::size_t k = 0; k < entries; ++k) g_[k] += weight_[k] * residual[k];
  gradients_changed();
  for (std::size_t j = 0; j < n; ++j) {
    if (free[j]) continue;
    Vec3 column = Vec3::Zero();
    for (std::size_t c = column_offset_[j]; c < column_offset_[j + 1]; ++c)
      column += volume[static_cast<std::size_t>(column_row_[c])] * g_column_[c];
    result.error_after = std::max(result.error_after, (boundary_area[j] - column).norm());
  }
  return result;
}

}  // namespace solver
