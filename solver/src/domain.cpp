#include "solver/domain.hpp"

#include "solver/parallel.hpp"

#include <algorithm>
#include <numeric>
#include <chrono>
#include <cmath>
#include <limits>

namespace solver {

double shell_element_mass(const Model& model, std::size_t e) {
  std::array<Vec3, 4> x;
  for (std::size_t k = 0; k < 4; ++k) x[k] = model.position[static_cast<std::size_t>(model.shell_nodes[e][k])];
  const Part& part = model.parts[static_cast<std::size_t>(model.shell_part[e])];
  return density(model.materials[static_cast<std::size_t>(part.material)]) * model.shell_thickness[e] * shell_area(x);
}

double solid_element_mass(const Model& model, std::size_t e) {
  std::array<Vec3, 8> x;
  for (std::size_t k = 0; k < 8; ++k) x[k] = model.position[static_cast<std::size_t>(model.solid_nodes[e][k])];
  const Part& part = model.parts[static_cast<std::size_t>(model.solid_part[e])];
  return density(model.materials[static_cast<std::size_t>(part.material)]) * hex_volume(x);
}

Domain::Domain(const Model& model) : model_(model) {
  const std::size_t n = model.n_nodes();
  x_ = model.position;
  x_previous_ = x_;
  v_ = model.initial_velocity;
  w_ = model.initial_angular_velocity;
  v_old_ = v_, w_old_ = w_;
  force_.assign(n, Vec3::Zero());
  moment_.assign(n, Vec3::Zero());
  reaction_force_.assign(n, Vec3::Zero());
  reaction_moment_.assign(n, Vec3::Zero());
  previous_reaction_force_ = reaction_force_;
  previous_reaction_moment_ = reaction_moment_;
  rotation_increment_.assign(n, Vec3::Zero());
  mass_.assign(n, 0.0);
  for (const Material& material : model.materials) laws_.push_back(material_law(material));
  inertia_.assign(n, 0.0);
  elements_.reserve(model.n_shells());
  element_mass_.assign(model.n_shells(), 0.0);
  for (std::size_t e = 0; e < model.n_shells(); ++e) {
    const Part& part = model.parts[static_cast<std::size_t>(model.shell_part[e])];
    const ShellSection& section = model.sections[static_cast<std::size_t>(part.section)];
    ShellElementState state = initial_state(section);
    state.thickness = model.shell_thickness[e];
    elements_.push_back(std::move(state));
    // Lumped mass, a quarter per corner; rotational inertia scaled so that rotations are never
    // more critical than translations: I = m max(t^2/12, A/8).
    std::array<Vec3, 4> corners;
    for (std::size_t k = 0; k < 4; ++k) corners[k] = x_[static_cast<std::size_t>(model.shell_nodes[e][k])];
    const double area = shell_area(corners), t = model.shell_thickness[e];
    const double m = shell_element_mass(model, e);
    element_mass_[e] = m;
    const bool triangle = model.shell_nodes[e][2] == model.shell_nodes[e][3];
    const double scale = std::max(t * t / 12.0, area / 8.0);
    for (std::size_t k = 0; k < (triangle ? 3u : 4u); ++k) {
      const auto node = static_cast<std::size_t>(model.shell_nodes[e][k]);
      mass_[node] += m / (triangle ? 3.0 : 4.0);
      inertia_[node] += m / (triangle ? 3.0 : 4.0) * scale;
    }
  }
  // Hexahedra: a lumped eighth of the mass at each corner, no rotary inertia.
  solid_states_.resize(model.n_solids());
  solid_forces_.resize(model.n_solids());
  for (HexForces& f : solid_forces_)  // Eigen vectors start undefined; rigid elements keep these zeros
    for (Vec3& v : f.force) v.setZero();
  solid_time_step_.resize(model.n_solids());
  solid_mass_.assign(model.n_solids(), 0.0);
  for (std::size_t e = 0; e < model.n_solids(); ++e) {
    const double m = solid_element_mass(model, e);
    solid_mass_[e] = m;
    for (int node : model.solid_nodes[e]) mass_[static_cast<std::size_t>(node)] += m / 8.0;
  }
  // Which element corners meet at each node (compressed rows), for the gather of forces: shell
  // corners are numbered 4 e + k, hexahedron corners after them, 4 n_shells + 8 e + k.
  element_forces_.resize(model.n_shells());
  for (ShellForces& f : element_forces_) {  // rigid elements keep these zeros
    for (Vec3& v : f.force) v.setZero();
    for (Vec3& v : f.moment) v.setZero();
  }
  element_time_step_.resize(model.n_shells());
  element_mass_scale_.assign(model.n_shells(), 1.0);
  corner_offset_.assign(n + 1, 0);
  for (const auto& corners : model.shell_nodes)
    for (int node : corners) ++corner_offset_[static_cast<std::size_t>(node) + 1];
  for (const auto& corners : model.solid_nodes)
    for (int node : corners) ++corner_offset_[static_cast<std::size_t>(node) + 1];
  for (std::size_t i = 0; i < n; ++i) corner_offset_[i + 1] += corner_offset_[i];
  corners_.resize(corner_offset_[n]);
  std::vector<std::size_t> fill(corner_offset_.begin(), corner_offset_.end() - 1);
  for (std::size_t e = 0; e < model.n_shells(); ++e)
    for (std::size_t k = 0; k < 4; ++k) corners_[fill[static_cast<std::size_t>(model.shell_nodes[e][k])]++] = 4 * e + k;
  for (std::size_t e = 0; e < model.n_solids(); ++e)
    for (std::size_t k = 0; k < 8; ++k)
      corners_[fill[static_cast<std::size_t>(model.solid_nodes[e][k])]++] = 4 * model.n_shells() + 8 * e + k;
  // Deformable parts that share nodes are one body (a sheet's SPG ring and its hexahedron ring):
  // each part's group is the lowest part index of its body (union-find over the elements' nodes).
  part_group_.resize(model.parts.size());
  std::iota(part_group_.begin(), part_group_.end(), 0);
  auto group = [&](int part) {
    while (part_group_[static_cast<std::size_t>(part)] != part) part = part_group_[static_cast<std::size_t>(part)];
    return part;
  };
  for (std::size_t i = 0; i < n; ++i) {
    int first = -1;
    for (std::size_t c = corner_offset_[i]; c < corner_offset_[i + 1]; ++c) {
      const std::size_t corner = corners_[c], shells = 4 * model.n_shells();
      const int part = corner < shells ? model.shell_part[corner / 4] : model.solid_part[(corner - shells) / 8];
      if (model.material_rigid[static_cast<std::size_t>(model.parts[static_cast<std::size_t>(part)].material)]) continue;
      if (first < 0) first = part;
      const int a = group(first), b = group(part);
      if (a != b) part_group_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  }
  for (std::size_t p = 0; p < part_group_.size(); ++p) part_group_[p] = group(static_cast<int>(p));
  for (const ContactDefinition& c : model.contacts) contacts_.emplace_back(model, c, model.shell_thickness);
  contact_force_.assign(n, Vec3::Zero());
  previous_contact_force_ = contact_force_;
  reactions_.resize(model.prescribed.size() + 1);
  for (std::size_t p = 0; p < model.prescribed.size(); ++p) reactions_[p] = {"prescribed", model.prescribed[p].set_id, Vec3::Zero(), Vec3::Zero()};
  reactions_.back() = {"spc", 0, Vec3::Zero(), Vec3::Zero()};
  impulse_.assign(n, Vec3::Zero()), moment_impulse_.assign(n, Vec3::Zero()), has_impulse_.assign(n, 0);
  particles_.emplace(model, mass_, laws_);
  // Rigid bodies: mass and inertia of their nodes' lumped masses, velocity and angular momentum
  // of their nodes' initial velocities; each node remembers where it sits in the body.
  for (const RigidBodyDefinition& definition : model.rigid_bodies) {
    std::vector<Vec3> at;
    std::vector<double> m, j;
    for (int node : definition.nodes) {
      at.push_back(x_[static_cast<std::size_t>(node)]);
      m.push_back(mass_[static_cast<std::size_t>(node)]);
      j.push_back(inertia_[static_cast<std::size_t>(node)]);
    }
    RigidBody body = rigid_body_from_points(at, m, j);
    std::vector<Vec3> offsets;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const auto node = static_cast<std::size_t>(definition.nodes[i]);
      const Vec3 r = at[i] - body.centre;
      offsets.push_back(r);
      body.velocity += m[i] / body.mass * v_[node];
      body.angular_momentum += r.cross(m[i] * v_[node]) + j[i] * w_[node];
    }
    bodies_.push_back(body);
    body_offsets_.push_back(std::move(offsets));
    // Which deformable part each node of the body is attached to: the body's load split by
    // where it comes from.
    BodyLoad load;
    std::vector<int> node_part;
    for (int node : definition.nodes) {
      const int attached = deformable_part_at(static_cast<std::size_t>(node));
      int k = -1;
      if (attached >= 0) {
        auto it = std::find_if(load.by_part.begin(), load.by_part.end(), [&](const auto& e) { return std::get<0>(e) == attached; });
        if (it == load.by_part.end()) load.by_part.emplace_back(attached, Vec3::Zero(), Vec3::Zero()), it = load.by_part.end() - 1;
        k = static_cast<int>(it - load.by_part.begin());
      }
      node_part.push_back(k);
    }
    body_load_.push_back(std::move(load));
    body_node_part_.push_back(std::move(node_part));
  }
  for (const FastenerContactDefinition& definition : model.fastener_contacts) {
    std::vector<int> node_part;
    for (int node : definition.nodes) node_part.push_back(deformable_part_at(static_cast<std::size_t>(node)));
    fastener_contacts_.emplace_back(definition, std::move(node_part), bodies_[static_cast<std::size_t>(definition.rigid_body)]);
    fastener_nodes_.insert(fastener_nodes_.end(), definition.nodes.begin(), definition.nodes.end());
  }
  // Each surface contact node's deformable body, for the contacts' load by body.
  for (const SurfaceContact& contact : contacts_)
    for (int node : contact.nodes()) {
      const int group = deformable_part_at(static_cast<std::size_t>(node));
      if (group < 0) continue;
      auto it = std::find(contact_body_.begin(), contact_body_.end(), group);
      if (it == contact_body_.end()) contact_body_.push_back(group), it = contact_body_.end() - 1;
      contact_node_entry_.emplace_back(node, static_cast<int>(it - contact_body_.begin()));
    }
  std::sort(fastener_nodes_.begin(), fastener_nodes_.end());
  fastener_nodes_.erase(std::unique(fastener_nodes_.begin(), fastener_nodes_.end()), fastener_nodes_.end());
  if (!fastener_contacts_.empty()) fastener_force_.assign(n, Vec3::Zero());
}

std::vector<std::tuple<int, Vec3, Vec3>> Domain::contact_loads() const {
  std::vector<std::tuple<int, Vec3, Vec3>> loads;
  for (int body : contact_body_) loads.emplace_back(body, Vec3::Zero(), Vec3::Zero());
  for (const auto& [node, entry] : contact_node_entry_) {
    auto& [body, force, moment] = loads[static_cast<std::size_t>(entry)];
    force += contact_force_[static_cast<std::size_t>(node)];
    moment += x_[static_cast<std::size_t>(node)].cross(contact_force_[static_cast<std::size_t>(node)]);
  }
  return loads;
}

int Domain::deformable_part_at(std::size_t n) const {
  for (std::size_t c = corner_offset_[n]; c < corner_offset_[n + 1]; ++c) {
    const std::size_t corner = corners_[c], shells = 4 * model_.n_shells();
    const int part = corner < shells ? model_.shell_part[corner / 4] : model_.solid_part[(corner - shells) / 8];
    if (!model_.material_rigid[static_cast<std::size_t>(model_.parts[static_cast<std::size_t>(part)].material)])
      return part_group_[static_cast<std::size_t>(part)];
  }
  return -1;
}

std::vector<double> Domain::drive_nodes(std::vector<int> nodes) {
  driven_ = std::move(nodes);
  std::vector<double> masses;
  for (int node : driven_) {
    const auto n = static_cast<std::size_t>(node);
    masses.push_back(mass_[n]);
    mass_[n] = 0.0, inertia_[n] = 0.0;
  }
  driven_velocity_.resize(driven_.size());
  for (std::size_t k = 0; k < driven_.size(); ++k) driven_velocity_[k] = v_[static_cast<std::size_t>(driven_[k])];
  driven_impulse_.assign(driven_.size(), Vec3::Zero());
  driven_force_.assign(driven_.size(), Vec3::Zero());
  return masses;
}

void Domain::set_driven_velocities(std::span<const Vec3> velocities) {
  std::copy(velocities.begin(), velocities.end(), driven_velocity_.begin());
}

void Domain::add_nodal_mass(int node, double mass, double inertia) {
  mass_[static_cast<std::size_t>(node)] += mass;
  inertia_[static_cast<std::size_t>(node)] += inertia;
}

void Domain::add_impulse(int node, const Vec3& impulse, const Vec3& moment_impulse) {
  const auto n = static_cast<std::size_t>(node);
  if (!has_impulse_[n]) has_impulse_[n] = 1, impulse_node_.push_back(node);
  impulse_[n] += impulse, moment_impulse_[n] += moment_impulse;
}

// Rigid bodies take the forces and moments on their nodes, move, and carry the nodes: each node's
// velocity becomes the one that brings it to its place in the body over the step.
// *BOUNDARY_PRESCRIBED_MOTION_RIGID: the body's velocity component replaced after the kick, and
// the impulse that took recorded as the motion's reaction (force, or moment about the centre).
void Domain::prescribe_rigid_motion(std::size_t r, double t_half, double t_next, double dt_average, double dt) {
  RigidBody& body = bodies_[r];
  const double t = global_.time;
  for (std::size_t p = 0; p < model_.prescribed.size(); ++p) {
    const PrescribedMotion& motion = model_.prescribed[p];
    if (motion.rigid_body != static_cast<int>(r) || t < motion.birth || t > motion.death) continue;
    const Curve& curve = model_.curves[static_cast<std::size_t>(motion.curve)];
    const int c = motion.component % 3;
    const bool rotation = motion.component >= 3;
    const double current = rotation ? angular_velocity(body)[c] : body.velocity[c];
    double value = current;
    switch (motion.quantity) {
      case PrescribedMotion::Quantity::velocity: value = motion.scale * curve.value(t_half); break;
      case PrescribedMotion::Quantity::displacement:
        if (dt > 0.0) value = motion.scale * (curve.value(t_next) - curve.value(t)) / dt;
        break;
      case PrescribedMotion::Quantity::acceleration: value = current + dt_average * motion.scale * curve.value(t); break;
    }
    if (rotation) {
      const Vec3 before = body.angular_momentum;
      set_angular_velocity(body, c, value);
      if (dt_average > 0.0) reactions_[p].moment += (body.angular_momentum - before) / dt_average;
    } else {
      if (dt_average > 0.0) reactions_[p].force[c] += body.mass * (value - current) / dt_average;
      body.velocity[c] = value;
    }
  }
}

void Domain::advance_rigid_bodies(double t_half, double t_next, double dt_average, double dt) {
  for (std::size_t r = 0; r < bodies_.size(); ++r) {
    RigidBody& body = bodies_[r];
    const RigidBodyDefinition& definition = model_.rigid_bodies[r];
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    BodyLoad& load = body_load_[r];
    for (auto& [part, f, m] : load.by_part) f.setZero(), m.setZero();
    for (std::size_t i = 0; i < definition.nodes.size(); ++i) {
      const auto n = static_cast<std::size_t>(definition.nodes[i]);
      const Vec3 f = -force_[n];  // force_ and moment_ hold internal forces: the applied ones are minus them
      const Vec3 m = (x_[n] - body.centre).cross(f) - moment_[n];
      force += f, torque += m;
      if (const int k = body_node_part_[r][i]; k >= 0) std::get<1>(load.by_part[static_cast<std::size_t>(k)]) += f, std::get<2>(load.by_part[static_cast<std::size_t>(k)]) += m;
    }
    for (const FastenerContact& contact : fastener_contacts_) {  // the sheets' contact with the fastener
      if (contact.rigid_body() != static_cast<int>(r)) continue;
      force += contact.body_force(), torque += contact.body_moment();
      for (const auto& [part, f, m] : contact.body_load_by_part()) {
        auto it = std::find_if(load.by_part.begin(), load.by_part.end(), [id = part](const auto& e) { return std::get<0>(e) == id; });  // clang < 16 cannot capture a binding by reference
        if (it == load.by_part.end()) load.by_part.emplace_back(part, Vec3::Zero(), Vec3::Zero()), it = load.by_part.end() - 1;
        std::get<1>(*it) += f, std::get<2>(*it) += m;
      }
    }
    load.force = force, load.moment = torque;
    for (int k = 0; k < 3; ++k)
      if (definition.fixed & (1u << k)) force[k] = 0.0, body.velocity[k] = 0.0;
    kick(body, force, torque, dt_average);
    for (int k = 0; k < 3; ++k)  // fixed rotations: those components of w held at zero (all three: L = 0)
      if (definition.fixed & (8u << k)) set_angular_velocity(body, k, 0.0);
    prescribe_rigid_motion(r, t_half, t_next, dt_average, dt);
    drift(body, dt);
    const Vec3 w = angular_velocity(body);
    for (std::size_t i = 0; i < definition.nodes.size(); ++i) {
      const auto n = static_cast<std::size_t>(definition.nodes[i]);
      if (dt > 0.0) v_[n] = (point_position(body, body_offsets_[r][i]) - x_[n]) / dt;
      w_[n] = w;
    }
  }
}

bool Domain::all_finite() const {
  for (std::size_t n = 0; n < x_.size(); ++n)
    if (!x_[n].allFinite() || !v_[n].allFinite()) return false;
  for (const HexState& e : solid_states_)
    for (double s : e.point.stress)
      if (!std::isfinite(s)) return false;
  for (std::size_t p = 0; p < particles_->size(); ++p)
    for (double s : particles_->point(p).stress)
      if (!std::isfinite(s)) return false;
  for (const ShellElementState& e : elements_) {
    if (!std::isfinite(e.thickness)) return false;
    for (const ShellPointState& p : e.points)
      if (!std::isfinite(p.stress[0] + p.stress[1] + p.stress[2] + p.plastic_strain)) return false;
  }
  return true;
}

double Domain::total_mass() const {
  double m = 0.0;
  for (double x : mass_) m += x;
  return m;
}

void Domain::add_element_mass(std::size_t e, double mass) {
  const auto& corners = model_.shell_nodes[e];
  const bool triangle = corners[2] == corners[3];
  const double share = mass / (triangle ? 3.0 : 4.0);
  std::array<Vec3, 4> x;
  for (std::size_t k = 0; k < 4; ++k) x[k] = x_[static_cast<std::size_t>(corners[k])];
  const double t = elements_[e].thickness, scale = std::max(t * t / 12.0, shell_area(x) / 8.0);
  for (std::size_t k = 0; k < (triangle ? 3u : 4u); ++k) {
    const auto n = static_cast<std::size_t>(corners[k]);
    mass_[n] += share;
    inertia_[n] += share * scale;
  }
  added_mass_ += mass;
}

void Domain::hold_particle_step(double floor, double budget) {
  particle_step_floor_ = floor, particle_mass_budget_ = budget;
}

// Torn particles' steep one-sided gradients raise their stiffness bound tens of times over the
// intact lattice's (a crack tip in the screw's coach peel: a particle with 19 of its 31 bonds
// bounds its step at a third, with 17 at an eighth); mass on those few holds the whole domain's
// step, as DT2MS does for shells.
void Domain::add_particle_mass() {
  const double left = particle_mass_budget_ - added_mass_;
  particle_budget_reached_ =
      particles_->hold_step(particle_target_step_, left, particle_step_elsewhere_, mass_, particle_mass_added_);
  for (const auto& [p, mass] : particle_mass_added_) {
    added_mass_ += mass;
    // The added mass moves with the particle from now on: the kinetic energy it takes is work
    // done on the model, as a load's is.
    global_.external_work += 0.5 * mass * particles_->momentum_velocity(static_cast<std::size_t>(p)).squaredNorm();
  }
}

double Domain::stable_time_step(int* controlling_element) {
  const auto n_shells = static_cast<std::ptrdiff_t>(model_.n_shells());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n_shells))
  for (std::ptrdiff_t i = 0; i < n_shells; ++i) {
    const auto e = static_cast<std::size_t>(i);
    std::array<Vec3, 4> corners;
    for (std::size_t k = 0; k < 4; ++k) corners[k] = x_[static_cast<std::size_t>(model_.shell_nodes[e][k])];
    const Part& part = model_.parts[static_cast<std::size_t>(model_.shell_part[e])];
    // The step grows with the square root of the density: scaled mass, longer step.
    const double step = shell_bt_time_step(corners, laws_[static_cast<std::size_t>(part.material)]);
    element_time_step_[e] = element_mass_scale_[e] == 1.0 ? step : step * std::sqrt(element_mass_scale_[e]);
    if (model_.material_rigid[static_cast<std::size_t>(part.material)]) element_time_step_[e] = std::numeric_limits<double>::infinity();
  }
  const double target = std::fabs(model_.mass_scaling_step);
  if (target > 0.0) {
    // Mass scaling: raise (or, for DT2MS > 0 on the first call, set) each element's density so
    // that its step is the target; the added mass goes to its corners as the element's own does.
    const bool set_all = model_.mass_scaling_step > 0.0 && cycle_ == 0 && !mass_scaling_started_;
    mass_scaling_started_ = true;
    for (std::size_t e = 0; e < model_.n_shells(); ++e) {
      const double dt = element_time_step_[e];
      if (dt >= target && !set_all) continue;
      const double factor = (target / dt) * (target / dt);  // on the current scale
      const double added = element_mass_[e] * element_mass_scale_[e] * (factor - 1.0);
      add_element_mass(e, added);
      element_mass_scale_[e] *= factor;
      element_time_step_[e] = target;
    }
  }
  struct Smallest {
    double dt = std::numeric_limits<double>::infinity();
    int element = -1;
    Smallest& operator+=(const Smallest& o) {
      if (o.dt < dt) *this = o;  // blocks come in order: a tie keeps the first element
      return *this;
    }
  };
  const std::size_t shell_count = model_.n_shells();
  const Smallest smallest = block_reduce<Smallest>(shell_count + model_.n_solids(), [&](std::size_t e, Smallest& m) {
    double step = 0.0;
    if (e < shell_count) {
      step = element_time_step_[e];
    } else {
      const std::size_t h = e - shell_count;
      std::array<Vec3, 8> corners;
      for (std::size_t k = 0; k < 8; ++k) corners[k] = x_[static_cast<std::size_t>(model_.solid_nodes[h][k])];
      const Part& part = model_.parts[static_cast<std::size_t>(model_.solid_part[h])];
      // The volume of the last force evaluation, one step old: what the step needs to the
      // accuracy a stability estimate has, at a fraction of the cost.
      const double volume = cycle_ > 0 ? solid_forces_[h].volume : hex_volume(corners);
      step = solid_time_step_[h] = model_.material_rigid[static_cast<std::size_t>(part.material)] || part.spg_section >= 0
                                       ? std::numeric_limits<double>::infinity()
                                       : hex_time_step(corners, volume, laws_[static_cast<std::size_t>(part.material)],
                                                       model_.solid_sections[static_cast<std::size_t>(part.solid_section)],
                                                       solid_states_[h].volumetric_rate);
    }
    if (step < m.dt) m = {step, static_cast<int>(e)};
  });
  Smallest overall = smallest;
  double penalty_step = smallest.dt;
  if (!particles_->empty()) {
    // A node that particles share with shells or hexahedra takes the stiffness of both: the
    // smallest step of those elements goes into the particle's bound.
    const std::span<const int> nodes = particles_->nodes();
    particle_step_elsewhere_.resize(nodes.size());
    for (std::size_t p = 0; p < nodes.size(); ++p) {
      const auto n = static_cast<std::size_t>(nodes[p]);
      double step = std::numeric_limits<double>::infinity();
      for (std::size_t c = corner_offset_[n]; c < corner_offset_[n + 1]; ++c)
        step = std::min(step, corners_[c] < shell_count * 4 ? element_time_step_[corners_[c] / 4]
                                                            : solid_time_step_[(corners_[c] - shell_count * 4) / 8]);
      particle_step_elsewhere_[p] = step;
    }
    int particle = -1;
    double step = particles_->stable_time_step(particle_step_elsewhere_, &particle);
    if (particle_step_floor_ > 0.0 && !particle_budget_reached_) {
      if (particle_target_step_ == 0.0) {  // the first step sets the floor and the budget
        particle_target_step_ = particle_step_floor_ * step;
        particle_mass_budget_ *= total_mass();
      }
      if (step < particle_target_step_) {
        add_particle_mass();
        step = particles_->stable_time_step(particle_step_elsewhere_, &particle);
      }
    }
    if (step < overall.dt) overall = {step, static_cast<int>(shell_count + model_.n_solids()) + particle};
    penalty_step = std::min(smallest.dt, particles_->row_bound_time_step(particle_step_elsewhere_));
  }
  if (controlling_element) *controlling_element = overall.element;
  stable_step_ = model_.time_step_scale * overall.dt;
  penalty_step_ = model_.time_step_scale * penalty_step;
  return after_previous_step(stable_step_);
}

