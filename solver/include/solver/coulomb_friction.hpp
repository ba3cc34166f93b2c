#pragma once
// Coulomb friction for the penalty contacts, as an elastic-plastic tangential spring (the usual
// form in explicit codes): the friction force of the last step, turned onto the current tangent
// plane, is loaded by the step's sliding and capped at mu times the normal force. A contact
// sticks while its spring holds (at any sliding speed) and slips at mu N. A friction capped by
// the sliding velocity instead (never more than k v dt, k the penalty stiffness) creeps, and in
// steady sliding gives k v dt per node: for the two plates of a clamped lap sliding at 1 mm/ms,
// under a tenth of mu N (tests/verification/test_fastener_contact.cpp).
//
// Units: the model's (force, velocity, time). Stateless: the caller keeps each contact's force.

#include <Eigen/Core>

namespace solver {

/// The friction force on a contact node after one step. `previous`: its friction force of the
/// last step (zero when it was not in contact); `normal`: the contact's unit normal now;
/// `sliding`: the node's velocity relative to the surface, tangential part; `stiffness_times_dt`:
/// the tangential spring's stiffness times the step (force per velocity); `limit`: mu times the
/// normal force (>= 0).
inline Eigen::Vector3d coulomb_friction(const Eigen::Vector3d& previous, const Eigen::Vector3d& normal, const Eigen::Vector3d& sliding,
                                        double stiffness_times_dt, double limit) {
  // Turned onto the tangent plane with its size kept: a surface that turns does not unload it.
  Eigen::Vector3d force = previous - previous.dot(normal) * normal;
  const double in_plane = force.norm();
  if (in_plane > 0.0) force *= previous.norm() / in_plane;
  force -= stiffness_times_dt * sliding;
  const double size = force.norm();
  if (size > limit) force *= limit > 0.0 ? limit / size : 0.0;
  return force;
}

}  // namespace solver
