#pragma once
// *TWOSCALE_FASTENER_CONTACT: the meso nodes and particles of the sheets against the analytic
// shape of a rigid fastener (shank, head and nut: three coaxial cylinders, see
// FastenerContactDefinition; the rims of the head's and the nut's bearing faces rounded to the
// edge radius RE, as a bolt's bearing face ends in a chamfer or radius rather than a knife
// edge), instead of a tie. The shape is exact and cheap for a rigid body:
// each node's depth inside it comes from its axial and radial coordinates in the body's frame.
//
// A node inside the shape is pushed out through the nearest face of the cylinder it is deepest
// in (a node that starts inside is resisted only beyond its starting depth, which shrinks as it
// comes out: LS-DYNA's IGNORE = 1; a stored penalty energy at the start would be energy made), with LS-DYNA's soft-constraint penalty k = 0.1 SFS m / dt^2 (m the node's mass; stable for
// any material, as *CONTACT_AUTOMATIC_SINGLE_SURFACE's), plus Coulomb friction on the sliding
// relative to the fastener's surface (coulomb_friction.hpp: a tangential spring of the same
// stiffness that sticks until it carries mu times the normal force, then slips). The body takes
// the opposite force at the node's place.
//
// The contact energy (what the contact forces took out of the motion of the nodes and the body:
// the penalty's stored energy plus the friction's dissipation) is kept by the trapezoid rule on
// each step's motion, as the shell contact's; glstat.csv reports it in `contact`.
//
// Preload (PRELOAD, TPRE): over TPRE the nut's bearing face is drawn along the axis towards the
// head, as a nut turned on its thread, until the sheets under it push back with the preload
// (ramped up over the first half of TPRE, then held); after TPRE the face stays where it is and
// the fastener is rigid. What drawing the face does (its force times its travel) is external
// work: the wrench's.
//
// Units: the model's. Ownership: owns its per-node state; the definition is copied.

#include <cstddef>
#include <span>
#include <tuple>
#include <vector>

#include "solver/model.hpp"
#include "solver/rigid_body.hpp"

namespace solver {

class FastenerContact {
 public:
  /// `node_part[k]` is the deformable part (index) of definition.nodes[k] (-1: none), for the
  /// body's load split by the sheet it comes from. `body` is the fastener at the start (its
  /// centre and orientation then define the shape's frame). Precondition: sizes match.
  FastenerContact(const FastenerContactDefinition& definition, std::vector<int> node_part, const RigidBody& body);

  /// The forces at time t^n, positions `x` (t^n) with velocities `v` (t^{n-1/2}) and the body's
  /// state (its position at t^n, its velocities at t^{n-1/2}); `mass` the nodal masses, `dt` the
  /// penalty's step (the domain's largest stable step so far). Adds the forces on the nodes to `applied` (external convention) and keeps the
  /// body's.
  void add_forces(double time, std::span<const Vec3> x, std::span<const Vec3> v, std::span<const double> mass, const RigidBody& body,
                  double dt, std::span<Vec3> applied);

  [[nodiscard]] int rigid_body() const { return definition_.rigid_body; }
  /// On the body at the last add_forces(): force, moment about its centre, and by part.
  [[nodiscard]] const Vec3& body_force() const { return body_force_; }
  [[nodiscard]] const Vec3& body_moment() const { return body_moment_; }
  [[nodiscard]] const std::vector<std::tuple<int, Vec3, Vec3>>& body_load_by_part() const { return by_part_; }
  /// The contact energy so far (stored plus dissipated), and its change at the last call.
  [[nodiscard]] double energy() const { return energy_; }
  [[nodiscard]] double energy_increment() const { return energy_increment_; }
  /// Nodes in contact at the last call.
  [[nodiscard]] std::size_t n_active() const { return n_active_; }
  /// The preload: how far the nut's face has been drawn in, the force under it at the last call
  /// (along the axis), and the wrench's work at the last call (external work).
  [[nodiscard]] double nut_travel() const { return nut_travel_; }
  [[nodiscard]] double nut_force() const { return nut_force_; }
  [[nodiscard]] double preload_work_increment() const { return preload_work_increment_; }

  /// Depth of a point inside the shape (<= 0 outside) and the outward normal of the face it
  /// leaves through, both in the shape's frame at the start. Exposed for tests.
  [[nodiscard]] std::pair<double, Vec3> penetration(const Vec3& start_frame_point) const;

 private:
  FastenerContactDefinition definition_;
  std::vector<int> node_entry_;             // per node: its entry in by_part_ (-1: no deformable part)
  Vec3 start_centre_;                      // the body's centre at the start
  std::vector<Vec3> force_, previous_force_, previous_x_;  // per node
  std::vector<Vec3> friction_;                           // per node: the friction's force
  std::vector<double> initial_depth_;                      // per node: the depth it started at, less what it has come out since
  Vec3 body_force_ = Vec3::Zero(), body_moment_ = Vec3::Zero();
  Vec3 previous_body_force_ = Vec3::Zero(), previous_body_moment_ = Vec3::Zero();
  Vec3 previous_centre_ = Vec3::Zero();
  Mat3 previous_rotation_ = Mat3::Identity();
  std::vector<std::tuple<int, Vec3, Vec3>> by_part_;
  double energy_ = 0.0, energy_increment_ = 0.0;
  double nut_travel_ = 0.0, nut_force_ = 0.0, nut_stiffness_ = 0.0;  // preload state (nut_stiffness_: its contacts' penalty sum)
  double preload_work_increment_ = 0.0;
  std::size_t n_active_ = 0;
  bool first_call_ = true;
};

}  // namespace solver
