#pragma once
// *CONTACT_AUTOMATIC_SINGLE_SURFACE for shells: every node of the contact parts against every
// shell segment of the same parts, both sides, with the contact surfaces offset by half the shell
// thickness. Penalty forces with a stiffness from the masses and the time step (LS-DYNA's soft
// constraint form, stable for any pair of materials), Coulomb friction regularised by the
// tangential stiffness. Candidate pairs come from a bucket grid, rebuilt when nodes have moved
// far enough to matter.

#include <array>
#include <cstdint>
#include <vector>

#include "solver/model.hpp"

namespace solver {

class ShellContact {
 public:
  /// Precondition: `model` outlives the contact (borrowed); `definition` indexes into it.
  ShellContact(const Model& model, const ContactDefinition& definition, const std::vector<double>& shell_thickness);

  /// Adds the contact forces for positions `x` and velocities `v` (mid-step) into `force`.
  /// `mass` are the nodal masses, `dt` the stable step (not a step shortened to meet an output or
  /// end time: the penalty stiffness scales with 1/dt^2).
  void add_forces(double time, const std::vector<Vec3>& x, const std::vector<Vec3>& v, const std::vector<double>& mass,
                  double dt, std::vector<Vec3>& force);

  [[nodiscard]] std::size_t n_candidates() const { return candidates_.size(); }
  [[nodiscard]] std::size_t n_active() const { return n_active_; }
  [[nodiscard]] std::int64_t n_searches() const { return n_searches_; }
  /// Segments whose contact thickness was reduced to half their shortest edge.
  [[nodiscard]] std::size_t n_thinned() const { return n_thinned_; }

 private:
  void search(const std::vector<Vec3>& x);

  const Model& model_;
  ContactDefinition definition_;
  std::vector<int> nodes_;                  // contact nodes (model node indices)
  std::vector<double> node_thickness_;      // per contact node: the thickest shell attached
  std::vector<std::size_t> neighbour_offset_;  // per contact node: nodes of its own elements,
  std::vector<int> neighbours_;                // sorted (compressed rows); their segments are skipped
  std::vector<std::array<int, 4>> segments_;  // model node indices (N3 = N4: triangle)
  std::vector<double> segment_thickness_;
  std::vector<std::pair<int, int>> candidates_;  // (contact node, segment)
  std::vector<Vec3> x_at_search_;
  // Search buffers, kept from search to search: segment boxes, the cell grid in compressed rows.
  std::vector<Vec3> low_, high_;
  std::vector<std::size_t> cell_offset_, fill_;
  std::vector<int> cell_segments_;
  // Per candidate pair, from the last call: force on the node, the segment corners and weights.
  std::vector<Vec3> pair_force_;
  std::vector<std::array<int, 3>> pair_corner_;
  std::vector<std::array<double, 3>> pair_weight_;
  std::vector<std::uint8_t> pair_active_;
  double margin_ = 0.0;
  std::int64_t calls_ = 0, n_searches_ = 0;
  std::size_t n_active_ = 0;
  std::size_t n_thinned_ = 0;
};

}  // namespace solver
