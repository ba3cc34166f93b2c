#include "solver/rk_shape.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace solver {

double cubic_spline(double z) {
  if (z <= 0.5) return 2.0 / 3.0 - 4.0 * z * z + 4.0 * z * z * z;
  if (z <= 1.0) return 4.0 / 3.0 * (1.0 - z) * (1.0 - z) * (1.0 - z);  // = 4/3 - 4z + 4z^2 - 4/3 z^3, exact 0 at 1
  return 0.0;
}

double cubic_spline_slope(double z) {
  if (z <= 0.5) return -8.0 * z + 12.0 * z * z;
  if (z <= 1.0) return -4.0 * (1.0 - z) * (1.0 - z);
  return 0.0;
}

namespace {

// The kernel of one particle at offset d = x - x_I and its gradient with respect to x.
double kernel(const Vec3& d, const Vec3& a, KernelShape shape, Vec3& gradient) {
  if (shape == KernelShape::spherical) {
    const double r = d.norm(), z = r / a.x();
    gradient.setZero();
    if (z >= 1.0) return 0.0;
    if (r > 0.0) gradient = cubic_spline_slope(z) / (a.x() * r) * d;
    return cubic_spline(z);
  }
  double value[3], slope[3];
  for (int k = 0; k < 3; ++k) {
    const double z = std::fabs(d[k]) / a[k];
    if (z >= 1.0) {
      gradient.setZero();
      return 0.0;
    }
    value[k] = cubic_spline(z);
    slope[k] = (d[k] < 0.0 ? -1.0 : 1.0) * cubic_spline_slope(z) / a[k];
  }
  gradient = Vec3(slope[0] * value[1] * value[2], value[0] * slope[1] * value[2], value[0] * value[1] * slope[2]);
  return value[0] * value[1] * value[2];
}

// A point without a regular moment matrix: zeros, never NaN.
RkPoint singular(RkPoint point, std::span<double> psi, std::span<Vec3> gradient) {
  std::fill(psi.begin(), psi.end(), 0.0);
  std::fill(gradient.begin(), gradient.end(), Vec3::Zero());
  point.reciprocal_condition = 0.0;
  return point;
}

}  // namespace

double kernel_value(const Vec3& d, const Vec3& a, KernelShape shape) {
  Vec3 unused;
  return kernel(d, a, shape, unused);
}

RkPoint rk_shape_functions(const Vec3& x, std::span<const Vec3> positions, std::span<const Vec3> support,
                           std::span<const double> weight, KernelShape shape, std::span<double> psi,
                           std::span<Vec3> gradient) {
  using Vec4 = Eigen::Vector4d;
  using Mat4 = Eigen::Matrix4d;
  const std::size_t n = positions.size();
  RkPoint point;
  // The basis is scaled by the mean support of the neighbours in range, so that M is O(1).
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) scale += support[i].x() + support[i].y() + support[i].z();
  scale = n > 0 ? scale / (3.0 * static_cast<double>(n)) : 1.0;
  const double inv_scale = 1.0 / scale;
  Mat4 M = Mat4::Zero(), dM[3] = {Mat4::Zero(), Mat4::Zero(), Mat4::Zero()};
  // The weighted kernel and its gradient are kept in psi and gradient until the second pass
  // turns them into the shape functions: each kernel is evaluated once.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = x - positions[i];
    Vec3 dphi;
    const double phi = kernel(d, support[i], shape, dphi) * weight[i];
    dphi *= weight[i];
    psi[i] = phi, gradient[i] = dphi;
    if (phi == 0.0 && dphi.isZero()) continue;
    ++point.in_support;
    const Vec4 H(1.0, d.x() * inv_scale, d.y() * inv_scale, d.z() * inv_scale);
    const Mat4 HHt = H * H.transpose();
    M += phi * HHt;
    for (int k = 0; k < 3; ++k) {
      // d H / d x_k = e_{k+1} / s: the outer products with H, symmetric.
      Mat4 dH = Mat4::Zero();
      dH.row(k + 1) += H.transpose() * inv_scale;
      dH.col(k + 1) += H * inv_scale;
      dM[k] += dphi[k] * HHt + phi * dH;
    }
  }
  const Eigen::LDLT<Mat4> ldlt(M);
  point.reciprocal_condition = point.in_support >= 4 ? ldlt.rcond() : 0.0;
  point.regular = ldlt.info() == Eigen::Success && point.reciprocal_condition > 1e-12;
  if (!point.regular) return singular(point, psi, gradient);
  const Vec4 b = ldlt.solve(Vec4::UnitX());
  Vec4 db[3];
  for (int k = 0; k < 3; ++k) db[k] = -ldlt.solve(dM[k] * b);  // d(M^-1) = -M^-1 dM M^-1
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = x - positions[i];
    const double phi = psi[i];
    const Vec3 dphi = gradient[i];
    const Vec4 H(1.0, d.x() * inv_scale, d.y() * inv_scale, d.z() * inv_scale);
    const double bH = b.dot(H);
    psi[i] = bH * phi;
    for (int k = 0; k < 3; ++k) gradient[i][k] = db[k].dot(H) * phi + b[k + 1] * inv_scale * phi + bH * dphi[k];
  }
  return point;
}

RkPoint rk_shape_functions_from_weights(const Vec3& x, std::span<const Vec3> positions, std::span<const double> weight,
                                        double scale, std::span<double> psi, std::span<Vec3> gradient) {
  using Vec4 = Eigen::Vector4d;
  using Mat4 = Eigen::Matrix4d;
  const std::size_t n = positions.size();
  const double inv_scale = 1.0 / scale;
  RkPoint point;
  Mat4 M = Mat4::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (weight[i] == 0.0) continue;
    ++point.in_support;
    const Vec3 d = (x - positions[i]) * inv_scale;
    const Vec4 H(1.0, d.x(), d.y(), d.z());
    M.selfadjointView<Eigen::Lower>().rankUpdate(H, weight[i]);
  }
  M.triangularView<Eigen::StrictlyUpper>() = M.transpose();
  const Eigen::LDLT<Mat4> ldlt(M);
  point.reciprocal_condition = point.in_support >= 4 ? ldlt.rcond() : 0.0;
  // Stricter than the direct form: nearly singular neighbourhoods, which broken bonds leave,
  // give gradients large enough to need a far shorter step; below 1e-4 the point is singular.
  point.regular = ldlt.info() == Eigen::Success && point.reciprocal_condition > 1e-4;
  if (!point.regular) return singular(point, psi, gradient);
  // Columns of M^-1 (symmetric): the first gives Psi, the other three the gradient.
  const Mat4 inverse = ldlt.solve(Mat4::Identity());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = (x - positions[i]) * inv_scale;
    const Vec4 H(1.0, d.x(), d.y(), d.z());
    const Vec4 c = inverse * H * weight[i];
    psi[i] = c[0];
    gradient[i] = -inv_scale * c.tail<3>();
  }
  return point;
}

}  // namespace solver
