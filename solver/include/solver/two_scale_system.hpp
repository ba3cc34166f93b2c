#pragma once
// The two-scale model advanced step by step (paper Fig. 4): the macro domain takes its step;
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
// A meso domain talks to the macro side only through a MesoReport (forces, impulses, positions
// at its coupling points, its totals) and the velocities of its points: the same exchange in one
// process and across MPI ranks (meso_exchange.hpp), so that both give the same numbers. Under
// MPI rank 0 holds the macro domain and runs step(); the other ranks call serve().
//
// A model without meso domains is the macro domain alone. Ownership: the system owns the split
// models, the domains and the couplings; it borrows the whole model (which must outlive it) and
// the exchange.

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/domain.hpp"
#include "solver/meso_exchange.hpp"
#include "solver/shell_coupling.hpp"
#include "solver/two_scale_model.hpp"

namespace solver {

/// What one meso domain did so far.
struct MesoDomainStatistics {
  std::int64_t id = 0;
  int rank = 0;                  ///< the MPI rank that advances it
  std::int64_t substeps = 0;     ///< meso steps taken
  int largest_ratio = 0, smallest_ratio = 0;  ///< substeps per macro step, over the run
  int last_ratio = 0;            ///< substeps in the last window
  double seconds = 0.0;          ///< wall time in the domain's steps and stable steps
  double last_step = 0.0;        ///< its last substep
  double added_mass = 0.0;       ///< mass added to its particles to hold their step (MSFAC)
  bool mass_budget_reached = false;  ///< MSMAX stopped it: the step fell below the floor after
};

/// What a meso domain tells the macro side at a synchronisation point (its state at t^n).
struct MesoReport {
  double stable_step = 0.0;
  std::vector<Vec3> force;     ///< per coupling point (the domain's drive order): the domain's force on it now
  std::vector<Vec3> impulse;   ///< per point: the impulse it put on it over the last window
  std::vector<Vec3> position;  ///< per point: where it is
  GlobalState global;
  std::size_t broken_bonds = 0;
  Vec3 fastener_force = Vec3::Zero(), fastener_moment = Vec3::Zero();  ///< jntforc.csv: the first sheet's load on the rigid bodies and, by their contact, on the other sheets; without a rigid body (a weld), its first coupling's load on the domain
  bool finite = true;
  std::vector<Reaction> reactions;
  MesoDomainStatistics statistics;
  std::string failure;  ///< empty: none
};

class TwoScaleSystem {
 public:
  /// Splits `whole` into its domains and sets up the couplings (projection, mass moved to the
  /// host nodes). With an active `exchange` the meso domains are shared out over the ranks
  /// (RANK, then DIST: by cost, rank 0's including the macro domain; or round robin) and each
  /// rank keeps the domains it advances. Precondition: `whole` was built without errors and
  /// outlives the system; every rank builds the same model. Throws CouplingSetupError for a
  /// coupling that cannot be set up (an input error; every rank throws it).
  explicit TwoScaleSystem(const Model& whole, const MesoExchange* exchange = nullptr);
  ~TwoScaleSystem();
  TwoScaleSystem(const TwoScaleSystem&) = delete;  // the domains hold references into split_
  TwoScaleSystem& operator=(const TwoScaleSystem&) = delete;

  /// Rank 0 (or the only process). The macro step: the macro domain's stable step, combined
  /// with the step the coupling points' stiffness asks of their host nodes, at most NSMAX (or
  /// exactly NSFIX) times the smallest meso domain's stable step. `controlling` as
  /// Domain::stable_time_step, of the macro model; -1 - d when meso domain d's step limits it.
  double stable_time_step(int* controlling = nullptr);
  /// Rank 0: advances every domain from t to t + dt. A meso domain's failure is returned with its id.
  std::optional<NumericalFailure> step(double dt);
  /// Rank 0: tells the other ranks that the run is over (also done by the destructor).
  void stop();
  /// Ranks other than 0: advance the local meso domains window by window as rank 0 orders,
  /// calling `after_window(time)` after each, until rank 0 stops.
  void serve(const std::function<void(double)>& after_window);

