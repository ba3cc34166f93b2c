#include "solver/two_scale_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace solver {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The meso model's step scale: the domain's TSSFM, else *CONTROL_TWOSCALE's, else TSSFAC.
double meso_scale(const Model& whole, const MesoDomainDefinition& d) {
  if (d.time_step_scale > 0.0) return d.time_step_scale;
  if (whole.two_scale.meso_time_step_scale > 0.0) return whole.two_scale.meso_time_step_scale;
  return whole.time_step_scale;
}

// Message tags: per meso domain, its velocities (to its rank) and its reports (to rank 0).
int velocity_tag(std::size_t d) { return static_cast<int>(2 * d); }
int report_tag(std::size_t d) { return static_cast<int>(2 * d + 1); }

// A report as doubles, and back (the layout is private to these two functions).
std::vector<double> pack(const MesoReport& r) {
  std::vector<double> out{r.stable_step, static_cast<double>(r.force.size())};
  for (const auto* list : {&r.force, &r.impulse, &r.position})
    for (const Vec3& v : *list) out.insert(out.end(), {v.x(), v.y(), v.z()});
  const GlobalState& g = r.global;
  out.insert(out.end(), {g.time, g.dt, g.kinetic, g.external_work, g.internal, g.hourglass, g.contact, g.momentum.x(), g.momentum.y(),
                         g.momentum.z(), g.angular_momentum.x(), g.angular_momentum.y(), g.angular_momentum.z()});
  out.insert(out.end(), {static_cast<double>(r.broken_bonds), r.finite ? 1.0 : 0.0});
  for (const Vec3* v : {&r.fastener_force, &r.fastener_moment}) out.insert(out.end(), {v->x(), v->y(), v->z()});
  out.push_back(static_cast<double>(r.reactions.size()));
  for (const Reaction& reaction : r.reactions)
    out.insert(out.end(), {reaction.force.x(), reaction.force.y(), reaction.force.z(), reaction.moment.x(), reaction.moment.y(), reaction.moment.z()});
  const MesoDomainStatistics& s = r.statistics;
  out.insert(out.end(), {static_cast<double>(s.substeps), static_cast<double>(s.largest_ratio), static_cast<double>(s.smallest_ratio),
                         static_cast<double>(s.last_ratio), s.seconds, s.last_step, s.added_mass, s.mass_budget_reached ? 1.0 : 0.0,
                         static_cast<double>(r.failure.size())});
  for (char c : r.failure) out.push_back(static_cast<double>(static_cast<unsigned char>(c)));
  return out;
}

MesoReport unpack(const std::vector<double>& in, const MesoReport& shape) {
  MesoReport r = shape;  // kinds, set ids, id and rank: known on both sides
  std::size_t at = 0;
  auto next = [&] { return in[at++]; };
  auto vec = [&] {
    const double x = next(), y = next(), z = next();
    return Vec3(x, y, z);
  };
  r.stable_step = next();
  const auto points = static_cast<std::size_t>(next());
  for (auto* list : {&r.force, &r.impulse, &r.position}) {
    list->resize(points);
    for (Vec3& v : *list) v = vec();
  }
  GlobalState& g = r.global;
  g.time = next(), g.dt = next(), g.kinetic = next(), g.external_work = next(), g.internal = next(), g.hourglass = next();
  g.contact = next(), g.momentum = vec(), g.angular_momentum = vec();
  r.broken_bonds = static_cast<std::size_t>(next());
  r.finite = next() != 0.0;
  r.fastener_force = vec(), r.fastener_moment = vec();
  r.reactions.resize(static_cast<std::size_t>(next()));
  for (Reaction& reaction : r.reactions) reaction.force = vec(), reaction.moment = vec();
  MesoDomainStatistics& s = r.statistics;
  s.substeps = static_cast<std::int64_t>(next()), s.largest_ratio = static_cast<int>(next()), s.smallest_ratio = static_cast<int>(next());
  s.last_ratio = static_cast<int>(next()), s.seconds = next(), s.last_step = next();
  s.added_mass = next(), s.mass_budget_reached = next() != 0.0;
  r.failure.resize(static_cast<std::size_t>(next()));
  for (char& c : r.failure) c = static_cast<char>(static_cast<unsigned char>(next()));
  return r;
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

std::vector<Vec3> unflatten(const std::vector<double>& in) {
  std::vector<Vec3> out(in.size() / 3);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = Vec3(in[3 * k], in[3 * k + 1], in[3 * k + 2]);
  return out;
}

}  // namespace

