#pragma once
// The highest squared frequency of an undamped linear system, M a = -K u, by Lanczos: the largest
// eigenvalue of M^-1 K for a symmetric positive semidefinite K given by its action and a lumped
// (diagonal, positive) mass M, for the stable step of central differences, dt = 2 / omega_max.
//
// Lanczos on M^-1/2 K M^-1/2 builds a tridiagonal matrix whose largest eigenvalue (Ritz value)
// theta approaches omega_max^2 from below, converging fastest at the ends of the spectrum; its
// residual r = beta_k |s_k| (s the Ritz vector's last component in the Lanczos basis) is the
// distance within which some eigenvalue lies. theta + r is what a step takes: above omega_max^2
// once the Ritz value has found the top of the spectrum, which a start from the last estimate's
// Ritz vector (a warm start) makes quick where the system changed little.
//
// Units: those of the stiffness's action and the masses (squared frequency: 1 / time^2).

#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace solver {

using Vec3 = Eigen::Vector3d;

/// f = K u for u given (both one Vec3 per mass point).
using StiffnessAction = std::function<void(std::span<const Vec3> u, std::span<Vec3> f)>;

struct FrequencyEstimate {
  double ritz = 0.0;      ///< theta, the largest Ritz value (a lower bound of omega_max^2)
  double residual = 0.0;  ///< r: some eigenvalue lies within it of theta
  int iterations = 0;     ///< Lanczos steps taken (fewer than asked when the space closed)
  /// What a stable step takes: theta + r.
  [[nodiscard]] double squared() const { return ritz + residual; }
};

/// `iterations` Lanczos steps from `start` (any nonzero vector; on return the Ritz vector of
/// theta, for the next warm start). Precondition: spans of one size, masses positive,
/// iterations >= 1.
FrequencyEstimate highest_squared_frequency(const StiffnessAction& stiffness, std::span<const double> mass,
                                            std::span<Vec3> start, int iterations);

}  // namespace solver
