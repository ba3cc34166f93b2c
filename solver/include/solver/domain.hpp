#pragma once
// A domain: a model's nodes, elements (shells, hexahedra) and MC-SPG particles, advanced together by the
// central difference method at one time step. It owns the state (positions, velocities, element states) and computes its
// forces, its stable time step and its energies. The run loop (simulation.hpp) drives it.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "solver/fastener_contact.hpp"
#include "solver/model.hpp"
#include "solver/parallel.hpp"
#include "solver/rigid_body.hpp"
#include "solver/surface_contact.hpp"
#include "solver/spg_particles.hpp"

namespace solver {

/// Totals over the domain at one instant (energies in force x length).
struct GlobalState {
  double time = 0.0, dt = 0.0;
  double kinetic = 0.0, external_work = 0.0;
  double internal = 0.0;   ///< work of the stresses, plastic work, bulk viscosity and hourglass included
  double hourglass = 0.0;  ///< the hourglass part of `internal`, reported on its own
  double contact = 0.0;  ///< energy taken by contact: stored in the penalty springs plus friction
  Vec3 momentum = Vec3::Zero(), angular_momentum = Vec3::Zero();  ///< angular: about the origin
};

/// Why a run cannot go on: which element or node, which cycle, what happened.
struct NumericalFailure {
  std::string message;
};

/// The reaction of one prescribed-motion or SPC group, as bndout.csv reports it.
struct Reaction {
  std::string kind;  ///< "prescribed" or "spc"
  std::int64_t set = 0;
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
};

/// An element's mass at the start (rho t A for a shell, rho V for a hexahedron): what a domain
/// lumps at its nodes.
double shell_element_mass(const Model& model, std::size_t element);
double solid_element_mass(const Model& model, std::size_t element);

class Domain {
 public:
  /// Precondition: `model` was built without errors; it must outlive the domain (borrowed).
  explicit Domain(const Model& model);

  /// The largest stable step for the current geometry, TSSFAC included, and the element that sets
  /// it (shells numbered first, then solids from n_shells on, then SPG particles from n_shells +
  /// n_solids on). With mass scaling (DT2MS), adds the
  /// mass that keeps every shell at its target step (solids are not mass-scaled yet).
  /// After a fall of the stable step, the first step is shorter still, so that the kick over the
  /// mean of the last step and this one is stable (after_previous_step()).
  double stable_time_step(int* controlling_element = nullptr);
  /// The stable step of the last stable_time_step() before that shortening (TSSFAC included).
  [[nodiscard]] double last_stable_step() const { return stable_step_; }
  [[nodiscard]] const std::vector<SurfaceContact>& contacts() const { return contacts_; }
  [[nodiscard]] const std::vector<FastenerContact>& fastener_contacts() const { return fastener_contacts_; }
  /// True when every position, velocity, thickness and stress is finite (a frame can be written).
  [[nodiscard]] bool all_finite() const;
  /// Wall seconds spent so far in element forces and in contact (the rest of a step is the rest).
  [[nodiscard]] double element_seconds() const { return element_seconds_; }
  [[nodiscard]] double contact_seconds() const { return contact_seconds_; }
  /// Mass added by mass scaling so far (the same units as the model's density times volume).
  [[nodiscard]] double added_mass() const { return added_mass_; }

  /// Advances from t to t + dt. Returns a failure (and leaves the state at t) when an element
  /// inverts or a value stops being finite. Energies, momenta and reactions computed on the way
  /// describe the state at t (the start of the step); time() is t + dt afterwards.
  std::optional<NumericalFailure> step(double dt);
  /// The first half of step(): the forces at the current positions (element stresses advanced
  /// with the last half step's velocities), once per cycle; step() then uses them. Lets another
  /// domain read the forces at a synchronisation point (driven_forces()) before this domain moves.
  std::optional<NumericalFailure> prepare();

