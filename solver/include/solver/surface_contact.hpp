#pragma once
// Penalty contact between surfaces: *CONTACT_AUTOMATIC_SINGLE_SURFACE (every node of the contact
// parts against every shell segment of the same parts, both sides, the surfaces offset by half
// the shell thickness) and *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE (the nodes of each of two sets
// of parts against the other set's segments: its shells as above, and the exterior faces of its
// solids, hexahedra and MC-SPG alike, one-sided: a node is in contact when it lies behind the
// face nearest to it, at most half the depth of the face's element). The second form is what
// keeps a joint's two sheets from passing through each other in a meso domain.
//
// Penalty forces with a stiffness from the masses and the time step (LS-DYNA's soft constraint
// form, stable for any pair of materials), Coulomb friction: a tangential spring per node that
// sticks until it carries mu N, then slips (coulomb_friction.hpp), one for its solid face and one
// for all the shell segments it touches (shared among them by their normal forces). Candidate
// pairs come from a bucket grid, rebuilt when nodes have moved far enough to matter.
//
// Units: the model's. Ownership: borrows the model, owns its search state.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/model.hpp"

namespace solver {

class SurfaceContact {
 public:
  /// Precondition: `model` outlives the contact (borrowed); `definition` indexes into it; the
  /// solids of a surface-to-surface contact have positive volume (outward face normals).
  SurfaceContact(const Model& model, const ContactDefinition& definition, const std::vector<double>& shell_thickness);

  /// Adds the contact forces for positions `x` and velocities `v` (mid-step) into `force`.
  /// `mass` are the nodal masses, `dt` the penalty's step (the domain's largest stable step so
  /// far, never one shortened to meet an output or end time: the stiffness scales with 1/dt^2); `cracked` flags the nodes of MC-SPG
  /// particles that have lost a bond (empty: none), whose solid faces are no contact surface.
  void add_forces(double time, const std::vector<Vec3>& x, const std::vector<Vec3>& v, const std::vector<double>& mass,
                  double dt, std::span<const std::uint8_t> cracked, std::vector<Vec3>& force);

  [[nodiscard]] std::size_t n_candidates() const { return candidates_.size(); }
  [[nodiscard]] std::size_t n_active() const { return n_active_; }
  [[nodiscard]] std::int64_t n_searches() const { return n_searches_; }
  /// Segments whose contact thickness was reduced to half their shortest edge.
  [[nodiscard]] std::size_t n_thinned() const { return n_thinned_; }
  /// The contact's nodes (model node indices, sorted).
  [[nodiscard]] const std::vector<int>& nodes() const { return nodes_; }
  /// Segments: shells, then the solids' exterior faces (surface to surface only).
  [[nodiscard]] std::size_t n_segments() const { return segments_.size(); }

 private:
  void search(const std::vector<Vec3>& x);
  /// A solid's face (one-sided, reached behind it) rather than a shell (two-sided, offset).
  [[nodiscard]] bool is_face(std::size_t segment) const { return segment_depth_[segment] > 0.0; }
  [[nodiscard]] bool has_friction() const { return definition_.static_friction > 0.0 || definition_.dynamic_friction > 0.0; }
  /// mu at a sliding speed (FS, FD, DC).
  [[nodiscard]] double friction_coefficient(double slip) const;
  /// The shell pairs' friction (one spring per node), added to their pair forces.
  void add_shell_friction(const std::vector<Vec3>& v);

  const Model& model_;
  ContactDefinition definition_;
  std::vector<int> nodes_;                  // contact nodes (model node indices)
  std::vector<double> node_thickness_;      // per contact node: the thickest shell attached
  std::vector<std::size_t> neighbour_offset_;  // per contact node: nodes of its own elements,
  std::vector<int> neighbours_;                // sorted (compressed rows); their segments are skipped
  std::vector<std::array<int, 4>> segments_;  // model node indices (N3 = N4: triangle)
  std::vector<double> segment_thickness_;     // a shell's contact thickness; a solid face's: 0
  // Surface to surface: the side (0 or 1) of each node and segment (pairs only across sides), and
  // per segment its reach behind a solid face (half its element's depth; 0 for a shell).
  bool two_surface_ = false;
  std::vector<std::uint8_t> node_side_, segment_side_;
  std::vector<double> segment_depth_;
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
  std::vector<double> pair_distance_;  // a solid face's pair: the node's distance to the face
  std::vector<double> pair_overlap_;   // a solid face's pair: how far the node is in beyond its allowance
  std::vector<Vec3> pair_normal_;      // the pair's unit normal (a solid face's, or towards a shell's node)
  std::vector<Vec3> node_friction_;    // per contact node: the friction force of its face contact
  // A shell pair's normal force (0: none), tangential stiffness times dt and segment velocity;
  // per contact node the friction force of its shell contacts, and whether it touched a shell
  // at this call (a buffer).
  std::vector<double> pair_normal_force_, pair_stiffness_dt_;
  std::vector<Vec3> pair_segment_velocity_, shell_friction_;
  std::vector<std::uint8_t> shell_touching_;
  // Per contact node, against solid faces: in contact at the last call, and the overlap it had
  // when it came into contact (shrinking as it comes out); a buffer for the next call's flags.
  std::vector<std::uint8_t> face_in_contact_, face_touching_;
  std::vector<double> face_allowance_;
  double margin_ = 0.0;
  std::int64_t calls_ = 0, n_searches_ = 0;
  std::size_t n_active_ = 0;
  std::size_t n_thinned_ = 0;
};

}  // namespace solver
