#include "solver/rigid_body.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace solver {

RigidBody rigid_body_from_points(std::span<const Vec3> x, std::span<const double> mass, std::span<const double> inertia) {
  RigidBody body;
  for (std::size_t i = 0; i < x.size(); ++i) body.mass += mass[i], body.centre += mass[i] * x[i];
  if (!(body.mass > 0.0)) {  // massless points: a body that nothing moves (advance() leaves it)
    body.mass = 0.0;
    body.centre.setZero();
    for (const Vec3& p : x) body.centre += p / static_cast<double>(x.size());
    return body;
  }
  body.centre /= body.mass;
  body.inertia_body.setZero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 r = x[i] - body.centre;
    body.inertia_body += mass[i] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    if (!inertia.empty()) body.inertia_body += inertia[i] * Mat3::Identity();
  }
  return body;
}

namespace {

Vec3 velocity_at(const Mat3& rotation, const Mat3& inertia_body, const Vec3& momentum) {
  // w = R I^-1 R^T L: the body-frame inertia is fixed, so only a 3 x 3 solve.
  return rotation * inertia_body.ldlt().solve(rotation.transpose() * momentum);
}

Mat3 turn(const Vec3& w, double dt) {
  const double angle = w.norm() * dt;
  if (angle == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix();
}

}  // namespace

Vec3 angular_velocity(const RigidBody& body) { return velocity_at(body.rotation, body.inertia_body, body.angular_momentum); }

double kinetic_energy(const RigidBody& body) {
  return 0.5 * body.mass * body.velocity.squaredNorm() + 0.5 * body.angular_momentum.dot(angular_velocity(body));
}

void kick(RigidBody& body, const Vec3& force, const Vec3& torque, double dt_average) {
  if (!(body.mass > 0.0)) return;
  body.velocity += dt_average / body.mass * force;
  body.angular_momentum += dt_average * torque;
}

void set_angular_velocity(RigidBody& body, int axis, double value) {
  Vec3 w = angular_velocity(body);
  w[axis] = value;
  body.angular_momentum = body.rotation * (body.inertia_body * (body.rotation.transpose() * w));
}

void drift(RigidBody& body, double dt) {
  if (!(body.mass > 0.0)) return;
  body.centre += dt * body.velocity;
  // Implicit midpoint: w is the angular velocity at the orientation half-way through the turn it
  // produces, by fixed-point passes (each shrinks the error by about w dt, tiny at explicit steps).
  Vec3 w = velocity_at(body.rotation, body.inertia_body, body.angular_momentum);
  for (int pass = 0; pass < 4; ++pass) w = velocity_at(turn(w, 0.5 * dt) * body.rotation, body.inertia_body, body.angular_momentum);
  body.rotation = turn(w, dt) * body.rotation;
  // Re-orthonormalise against the slow accumulation of round-off.
  const Eigen::JacobiSVD<Mat3> svd(body.rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
  body.rotation = svd.matrixU() * svd.matrixV().transpose();
}

Vec3 point_velocity(const RigidBody& body, const Vec3& offset) {
  return body.velocity + angular_velocity(body).cross(body.rotation * offset);
}

}  // namespace solver
