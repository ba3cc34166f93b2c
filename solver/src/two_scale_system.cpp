#include "solver/two_scale_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace solver {
namespace {

// The meso model's step scale: the domain's TSSFM, else *CONTROL_TWOSCALE's, else TSSFAC.
double meso_scale(const Model& whole, const MesoDomainDefinition& d) {
  if (d.time_step_scale > 0.0) return d.time_step_scale;
  if (whole.two_scale.meso_time_step_scale > 0.0) return whole.two_scale.meso_time_step_scale;
  return whole.time_step_scale;
}

}  // namespace

TwoScaleSystem::TwoScaleSystem(const Model& whole)
    : split_(split_two_scale(whole)),
      control_(whole.two_scale),
      macro_model_(split_.macro_is_whole ? whole : split_.macro.model),
      macro_(macro_model_) {
  for (std::size_t d = 0; d < split_.meso.size(); ++d)
    split_.meso[d].model.time_step_scale = meso_scale(whole, whole.meso_domains[d]);
  meso_.reserve(split_.meso.size());  // no reallocation: the run loop keeps references
  for (const DomainModel& m : split_.meso) meso_.emplace_back(m.model);
  for (const MesoDomainDefinition& d : whole.meso_domains) statistics_.push_back({d.id, 0, 0, 0, 0.0, 0.0});
  for (const PrescribedMotion& motion : whole.prescribed) reaction_names_.push_back({"prescribed", motion.set_id, Vec3::Zero(), Vec3::Zero()});
  reaction_names_.push_back({"spc", 0, Vec3::Zero(), Vec3::Zero()});
  // Each meso domain's driven nodes: the points of all its couplings, in coupling order.
  std::vector<std::vector<int>> driven(meso_.size());
  for (const ShellCouplingDefinition& definition : whole.shell_couplings) {
    couplings_.emplace_back(definition, split_);
    const ShellCoupling& c = couplings_.back();
    for (int node : c.meso_nodes()) {
      std::vector<int>& list = driven[static_cast<std::size_t>(c.domain())];
      if (std::find(list.begin(), list.end(), node) != list.end())
        throw CouplingSetupError("*TWOSCALE_COUPLING_SHELL " + std::to_string(c.id()) + ": node " +
                                 std::to_string(split_.meso[static_cast<std::size_t>(c.domain())].model.node_id[static_cast<std::size_t>(node)]) +
                                 " is a point of two couplings");
      list.push_back(node);
    }
    velocity_.emplace_back(c.points().size(), Vec3::Zero());
    impulse_.emplace_back(c.points().size(), Vec3::Zero());
    bank_.emplace_back(c.points().size(), Vec3::Zero());
  }
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    const Model& m = split_.meso[d].model;
    for (int node : driven[d]) {
      const auto n = static_cast<std::size_t>(node);
      const std::string name = "node " + std::to_string(m.node_id[n]);
      if (meso_[d].particles().particle_of(n) >= 0)
        throw CouplingSetupError(name + " of meso domain " + std::to_string(statistics_[d].id) +
                                 " is an SPG particle: coupling points must be nodes of hexahedra");
      for (const RigidBodyDefinition& body : m.rigid_bodies)
        if (std::binary_search(body.nodes.begin(), body.nodes.end(), node))
          throw CouplingSetupError(name + " of meso domain " + std::to_string(statistics_[d].id) + " belongs to a rigid body");
    }
    const std::vector<double> masses = meso_[d].drive_nodes(driven[d]);
    std::size_t at = 0;
    for (const ShellCoupling& c : couplings_) {
      if (static_cast<std::size_t>(c.domain()) != d) continue;
      c.move_mass(std::span<const double>(masses).subspan(at, c.points().size()), macro_);
      at += c.points().size();
    }
  }
  // The host nodes carry the meso stiffness of their points with their own mass (the points'
  // included): a frequency the macro step must resolve, 2 sqrt(M_a / K_a).
  std::vector<double> stiffness(macro_model_.n_nodes(), 0.0);
  for (const ShellCoupling& c : couplings_) c.add_host_stiffness(stiffness);
  for (std::size_t n = 0; n < stiffness.size(); ++n)
    if (stiffness[n] > 0.0) coupling_step_ = std::min(coupling_step_, 2.0 * std::sqrt(macro_.masses()[n] / stiffness[n]));
}

