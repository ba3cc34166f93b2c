#include "solver/highest_frequency.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace solver {
namespace {

double dot(std::span<const Vec3> a, std::span<const Vec3> b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i].dot(b[i]);
  return sum;
}

}  // namespace

FrequencyEstimate highest_squared_frequency(const StiffnessAction& stiffness, std::span<const double> mass,
                                            std::span<Vec3> start, int iterations) {
  const std::size_t n = mass.size();
  FrequencyEstimate estimate;
  if (n == 0) return estimate;
  std::vector<double> root(n);
  for (std::size_t i = 0; i < n; ++i) root[i] = std::sqrt(mass[i]);
  // The basis y_j of the Krylov space of B = M^-1/2 K M^-1/2, orthonormal in the plain product.
  std::vector<std::vector<Vec3>> basis;
  std::vector<double> alpha, beta;
  std::vector<Vec3> y(n), u(n), w(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = root[i] * start[i];
  double norm = std::sqrt(dot(y, y));
  if (!(norm > 0.0)) return estimate;
  for (Vec3& value : y) value /= norm;
  for (int j = 0; j < iterations; ++j) {
    for (std::size_t i = 0; i < n; ++i) u[i] = y[i] / root[i];
    stiffness(u, w);
    for (std::size_t i = 0; i < n; ++i) w[i] /= root[i];
    const double a = dot(w, y);
    for (std::size_t i = 0; i < n; ++i) w[i] -= a * y[i];
    if (j > 0)
      for (std::size_t i = 0; i < n; ++i) w[i] -= beta.back() * basis.back()[i];
    // Full reorthogonalisation: a handful of vectors, and the Ritz values stay clean of copies.
    for (const std::vector<Vec3>& b : basis) {
      const double c = dot(w, b);
      for (std::size_t i = 0; i < n; ++i) w[i] -= c * b[i];
    }
    const double c = dot(w, y);
    for (std::size_t i = 0; i < n; ++i) w[i] -= c * y[i];
    alpha.push_back(a + c);
    basis.push_back(y);
    const double b = std::sqrt(dot(w, w));
    beta.push_back(b);
    if (!(b > 1e-12 * std::abs(alpha.front()))) break;  // the space closed: theta is exact
    for (std::size_t i = 0; i < n; ++i) y[i] = w[i] / b;
  }
  const auto k = static_cast<Eigen::Index>(alpha.size());
  Eigen::VectorXd diagonal(k), off(std::max<Eigen::Index>(k - 1, 0));
  for (Eigen::Index j = 0; j < k; ++j) diagonal(j) = alpha[static_cast<std::size_t>(j)];
  for (Eigen::Index j = 0; j + 1 < k; ++j) off(j) = beta[static_cast<std::size_t>(j)];
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tridiagonal;
  tridiagonal.computeFromTridiagonal(diagonal, off);
  const Eigen::VectorXd s = tridiagonal.eigenvectors().col(k - 1);
  estimate.ritz = tridiagonal.eigenvalues()(k - 1);
  estimate.residual = std::abs(beta.back() * s(k - 1));
  estimate.iterations = static_cast<int>(k);
  for (std::size_t i = 0; i < n; ++i) start[i].setZero();
  for (Eigen::Index j = 0; j < k; ++j)
    for (std::size_t i = 0; i < n; ++i) start[i] += s(j) * basis[static_cast<std::size_t>(j)][i] / root[i];
  return estimate;
}

}  // namespace solver