TwoScaleSystem::TwoScaleSystem(const Model& whole, const MesoExchange* exchange)
    : split_(split_two_scale(whole)),
      control_(whole.two_scale),
      macro_model_(split_.macro_is_whole ? whole : split_.macro.model),
      exchange_(exchange && exchange->active() ? exchange : nullptr),
      macro_(std::make_unique<Domain>(macro_model_)) {
  for (std::size_t d = 0; d < split_.meso.size(); ++d) {
    split_.meso[d].model.time_step_scale = meso_scale(whole, whole.meso_domains[d]);
    meso_.push_back(std::make_unique<Domain>(split_.meso[d].model));
    meso_.back()->hold_particle_step(control_.particle_step_floor, control_.particle_mass_budget);
  }
  for (const PrescribedMotion& motion : whole.prescribed) reaction_names_.push_back({"prescribed", motion.set_id, Vec3::Zero(), Vec3::Zero()});
  reaction_names_.push_back({"spc", 0, Vec3::Zero(), Vec3::Zero()});
  // Each meso domain's driven nodes: the points of all its couplings, in coupling order.
  std::vector<std::vector<int>> driven(meso_.size());
  domain_couplings_.resize(meso_.size());
  for (const ShellCouplingDefinition& definition : whole.shell_couplings) {
    couplings_.emplace_back(definition, split_);
    const ShellCoupling& c = couplings_.back();
    const auto d = static_cast<std::size_t>(c.domain());
    domain_couplings_[d].push_back(couplings_.size() - 1);
    for (int node : c.meso_nodes()) {
      if (std::find(driven[d].begin(), driven[d].end(), node) != driven[d].end())
        throw CouplingSetupError("*TWOSCALE_COUPLING_SHELL " + std::to_string(c.id()) + ": node " +
                                 std::to_string(split_.meso[d].model.node_id[static_cast<std::size_t>(node)]) + " is a point of two couplings");
      driven[d].push_back(node);
    }
    velocity_.emplace_back(c.points().size(), Vec3::Zero());
    impulse_.emplace_back(c.points().size(), Vec3::Zero());
    bank_.emplace_back(c.points().size(), Vec3::Zero());
  }
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    const Model& m = split_.meso[d].model;
    const std::string domain = " of meso domain " + std::to_string(whole.meso_domains[d].id);
    for (int node : driven[d]) {
      const auto n = static_cast<std::size_t>(node);
      if (meso_[d]->particles().particle_of(n) >= 0)
        throw CouplingSetupError("node " + std::to_string(m.node_id[n]) + domain + " is an SPG particle: coupling points must be nodes of hexahedra");
      for (const RigidBodyDefinition& body : m.rigid_bodies)
        if (std::binary_search(body.nodes.begin(), body.nodes.end(), node))
          throw CouplingSetupError("node " + std::to_string(m.node_id[n]) + domain + " belongs to a rigid body");
    }
    const std::vector<double> masses = meso_[d]->drive_nodes(driven[d]);
    std::size_t at = 0;
    for (std::size_t c : domain_couplings_[d]) {
      couplings_[c].move_mass(std::span<const double>(masses).subspan(at, couplings_[c].points().size()), *macro_);
      at += couplings_[c].points().size();
    }
    meso_mass_.push_back(meso_[d]->total_mass());
  }
  // The host nodes carry the meso stiffness of their points with their own mass (the points'
  // included): a frequency the macro step must resolve, 2 sqrt(M_a / K_a).
  std::vector<double> stiffness(macro_model_.n_nodes(), 0.0);
  for (const ShellCoupling& c : couplings_) c.add_host_stiffness(stiffness);
  for (std::size_t n = 0; n < stiffness.size(); ++n)
    if (stiffness[n] > 0.0) coupling_step_ = std::min(coupling_step_, 2.0 * std::sqrt(macro_->masses()[n] / stiffness[n]));
  assign_ranks(whole);
  // Every domain's state at the start, as its rank reports it; each rank keeps its own domains.
  const int rank = exchange_ ? exchange_->rank() : 0;
  reports_.resize(meso_.size());
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    MesoReport& r = reports_[d];
    r.statistics = MesoDomainStatistics{};
    r.statistics.id = whole.meso_domains[d].id, r.statistics.rank = owner_[d];
    for (std::size_t p : split_.meso[d].prescribed) r.reactions.push_back(reaction_names_[p]);
    r.reactions.push_back(reaction_names_.back());
    if (owner_[d] == rank) {
      if (auto failure = meso_[d]->prepare()) r.failure = failure->message;
      r = report(d, nullptr);
      if (rank != 0) exchange_->send(0, report_tag(d), pack(r));
    } else {
      meso_[d].reset();
      if (rank == 0) r = unpack(exchange_->receive(owner_[d], report_tag(d)), r);
    }
  }
  if (rank != 0) macro_.reset();  // the macro domain lives on rank 0 only
}

