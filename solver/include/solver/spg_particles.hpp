#pragma once
// The MC-SPG particles of a model: every node of an ELFORM = 47 part is a particle, with the
// volume of its share of the part's elements (V_I = sum_e V_e / 8) and its node's whole mass
// (a node shared with FE solids carries both). One explicit cycle, as the paper's Section 2:
//  - at t^n: the incremental deformation gradient since the last kernel update (Eq. 14), the
//    velocity gradient of the smoothed velocities, the Jaumann stress update with the 3D J2
//    return of the part's material, the continuity density and volume (Eqs. 8-9); the internal
//    force by direct nodal integration;
//  - kick(): the unsmoothed velocities take the forces through the scatter (Eqs. 10-11);
//  - smooth(): the velocities the particles move with, by the RK gather (Eqs. 2-6; see
//    spg_kernel.hpp for why the RK functions rather than the paper's mass-weighted form);
//  - update_kernel(), at t^{n+1}: bonds fail and the kernel is updated when due. It comes after
//    the step, not within it, so that the step size is always that of the kernel the forces
//    use: a broken bond can make a neighbourhood one-sided and its particles ten times stiffer,
//    and one step at the old size then threw them off (energy_ratio 1.13 at separation). The
//    angular momentum the update would drop (the moment of the particle-scale motion the
//    smoothing took out of the positions) goes back to the unsmoothed velocities as a rigid spin
//    (spg_moment_restoration.hpp), so that sum m x^ x v^ is kept to round-off through updates.
//
// Particles that share their node with other elements (the hexahedra around an SPG zone,
// shells, a rigid body) are not smoothed (S_IJ = delta_IJ in their row): the other elements'
// forces act on them as on any node. Smoothed through their one-sided neighbourhood (|S| row sums
// of 2 to 3 at the interface's edges), those elements' stiffness would grow past their own step.
//
// Kernel: Lagrangian (KERNEL 0, 2; the Eulerian KERNEL 1 is refused by the model builder) keeps
// the neighbours of the start with kernel weights of the initial distances (the support deforms
// and turns with the material); the shape functions are rebuilt at the current positions every
// SMSTEP steps (the smallest of the SPG parts'), when a bond breaks, and when the deformation
// since the last update exceeds |f - I| = 0.2 at a particle.
//
// Bonds (Eqs. 15-17): the pair (I, J) breaks for good when (ep_I + ep_J) / 2 >= FS while it is
// in tension (longer than at the start, with a mean stress that is not compressive: see the
// source for why the stress), or when its stretch passes STRETCH; no kernel update makes it again.
// A particle left with less than SpgSection::torn_fraction (40 %) of the bonds it started with
// is torn off: its other bonds break with them. Such a particle has been cut off on more than one
// side (a fragment's corner, a sliver between cracks), and its gradient from a few one-sided
// neighbours no longer describes the material: the rule releases it as debris, as element
// erosion does a failed element. Without it the single joint runs until a sliver is crushed to
// a non-positive density; at 20 % the slivers keep bearing and the joint's force does not
// converge with the spacing (docs/verification.md has the numbers).
// SPG parts that share nodes are one body (a weld's heat-affected ring and the ring around it):
// their particles bond across the parts, a node's particle has the volume of every SPG element at
// it, and a pair across two parts breaks at the smaller FS (and STRETCH) of the two. Particles of
// two parts bond only when those two parts share nodes themselves: a weld's nugget joins both
// sheets' heat-affected rings into one body, yet the sheets' rings, which meet only at the faying
// surface, do not bond across it.
// Low-energy modes (the odd-even patterns nodal integration does not see) are held by springs
// along the bonds that load only the motion the particles' deformation gradients do not
// describe (spg_mode_control.hpp), of the part's *HOURGLASS QM (0.1 by default; QM = 0 turns
// them off); the deformation gradient they compare with is the total one since the start, the
// incremental ones of the kernel updates composed, and their energy is a potential whose exact
// gradient they are.
// A particle left without a regular moment matrix moves as a free mass point (it keeps its
// stress, carries no stress force) and is flagged failed in the output.
//
// Constraints, component by component: a particle's component held by an SPC, a prescribed
// motion or a rigid body takes the velocity the constraint sets, unsmoothed, and the force on it
// stays on it (its row of the smoothing and of the scatter is the identity for that component:
// the pair stays each other's transpose, and the power of the forces is kept); the reaction is
// what that force took. Its free components are smoothed as usual.
//
// Units: the model's. Ownership: owns the particle state; points into the Model's SPG sections
// (the Model must outlive it).

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "solver/model.hpp"
#include "solver/highest_frequency.hpp"
#include "solver/spg_kernel.hpp"
#include "solver/spg_mode_control.hpp"
#include "solver/spg_moment_restoration.hpp"