// The velocities take the forces of this cycle over the mean of the last step and this one
// (step()): after a fall of the stable step (a kernel update that tears particles off, an
// element crushed in one cycle) the first kick would be too long for the new frequencies. The
// step s that keeps s (s + dt_previous) / 2 at the stable step squared is stable for that kick
// and back at the stable step from the next cycle on.
double Domain::after_previous_step(double stable) const {
  if (cycle_ == 0 || !(dt_previous_ > stable)) return stable;
  return 0.5 * (std::sqrt(dt_previous_ * dt_previous_ + 8.0 * stable * stable) - dt_previous_);
}

// Element forces in parallel into per-element buffers, then gathered per node in a fixed order;
// energies summed in fixed blocks: the result is the same whatever the number of threads.
void Domain::compute_forces(double dt_previous, std::optional<NumericalFailure>& failure) {
  struct Powers {
    double internal = 0.0, hourglass = 0.0;
    std::size_t failed = std::numeric_limits<std::size_t>::max();  // the first element that failed
    Powers& operator+=(const Powers& o) {
      internal += o.internal, hourglass += o.hourglass, failed = std::min(failed, o.failed);
      return *this;
    }
  };
  const Powers powers = element_blocks_.reduce<Powers>(model_.n_shells(), [&](std::size_t e, Powers& sum) {
    const auto& corners = model_.shell_nodes[e];
    ShellNodes nodes;
    for (std::size_t k = 0; k < 4; ++k) {
      const auto n = static_cast<std::size_t>(corners[k]);
      nodes.x[k] = x_[n], nodes.v[k] = v_[n], nodes.w[k] = w_[n];
    }
    const Part& part = model_.parts[static_cast<std::size_t>(model_.shell_part[e])];
    ShellForces& out = element_forces_[e];
    if (model_.material_rigid[static_cast<std::size_t>(part.material)]) return;  // forces stay zero
    shell_bt_forces(nodes, dt_previous, laws_[static_cast<std::size_t>(part.material)],
                    model_.sections[static_cast<std::size_t>(part.section)], elements_[e], out);
    if (!(out.area > 0.0) || !std::isfinite(out.internal_power)) sum.failed = std::min(sum.failed, e);
    sum.internal += out.internal_power;
    sum.hourglass += out.hourglass_power;
  });
  const Powers solid_powers = solid_blocks_.reduce<Powers>(model_.n_solids(), [&](std::size_t e, Powers& sum) {
    HexNodes nodes;
    for (std::size_t k = 0; k < 8; ++k) {
      const auto n = static_cast<std::size_t>(model_.solid_nodes[e][k]);
      nodes.x[k] = x_[n], nodes.v[k] = v_[n];
    }
    const Part& part = model_.parts[static_cast<std::size_t>(model_.solid_part[e])];
    HexForces& out = solid_forces_[e];
    // Rigid elements and the elements of SPG parts (their nodes are particles) keep zero forces.
    if (model_.material_rigid[static_cast<std::size_t>(part.material)] || part.spg_section >= 0) return;
    hex_forces(nodes, dt_previous, laws_[static_cast<std::size_t>(part.material)],
               model_.solid_sections[static_cast<std::size_t>(part.solid_section)], solid_states_[e], out);
    if (!(out.volume > 0.0) || !std::isfinite(out.internal_power)) sum.failed = std::min(sum.failed, e);
    sum.internal += out.internal_power;
    sum.hourglass += out.hourglass_power;
  });
  // The first element that failed, named with its part, the cycle and what happened.
  auto failed = [&](const char* kind, std::int64_t id, int part, bool inverted, const char* measure, double value) {
    failure = NumericalFailure{std::string(kind) + " " + std::to_string(id) + " (part " +
                               std::to_string(model_.parts[static_cast<std::size_t>(part)].id) + ") " +
                               (inverted ? std::string("inverted (") + measure + " " + std::to_string(value) + ")"
                                         : std::string("produced a non-finite stress")) +
                               " at cycle " + std::to_string(cycle_) + ", time " + std::to_string(global_.time)};
  };
  if (powers.failed < model_.n_shells()) {
    const std::size_t e = powers.failed;
    const double area = element_forces_[e].area;
    failed("shell", model_.shell_id[e], model_.shell_part[e], !(area > 0.0), "area", area);
    return;
  }
  if (solid_powers.failed < model_.n_solids()) {
    const std::size_t e = solid_powers.failed;
    const double volume = solid_forces_[e].volume;
    failed("solid", model_.solid_id[e], model_.solid_part[e], !(volume > 0.0), "volume", volume);
    return;
  }
  const auto n_nodes = static_cast<std::ptrdiff_t>(x_.size());
  const std::size_t shell_corners = 4 * model_.n_shells();
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n_nodes))
  for (std::ptrdiff_t i = 0; i < n_nodes; ++i) {
    const auto n = static_cast<std::size_t>(i);
    Vec3 f = Vec3::Zero(), m = Vec3::Zero();
    for (std::size_t c = corner_offset_[n]; c < corner_offset_[n + 1]; ++c) {
      const std::size_t corner = corners_[c];
      if (corner < shell_corners) {
        const std::size_t e = corner / 4, k = corner % 4;  // a triangle's N4 adds at N3
        f += element_forces_[e].force[k];
        m += element_forces_[e].moment[k];
      } else {
        const std::size_t e = (corner - shell_corners) / 8, k = (corner - shell_corners) % 8;
        f += solid_forces_[e].force[k];
      }
    }
    force_[n] = f;
    moment_[n] = m;
  }
  global_.internal += powers.internal + solid_powers.internal;
  global_.hourglass += powers.hourglass + solid_powers.hourglass;
  if (particles_->empty()) return;
  const SpgParticles::Update update = particles_->update(x_, v_, dt_previous, force_);
  if (update.failed >= 0) {
    const auto p = static_cast<std::size_t>(update.failed);
    failure = NumericalFailure{"particle " + std::to_string(model_.node_id[static_cast<std::size_t>(particles_->nodes()[p])]) +
                               " (part " + std::to_string(model_.parts[static_cast<std::size_t>(particles_->part(p))].id) + ") " +
                               update.reason + " at cycle " + std::to_string(cycle_) + ", time " + std::to_string(global_.time)};
    return;
  }
  global_.internal += update.internal_energy;
  global_.hourglass += update.mode_energy;
}