TwoScaleSystem::~TwoScaleSystem() {
  if (exchange_ && exchange_->rank() == 0) stop();
}

void TwoScaleSystem::assign_ranks(const Model& whole) {
  owner_.assign(meso_.size(), 0);
  if (!exchange_) return;
  const int ranks = exchange_->size();
  // The cost of a macro step: the shells', and per meso domain its elements and particles (a
  // particle about three hexahedra) times the substeps it will take.
  std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
  load[0] = static_cast<double>(macro_model_.n_shells() + macro_model_.n_solids());
  const double macro_step = macro_->stable_time_step();
  int next_round_robin = 1;
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    const int asked = whole.meso_domains[d].rank;
    if (asked >= ranks)
      throw CouplingSetupError("*TWOSCALE_MESO_DOMAIN " + std::to_string(whole.meso_domains[d].id) + ": RANK " + std::to_string(asked) +
                               ", but the run has " + std::to_string(ranks) + " ranks");
    const double ratio = std::max(1.0, std::ceil(macro_step / meso_[d]->stable_time_step()));
    const double cost = ratio * static_cast<double>(split_.meso[d].model.n_solids() + 3 * meso_[d]->particles().size());
    int rank = asked;
    if (asked == 0 && control_.distribution == 1) {
      rank = next_round_robin, next_round_robin = next_round_robin % (ranks - 1) + 1;
    } else if (asked == 0) {
      rank = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
    }
    owner_[d] = rank;
    load[static_cast<std::size_t>(rank)] += cost;
  }
}

MesoReport TwoScaleSystem::report(std::size_t d, const MesoReport* previous_window) {
  Domain& meso = *meso_[d];
  MesoReport r = reports_[d];
  if (previous_window) r = *previous_window;
  r.stable_step = meso.stable_time_step();
  r.force = meso.driven_forces();
  r.position.clear();
  for (std::size_t c : domain_couplings_[d])
    for (const CouplingPoint& p : couplings_[c].points()) r.position.push_back(meso.positions()[static_cast<std::size_t>(p.node)]);
  r.global = meso.global();
  r.broken_bonds = meso.particles().broken_bonds();
  r.statistics.added_mass = meso.added_mass();
  r.statistics.mass_budget_reached = meso.particle_mass_budget_reached();
  r.finite = meso.all_finite();
  // The joint force: what the first sheet (the deformable body, its parts sharing nodes, of lowest
  // part index: a sheet's SPG and hexahedron rings) puts on the fastener, by ties and contact,
  // and on the other sheets by their contact; the fastener's net force is only its inertia.
  r.fastener_force.setZero(), r.fastener_moment.setZero();
  const std::vector<Domain::BodyLoad> bodies = meso.rigid_body_loads();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Domain::BodyLoad& load = bodies[b];
    const auto first = std::min_element(load.by_part.begin(), load.by_part.end(),
                                        [](const auto& a, const auto& c) { return std::get<0>(a) < std::get<0>(c); });
    if (first == load.by_part.end()) continue;
    r.fastener_force += std::get<1>(*first), r.fastener_moment += std::get<2>(*first);
    if (b > 0) continue;  // the sheets' contact counted once, about the first fastener's centre
    const Vec3& centre = meso.rigid_bodies()[b].centre;
    for (const auto& [group, force, moment] : meso.contact_loads())
      if (group == std::get<0>(*first)) r.fastener_force -= force, r.fastener_moment -= moment - centre.cross(force);
  }
  if (bodies.empty() && !domain_couplings_[d].empty()) {
    // No fastener (a weld): the load the first coupling's shells put on the domain, its moment
    // about the coupling points' centre; the domain's force on the points is the opposite.
    const std::size_t n = couplings_[domain_couplings_[d].front()].points().size();
    Vec3 centre = Vec3::Zero();
    for (std::size_t k = 0; k < n; ++k) centre += r.position[k] / static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) r.fastener_force -= r.force[k], r.fastener_moment -= (r.position[k] - centre).cross(r.force[k]);
  }
  const std::vector<Reaction>& reactions = meso.reactions();
  for (std::size_t k = 0; k < reactions.size(); ++k) r.reactions[k].force = reactions[k].force, r.reactions[k].moment = reactions[k].moment;
  if (!previous_window) r.impulse.assign(r.force.size(), Vec3::Zero());
  return r;
}