  /// Totals at the start of the last step (see step()).
  [[nodiscard]] const GlobalState& global() const { return global_; }
  [[nodiscard]] std::int64_t cycle() const { return cycle_; }
  [[nodiscard]] double time() const { return time_; }  ///< the time the positions are at
  [[nodiscard]] const std::vector<Vec3>& positions() const { return x_; }
  [[nodiscard]] const std::vector<Vec3>& velocities() const { return v_; }
  [[nodiscard]] const std::vector<ShellElementState>& element_states() const { return elements_; }
  [[nodiscard]] const std::vector<HexState>& solid_states() const { return solid_states_; }
  /// The MC-SPG particles (empty for a model without SPG parts).
  [[nodiscard]] const SpgParticles& particles() const { return *particles_; }
  [[nodiscard]] const std::vector<double>& masses() const { return mass_; }  ///< lumped, per node
  [[nodiscard]] double total_mass() const;
  /// Per rigid body (Model::rigid_bodies order), the force and the moment about its centre that
  /// the rest of the model put on it in the last step, in all and split by the deformable body
  /// its nodes are attached to or touch (deformable parts that share nodes are one body, named by
  /// its lowest part index): a fastener's load from each sheet, its SPG and hexahedron rings
  /// together.
  struct BodyLoad {
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    std::vector<std::tuple<int, Vec3, Vec3>> by_part;  ///< part, force, moment
  };
  [[nodiscard]] const std::vector<BodyLoad>& rigid_body_loads() const { return body_load_; }
  /// The rigid bodies' state (Model::rigid_bodies order).
  [[nodiscard]] const std::vector<RigidBody>& rigid_bodies() const { return bodies_; }
  /// After prepare(): the surface contacts' load now on each deformable body (named as in
  /// BodyLoad) that has contact nodes: part, force, moment about the origin. A joint's sheets pass
  /// load to each other this way besides through the fastener.
  [[nodiscard]] std::vector<std::tuple<int, Vec3, Vec3>> contact_loads() const;
  /// Reactions of the prescribed motions (in Model::prescribed order) and of the SPC nodes
  /// (one entry for all of them), from the last step.
  [[nodiscard]] const std::vector<Reaction>& reactions() const { return reactions_; }

  // --- two-scale coupling (shell_coupling.hpp, two_scale_system.hpp) --------------------------
  /// Meso side, at set-up: the nodes another domain moves (coupling points). Their mass leaves
  /// this domain (the coupling moves it to the host shell nodes; returned here per node); from
  /// then on every step takes their velocities from set_driven_velocities() and reports the
  /// impulse this domain's elements put on them (driven_impulses()). Precondition: none of them
  /// is an SPG particle, a rigid body node or otherwise constrained; called once, before any step.
  std::vector<double> drive_nodes(std::vector<int> nodes);
  /// Before each step: v^{n+1/2} of the driven nodes, in drive_nodes() order.
  void set_driven_velocities(std::span<const Vec3> velocities);
  /// After a step: per driven node, the impulse (force x time) this domain put on it in the
  /// step's velocity update, f dt_average with f the net force of its elements at the node.
  [[nodiscard]] const std::vector<Vec3>& driven_impulses() const { return driven_impulse_; }
  /// After prepare(): per driven node, the net force of this domain's elements on it now.
  [[nodiscard]] const std::vector<Vec3>& driven_forces() const { return driven_force_; }
  /// Meso side, at set-up: from the first stable step on, particles whose step falls below
  /// `floor` times the particles' step at the start get the mass that holds them there, until
  /// the added mass reaches `budget` times the domain's mass (added_mass(); the kinetic energy
  /// the added mass takes at the particle's speed counts as external work). `floor` 0: off.
  /// Precondition: 0 <= floor < 1, budget >= 0; called before the first stable_time_step().
  void hold_particle_step(double floor, double budget);
  [[nodiscard]] bool particle_mass_budget_reached() const { return particle_budget_reached_; }
  /// Macro side, at set-up: mass and rotary inertia moved here from coupling points.
  void add_nodal_mass(int node, double mass, double inertia);
  /// Before a step: an impulse and a moment impulse for the next velocity update at `node` (the
  /// coupling's gathered impulses); counted in the external work; cleared by step().
  void add_impulse(int node, const Vec3& impulse, const Vec3& moment_impulse);
  /// Shells' current thickness (ISTUPD) per element.
  [[nodiscard]] double shell_thickness(std::size_t element) const { return elements_[element].thickness; }
  [[nodiscard]] const std::vector<Vec3>& angular_velocities() const { return w_; }

 private:
  /// The largest step after the last one that keeps the first kick stable at a stable step `stable`.
  [[nodiscard]] double after_previous_step(double stable) const;
  void compute_forces(double dt_previous, std::optional<NumericalFailure>& failure);
  void apply_constraints(double t_half, double t_next, double dt_average, double dt);
  void advance_rigid_bodies(double t_half, double t_next, double dt_average, double dt);
  void prescribe_rigid_motion(std::size_t body, double t_half, double t_next, double dt_average, double dt);