namespace solver {

class SpgParticles {
 public:
  /// Precondition: the model is valid; `node_mass` holds every node's lumped mass, `laws` one
  /// MaterialLaw per model material. An empty set when the model has no SPG part.
  SpgParticles(const Model& model, std::span<const double> node_mass, std::span<const MaterialLaw> laws);

  [[nodiscard]] bool empty() const { return node_.empty(); }
  [[nodiscard]] std::size_t size() const { return node_.size(); }
  [[nodiscard]] std::span<const int> nodes() const { return node_; }  ///< particle -> node index
  /// -1 for a node that is no particle.
  [[nodiscard]] int particle_of(std::size_t node) const { return particle_of_node_[node]; }

  struct Update {
    double internal_energy = 0.0;  ///< work of the stresses and of the mode control over the step
    double mode_energy = 0.0;      ///< the mode control's share of it (hourglass energy)
    int failed = -1;               ///< the first particle that inverted or lost finite values
    std::string reason;
  };
  /// The cycle at t^n (see the header): positions x^n and the smoothed velocities of the last
  /// half step are the nodes'; `dt` the last step. Adds the internal forces to `node_force`.
  Update update(std::span<const Vec3> x, std::span<const Vec3> v, double dt, std::span<Vec3> node_force);
  /// After the positions reached t^{n+1}: breaks the bonds that failed and updates the kernel
  /// when it is due (every SMSTEP cycles, a bond broken, or too large a deformation since the
  /// last update), so that the next stable step is that of the kernel the next forces use.
  /// `dt`: the step that brought the positions there (the unsmoothed path advances with it).
  void update_kernel(std::span<const Vec3> x, double dt);
  /// Unsmoothed velocities to t^{n+1/2} from the nodes' internal-convention forces (M a = -f)
  /// through the scatter; the scattered forces replace the particles' in `node_force`, and the
  /// velocities are written into `v` at the particles' nodes for the constraints to act on.
  void kick(std::span<Vec3> node_force, double dt, std::span<Vec3> v);
  /// Takes the constrained velocities back, then writes the smoothed ones into `v`.
  void smooth(std::span<Vec3> v);

  /// The largest stable step without TSSFAC, 2 / omega_max: per particle, Gershgorin's row sums
  /// of the DNI stiffness through the smoothing, (lambda + 2 mu) k_J / m_J (SpgKernel::
  /// stiffness_bound, taken at each kernel update and grown since with the neighbourhood's
  /// stiffening()) and the mode control's; where the neighbourhood is whole, scaled by one ratio
  /// so that their largest is the highest squared frequency of the particle system that Lanczos
  /// finds at the update, times a safety factor of 3 (spg_particles_step.cpp). `step_elsewhere[p]`
  /// (empty: none) is the smallest stable step of the other elements at particle p's node
  /// (infinite where there are none): their squared frequency adds to the particle's. The
  /// particle setting it.
  double stable_time_step(std::span<const double> step_elsewhere = {}, int* controlling = nullptr) const;
  /// The same with the row bounds alone (no estimate): the step the contacts' penalty is taken
  /// with (Domain::stable_time_step), so that a sharper estimate does not soften the contacts.
  [[nodiscard]] double row_bound_time_step(std::span<const double> step_elsewhere = {}) const;
  /// Selective mass scaling: adds mass to each particle free in some direction (not held in all
  /// three, nor carried by a rigid body) whose step (as stable_time_step() takes it) is below `target`, just enough to bring it there, in particle order until the added
  /// mass would pass `budget` (mass). The mass goes to the particle and to its node in
  /// `node_mass` (the domain's); `added` lists the particles and their added mass. Returns
  /// whether the budget stopped it (the particles after the one it stopped at got nothing).
  bool hold_step(double target, double budget, std::span<const double> step_elsewhere, std::span<double> node_mass,
                   std::vector<std::pair<int, double>>& added);