void Domain::apply_constraints(double t_half, double t_next, double dt_average, double dt) {
  const double t = global_.time;
  std::fill(reaction_force_.begin(), reaction_force_.end(), Vec3::Zero());
  std::fill(reaction_moment_.begin(), reaction_moment_.end(), Vec3::Zero());
  // The reaction is what the constraint had to add to reach the prescribed velocity.
  auto enforce = [&](std::size_t n, int component, double value) -> double {
    Vec3& velocity = component < 3 ? v_[n] : w_[n];
    const int c = component % 3;
    const double m = component < 3 ? mass_[n] : inertia_[n];
    const double reaction = dt_average > 0.0 ? m * (value - velocity[c]) / dt_average : 0.0;
    velocity[c] = value;
    (component < 3 ? reaction_force_[n] : reaction_moment_[n])[c] += reaction;
    return reaction;
  };
  Reaction& spc = reactions_.back();
  spc.force.setZero(), spc.moment.setZero();
  for (std::size_t n = 0; n < x_.size(); ++n) {
    const std::uint8_t bits = model_.fixed[n];
    if (!bits) continue;
    for (int k = 0; k < 6; ++k)
      if (bits & (1u << k)) {
        const double r = enforce(n, k, 0.0);
        (k < 3 ? spc.force : spc.moment)[k % 3] += r;
      }
  }
  for (std::size_t p = 0; p < model_.prescribed.size(); ++p) {
    const PrescribedMotion& motion = model_.prescribed[p];
    Reaction& total = reactions_[p];
    total.force.setZero(), total.moment.setZero();
    if (t < motion.birth || t > motion.death) continue;
    const Curve& curve = model_.curves[static_cast<std::size_t>(motion.curve)];
    for (int node : motion.nodes) {
      const auto n = static_cast<std::size_t>(node);
      const int c = motion.component % 3;
      const Vec3& current = motion.component < 3 ? v_[n] : w_[n];
      double value = 0.0;
      switch (motion.quantity) {
        case PrescribedMotion::Quantity::velocity: value = motion.scale * curve.value(t_half); break;
        case PrescribedMotion::Quantity::displacement:
          value = dt > 0.0 ? motion.scale * (curve.value(t_next) - curve.value(t)) / dt : current[c];
          break;
        case PrescribedMotion::Quantity::acceleration:
          // `current` already holds the free update; the prescribed one replaces a = f/m.
          // (a node without mass has no free acceleration: the prescribed one is all there is)
          value = current[c] + dt_average * (motion.scale * curve.value(t) -
                                             (motion.component < 3 ? (mass_[n] > 0.0 ? -force_[n][c] / mass_[n] : 0.0)
                                                                   : (inertia_[n] > 0.0 ? -moment_[n][c] / inertia_[n] : 0.0)));
          break;
      }
      const double r = enforce(n, motion.component, value);
      (motion.component < 3 ? total.force : total.moment)[c] += r;
    }
  }
}

