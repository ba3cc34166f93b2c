#include "solver/fastener_contact.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "solver/coulomb_friction.hpp"
#include "solver/parallel.hpp"

namespace solver {
namespace {

// Depth inside a cylinder of radius `radius` over [low, high] along the axis, for a point at
// radial distance r (direction `radial`, unit) and axial coordinate z, with the outward normal
// of the nearest face; a depth <= 0 when outside.
std::pair<double, Vec3> cylinder_depth(double radius, double low, double high, double r, double z, const Vec3& radial,
                                       const Vec3& axis) {
  if (radius <= 0.0 || r >= radius || z <= low || z >= high) return {0.0, Vec3::Zero()};
  const double side = radius - r, below = z - low, above = high - z;
  if (side <= below && side <= above) return {side, radial};
  return below < above ? std::pair{below, Vec3(-axis)} : std::pair{above, axis};
}

// cylinder_depth with the rim of its face at `face` (its low or its high end) rounded to
// `edge`: in the corner a point's depth is measured to the quarter torus of that radius, and its
// normal turns with it from the face's to the side's, so that no corner digs into what it
// presses on and the push's direction has no jump.
std::pair<double, Vec3> rounded_cylinder_depth(double radius, double low, double high, bool rounded_at_high, double edge, double r, double z,
                                               const Vec3& radial, const Vec3& axis) {
  const std::pair<double, Vec3> sharp = cylinder_depth(radius, low, high, r, z, radial, axis);
  if (edge <= 0.0 || sharp.first <= 0.0) return sharp;
  const double face = rounded_at_high ? high : low, towards = rounded_at_high ? 1.0 : -1.0;
  const double along = (z - (face - towards * edge)) * towards;  // beyond the torus' centre, towards the face
  const double across = r - (radius - edge);                       // beyond it, towards the side
  if (along <= 0.0 || across <= 0.0) return sharp;  // not in the corner
  const double distance = std::hypot(along, across);
  if (distance >= edge) return {0.0, Vec3::Zero()};  // outside the rounded rim
  return {edge - distance, Vec3((across * radial + along * towards * axis) / distance)};
}

// The rotation vector of a small rotation matrix (the step's turn of the body).
Vec3 rotation_vector(const Mat3& turn) {
  const Eigen::AngleAxisd a(turn);
  return a.angle() * a.axis();
}

}  // namespace

FastenerContact::FastenerContact(const FastenerContactDefinition& definition, std::vector<int> node_part, const RigidBody& body)
    : definition_(definition), start_centre_(body.centre) {
  definition_.axis.normalize();
  force_.assign(definition_.nodes.size(), Vec3::Zero());
  friction_.assign(definition_.nodes.size(), Vec3::Zero());
  initial_depth_.assign(definition_.nodes.size(), 0.0);
  previous_force_ = force_;
  previous_x_.assign(definition_.nodes.size(), Vec3::Zero());
  previous_centre_ = body.centre, previous_rotation_ = body.rotation;
  // Each node's entry in the load by part, found once here rather than at every contact.
  node_entry_.assign(node_part.size(), -1);
  for (std::size_t k = 0; k < node_part.size(); ++k) {
    if (node_part[k] < 0) continue;
    auto at = std::find_if(by_part_.begin(), by_part_.end(), [&](const auto& e) { return std::get<0>(e) == node_part[k]; });
    if (at == by_part_.end()) by_part_.emplace_back(node_part[k], Vec3::Zero(), Vec3::Zero()), at = by_part_.end() - 1;
    node_entry_[k] = static_cast<int>(at - by_part_.begin());
  }
}

std::pair<double, Vec3> FastenerContact::penetration(const Vec3& p) const {
  const FastenerContactDefinition& d = definition_;
  const Vec3 offset = p - d.point;
  const double z = offset.dot(d.axis);
  Vec3 radial = offset - z * d.axis;
  const double r = radial.norm();
  // On the axis any direction across it will do.
  radial = r > 1e-12 * std::max(d.shank_radius, 1.0) ? Vec3(radial / r) : Vec3(d.axis.unitOrthogonal());
  std::pair<double, Vec3> deepest{0.0, Vec3::Zero()};
  for (const auto& piece : {cylinder_depth(d.shank_radius, d.shank_start, d.shank_end, r, z, radial, d.axis),
                            rounded_cylinder_depth(d.head_radius, d.shank_start, d.head_face, true, d.edge_radius, r, z, radial, d.axis),
                            rounded_cylinder_depth(d.nut_radius, d.nut_face - nut_travel_, d.shank_end, false, d.edge_radius, r, z, radial,
                                                   d.axis)})
    if (piece.first > deepest.first) deepest = piece;
  return deepest;
}

void FastenerContact::add_forces(double time, std::span<const Vec3> x, std::span<const Vec3> v, std::span<const double> mass,
                                 const RigidBody& body, double dt, std::span<Vec3> applied) {
  const std::size_t n = definition_.nodes.size();
  const double stiffness_factor = dt > 0.0 ? 0.1 * definition_.penalty_scale / (dt * dt) : 0.0;
  // Preload: draw the nut's face in by a fifth of what its contacts' penalty says is missing (the
  // sheets' own compliance makes that an under-estimate: no overshoot); while nothing touches it
  // yet, with the penalty of all the contact's nodes (far stiffer: small steps, no blow).
  const double travel_before = nut_travel_;
  if (definition_.preload > 0.0 && time < definition_.preload_time) {
    double all = 0.0;
    if (nut_stiffness_ <= 0.0)
      for (int node : definition_.nodes) all += stiffness_factor * mass[static_cast<std::size_t>(node)];
    const double target = definition_.preload * std::min(1.0, 2.0 * time / definition_.preload_time);
    const double stiffness = nut_stiffness_ > 0.0 ? nut_stiffness_ : all;
    if (stiffness > 0.0) nut_travel_ += std::max(0.0, 0.2 * (target - nut_force_) / stiffness);
  }
  const Vec3 w = angular_velocity(body);
  const Mat3 to_start = body.rotation.transpose();
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (parallel_worthwhile(count))
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto node = static_cast<std::size_t>(definition_.nodes[k]);
    const Vec3 arm = x[node] - body.centre;
    const auto [found, start_normal] = penetration(start_centre_ + to_start * arm);
    // A node inside the fastener at the start (a mesh placed in it) is not pushed out: only what
    // it penetrates beyond that depth is resisted, and the allowance shrinks as it comes out.
    if (first_call_) initial_depth_[k] = std::max(found, 0.0);
    const double depth = found - initial_depth_[k];
    if (depth <= 0.0) {
      initial_depth_[k] = std::max(0.0, std::min(initial_depth_[k], found));
      force_[k].setZero(), friction_[k].setZero();
      continue;
    }
    const Vec3 normal = body.rotation * start_normal;
    const double stiffness = stiffness_factor * mass[node];
    const double normal_force = stiffness * depth;
    Vec3 f = normal_force * normal;
    const Vec3 relative = v[node] - (body.velocity + w.cross(arm));
    const Vec3 tangential = relative - relative.dot(normal) * normal;
    friction_[k] = coulomb_friction(friction_[k], normal, tangential, stiffness * dt, definition_.friction * normal_force);
    force_[k] = f + friction_[k];
  }
  // Summed in node order: the same loads for any number of threads.
  body_force_.setZero(), body_moment_.setZero();
  for (auto& [part, f, m] : by_part_) f.setZero(), m.setZero();
  n_active_ = 0;
  double work = 0.0, nut_force = 0.0, nut_stiffness = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto node = static_cast<std::size_t>(definition_.nodes[k]);
    if (!first_call_) work += 0.5 * (previous_force_[k] + force_[k]).dot(x[node] - previous_x_[k]);
    previous_x_[k] = x[node];
    if (force_[k].isZero(0.0)) continue;
    ++n_active_;
    // Under the nut: pushed back towards the head, along the axis.
    const double along = -force_[k].dot(body.rotation * definition_.axis);
    if (definition_.preload > 0.0 && along > 0.0 && (x[node] - body.centre).dot(body.rotation * definition_.axis) > 0.0 &&
        std::abs(along) > 0.5 * force_[k].norm())
      nut_force += along, nut_stiffness += stiffness_factor * mass[node];
    applied[node] += force_[k];
    const Vec3 on_body = -force_[k], moment = (x[node] - body.centre).cross(on_body);
    body_force_ += on_body, body_moment_ += moment;
    if (const int e = node_entry_[k]; e >= 0)
      std::get<1>(by_part_[static_cast<std::size_t>(e)]) += on_body, std::get<2>(by_part_[static_cast<std::size_t>(e)]) += moment;
  }
  if (!first_call_) {
    work += 0.5 * (previous_body_force_ + body_force_).dot(body.centre - previous_centre_);
    work += 0.5 * (previous_body_moment_ + body_moment_).dot(rotation_vector(body.rotation * previous_rotation_.transpose()));
  }
  // The wrench's work: the face drawn in by `travel` against the nodes where they are now, its
  // force rising by the penalty's stiffness times the travel to what it is now: the mean force
  // over the travel, times the travel.
  const double travel = nut_travel_ - travel_before;
  preload_work_increment_ = travel * (nut_force - 0.5 * nut_stiffness * travel);
  if (definition_.preload > 0.0) nut_force_ = nut_force, nut_stiffness_ = nut_stiffness;
  work -= preload_work_increment_;  // the contact's energy: what it took from the motion, and what the wrench put in
  first_call_ = false;
  previous_force_.swap(force_);
  previous_body_force_ = body_force_, previous_body_moment_ = body_moment_;
  previous_centre_ = body.centre, previous_rotation_ = body.rotation;
  energy_increment_ = -work;
  energy_ += energy_increment_;
}

}  // namespace solver