  /// The unsmoothed velocity at t^{n+1/2} and at t^{n-1/2} (the kinetic energy's velocity).
  [[nodiscard]] const Vec3& momentum_velocity(std::size_t p) const { return v_hat_[p]; }
  [[nodiscard]] const Vec3& previous_momentum_velocity(std::size_t p) const { return v_hat_old_[p]; }

  // Results.
  [[nodiscard]] const SolidPointState& point(std::size_t p) const { return state_[p]; }
  [[nodiscard]] int intact_bonds(std::size_t p) const;
  /// The intact bonds: per particle its bonded particles (itself included), sorted.
  [[nodiscard]] const NeighbourLists& bonds() const { return kernel_.neighbours(); }
  [[nodiscard]] bool failed(std::size_t p) const { return !kernel_.regular(p); }
  [[nodiscard]] std::size_t broken_bonds() const { return broken_.size(); }
  /// Whether particle p has lost a bond (it lies at a crack or a torn edge).
  [[nodiscard]] bool cracked(std::size_t p) const { return p < cracked_.size() && cracked_[p] != 0; }
  [[nodiscard]] std::size_t n_failed() const { return kernel_.n_singular(); }
  [[nodiscard]] std::int64_t kernel_updates() const { return kernel_updates_; }
  [[nodiscard]] int part(std::size_t p) const { return part_[p]; }
  [[nodiscard]] double mean_neighbours() const;
  /// What the kernel updates gave back so far: the spins' kinetic energy, and the moment of the
  /// groups that could not take one (spg_moment_restoration.hpp).
  [[nodiscard]] const MomentRestoration& moment_restoration() const { return restoration_; }
  /// The highest squared frequency of the particle system found at the last estimate (the first
  /// kernel and the updates SMSTEP or the deformation call for), and the ratio it scales the row
  /// bounds of whole neighbourhoods by (at most 1).
  [[nodiscard]] const FrequencyEstimate& frequency_estimate() const { return frequency_; }
  [[nodiscard]] double frequency_ratio() const { return frequency_ratio_; }

 private:
  /// The smallest step over the particles, with each row bound scaled by step_scale() or not.
  double smallest_step(std::span<const double> step_elsewhere, bool scaled, int* controlling) const;
  /// With `estimate`, the highest frequency too (estimate_highest_frequency()).
  void build_kernel(std::span<const Vec3> x, bool estimate);
  /// The stiffness the unsmoothed velocities see, S^T (K + K_m) S, acting on `q` (held components
  /// out of it), for the step's estimate (spg_particles_step.cpp).
  void apply_stiffness(std::span<const Vec3> q, std::span<Vec3> force);
  /// Lanczos on it, warm-started; sets frequency_ and frequency_ratio_.
  /// What particle i's row bound is scaled by: the ratio where its neighbourhood is intact, 1
  /// (the rigorous bound) where a bond broke in it.
  [[nodiscard]] double step_scale(std::size_t i) const { return intact_[i] ? frequency_ratio_ : 1.0; }
  void estimate_highest_frequency();
  /// The bound on particle i's stiffness (force per length): (lambda + 2 mu) k_i times the
  /// largest stiffening() in its neighbourhood, plus the mode control's.
  [[nodiscard]] double stiffness(std::size_t i) const;
  /// How much particle p's deformation since the kernel update, f, stiffens it: the stresses'
  /// forces are V sigma f^-T through the update's gradients, so that the stiffness goes as
  /// (V / V_update) |f^-1|^2 (at least 1).
  [[nodiscard]] double stiffening(std::size_t p) const;
  [[nodiscard]] NeighbourLists neighbours_within_parts(std::span<const Vec3> x) const;
  bool break_bonds(std::span<const Vec3> x);