double TwoScaleSystem::stable_time_step(int* controlling) {
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  double dt = macro_.stable_time_step(controlling);
  macro_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
  // The shells' and the coupling's frequencies add at a host node (their squares do).
  if (coupling_step_ < std::numeric_limits<double>::infinity()) {
    const double coupling = macro_model_.time_step_scale * coupling_step_;
    dt = 1.0 / std::sqrt(1.0 / (dt * dt) + 1.0 / (coupling * coupling));
  }
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    start = Clock::now();
    const double meso = meso_[d].stable_time_step();
    statistics_[d].seconds += std::chrono::duration<double>(Clock::now() - start).count();
    const int ratio = control_.fixed_substeps > 0 ? control_.fixed_substeps : control_.most_substeps;
    if (ratio * meso < dt) {
      dt = ratio * meso;
      if (controlling) *controlling = -1;
    }
  }
  return dt;
}

std::optional<NumericalFailure> TwoScaleSystem::step(double dt) {
  using Clock = std::chrono::steady_clock;
  // The exchange at t^n: the meso domains' forces on their coupling points now (each domain is
  // at t^n, its forces computed once for the cycle), times the macro step's velocity-update
  // interval, plus what is in the bank: the difference between the impulses the meso domains
  // actually put on the points over the last window and what the macro domain was given for
  // it. Synchronous forces keep the exchange a central difference (a lagged one would feed
  // energy in at every step); the bank keeps the momentum exact.
  const double dt_average = macro_.cycle() == 0 ? 0.5 * dt : 0.5 * (macro_dt_previous_ + dt);
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    const auto start = Clock::now();
    auto failure = meso_[d].prepare();
    statistics_[d].seconds += std::chrono::duration<double>(Clock::now() - start).count();
    if (failure) return NumericalFailure{"meso domain " + std::to_string(statistics_[d].id) + ": " + failure->message};
  }
  {
    const auto start = Clock::now();
    std::vector<std::size_t> at(meso_.size(), 0);
    for (std::size_t c = 0; c < couplings_.size(); ++c) {
      const auto d = static_cast<std::size_t>(couplings_[c].domain());
      const std::vector<Vec3>& forces = meso_[d].driven_forces();
      for (std::size_t k = 0; k < couplings_[c].points().size(); ++k) {
        const Vec3 now = dt_average * forces[at[d]++];
        impulse_[c][k] = now + bank_[c][k];
        bank_[c][k] = -now;
      }
      couplings_[c].gather(impulse_[c], macro_);
    }
    coupling_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
  }
  const auto start = Clock::now();
  if (auto failure = macro_.step(dt)) return failure;
  macro_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
  macro_dt_previous_ = dt;
  // The window [t^n, t^{n+1}]: the macro domain is at its end; the meso domains catch up.
  const double t_end = macro_.time();
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    const auto window_start = Clock::now();
    Domain& meso = meso_[d];
    std::vector<Vec3> velocities;
    for (std::size_t c = 0; c < couplings_.size(); ++c) {
      if (static_cast<std::size_t>(couplings_[c].domain()) != d) continue;
      couplings_[c].drive(macro_, dt, meso.positions(), velocity_[c]);
      velocities.insert(velocities.end(), velocity_[c].begin(), velocity_[c].end());
    }
    meso.set_driven_velocities(velocities);
    coupling_seconds_ += std::chrono::duration<double>(Clock::now() - window_start).count();
    const auto substeps_start = Clock::now();
    int substeps = 0;
    while (meso.time() < t_end - 1e-12 * dt) {
      const double remaining = t_end - meso.time();
      // Equal substeps to the window's end: as many as the stable step asks (or NSFIX).
      const int left = control_.fixed_substeps > 0
                           ? control_.fixed_substeps - substeps
                           : std::max(1, static_cast<int>(std::ceil(remaining / meso.stable_time_step() * (1.0 - 1e-12))));
      const double sub = left > 1 ? remaining / left : remaining;
      if (auto failure = meso.step(sub))
        return NumericalFailure{"meso domain " + std::to_string(statistics_[d].id) + ": " + failure->message};
      ++substeps;
      std::size_t at = 0;
      for (std::size_t c = 0; c < couplings_.size(); ++c) {
        if (static_cast<std::size_t>(couplings_[c].domain()) != d) continue;
        for (Vec3& b : bank_[c]) b += meso.driven_impulses()[at++];
      }
      statistics_[d].last_step = sub;
    }
    MesoDomainStatistics& s = statistics_[d];
    s.substeps += substeps;
    s.largest_ratio = std::max(s.largest_ratio, substeps);
    s.smallest_ratio = s.smallest_ratio == 0 ? substeps : std::min(s.smallest_ratio, substeps);
    s.seconds += std::chrono::duration<double>(Clock::now() - substeps_start).count();
  }
  return std::nullopt;
}