  /// Totals over all domains: energies and momenta of the macro domain (with the coupling
  /// points' mass) and of the meso domains (without it), their external work including the
  /// exchange at the interfaces.
  [[nodiscard]] GlobalState global() const;
  [[nodiscard]] double time() const { return macro_->time(); }
  [[nodiscard]] std::int64_t cycle() const { return macro_->cycle(); }
  [[nodiscard]] const TwoScaleModel& split() const { return split_; }
  /// The macro domain's model: the whole model itself when it has no meso domain.
  [[nodiscard]] const Model& macro_model() const { return macro_model_; }
  [[nodiscard]] const Domain& macro() const { return *macro_; }
  [[nodiscard]] std::size_t n_meso() const { return meso_.size(); }
  /// True when meso domain `d` is advanced by this process; meso_domain(d) then exists.
  [[nodiscard]] bool local(std::size_t d) const { return meso_[d] != nullptr; }
  [[nodiscard]] const Domain& meso_domain(std::size_t d) const { return *meso_[d]; }
  [[nodiscard]] Domain& meso_domain(std::size_t d) { return *meso_[d]; }
  [[nodiscard]] const std::vector<ShellCoupling>& couplings() const { return couplings_; }
  [[nodiscard]] std::vector<MesoDomainStatistics> statistics() const;
  /// Per meso domain: the force and moment (about the body's centre) that its first sheet (the
  /// lowest-numbered deformable part attached) puts on its rigid bodies, the fastener, at the
  /// last synchronisation point, and its broken bonds (jntforc.csv).
  struct FastenerLoad {
    std::int64_t id = 0;
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    std::size_t broken_bonds = 0;
  };
  [[nodiscard]] std::vector<FastenerLoad> fastener_loads() const;
  /// The host nodes' stable step with the coupling points' stiffness (before TSSFAC; infinite
  /// without couplings).
  [[nodiscard]] double coupling_step() const { return coupling_step_; }
  /// Wall seconds: the macro domain's steps and stable steps; the coupling between the scales
  /// (projection of the kinematics, gathering of the impulses). Each meso domain's are in its
  /// statistics.
  [[nodiscard]] double macro_seconds() const { return macro_seconds_; }
  [[nodiscard]] double coupling_seconds() const { return coupling_seconds_; }
  /// Rank 0 under MPI: the messages to and from the other ranks, waiting for them included.
  [[nodiscard]] double exchange_seconds() const { return exchange_seconds_; }
  /// The impulse the meso domains put on the coupling points that the macro domain has not been
  /// given yet (negative where it was given ahead): part of the momentum between two steps.
  [[nodiscard]] Vec3 impulse_in_transit() const;
  /// The reactions of the whole model's prescribed motions (in Model::prescribed order) and of
  /// its SPC nodes (one entry last), summed over the domains.
  [[nodiscard]] std::vector<Reaction> reactions() const;
  [[nodiscard]] std::size_t broken_bonds() const;
  [[nodiscard]] double added_mass() const;  ///< by mass scaling, all domains
  [[nodiscard]] double total_mass() const;  ///< at the start, all domains
  /// Meso domain d's mass at the start, without its coupling points' (moved to the shells).
  [[nodiscard]] double meso_mass(std::size_t d) const { return meso_mass_[d]; }
  [[nodiscard]] bool all_finite() const;
  /// True when this process holds the node of the whole model (macro, or a local meso domain).
  [[nodiscard]] bool holds(int whole_node) const;
  /// Position and velocity of a node of the whole model: a macro node, or a node of a local
  /// meso domain (precondition: holds()).
  [[nodiscard]] const Vec3& position(int whole_node) const;
  [[nodiscard]] const Vec3& velocity(int whole_node) const;

 private:
  void assign_ranks(const Model& whole);
  // Domain d's report of its current state, `previous_window` carrying the window's impulses.
  MesoReport report(std::size_t d, const MesoReport* previous_window);
  // Runs domain d's window to `end` with its points' `velocities`; its report afterwards.
  MesoReport run_window(std::size_t d, const std::vector<Vec3>& velocities, double dt, double end);

  TwoScaleModel split_;
  const TwoScaleControl control_;
  const Model& macro_model_;  // the whole model, or split_.macro.model
  const MesoExchange* exchange_;
  std::unique_ptr<Domain> macro_;
  std::vector<std::unique_ptr<Domain>> meso_;  // null where another rank advances it
  std::vector<int> owner_;                     // per meso domain: its rank
  std::vector<ShellCoupling> couplings_;
  std::vector<std::vector<std::size_t>> domain_couplings_;  // per meso domain: its couplings, in order
  std::vector<MesoReport> reports_;                         // per meso domain: the last
  std::vector<std::vector<Vec3>> velocity_, impulse_;       // per coupling, per point: driven velocity, impulse given
  std::vector<std::vector<Vec3>> bank_;  // per coupling, per point: impulse the meso put on it, less what the macro got
  std::vector<Reaction> reaction_names_;  // the whole model's reactions, zero: kinds and set ids
  std::vector<double> meso_mass_;         // per meso domain, at the start, without its points
  double macro_dt_previous_ = 0.0;
  double coupling_step_ = std::numeric_limits<double>::infinity();  // the host nodes' step with the points' stiffness (no TSSFAC)
  double macro_seconds_ = 0.0, coupling_seconds_ = 0.0, exchange_seconds_ = 0.0;
  bool stopped_ = false;
};

}  // namespace solver