MesoReport TwoScaleSystem::run_window(std::size_t d, const std::vector<Vec3>& velocities, double dt, double end) {
  Domain& meso = *meso_[d];
  MesoReport r = reports_[d];
  const auto start = Clock::now();
  meso.set_driven_velocities(velocities);
  r.impulse.assign(velocities.size(), Vec3::Zero());
  int substeps = 0;
  double stable = r.stable_step;  // the last report's, of this very state
  while (r.failure.empty() && meso.time() < end - 1e-12 * dt) {
    const double remaining = end - meso.time();
    if (substeps > 0) stable = meso.stable_time_step();
    // Equal substeps to the window's end: as many as the stable step asks (or NSFIX).
    const int left = control_.fixed_substeps > 0
                         ? control_.fixed_substeps - substeps
                         : std::max(1, static_cast<int>(std::ceil(remaining / stable * (1.0 - 1e-12))));
    const double sub = left > 1 ? remaining / left : remaining;
    if (auto failure = meso.step(sub)) {
      r.failure = failure->message;
      break;
    }
    ++substeps;
    for (std::size_t k = 0; k < r.impulse.size(); ++k) r.impulse[k] += meso.driven_impulses()[k];
    r.statistics.last_step = sub;
  }
  // The totals as of the last substep (what the macro domain's are of its step), then the forces
  // at the window's end for the macro domain's next velocity update (they add the stress work
  // of the coming step to the domain's internal energy).
  const GlobalState totals = meso.global();
  if (r.failure.empty())
    if (auto failure = meso.prepare()) r.failure = failure->message;
  MesoDomainStatistics& s = r.statistics;
  s.substeps += substeps;
  s.largest_ratio = std::max(s.largest_ratio, substeps);
  s.smallest_ratio = s.smallest_ratio == 0 ? substeps : std::min(s.smallest_ratio, substeps);
  s.last_ratio = substeps;
  MesoReport out = report(d, &r);
  out.global = totals;
  out.statistics.seconds += seconds_since(start);
  return out;
}

double TwoScaleSystem::stable_time_step(int* controlling) {
  auto start = Clock::now();
  double dt = macro_->stable_time_step(controlling);
  macro_seconds_ += seconds_since(start);
  // The shells' and the coupling's frequencies add at a host node (their squares do).
  if (coupling_step_ < std::numeric_limits<double>::infinity()) {
    const double coupling = macro_model_.time_step_scale * coupling_step_;
    dt = 1.0 / std::sqrt(1.0 / (dt * dt) + 1.0 / (coupling * coupling));
  }
  const int ratio = control_.fixed_substeps > 0 ? control_.fixed_substeps : control_.most_substeps;
  for (std::size_t d = 0; d < reports_.size(); ++d)
    if (reports_[d].failure.empty() && ratio * reports_[d].stable_step < dt) {  // a failed domain stops the next step()
      dt = ratio * reports_[d].stable_step;
      if (controlling) *controlling = -1 - static_cast<int>(d);
    }
  return dt;
}