GlobalState TwoScaleSystem::global() const {
  GlobalState g = macro_.global();
  for (const Domain& m : meso_) {
    const GlobalState& s = m.global();
    g.kinetic += s.kinetic, g.internal += s.internal, g.hourglass += s.hourglass, g.contact += s.contact;
    g.external_work += s.external_work;
    g.momentum += s.momentum, g.angular_momentum += s.angular_momentum;
  }
  return g;
}

std::vector<Reaction> TwoScaleSystem::reactions() const {
  if (meso_.empty()) return macro_.reactions();  // the whole model's own order
  std::vector<Reaction> whole = reaction_names_;
  auto add = [&](const std::vector<Reaction>& domain, const std::vector<int>& motion) {
    for (std::size_t k = 0; k < motion.size(); ++k) {  // a domain's motions, then its SPC entry
      Reaction& r = whole[static_cast<std::size_t>(motion[k])];
      r.force += domain[k].force, r.moment += domain[k].moment;
    }
    whole.back().force += domain.back().force, whole.back().moment += domain.back().moment;
  };
  add(macro_.reactions(), split_.macro.prescribed);
  for (std::size_t d = 0; d < meso_.size(); ++d) add(meso_[d].reactions(), split_.meso[d].prescribed);
  return whole;
}

std::size_t TwoScaleSystem::broken_bonds() const {
  std::size_t sum = macro_.particles().broken_bonds();
  for (const Domain& m : meso_) sum += m.particles().broken_bonds();
  return sum;
}

double TwoScaleSystem::added_mass() const {
  double sum = macro_.added_mass();
  for (const Domain& m : meso_) sum += m.added_mass();
  return sum;
}

double TwoScaleSystem::total_mass() const {
  double sum = macro_.total_mass();
  for (const Domain& m : meso_) sum += m.total_mass();
  return sum;
}

double TwoScaleSystem::part_mass(int part) const {
  double sum = macro_.part_mass(part);
  for (const Domain& m : meso_) sum += m.part_mass(part);
  return sum;
}

bool TwoScaleSystem::all_finite() const {
  return macro_.all_finite() && std::all_of(meso_.begin(), meso_.end(), [](const Domain& m) { return m.all_finite(); });
}

Vec3 TwoScaleSystem::impulse_in_transit() const {
  Vec3 sum = Vec3::Zero();
  for (const std::vector<Vec3>& owed : bank_)
    for (const Vec3& b : owed) sum += b;
  return sum;
}

const Vec3& TwoScaleSystem::position(int whole_node) const {
  const auto n = static_cast<std::size_t>(whole_node);
  const int d = split_.domain_of_node[n];
  const auto local = static_cast<std::size_t>(split_.local_node[n]);
  return d < 0 ? macro_.positions()[local] : meso_[static_cast<std::size_t>(d)].positions()[local];
}

const Vec3& TwoScaleSystem::velocity(int whole_node) const {
  const auto n = static_cast<std::size_t>(whole_node);
  const int d = split_.domain_of_node[n];
  const auto local = static_cast<std::size_t>(split_.local_node[n]);
  return d < 0 ? macro_.velocities()[local] : meso_[static_cast<std::size_t>(d)].velocities()[local];
}

}  // namespace solver
