// The particles' stable step: Gershgorin's row bounds of their stiffness through the smoothing,
// per particle, scaled to the highest frequency of the whole particle system that Lanczos finds
// at each kernel update (highest_frequency.hpp), and the mass that holds torn particles' step.
//
// The row bounds (SpgKernel::stiffness_bound, the mode control's springs through the smoothing)
// are rigorous and per particle, but sums of absolute values: on a perturbed block they put the
// highest squared frequency at three to four times its value. The estimate is of the operator
// the unsmoothed velocities see, S^T (K + K_m) S, with K the direct-nodal-integration stiffness
// of each particle's elastic moduli at its present volume (the elastic moduli bound the plastic
// tangent) and K_m the mode control's springs (their Gauss-Newton stiffness, through the bonds
// and the deformation gradients); held components are out of it as they are out of the motion.
// The bound of each particle whose neighbourhood is whole is scaled by one ratio, so that their
// largest is the estimate times a safety factor: the particles keep their order (which one sets
// the step, where mass holds it, what adds to the other elements at a shared node). Where a bond
// broke, the one-sided neighbourhoods' bounds are close to their own frequencies and the lattice's
// ratio would be optimistic: they keep their bounds. Between kernel updates each bound grows with
// its neighbourhood's stiffening (SpgParticles::stiffening).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Eigenvalues>

#include "solver/parallel.hpp"
#include "solver/spg_particles.hpp"

namespace solver {
namespace {

// Above the estimate (theta + r of highest_frequency.hpp), on the squared frequency. The estimate
// itself is within 1 % of the measured limit (tests/verification/test_spg_stable_step.cpp), and
// 1.1 would cover what the elastic moduli leave out of the present tangent; but a step that
// close to the limit breaks the energy balance where bonds break: a free-flying block with
// random velocities and FS 0.005 gains 2.8 % at 1.1, 1.7 % at 1.5, 1.1 % at 2 and under 1 %
// from 2.5. Why is open: giving the first kick after a break its first half with the old
// kernel's forces (the stresses advanced to the new positions with it) did not lessen it (3.3 %
// at 1.1). 3 keeps the balances of tests/verification within their 1 % with a step 1.76 times
// Gershgorin's on a regular lattice (bench_spg_block).
constexpr double frequency_safety = 3.0;
// Lanczos steps: from a start at the first build, then from the last estimate's Ritz vector.
// Over the 1,288 updates of two tearing tests of tests/verification, 6 warm steps came within
// 0.2 % below a cold 60-step estimate at 99 % of them and 5.3 % below at worst; 3 steps, 17 %.
constexpr int cold_iterations = 24, warm_iterations = 6;

// A start that touches every particle with a weight of its own bound (so that a particle whose
// neighbourhood just became stiff, a torn one, is in the Krylov space from the first step), in
// signs that no smooth field has.
Vec3 start_component(std::size_t i, double weight) {
  const auto hash = static_cast<std::uint32_t>(i) * 2654435761u;
  return weight * Vec3((hash & 1u) ? 1.0 : -1.0, (hash & 2u) ? 1.0 : -1.0, (hash & 4u) ? 1.0 : -1.0);
}

}  // namespace

void SpgParticles::apply_stiffness(std::span<const Vec3> q, std::span<Vec3> force) {
  const std::size_t n = size();
  auto free_only = [&](std::span<Vec3> field) {
    for (std::size_t p = 0; p < n; ++p)
      for (int c = 0; c < 3; ++c)
        if (constrained_[p] & (1u << c)) field[p][c] = 0.0;
  };
  step_q_.assign(q.begin(), q.end());
  free_only(step_q_);
  kernel_.smooth(step_q_, step_u_);
  free_only(step_u_);
  kernel_.deformation_gradient(step_u_, step_f_);
  for (std::size_t p = 0; p < n; ++p) {
    const MaterialLaw& law = laws_[static_cast<std::size_t>(law_[p])];
    const double mu = law.young / (2.0 * (1.0 + law.poisson));
    const double lambda = law.young * law.poisson / ((1.0 + law.poisson) * (1.0 - 2.0 * law.poisson));
    step_f_[p] -= Mat3::Identity();
    const Mat3 strain = 0.5 * (step_f_[p] + step_f_[p].transpose());
    step_stress_[p] = volume_[p] * (lambda * strain.trace() * Mat3::Identity() + 2.0 * mu * strain);
  }
  std::fill(step_spring_.begin(), step_spring_.end(), Vec3::Zero());
  mode_control_.add_stiffness_action(reference_, step_f_, step_u_, step_spring_, step_stress_);
  kernel_.internal_forces(step_stress_, step_force_);
  for (std::size_t p = 0; p < n; ++p) step_force_[p] += step_spring_[p];
  free_only(step_force_);
  kernel_.scatter(step_force_, force);
  free_only(force);
}

void SpgParticles::estimate_highest_frequency() {
  const std::size_t n = size();
  int iterations = warm_iterations;
  if (n == 0) return;
  double largest_bound = 0.0, largest_intact = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    largest_bound = std::max(largest_bound, stiffness(p) / mass_[p]);
    if (intact_[p]) largest_intact = std::max(largest_intact, stiffness(p) / mass_[p]);
  }
  if (!(largest_intact > 0.0)) {
    frequency_ratio_ = 1.0;
    return;
  }
  if (top_mode_.size() != n) {
    top_mode_.resize(n), iterations = std::max(iterations, cold_iterations);
    for (std::size_t p = 0; p < n; ++p) top_mode_[p] = start_component(p, 1.0);
  }
  // The warm start, with every particle's own share on top: one a broken bond made stiff is in
  // the space from the start.
  double norm = 0.0;
  for (std::size_t p = 0; p < n; ++p) norm += mass_[p] * top_mode_[p].squaredNorm();
  double weights = 0.0;
  for (std::size_t p = 0; p < n; ++p) weights += mass_[p] * 3.0 * std::pow(stiffness(p) / mass_[p] / largest_bound, 2);
  const double share = norm > 0.0 && weights > 0.0 ? 0.1 * std::sqrt(norm / weights) : 1.0;
  for (std::size_t p = 0; p < n; ++p) top_mode_[p] += start_component(p, share * stiffness(p) / mass_[p] / largest_bound);
  step_q_.resize(n), step_u_.resize(n), step_force_.resize(n), step_spring_.resize(n), step_f_.resize(n), step_stress_.resize(n);
  frequency_ = highest_squared_frequency([this](std::span<const Vec3> q, std::span<Vec3> f) { apply_stiffness(q, f); },
                                         mass_, top_mode_, iterations);
  frequency_ratio_ = std::min(1.0, frequency_safety * frequency_.squared() / largest_intact);
}