std::optional<NumericalFailure> TwoScaleSystem::step(double dt) {
  for (std::size_t d = 0; d < reports_.size(); ++d)
    if (!reports_[d].failure.empty())
      return NumericalFailure{"meso domain " + std::to_string(reports_[d].statistics.id) + ": " + reports_[d].failure};
  // The exchange at t^n: the meso domains' forces on their coupling points now (each domain is
  // at t^n, its forces computed once for the cycle), times the macro step's velocity-update
  // interval, plus what is in the bank: the difference between the impulses the meso domains
  // actually put on the points over the last window and what the macro domain was given for
  // it. Synchronous forces keep the exchange a central difference (a lagged one would feed
  // energy in at every step); the bank keeps the momentum exact.
  const double dt_average = macro_->cycle() == 0 ? 0.5 * dt : 0.5 * (macro_dt_previous_ + dt);
  auto start = Clock::now();
  for (std::size_t d = 0; d < reports_.size(); ++d) {
    std::size_t at = 0;
    for (std::size_t c : domain_couplings_[d]) {
      for (std::size_t k = 0; k < couplings_[c].points().size(); ++k) {
        const Vec3 now = dt_average * reports_[d].force[at++];
        impulse_[c][k] = now + bank_[c][k];
        bank_[c][k] = -now;
      }
      couplings_[c].gather(impulse_[c], *macro_);
    }
  }
  coupling_seconds_ += seconds_since(start);
  start = Clock::now();
  if (auto failure = macro_->step(dt)) return failure;
  macro_seconds_ += seconds_since(start);
  macro_dt_previous_ = dt;
  // The window [t^n, t^{n+1}]: the macro domain is at its end; the meso domains catch up, the
  // remote ones while this rank runs its own.
  start = Clock::now();
  const double end = macro_->time();
  MesoExchange::StepOrder order{dt, end, false};
  if (exchange_) {
    const auto sent = Clock::now();
    exchange_->broadcast(order);
    exchange_seconds_ += seconds_since(sent);
  }
  std::vector<std::vector<Vec3>> velocities(meso_.size());
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    std::size_t at = 0;
    for (std::size_t c : domain_couplings_[d]) {
      couplings_[c].drive(*macro_, dt, std::span<const Vec3>(reports_[d].position).subspan(at, couplings_[c].points().size()),
                          velocity_[c]);
      velocities[d].insert(velocities[d].end(), velocity_[c].begin(), velocity_[c].end());
      at += couplings_[c].points().size();
    }
  }
  coupling_seconds_ += seconds_since(start);
  start = Clock::now();
  for (std::size_t d = 0; d < meso_.size(); ++d)
    if (owner_[d] != 0) exchange_->send(owner_[d], velocity_tag(d), flatten(velocities[d]));
  exchange_seconds_ += seconds_since(start);
  for (std::size_t d = 0; d < meso_.size(); ++d)
    if (owner_[d] == 0) reports_[d] = run_window(d, velocities[d], dt, end);
  start = Clock::now();
  for (std::size_t d = 0; d < meso_.size(); ++d)
    if (owner_[d] != 0) reports_[d] = unpack(exchange_->receive(owner_[d], report_tag(d)), reports_[d]);
  exchange_seconds_ += seconds_since(start);
  start = Clock::now();
  for (std::size_t d = 0; d < meso_.size(); ++d) {
    std::size_t at = 0;
    for (std::size_t c : domain_couplings_[d])
      for (Vec3& b : bank_[c]) b += reports_[d].impulse[at++];
  }
  coupling_seconds_ += seconds_since(start);
  return std::nullopt;
}

void TwoScaleSystem::stop() {
  if (!exchange_ || stopped_) return;
  stopped_ = true;
  MesoExchange::StepOrder order{0.0, 0.0, true};
  exchange_->broadcast(order);
}

void TwoScaleSystem::serve(const std::function<void(double)>& after_window) {
  const int rank = exchange_->rank();
  while (true) {
    MesoExchange::StepOrder order;
    exchange_->broadcast(order);
    if (order.stop) return;
    std::vector<std::vector<Vec3>> velocities(meso_.size());
    for (std::size_t d = 0; d < meso_.size(); ++d)
      if (owner_[d] == rank) velocities[d] = unflatten(exchange_->receive(0, velocity_tag(d)));
    // All windows first, then the reports: a blocking send waits for rank 0, which is busy with
    // its own domains, and would hold back this rank's next window.
    for (std::size_t d = 0; d < meso_.size(); ++d)
      if (owner_[d] == rank) reports_[d] = run_window(d, velocities[d], order.dt, order.end);
    for (std::size_t d = 0; d < meso_.size(); ++d)
      if (owner_[d] == rank) exchange_->send(0, report_tag(d), pack(reports_[d]));
    after_window(order.end);
  }
}

