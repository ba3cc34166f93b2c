#pragma once
// The two-scale model advanced in one process (paper Fig. 4): the macro domain takes its step;
// then each meso domain takes as many substeps as its own stable step needs to reach the same
// time exactly, its coupling points driven by their host shells, and accumulates the impulses it
// put on them (the paper's coupling momentum P_c and its moment). The macro domain's velocity
// update at each synchronisation point takes the meso domains' forces on the points at that
// instant (a central difference across the scales: with one substep per step the scheme is the
// single-domain one) plus the difference between the window's accumulated impulses and what it
// was given for them, so that momentum is kept exactly. Sending the accumulated impulse alone, a
// window late, would act as negative damping at the interface (measured: the assembly of the
// coupling tests blows up within 300 steps).
//
// Ownership: the system owns the split models, the domains and the couplings; it borrows
// nothing from the whole model after construction.

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "solver/domain.hpp"
#include "solver/shell_coupling.hpp"
#include "solver/two_scale_model.hpp"

namespace solver {

/// What one meso domain did so far.
struct MesoDomainStatistics {
  std::int64_t id = 0;
  std::int64_t substeps = 0;     ///< meso steps taken
  int largest_ratio = 0, smallest_ratio = 0;  ///< substeps per macro step, over the run
  double seconds = 0.0;          ///< wall time in the domain's steps and stable steps
  double last_step = 0.0;        ///< its last substep
};

class TwoScaleSystem {
 public:
  /// Splits `whole` into its domains and sets up the couplings (projection, mass moved to the
  /// host nodes); a model without meso domains is the macro domain alone. Precondition: `whole`
  /// was built without errors and outlives the system. Throws CouplingSetupError for a coupling
  /// that cannot be set up (an input error).
  explicit TwoScaleSystem(const Model& whole);
  TwoScaleSystem(const TwoScaleSystem&) = delete;  // the domains hold references into split_
  TwoScaleSystem& operator=(const TwoScaleSystem&) = delete;

  /// The macro step: the macro domain's stable step, combined with the step the coupling
  /// points' stiffness asks of their host nodes, at most NSMAX (or exactly NSFIX) times the
  /// smallest meso domain's stable step. `controlling` as Domain::stable_time_step, of the macro
  /// model; -1 when a meso domain's step limits it.
  double stable_time_step(int* controlling = nullptr);

  /// Advances every domain from t to t + dt. A meso domain's failure is returned with its id.
  std::optional<NumericalFailure> step(double dt);

  /// Totals over all domains: energies and momenta of the macro domain (with the coupling
  /// points' mass) and of the meso domains (without it), their external work including the
  /// exchange at the interfaces.
  [[nodiscard]] GlobalState global() const;
  [[nodiscard]] double time() const { return macro_.time(); }
  [[nodiscard]] std::int64_t cycle() const { return macro_.cycle(); }
  [[nodiscard]] const TwoScaleModel& split() const { return split_; }
  /// The macro domain's model: the whole model itself when it has no meso domain.
  [[nodiscard]] const Model& macro_model() const { return macro_model_; }
  [[nodiscard]] const Domain& macro() const { return macro_; }
  [[nodiscard]] const std::vector<Domain>& meso() const { return meso_; }
  [[nodiscard]] Domain& meso_domain(std::size_t d) { return meso_[d]; }
  /// The host nodes' stable step with the coupling points' stiffness (before TSSFAC; infinite
  /// without couplings).
  [[nodiscard]] double coupling_step() const { return coupling_step_; }
  [[nodiscard]] const std::vector<ShellCoupling>& couplings() const { return couplings_; }
  [[nodiscard]] const std::vector<MesoDomainStatistics>& statistics() const { return statistics_; }
  /// Wall seconds: the macro domain's steps and stable steps; the exchange between the scales
  /// (projection of the kinematics, gathering of the impulses). Each meso domain's are in its
  /// statistics.
  [[nodiscard]] double macro_seconds() const { return macro_seconds_; }
  [[nodiscard]] double coupling_seconds() const { return coupling_seconds_; }
  /// The impulse the meso domains put on the coupling points that the macro domain has not been
  /// given yet (negative where it was given ahead): part of the momentum between two steps.
  [[nodiscard]] Vec3 impulse_in_transit() const;
  /// The reactions of the whole model's prescribed motions (in Model::prescribed order) and of
  /// its SPC nodes (one entry last), summed over the domains.
  [[nodiscard]] std::vector<Reaction> reactions() const;
  [[nodiscard]] std::size_t broken_bonds() const;
  [[nodiscard]] double added_mass() const;  ///< by mass scaling, all domains
  [[nodiscard]] double total_mass() const;
  [[nodiscard]] double part_mass(int part) const;
  [[nodiscard]] bool all_finite() const;
  /// Position and velocity of a node of the whole model, wherever it lives.
  [[nodiscard]] const Vec3& position(int whole_node) const;
  [[nodiscard]] const Vec3& velocity(int whole_node) const;

 private:
  TwoScaleModel split_;
  const TwoScaleControl control_;
  const Model& macro_model_;  // the whole model, or split_.macro.model
  Domain macro_;
  std::vector<Domain> meso_;
  std::vector<ShellCoupling> couplings_;
  std::vector<std::vector<Vec3>> velocity_, impulse_;  // per coupling, per point: driven velocity, impulse given
  std::vector<std::vector<Vec3>> bank_;  // per coupling, per point: impulse the meso put on it, less what the macro got
  double macro_dt_previous_ = 0.0;
  double coupling_step_ = std::numeric_limits<double>::infinity();  // the host nodes' step with the points' stiffness (no TSSFAC)
  std::vector<MesoDomainStatistics> statistics_;
  std::vector<Reaction> reaction_names_;  // the whole model's reactions, zero: kinds and set ids
  double macro_seconds_ = 0.0, coupling_seconds_ = 0.0;
};

}  // namespace solver
