// Rigid bodies against closed-form answers: the inertia of point masses, a torque-free tumbling
// body that keeps its angular momentum exactly and its kinetic energy to the accuracy of the
// midpoint rule, attached points that keep their distances and move with the body's velocity,
// and the spin-up of a principal axis under a constant torque.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "solver/rigid_body.hpp"

using namespace solver;

namespace {

// Six unit masses at +-2 on x, +-1.5 on y and +-1 on z: principal moments 6.5, 10 and 12.5.
struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> m;
};
Cloud asymmetric_body() {
  Cloud c;
  const double a = 2.0, b = 1.5, z = 1.0;
  for (double s : {-1.0, 1.0}) {
    c.x.emplace_back(s * a, 0, 0), c.m.push_back(1.0);
    c.x.emplace_back(0, s * b, 0), c.m.push_back(1.0);
    c.x.emplace_back(0, 0, s * z), c.m.push_back(1.0);
  }
  return c;
}

}  // namespace

TEST(RigidBody, InertiaOfPointMasses) {
  const Cloud c = asymmetric_body();
  const RigidBody body = rigid_body_from_points(c.x, c.m);
  EXPECT_DOUBLE_EQ(body.mass, 6.0);
  EXPECT_LT(body.centre.norm(), 1e-15);
  // I_xx = sum m (y^2 + z^2) = 2 (1.5^2 + 1) = 6.5; I_yy = 2 (4 + 1) = 10; I_zz = 2 (4 + 2.25) = 12.5.
  EXPECT_NEAR(body.inertia_body(0, 0), 6.5, 1e-14);
  EXPECT_NEAR(body.inertia_body(1, 1), 10.0, 1e-14);
  EXPECT_NEAR(body.inertia_body(2, 2), 12.5, 1e-14);
  EXPECT_NEAR(body.inertia_body(0, 1), 0.0, 1e-14);
}

TEST(RigidBody, TorqueFreeTumblingKeepsMomentumAndEnergy) {
  // Spinning mostly about the major axis with a wobble (a stable, precessing motion), 20 turns
  // at 2,000 steps per turn: the angular momentum cannot change (no torque, kept in the global
  // frame), the kinetic energy changes by the midpoint rule's O((w dt)^2) and does not drift.
  const Cloud c = asymmetric_body();
  RigidBody body = rigid_body_from_points(c.x, c.m);
  body.angular_momentum = body.inertia_body * Vec3(0.3, 0.2, 2.0 * M_PI);
  const Vec3 momentum = body.angular_momentum;
  const double energy = kinetic_energy(body), dt = 1.0 / 2000.0;
  double worst = 0.0;
  for (int step = 0; step < 20 * 2000; ++step) {
    advance(body, Vec3::Zero(), Vec3::Zero(), dt, dt);
    worst = std::max(worst, std::fabs(kinetic_energy(body) / energy - 1.0));
  }
  EXPECT_LT((body.angular_momentum - momentum).norm(), 1e-12 * momentum.norm());
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT((body.rotation * body.rotation.transpose() - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(body.rotation.determinant(), 1.0, 1e-12);
}

TEST(RigidBody, AttachedPointsFollowTheBody) {
  const Cloud c = asymmetric_body();
  RigidBody body = rigid_body_from_points(c.x, c.m);
  body.velocity = Vec3(1.0, -2.0, 0.5);
  body.angular_momentum = body.inertia_body * Vec3(1.0, 2.0, 3.0);
  const Vec3 a(0.3, -0.7, 1.1), b(-1.2, 0.4, 0.2);  // two points of the body (offsets at the start)
  const double distance = (a - b).norm(), dt = 1e-4;
  for (int step = 0; step < 1000; ++step) advance(body, Vec3::Zero(), Vec3::Zero(), dt, dt);
  EXPECT_NEAR((point_position(body, a) - point_position(body, b)).norm(), distance, 1e-12);
  // The velocity of a point against the central difference of its positions: O(dt^2).
  RigidBody before = body, after = body;
  advance(after, Vec3::Zero(), Vec3::Zero(), dt, dt);
  const Vec3 moved = (point_position(after, a) - point_position(before, a)) / dt;
  EXPECT_LT((moved - point_velocity(body, a)).norm(), 1e-3 * point_velocity(body, a).norm());
}

TEST(RigidBody, ConstantTorqueSpinsUpAPrincipalAxis) {
  // About a principal axis there is no gyroscopic coupling: w = T t / I_zz exactly.
  const Cloud c = asymmetric_body();
  RigidBody body = rigid_body_from_points(c.x, c.m);
  const double torque = 5.0, dt = 1e-3;
  for (int step = 0; step < 1000; ++step) advance(body, Vec3::Zero(), Vec3(0, 0, torque), dt, dt);
  EXPECT_NEAR(angular_velocity(body).z(), torque * 1.0 / 12.5, 1e-12);
  EXPECT_NEAR(angular_velocity(body).x(), 0.0, 1e-12);
}