  std::vector<int> node_, particle_of_node_, part_, law_;
  std::vector<double> initial_bonds_;            // per particle: its bonds at the start (the torn-off rule)
  std::vector<unsigned char> adjacent_parts_;    // parts x parts: 1 where two parts share nodes (or are one)
  std::size_t n_parts_ = 0;
  std::vector<int> member_body_;                // the SPG bodies (parts sharing nodes), and per body its particles
  std::vector<std::vector<int>> members_;
  std::vector<const SpgSection*> section_;
  std::vector<MaterialLaw> laws_;
  std::vector<Vec3> initial_, reference_, support_;  // X (start), X^r (last update), kernel support
  std::vector<double> mass_, own_mass_, density_, volume_;  // node mass, rho V at the start, rho, V
  std::vector<unsigned char> constrained_;  // bits 0-2: translations held by a constraint
  std::vector<unsigned char> shared_;       // the node belongs to other elements too: not smoothed
  std::vector<SolidPointState> state_;
  std::vector<Vec3> v_hat_, v_hat_old_;
  std::vector<Vec3> path_;  // the unsmoothed path x^ since the last kernel update
  MomentRestoration restoration_;
  NeighbourLists bonds_;             // Lagrangian: the neighbours of the start
  std::vector<std::uint64_t> broken_;  // broken pairs (min << 32 | max), sorted
  std::vector<std::uint8_t> cracked_;  // per particle: 1 once it has lost a bond
  SpgKernel kernel_;
  std::int64_t steps_since_update_ = 0, kernel_updates_ = 0;
  bool kernel_due_ = false;             // set by update(), acted on by update_kernel()
  double largest_plastic_strain_ = 0.0;  // over the particles, at the last update()
  // Over the SPG parts: the smallest FS and STRETCH (below them no bond can break), SMSTEP.
  double smallest_failure_strain_ = std::numeric_limits<double>::infinity();
  double smallest_stretch_ = std::numeric_limits<double>::infinity();
  int update_interval_ = std::numeric_limits<int>::max();
  // Scratch, one entry per particle.
  std::vector<Vec3> scratch_x_, scratch_u_, scratch_v_, scratch_force_;
  std::vector<Mat3> f_, f_inverse_, gradient_, weighted_stress_;
  // The stiffness bound at the last kernel update, the volumes it was taken with, and each
  // particle's stiffening since (stiffening()) and the largest in its neighbourhood, which its
  // bound grows by (taken once per cycle in update()).
  std::vector<double> bound_, bound_volume_, stiffening_, bound_growth_;
  // The highest squared frequency of the particle system at the last estimate, its Ritz vector
  // (the next one's start), and the ratio that scales every row bound so that the largest is it
  // (times a safety factor); scratch of the stiffness's action.
  FrequencyEstimate frequency_;
  std::vector<Vec3> top_mode_;
  double frequency_ratio_ = 1.0;
  std::vector<unsigned char> intact_;  // per particle: it and its neighbours have every bond they started with
  std::vector<Vec3> step_q_, step_u_, step_force_, step_spring_;
  std::vector<Mat3> step_f_, step_stress_;
  // The low-energy modes' springs: QM (lambda + 2 mu) h per particle, the bound on their rows
  // through the smoothing (for the step), the total deformation gradient at the last kernel
  // update, and the springs' central forces of the last update().
  SpgModeControl mode_control_;
  std::vector<double> mode_scale_, mode_bound_;
  std::vector<Mat3> total_at_update_;
  std::vector<Vec3> mode_force_;
};

}  // namespace solver
