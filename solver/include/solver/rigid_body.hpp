#pragma once
// A rigid body (the bolt or screw of a joint, *MAT_RIGID): its mass properties from lumped point
// masses, and its motion by central differences. The translation is that of a point mass at the
// centre of mass; the rotation follows the angular momentum about the centre, kept in the global
// frame (L^{n+1/2} = L^{n-1/2} + dt T^n, exactly constant without torque), with the orientation
// turned by the implicit midpoint rule: R^{n+1} = exp(dt w) R^n, where w is the angular velocity
// the momentum gives at the half-turned orientation. R stays orthonormal to round-off.
//
// Units: consistent (mass, length, time). Inertia is about the centre of mass.

#include <span>

#include <Eigen/Core>

namespace solver {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct RigidBody {
  double mass = 0.0;
  Vec3 centre = Vec3::Zero();
  Mat3 inertia_body = Mat3::Identity();  ///< about the centre, in the body frame (the global frame at the start)
  Mat3 rotation = Mat3::Identity();      ///< body frame to global frame
  Vec3 velocity = Vec3::Zero();          ///< of the centre, at the last half step
  Vec3 angular_momentum = Vec3::Zero();  ///< about the centre, global frame, at the last half step
};

/// Mass, centre and inertia of point masses `mass[i]` at `x[i]` (plus rotary inertia `inertia[i]`
/// about each point's own centre, isotropic; may be empty). Points without mass give a body of
/// mass 0 centred at their mean, which advance() leaves where it is.
RigidBody rigid_body_from_points(std::span<const Vec3> x, std::span<const double> mass, std::span<const double> inertia = {});

/// The angular velocity (global frame) the body's momentum gives at its orientation.
Vec3 angular_velocity(const RigidBody& body);
double kinetic_energy(const RigidBody& body);

/// One step: force and torque (about the centre, global) at t^n change the velocity and the
/// angular momentum over `dt_average` (kick); then the centre and the orientation move over `dt`
/// (drift). Between the two a caller may prescribe velocities. A body of mass 0 does not move.
void kick(RigidBody& body, const Vec3& force, const Vec3& torque, double dt_average);
void drift(RigidBody& body, double dt);
inline void advance(RigidBody& body, const Vec3& force, const Vec3& torque, double dt_average, double dt) {
  kick(body, force, torque, dt_average);
  drift(body, dt);
}

/// Sets one component (global axes) of the angular velocity, keeping the others: the angular
/// momentum becomes R I R^T w.
void set_angular_velocity(RigidBody& body, int axis, double value);

/// Where a point of the body goes and how fast: `offset` is its position relative to the centre
/// in the body frame (the global offset at the start).
inline Vec3 point_position(const RigidBody& body, const Vec3& offset) { return body.centre + body.rotation * offset; }
Vec3 point_velocity(const RigidBody& body, const Vec3& offset);

}  // namespace solver