std::optional<NumericalFailure> Domain::prepare() {
  if (prepared_cycle_ == cycle_) return std::nullopt;
  std::optional<NumericalFailure> failure;
  global_.time = time_;
  // Internal forces at x^n from the velocities of the last half step.
  const auto t0 = std::chrono::steady_clock::now();
  compute_forces(dt_previous_, failure);
  const auto t1 = std::chrono::steady_clock::now();
  element_seconds_ += std::chrono::duration<double>(t1 - t0).count();
  if (failure) return failure;
  // The contacts' penalties follow the largest stable step so far: not a last step cut short to
  // meet the end time, and not a step that shrinks (a meso domain tearing), which would stiffen a
  // penalty that holds a penetration (a bolt's clamp) and make energy; LS-DYNA's soft constraint
  // likewise keeps its initial step unless the step grows.
  // Particles count with their row bounds alone (SpgParticles::row_bound_time_step): the
  // sharper estimate of their step is not to soften the contacts (three times, in a joint).
  double present_step = 0.0;
  if (!contacts_.empty() || !fastener_contacts_.empty()) {
    if (!(penalty_step_ > 0.0)) (void)stable_time_step();  // sets penalty_step_
    present_step = penalty_step_;
  }
  contact_step_ = std::max(contact_step_, present_step);
  const double stiffness_step = contact_step_;
  if (!contacts_.empty()) {
    std::fill(contact_force_.begin(), contact_force_.end(), Vec3::Zero());
    if (particles_ && !particles_->empty() && (cracked_node_.empty() || particles_->broken_bonds() != cracked_at_bonds_)) {
      cracked_node_.resize(x_.size(), 0);  // renewed only when bonds have broken since
      for (std::size_t p = 0; p < particles_->size(); ++p)
        cracked_node_[static_cast<std::size_t>(particles_->nodes()[p])] = particles_->cracked(p) ? 1 : 0;
      cracked_at_bonds_ = particles_->broken_bonds();
    }
    for (SurfaceContact& contact : contacts_) contact.add_forces(time_, x_, v_, mass_, stiffness_step, cracked_node_, contact_force_);
#pragma omp parallel for schedule(static) if (parallel_worthwhile(static_cast<std::ptrdiff_t>(x_.size())))
    for (std::ptrdiff_t n = 0; n < static_cast<std::ptrdiff_t>(x_.size()); ++n)
      force_[static_cast<std::size_t>(n)] -= contact_force_[static_cast<std::size_t>(n)];  // force_ holds internal forces
    contact_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  if (!fastener_contacts_.empty()) {
    const auto t2 = std::chrono::steady_clock::now();
    for (int node : fastener_nodes_) fastener_force_[static_cast<std::size_t>(node)].setZero();
    for (FastenerContact& contact : fastener_contacts_)
      contact.add_forces(time_, x_, v_, mass_, bodies_[static_cast<std::size_t>(contact.rigid_body())], stiffness_step, fastener_force_);
    for (int node : fastener_nodes_) force_[static_cast<std::size_t>(node)] -= fastener_force_[static_cast<std::size_t>(node)];
    contact_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
  }
  for (std::size_t k = 0; k < driven_.size(); ++k) driven_force_[k] = -force_[static_cast<std::size_t>(driven_[k])];
  prepared_cycle_ = cycle_;
  return std::nullopt;
}

std::optional<NumericalFailure> Domain::step(double dt) {
  if (auto failure = prepare()) return failure;
  const double dt_average = cycle_ == 0 ? 0.5 * dt : 0.5 * (dt_previous_ + dt);
  const std::vector<Vec3>& v_old = v_old_;  // buffers reused from step to step: no allocation
  const std::vector<Vec3>& w_old = w_old_;
  const auto n_nodes = static_cast<std::ptrdiff_t>(x_.size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n_nodes))
  for (std::ptrdiff_t i = 0; i < n_nodes; ++i) {
    const auto n = static_cast<std::size_t>(i);
    v_old_[n] = v_[n], w_old_[n] = w_[n];
    if (mass_[n] > 0.0) v_[n] -= (dt_average / mass_[n]) * force_[n];
    if (inertia_[n] > 0.0) w_[n] -= (dt_average / inertia_[n]) * moment_[n];
  }
  for (int node : impulse_node_) {  // the coupling's impulses, gathered from the meso domains
    const auto n = static_cast<std::size_t>(node);
    if (mass_[n] > 0.0) v_[n] += impulse_[n] / mass_[n];
    if (inertia_[n] > 0.0) w_[n] += moment_impulse_[n] / inertia_[n];
  }
  // Particles: the unsmoothed velocities from the scattered accelerations, constrained like any
  // node, then smoothed into the velocities they move with.
  const bool particles = !particles_->empty();
  if (particles) particles_->kick(force_, dt_average, v_);
  apply_constraints(global_.time + 0.5 * dt, global_.time + dt, dt_average, dt);
  // Coupling: impulses in count as external forces; driven nodes are massless here, so what
  // holds them is the force of the elements on them, which the other domain takes as an impulse.
  for (int node : impulse_node_) {
    const auto n = static_cast<std::size_t>(node);
    if (dt_average > 0.0) reaction_force_[n] += impulse_[n] / dt_average, reaction_moment_[n] += moment_impulse_[n] / dt_average;
    impulse_[n].setZero(), moment_impulse_[n].setZero(), has_impulse_[n] = 0;
  }
  impulse_node_.clear();
  for (std::size_t k = 0; k < driven_.size(); ++k) {
    const auto n = static_cast<std::size_t>(driven_[k]);
    v_[n] = driven_velocity_[k];
    reaction_force_[n] += force_[n];
    driven_impulse_[k] = -dt_average * force_[n];
  }
  if (!bodies_.empty()) advance_rigid_bodies(global_.time + 0.5 * dt, global_.time + dt, dt_average, dt);
  if (particles) particles_->smooth(v_);

  // External work of the reactions over the last step (trapezoid), kinetic energy at t^n.
  const double half_previous = cycle_ == 0 || dt_average <= 0.0 ? 0.0 : 0.5 * dt_previous_ / dt_average;
  const bool contact = !contacts_.empty();
  struct Totals {
    double work = 0.0, kinetic = 0.0, contact_work = 0.0;
    Vec3 momentum = Vec3::Zero(), angular = Vec3::Zero();
    Totals& operator+=(const Totals& o) {
      work += o.work, kinetic += o.kinetic, contact_work += o.contact_work;
      momentum += o.momentum, angular += o.angular;
      return *this;
    }
  };
  const Totals totals = block_reduce<Totals>(x_.size(), [&](std::size_t n, Totals& sum) {
    const Vec3 moved = x_[n] - x_previous_[n];
    sum.work += 0.5 * (previous_reaction_force_[n] + reaction_force_[n]).dot(moved);
    sum.work += 0.5 * (previous_reaction_moment_[n] + reaction_moment_[n]).dot(rotation_increment_[n]);
    if (contact) sum.contact_work += 0.5 * (previous_contact_force_[n] + contact_force_[n]).dot(moved);
    // v^n = v^{n-1/2} + (dt_prev / 2) a^n, with a^n = (v^{n+1/2} - v^{n-1/2}) / dt_average; a
    // particle's kinetic energy and momentum are those of its unsmoothed velocity.
    const int p = particles ? particles_->particle_of(n) : -1;
    const Vec3& v_before = p < 0 ? v_old[n] : particles_->previous_momentum_velocity(static_cast<std::size_t>(p));
    const Vec3& v_after = p < 0 ? v_[n] : particles_->momentum_velocity(static_cast<std::size_t>(p));
    const Vec3 v_now = v_before + half_previous * (v_after - v_before);
    const Vec3 w_now = w_old[n] + half_previous * (w_[n] - w_old[n]);
    sum.kinetic += 0.5 * (mass_[n] * v_now.squaredNorm() + inertia_[n] * w_now.squaredNorm());
    sum.momentum += mass_[n] * v_now;
    sum.angular += x_[n].cross(mass_[n] * v_now) + inertia_[n] * w_now;
  });
  const double work = totals.work, kinetic = totals.kinetic, contact_work = totals.contact_work;
  const Vec3 momentum = totals.momentum, angular = totals.angular;
  if (!std::isfinite(kinetic) || !std::isfinite(work)) {
    v_ = v_old_, w_ = w_old_;
    return NumericalFailure{"velocities stopped being finite at cycle " + std::to_string(cycle_) + ", time " +
                            std::to_string(global_.time)};
  }
  global_.external_work += work;
  global_.contact -= contact_work;  // what the contact forces took out of the motion
  for (const FastenerContact& contact : fastener_contacts_)
    global_.contact += contact.energy_increment(), global_.external_work += contact.preload_work_increment();
  if (!contacts_.empty()) previous_contact_force_.swap(contact_force_);  // zeroed at the next step
  global_.kinetic = kinetic;
  global_.momentum = momentum;
  global_.angular_momentum = angular;
  global_.dt = dt;
  previous_reaction_force_.swap(reaction_force_);  // zeroed by the next apply_constraints
  previous_reaction_moment_.swap(reaction_moment_);

  // Positions to t^{n+1}.
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n_nodes))
  for (std::ptrdiff_t i = 0; i < n_nodes; ++i) {
    const auto n = static_cast<std::size_t>(i);
    x_previous_[n] = x_[n];
    x_[n] += dt * v_[n];
    rotation_increment_[n] = dt * w_[n];
  }
  if (particles) particles_->update_kernel(x_, dt);
  dt_previous_ = dt;
  time_ += dt;
  ++cycle_;
  return std::nullopt;
}

}  // namespace solver