double SpgParticles::stable_time_step(std::span<const double> step_elsewhere, int* controlling) const {
  return smallest_step(step_elsewhere, true, controlling);
}

double SpgParticles::row_bound_time_step(std::span<const double> step_elsewhere) const {
  return smallest_step(step_elsewhere, false, nullptr);
}

double SpgParticles::smallest_step(std::span<const double> step_elsewhere, bool scaled, int* controlling) const {
  struct Smallest {
    double dt = std::numeric_limits<double>::infinity();
    int particle = -1;
    Smallest& operator+=(const Smallest& o) {
      if (o.dt < dt) *this = o;
      return *this;
    }
  };
  const Smallest smallest = block_reduce<Smallest>(size(), [&](std::size_t i, Smallest& m) {
    // Stiffnesses at a node add: so do the squared frequencies of the particle and of the other
    // elements at its node (2 / their step).
    const double other = step_elsewhere.empty() ? std::numeric_limits<double>::infinity() : step_elsewhere[i];
    const double omega_squared = (scaled ? step_scale(i) : 1.0) * stiffness(i) / mass_[i] + (std::isfinite(other) ? 4.0 / (other * other) : 0.0);
    const double step = omega_squared > 0.0 ? 2.0 / std::sqrt(omega_squared) : std::numeric_limits<double>::infinity();
    if (step < m.dt) m = {step, static_cast<int>(i)};
  });
  if (controlling) *controlling = smallest.particle;
  return smallest.dt;
}

double SpgParticles::stiffness(std::size_t i) const {
  const MaterialLaw& law = laws_[static_cast<std::size_t>(law_[i])];
  const double modulus = law.density * law.dilatational_wave_speed * law.dilatational_wave_speed;  // lambda + 2 mu
  return modulus * bound_growth_[i] * bound_[i] + mode_bound_[i];
}

double SpgParticles::stiffening(std::size_t p) const {
  // |f^-1|^2 is the largest eigenvalue of f^-T f^-1 (the inverse of the smallest stretch, squared).
  const Mat3 metric = f_inverse_[p].transpose() * f_inverse_[p];
  Eigen::SelfAdjointEigenSolver<Mat3> eigen;
  eigen.computeDirect(metric, Eigen::EigenvaluesOnly);
  return std::max(1.0, volume_[p] / bound_volume_[p] * eigen.eigenvalues()(2));
}

bool SpgParticles::hold_step(double target, double budget, std::span<const double> step_elsewhere, std::span<double> node_mass,
                               std::vector<std::pair<int, double>>& added) {
  added.clear();
  double used = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    // A particle held or prescribed in all three directions, or one a rigid body carries, is
    // moved by its constraint: mass there would not slow it (and a body's mass is its own).
    if (constrained_[i] == 7u) continue;
    const double other = step_elsewhere.empty() ? std::numeric_limits<double>::infinity() : step_elsewhere[i];
    // The squared frequency the particle may have beside the other elements at its node; where
    // those alone are too fast for the target, mass here would not help.
    const double room = 4.0 / (target * target) - (std::isfinite(other) ? 4.0 / (other * other) : 0.0);
    if (!(room > 0.0)) continue;
    const double needed = step_scale(i) * stiffness(i) / room - mass_[i];
    if (!(needed > 0.0)) continue;
    if (used + needed > budget) return true;  // in particle order, so that the same particles get it on any thread count
    used += needed;
    mass_[i] += needed;
    node_mass[static_cast<std::size_t>(node_[i])] += needed;
    added.emplace_back(static_cast<int>(i), needed);
  }
  // Added mass only lowers the frequencies: the last estimate's ratio stays on the safe side until
  // the next kernel update takes a new one (an estimate here, at every cycle a torn particle
  // takes mass, cost a few cycles' work each time).
  return false;
}

}  // namespace solver