  const Model& model_;
  std::vector<Vec3> x_, v_, w_, force_, moment_;
  std::vector<double> mass_, inertia_;
  std::vector<ShellElementState> elements_;
  std::vector<SurfaceContact> contacts_;
  std::vector<Vec3> contact_force_, previous_contact_force_;
  std::vector<FastenerContact> fastener_contacts_;
  std::vector<int> fastener_nodes_;    // every node of a fastener contact, once
  std::vector<Vec3> fastener_force_;   // per node: the fastener contacts' force (external convention)
  std::vector<ShellForces> element_forces_;                 // per element, last force evaluation
  std::vector<double> element_time_step_;                  // per element, scratch of stable_time_step()
  std::vector<double> element_mass_scale_;                 // density factor from mass scaling (1: none)
  double added_mass_ = 0.0;
  double stable_step_ = 0.0;   // the last stable_time_step() before the shortening after a fall
  double penalty_step_ = 0.0;  // the same with the particles' row bounds alone, for the contacts' penalty
  double element_seconds_ = 0.0, contact_seconds_ = 0.0;
  bool mass_scaling_started_ = false;
  double particle_step_floor_ = 0.0, particle_mass_budget_ = 0.0;  // hold_particle_step(): fraction, then mass
  double particle_target_step_ = 0.0;                               // set by the first stable_time_step()
  bool particle_budget_reached_ = false;
  std::vector<std::pair<int, double>> particle_mass_added_;         // scratch of stable_time_step()
  void add_element_mass(std::size_t element, double mass);
  void add_particle_mass();  // hold_particle_step()'s mass, where a particle's step is below the floor
  // The group (deformable body, by its lowest part index) of the first non-rigid element at a node (-1: none).
  [[nodiscard]] int deformable_part_at(std::size_t node) const;
  std::vector<int> part_group_;  // per part: the lowest part index of the deformable parts sharing nodes with it
  std::vector<std::size_t> corner_offset_, corners_;      // node -> element corners (4 e + k)
  std::vector<double> element_mass_;
  std::vector<Vec3> reaction_force_, reaction_moment_;  // per node, last step
  BalancedBlocks element_blocks_, solid_blocks_;        // the element loops' split over threads
  std::vector<HexState> solid_states_;
  std::vector<HexForces> solid_forces_;                 // per hexahedron, last force evaluation
  std::vector<double> solid_time_step_;                 // per hexahedron, scratch of stable_time_step()
  std::vector<double> particle_step_elsewhere_;         // per particle: the smallest step of other elements at its node
  std::vector<double> solid_mass_;                      // per hexahedron, rho V at the start
  std::vector<MaterialLaw> laws_;
  std::optional<SpgParticles> particles_;               // set once the nodal masses are known
  std::vector<RigidBody> bodies_;                       // one per Model::rigid_bodies entry
  std::vector<int> contact_body_;                         // the deformable bodies with surface-contact nodes
  std::vector<std::pair<int, int>> contact_node_entry_;   // contact node, its body's entry in contact_body_
  std::vector<std::uint8_t> cracked_node_;               // per node: an MC-SPG particle that has lost a bond
  std::size_t cracked_at_bonds_ = 0;                     // the broken bonds cracked_node_ was made at
  double contact_step_ = 0.0;                            // the largest stable step so far: the contacts' penalty step
  std::vector<BodyLoad> body_load_;                     // per body, the last step's
  std::vector<std::vector<int>> body_node_part_;        // per body, per node: its entry in by_part (-1: none)
  std::vector<std::vector<Vec3>> body_offsets_;         // per body, its nodes relative to the centre (body frame)                    // one per material
  std::vector<Vec3> previous_reaction_force_, previous_reaction_moment_;
  std::vector<Reaction> reactions_;
  GlobalState global_;
  std::int64_t cycle_ = 0;
  double time_ = 0.0;
  double dt_previous_ = 0.0;
  std::vector<Vec3> x_previous_, v_old_, w_old_;
  std::vector<Vec3> rotation_increment_;  // w^{n-1/2} dt of the last step, for external work of moments
  std::vector<int> driven_;                // coupling points this domain does not move itself
  std::vector<Vec3> driven_velocity_, driven_impulse_, driven_force_;
  std::int64_t prepared_cycle_ = -1;       // the cycle whose forces prepare() computed
  std::vector<int> impulse_node_;          // where add_impulse() put something for the next step
  std::vector<Vec3> impulse_, moment_impulse_;  // per node, for the next step
  std::vector<unsigned char> has_impulse_;      // per node: listed in impulse_node_
};

}  // namespace solver