GlobalState TwoScaleSystem::global() const {
  GlobalState g = macro_->global();
  for (const MesoReport& r : reports_) {
    const GlobalState& s = r.global;
    g.kinetic += s.kinetic, g.internal += s.internal, g.hourglass += s.hourglass, g.contact += s.contact;
    g.external_work += s.external_work;
    g.momentum += s.momentum, g.angular_momentum += s.angular_momentum;
  }
  return g;
}

std::vector<TwoScaleSystem::FastenerLoad> TwoScaleSystem::fastener_loads() const {
  std::vector<FastenerLoad> out;
  for (const MesoReport& r : reports_) out.push_back({r.statistics.id, r.fastener_force, r.fastener_moment, r.broken_bonds});
  return out;
}

std::vector<MesoDomainStatistics> TwoScaleSystem::statistics() const {
  std::vector<MesoDomainStatistics> out;
  for (const MesoReport& r : reports_) out.push_back(r.statistics);
  return out;
}

std::vector<Reaction> TwoScaleSystem::reactions() const {
  if (meso_.empty()) return macro_->reactions();  // the whole model's own order
  std::vector<Reaction> whole = reaction_names_;
  auto add = [&](const std::vector<Reaction>& domain, const std::vector<int>& motion) {
    for (std::size_t k = 0; k < motion.size(); ++k) {  // a domain's motions, then its SPC entry
      Reaction& r = whole[static_cast<std::size_t>(motion[k])];
      r.force += domain[k].force, r.moment += domain[k].moment;
    }
    whole.back().force += domain.back().force, whole.back().moment += domain.back().moment;
  };
  add(macro_->reactions(), split_.macro.prescribed);
  for (std::size_t d = 0; d < meso_.size(); ++d) add(reports_[d].reactions, split_.meso[d].prescribed);
  return whole;
}

std::size_t TwoScaleSystem::broken_bonds() const {
  std::size_t sum = macro_->particles().broken_bonds();
  for (const MesoReport& r : reports_) sum += r.broken_bonds;
  return sum;
}

double TwoScaleSystem::added_mass() const {
  double sum = macro_->added_mass();
  for (const MesoReport& r : reports_) sum += r.statistics.added_mass;
  return sum;
}

double TwoScaleSystem::total_mass() const {
  double sum = macro_->total_mass();
  for (double m : meso_mass_) sum += m;
  return sum;
}

bool TwoScaleSystem::all_finite() const {
  return macro_->all_finite() && std::all_of(reports_.begin(), reports_.end(), [](const MesoReport& r) { return r.finite; });
}

Vec3 TwoScaleSystem::impulse_in_transit() const {
  Vec3 sum = Vec3::Zero();
  for (const std::vector<Vec3>& owed : bank_)
    for (const Vec3& b : owed) sum += b;
  return sum;
}

bool TwoScaleSystem::holds(int whole_node) const {
  const int d = split_.domain_of_node[static_cast<std::size_t>(whole_node)];
  return d < 0 ? macro_ != nullptr : meso_[static_cast<std::size_t>(d)] != nullptr;
}

const Vec3& TwoScaleSystem::position(int whole_node) const {
  const auto n = static_cast<std::size_t>(whole_node);
  const int d = split_.domain_of_node[n];
  const auto local = static_cast<std::size_t>(split_.local_node[n]);
  return d < 0 ? macro_->positions()[local] : meso_[static_cast<std::size_t>(d)]->positions()[local];
}

const Vec3& TwoScaleSystem::velocity(int whole_node) const {
  const auto n = static_cast<std::size_t>(whole_node);
  const int d = split_.domain_of_node[n];
  const auto local = static_cast<std::size_t>(split_.local_node[n]);
  return d < 0 ? macro_->velocities()[local] : meso_[static_cast<std::size_t>(d)]->velocities()[local];
}

}  // namespace solver
