#include "solver/spg_particles.hpp"

#include <algorithm>
#include <numeric>
#include <cmath>
#include <limits>
#include <unordered_set>

#include <Eigen/LU>

#include "solver/parallel.hpp"
#include "solver/solid_hex.hpp"

namespace solver {
namespace {

// Largest change of the deformation gradient since the last kernel update before the kernel is
// updated anyway: beyond it the reference shape functions stop describing the neighbourhood well.
constexpr double largest_deformation_between_updates = 0.2;

// Eq. (17)'s "in tension", e_IJ > 1, is read with the pair's stress as well: in uniaxial
// compression the bonds across the load lengthen (the lateral expansion; the layers of a block
// squeezed between platens also turn wavy by about 1 % of the spacing near its ends), and the
// stretch alone would break them once the plastic strain passes FS, although nothing in the
// material is in tension. The pair breaks only while its mean stress is not compressive
// (SpgSection::tension_needs_mean_stress; without it the squeezed block of the verification
// tests loses 2,000 bonds).

std::uint64_t pair_key(std::size_t i, std::size_t j) {
  const auto a = static_cast<std::uint64_t>(std::min(i, j)), b = static_cast<std::uint64_t>(std::max(i, j));
  return a << 32 | b;
}

}  // namespace

SpgParticles::SpgParticles(const Model& model, std::span<const double> node_mass, std::span<const MaterialLaw> laws)
    : laws_(laws.begin(), laws.end()) {
  const std::size_t n_nodes = model.n_nodes();
  particle_of_node_.assign(n_nodes, -1);
  // Each node's particle takes the first SPG part that uses it; parts that share nodes form one
  // body (union-find over parts), whose particles bond with each other across the parts.
  std::vector<int> node_part(n_nodes, -1), body(model.parts.size());
  std::iota(body.begin(), body.end(), 0);
  const std::size_t n_parts = n_parts_ = model.parts.size();
  adjacent_parts_.assign(n_parts * n_parts, 0);
  for (std::size_t p = 0; p < n_parts; ++p) adjacent_parts_[p * n_parts + p] = 1;
  std::vector<std::vector<int>> parts_at(n_nodes);  // per node, the SPG parts of its elements
  auto root = [&](int part) {
    while (body[static_cast<std::size_t>(part)] != part) part = body[static_cast<std::size_t>(part)] = body[static_cast<std::size_t>(body[static_cast<std::size_t>(part)])];
    return part;
  };
  for (std::size_t e = 0; e < model.n_solids(); ++e) {
    const int part = model.solid_part[e];
    if (model.parts[static_cast<std::size_t>(part)].spg_section < 0) continue;
    for (int node : model.solid_nodes[e]) {
      int& owner = node_part[static_cast<std::size_t>(node)];
      if (owner < 0) owner = part;
      else if (root(owner) != root(part)) body[static_cast<std::size_t>(root(part))] = root(owner);
      std::vector<int>& here = parts_at[static_cast<std::size_t>(node)];
      if (std::find(here.begin(), here.end(), part) != here.end()) continue;
      for (int other : here)  // every pair of SPG parts that meet at this node
        adjacent_parts_[static_cast<std::size_t>(other) * n_parts + static_cast<std::size_t>(part)] =
            adjacent_parts_[static_cast<std::size_t>(part) * n_parts + static_cast<std::size_t>(other)] = 1;
      here.push_back(part);
    }
  }
  for (std::size_t i = 0; i < n_nodes; ++i)  // particles in node order: the same numbering every run
    if (node_part[i] >= 0) {
      particle_of_node_[i] = static_cast<int>(node_.size());
      node_.push_back(static_cast<int>(i));
      const Part& part = model.parts[static_cast<std::size_t>(node_part[i])];
      part_.push_back(node_part[i]);
      law_.push_back(part.material);
      section_.push_back(&model.spg_sections[static_cast<std::size_t>(part.spg_section)]);
    }
  const std::size_t n = node_.size();
  if (n == 0) return;
  // Volume and spacing from the part's elements: an eighth of each element's volume, the
  // longest edge of the elements at the particle.
  volume_.assign(n, 0.0);
  std::vector<double> spacing(n, 0.0), elements_at(n, 0.0);
  static constexpr int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (std::size_t e = 0; e < model.n_solids(); ++e) {
    if (model.parts[static_cast<std::size_t>(model.solid_part[e])].spg_section < 0) continue;
    std::array<Vec3, 8> x;
    for (std::size_t k = 0; k < 8; ++k) x[k] = model.position[static_cast<std::size_t>(model.solid_nodes[e][k])];
    double longest = 0.0;
    for (const auto& edge : edges) longest = std::max(longest, (x[static_cast<std::size_t>(edge[0])] - x[static_cast<std::size_t>(edge[1])]).norm());
    const double share = hex_volume(x) / 8.0;
    for (int node : model.solid_nodes[e]) {
      const auto p = static_cast<std::size_t>(particle_of_node_[static_cast<std::size_t>(node)]);
      volume_[p] += share;  // from every SPG element at the node, whichever part it is in
      spacing[p] = std::max(spacing[p], longest);
      elements_at[p] += 1.0;
    }
  }
  initial_.resize(n), support_.resize(n), mass_.resize(n), own_mass_.resize(n), density_.resize(n);
  v_hat_.resize(n), constrained_.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const auto node = static_cast<std::size_t>(node_[p]);
    initial_[p] = model.position[node];
    support_[p] = section_[p]->dilation * spacing[p];
    mass_[p] = node_mass[node];
    density_[p] = laws_[static_cast<std::size_t>(law_[p])].density;
    own_mass_[p] = density_[p] * volume_[p];
    v_hat_[p] = model.initial_velocity[node];
    constrained_[p] = model.fixed[node] & 7u;
  }
  auto constrain = [&](int node, unsigned bits) {
    const int p = particle_of_node_[static_cast<std::size_t>(node)];
    if (p >= 0) constrained_[static_cast<std::size_t>(p)] |= static_cast<unsigned char>(bits);
  };
  for (const PrescribedMotion& motion : model.prescribed)
    if (motion.component < 3)
      for (int node : motion.nodes) constrain(node, 1u << motion.component);
  for (const RigidBodyDefinition& body : model.rigid_bodies)
    for (int node : body.nodes) constrain(node, 7u);
  // Particles whose node other elements or a rigid body share smooth to themselves: the forces of
  // those elements then act on the particle as on any node. Smoothed through a one-sided
  // neighbourhood (the row sums of |S| reach 2 to 3 at the interface's edges), the hexahedra's
  // stiffness would be amplified past their own stable step.
  shared_.assign(n, 0);
  auto share = [&](int node) {
    const int p = particle_of_node_[static_cast<std::size_t>(node)];
    if (p >= 0) shared_[static_cast<std::size_t>(p)] = 1;
  };
  for (std::size_t e = 0; e < model.n_solids(); ++e)
    if (model.parts[static_cast<std::size_t>(model.solid_part[e])].spg_section < 0)
      for (int node : model.solid_nodes[e]) share(node);
  for (const auto& shell : model.shell_nodes)
    for (int node : shell) share(node);
  for (const RigidBodyDefinition& body : model.rigid_bodies)
    for (int node : body.nodes) share(node);
  v_hat_old_ = v_hat_;
  state_.resize(n);
  f_.assign(n, Mat3::Identity()), f_inverse_ = f_, gradient_.assign(n, Mat3::Zero()), weighted_stress_ = gradient_;
  scratch_x_ = initial_, scratch_u_.resize(n), scratch_v_.resize(n), scratch_force_.resize(n);
  for (const SpgSection* s : section_) {
    smallest_failure_strain_ = std::min(smallest_failure_strain_, s->failure_strain);
    smallest_stretch_ = std::min(smallest_stretch_, s->stretch);
    update_interval_ = std::min(update_interval_, s->update_interval);
  }
  for (std::size_t p = 0; p < n; ++p) {
    const int b = root(part_[p]);
    auto at = std::find(member_body_.begin(), member_body_.end(), b);
    if (at == member_body_.end()) member_body_.push_back(b), members_.emplace_back(), at = member_body_.end() - 1;
    members_[static_cast<std::size_t>(at - member_body_.begin())].push_back(static_cast<int>(p));
  }
  // The mode control's scale: QM (lambda + 2 mu) h, h the cube root of the mean volume of the
  // particle's elements (its spacing, on a surface as inside).
  mode_scale_.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const Part& part = model.parts[static_cast<std::size_t>(part_[p])];
    const double qm = model.solid_sections[static_cast<std::size_t>(part.solid_section)].hourglass.qm;
    const MaterialLaw& law = laws_[static_cast<std::size_t>(law_[p])];
    const double modulus = law.density * law.dilatational_wave_speed * law.dilatational_wave_speed;
    mode_scale_[p] = qm * modulus * std::cbrt(8.0 * volume_[p] / elements_at[p]);
  }
  total_at_update_.assign(n, Mat3::Identity()), mode_force_.assign(n, Vec3::Zero());
  bonds_ = neighbours_within_parts(initial_);
  build_kernel(initial_, true);
  initial_bonds_.resize(n);
  for (std::size_t p = 0; p < n; ++p) initial_bonds_[p] = static_cast<double>(kernel_.neighbours().count(p)) - 1.0;
}

NeighbourLists SpgParticles::neighbours_within_parts(std::span<const Vec3> x) const {
  const std::size_t n = size();
  NeighbourLists lists;
  lists.offset.assign(n + 1, 0);
  if (n == 0) return lists;
  std::vector<std::vector<int>> rows(n);
  for (const std::vector<int>& members : members_) {  // particles of two bodies never bond
    std::vector<Vec3> at, support;
    for (int p : members) at.push_back(x[static_cast<std::size_t>(p)]), support.push_back(support_[static_cast<std::size_t>(p)]);
    const NeighbourLists local = find_neighbours(at, support, section_[static_cast<std::size_t>(members.front())]->shape);
    for (std::size_t i = 0; i < members.size(); ++i) {
      const auto pi = static_cast<std::size_t>(part_[static_cast<std::size_t>(members[i])]);
      for (std::size_t k = local.offset[i]; k < local.offset[i + 1]; ++k) {
        const int j = members[static_cast<std::size_t>(local.index[k])];
        // Two parts of one body bond only where they share nodes themselves (see the header).
        if (adjacent_parts_[pi * n_parts_ + static_cast<std::size_t>(part_[static_cast<std::size_t>(j)])])
          rows[static_cast<std::size_t>(members[i])].push_back(j);
      }
    }
  }
  for (std::size_t p = 0; p < n; ++p) {  // sorted: members are in particle order
    lists.index.insert(lists.index.end(), rows[p].begin(), rows[p].end());
    lists.offset[p + 1] = lists.index.size();
  }
  return lists;
}

void SpgParticles::build_kernel(std::span<const Vec3> x, bool estimate) {
  const std::size_t n = size();
  if (kernel_.size() == n) {
    // The total deformation gradient carried through the update: the old kernel's increment to x.
    for (std::size_t p = 0; p < n; ++p) scratch_u_[p] = x[p] - reference_[p];
    kernel_.deformation_gradient(scratch_u_, f_);
    for (std::size_t p = 0; p < n; ++p) total_at_update_[p] = f_[p] * total_at_update_[p];
    // The path restarts at the positions: the moment it led them by goes back as a spin.
    std::vector<unsigned char> receives(n);
    for (std::size_t p = 0; p < n; ++p) receives[p] = constrained_[p] == 0 ? 1 : 0;
    const MomentRestoration restored = restore_dropped_moment(kernel_.neighbours(), x, path_, mass_, receives, v_hat_);
    restoration_.kinetic_energy += restored.kinetic_energy;
    restoration_.unrestored += restored.unrestored;
  }
  path_.assign(x.begin(), x.end());
  // The Lagrangian kernel: the neighbours of the start, weights phi(d / a_J) V_J of their
  // initial distance d; zero for a broken pair, which drops it.
  const NeighbourLists& candidates = bonds_;
  std::vector<double> weight(candidates.index.size()), scale(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t k = candidates.offset[i]; k < candidates.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(candidates.index[k]);
      const Vec3 d = initial_[i] - initial_[j];
      const bool broken = j != i && std::binary_search(broken_.begin(), broken_.end(), pair_key(i, j));
      weight[k] = broken ? 0.0 : kernel_value(d, support_[j], section_[j]->shape) * volume_[j];
      sum += support_[j].sum() / 3.0;
    }
    scale[i] = sum / static_cast<double>(std::max<std::size_t>(candidates.count(i), 1));
  }
  kernel_.build(x, candidates, weight, scale, shared_);
  std::vector<unsigned char> regular(n);
  for (std::size_t p = 0; p < n; ++p) regular[p] = kernel_.regular(p) ? 1 : 0;
  mode_control_.rebuild(kernel_.neighbours(), regular, mode_scale_, initial_, total_at_update_);
  mode_bound_.resize(n);
  kernel_.smoothed_bound(mode_control_.row_bounds(), mode_bound_);
  // The stiffness bound and the estimate are taken here, at f = I; the deformation since
  // stiffens a particle by its stiffening() (stable_time_step()).
  bound_.resize(n);
  kernel_.stiffness_bound(volume_, bound_);
  bound_volume_ = volume_;
  stiffening_.assign(n, 1.0), bound_growth_.assign(n, 1.0);
  // The estimate's ratio holds where the lattice is whole; where bonds broke, the one-sided
  // neighbourhoods' bounds are much closer to their own frequencies than the lattice's are.
  const NeighbourLists& lists = kernel_.neighbours();
  std::vector<unsigned char> whole(n);
  for (std::size_t p = 0; p < n; ++p)
    whole[p] = initial_bonds_.empty() || static_cast<double>(lists.count(p)) - 1.0 >= initial_bonds_[p] ? 1 : 0;
  intact_.assign(n, 1);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t k = lists.offset[p]; k < lists.offset[p + 1]; ++k)
      if (!whole[static_cast<std::size_t>(lists.index[k])]) intact_[p] = 0;
  reference_.assign(x.begin(), x.end());
  steps_since_update_ = 0;
  ++kernel_updates_;
  if (estimate) estimate_highest_frequency();
}

bool SpgParticles::break_bonds(std::span<const Vec3> x) {
  const NeighbourLists& lists = kernel_.neighbours();
  std::vector<std::uint64_t> found;
  for (std::size_t i = 0; i < size(); ++i) {
    for (std::size_t k = lists.offset[i]; k < lists.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(lists.index[k]);
      if (j <= i) continue;  // each pair once, from its lower particle (rows of both hold it)
      // A pair across two parts of one body breaks at the weaker part's limits.
      const double failure_strain = std::min(section_[i]->failure_strain, section_[j]->failure_strain);
      const double stretch_limit = std::min(section_[i]->stretch, section_[j]->stretch);
      const double initial = (initial_[j] - initial_[i]).norm();
      const double stretch = initial > 0.0 ? (x[j] - x[i]).norm() / initial : 1.0;
      const double strain = 0.5 * (state_[i].plastic_strain + state_[j].plastic_strain);
      // Tension: the bond longer than at the start and, unless turned off, the pair's mean
      // stress not compressive.
      const double mean_stress = state_[i].stress[0] + state_[i].stress[1] + state_[i].stress[2] + state_[j].stress[0] +
                                 state_[j].stress[1] + state_[j].stress[2];
      const bool by_stress = section_[i]->tension_needs_mean_stress || section_[j]->tension_needs_mean_stress;
      const bool tension = stretch > 1.0 && (!by_stress || mean_stress >= 0.0);
      if ((strain >= failure_strain && tension) || stretch > stretch_limit) found.push_back(pair_key(i, j));
    }
  }
  if (found.empty()) return false;
  // A particle left with fewer than its section's torn_fraction of the bonds it started with is
  // torn off: its other bonds break too, which may tear off its neighbours in turn (the header
  // says why, and docs/verification.md what the single joint does without it).
  // Rows need not hold each other (supports differ): a pair counts against a particle only when
  // its row holds it, and a torn particle's pairs are found in its row and in its column.
  const std::size_t n = size();
  auto in_row = [&](std::size_t i, std::size_t j) {
    const auto first = lists.index.begin() + static_cast<std::ptrdiff_t>(lists.offset[i]);
    return std::binary_search(first, lists.index.begin() + static_cast<std::ptrdiff_t>(lists.offset[i + 1]), static_cast<int>(j));
  };
  std::unordered_set<std::uint64_t> breaking(found.begin(), found.end());
  std::vector<double> intact(n);
  for (std::size_t i = 0; i < n; ++i) intact[i] = static_cast<double>(lists.count(i)) - 1.0;
  auto lose = [&](std::size_t i, std::size_t j) {
    if (in_row(i, j)) intact[i] -= 1.0;
    if (in_row(j, i)) intact[j] -= 1.0;
  };
  for (std::uint64_t key : breaking) lose(static_cast<std::size_t>(key >> 32), static_cast<std::size_t>(key & 0xffffffffu));
  auto tearing = [&](std::size_t i) { return intact[i] > 0.0 && intact[i] < section_[i]->torn_fraction * initial_bonds_[i]; };
  std::vector<std::size_t> torn;
  for (std::size_t i = 0; i < n; ++i)
    if (tearing(i)) torn.push_back(i);
  std::vector<std::vector<int>> column;  // who holds a particle in its row: built when one tears
  if (!torn.empty()) {
    column.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = lists.offset[i]; k < lists.offset[i + 1]; ++k) column[static_cast<std::size_t>(lists.index[k])].push_back(static_cast<int>(i));
  }
  while (!torn.empty()) {
    const std::size_t i = torn.back();
    torn.pop_back();
    auto cut = [&](std::size_t j) {
      if (j == i || !breaking.insert(pair_key(i, j)).second) return;
      lose(i, j);
      if (tearing(j)) torn.push_back(j);
    };
    for (std::size_t k = lists.offset[i]; k < lists.offset[i + 1]; ++k) cut(static_cast<std::size_t>(lists.index[k]));
    for (int j : column[i]) cut(static_cast<std::size_t>(j));
  }
  found.assign(breaking.begin(), breaking.end());
  std::vector<std::uint64_t> merged;
  merged.reserve(broken_.size() + found.size());
  std::sort(found.begin(), found.end());
  std::merge(broken_.begin(), broken_.end(), found.begin(), found.end(), std::back_inserter(merged));
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  broken_.swap(merged);
  cracked_.resize(size(), 0);
  for (const std::uint64_t key : found) cracked_[key >> 32] = 1, cracked_[key & 0xffffffffU] = 1;
  return true;
}

SpgParticles::Update SpgParticles::update(std::span<const Vec3> x, std::span<const Vec3> v, double dt, std::span<Vec3> node_force) {
  Update result;
  const std::size_t n = size();
  if (n == 0) return result;
  for (std::size_t p = 0; p < n; ++p) {
    const auto node = static_cast<std::size_t>(node_[p]);
    scratch_x_[p] = x[node], scratch_v_[p] = v[node], scratch_u_[p] = x[node] - reference_[p];
  }
  kernel_.gradients(scratch_u_, scratch_v_, f_, gradient_);
  struct Sums {
    double energy = 0.0, deformation = 0.0, strain = 0.0;
    std::size_t inverted = std::numeric_limits<std::size_t>::max(), failed = inverted;
    Sums& operator+=(const Sums& o) {
      energy += o.energy, deformation = std::max(deformation, o.deformation), strain = std::max(strain, o.strain);
      inverted = std::min(inverted, o.inverted), failed = std::min(failed, o.failed);
      return *this;
    }
  };
  // Every f is checked before any stress changes: an inverted particle leaves the state as it was.
  const Sums inverted = block_reduce<Sums>(n, [&](std::size_t p, Sums& sum) {
    if (!(f_[p].determinant() > 0.0)) sum.inverted = std::min(sum.inverted, p);
    else f_inverse_[p] = f_[p].inverse();
    sum.deformation = std::max(sum.deformation, (f_[p] - Mat3::Identity()).norm());
  });
  if (inverted.inverted < n) {
    result.failed = static_cast<int>(inverted.inverted);
    result.reason = "inverted (det f " + std::to_string(f_[inverted.inverted].determinant()) + ")";
    return result;
  }
  const Sums sums = block_reduce<Sums>(n, [&](std::size_t p, Sums& sum) {
    gradient_[p] = gradient_[p] * f_inverse_[p];  // the velocity gradient at x
    SolidPointState& s = state_[p];
    const double work = jaumann_update(laws_[static_cast<std::size_t>(law_[p])], gradient_[p], dt, s);
    density_[p] *= 1.0 - dt * gradient_[p].trace();  // continuity (Eq. 8), then V = m / rho (Eq. 9)
    volume_[p] = own_mass_[p] / density_[p];
    sum.energy += volume_[p] * work;
    stiffening_[p] = stiffening(p);
    if (!(density_[p] > 0.0) || !std::isfinite(s.stress[0] + s.stress[1] + s.stress[2] + s.stress[3] + s.stress[4] + s.stress[5]))
      sum.failed = std::min(sum.failed, p);
    sum.strain = std::max(sum.strain, s.plastic_strain);
  });
  if (sums.failed < n) {
    result.failed = static_cast<int>(sums.failed);
    result.reason = !(density_[sums.failed] > 0.0) ? "was compressed to a non-positive density" : "produced a non-finite stress";
    return result;
  }
  // Each row bound grows with the largest stiffening in its neighbourhood: taken once here for
  // the step and the penalty's step of the next cycle.
  const NeighbourLists& lists = kernel_.neighbours();
  for (std::size_t p = 0; p < n; ++p) {
    double growth = 1.0;
    for (std::size_t k = lists.offset[p]; k < lists.offset[p + 1]; ++k)
      growth = std::max(growth, stiffening_[static_cast<std::size_t>(lists.index[k])]);
    bound_growth_[p] = growth;
  }
  result.internal_energy = sums.energy;
  ++steps_since_update_;
  largest_plastic_strain_ = sums.strain;
  kernel_due_ = steps_since_update_ >= update_interval_ || inverted.deformation > largest_deformation_between_updates;
  for (std::size_t p = 0; p < n; ++p) weighted_stress_[p] = volume_[p] * symmetric_tensor(state_[p].stress) * f_inverse_[p].transpose();
  // The mode control's central forces, and its pseudo-stress through the same DNI operator.
  std::fill(mode_force_.begin(), mode_force_.end(), Vec3::Zero());
  result.mode_energy = mode_control_.add_forces(scratch_x_, f_, mode_force_, weighted_stress_);
  result.internal_energy += result.mode_energy;
  kernel_.internal_forces(weighted_stress_, scratch_force_);
  for (std::size_t p = 0; p < n; ++p) scratch_force_[p] += mode_force_[p];
  for (std::size_t p = 0; p < n; ++p) node_force[static_cast<std::size_t>(node_[p])] += scratch_force_[p];
  return result;
}

void SpgParticles::update_kernel(std::span<const Vec3> x, double dt) {
  const std::size_t n = size();
  if (n == 0) return;
  for (std::size_t p = 0; p < n; ++p) scratch_x_[p] = x[static_cast<std::size_t>(node_[p])], path_[p] += dt * v_hat_[p];
  // Bonds can break only once a particle's plastic strain reaches FS, or with a stretch limit.
  const bool broke = (largest_plastic_strain_ >= smallest_failure_strain_ || smallest_stretch_ < 1e9) && break_bonds(scratch_x_);
  if (!broke && !kernel_due_) return;
  // Bonds break every cycle or two while a sheet tears: the estimate (a few cycles' work) is
  // taken at the updates SMSTEP or the deformation call for, and the broken bonds' particles
  // keep their own bounds in between.
  build_kernel(scratch_x_, kernel_due_);
  kernel_due_ = false;
}

// Every force on a particle, the SPG internal force as any other, reaches the unsmoothed
// velocities through the scatter (the transpose of the smoothing): momentum, angular momentum and
// the power of the forces on the smoothed velocities are kept. The scattered force replaces the
// node's, so that constraints and rigid bodies act on what the particle actually receives.
// A component held by a constraint is not smoothed (smooth() leaves it at the constraint's
// velocity): its row of the smoothing is the identity for that component, and so is its share of
// the transpose. The force on it stays on it rather than being spread over its neighbours;
// spread, it would do work on velocities the particle does not have (a sheet pulled over a
// quarter of its edge gained 1.7 % of the work put in).
void SpgParticles::kick(std::span<Vec3> node_force, double dt, std::span<Vec3> v) {
  const std::size_t n = size();
  for (std::size_t p = 0; p < n; ++p) scratch_force_[p] = node_force[static_cast<std::size_t>(node_[p])];
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c)
      if (constrained_[p] & (1u << c)) scratch_force_[p][c] = 0.0;
  kernel_.scatter(scratch_force_, scratch_v_);
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c)
      if (constrained_[p] & (1u << c)) scratch_v_[p][c] += node_force[static_cast<std::size_t>(node_[p])][c];
  v_hat_old_ = v_hat_;
  for (std::size_t p = 0; p < n; ++p) {
    const auto node = static_cast<std::size_t>(node_[p]);
    node_force[node] = scratch_v_[p];
    v_hat_[p] -= (dt / mass_[p]) * scratch_v_[p];
    v[node] = v_hat_[p];
  }
}

void SpgParticles::smooth(std::span<Vec3> v) {
  const std::size_t n = size();
  for (std::size_t p = 0; p < n; ++p)
    if (constrained_[p]) v_hat_[p] = v[static_cast<std::size_t>(node_[p])];
  kernel_.smooth(v_hat_, scratch_v_);
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c)
      if (!(constrained_[p] & (1u << c))) v[static_cast<std::size_t>(node_[p])][c] = scratch_v_[p][c];
}

int SpgParticles::intact_bonds(std::size_t p) const { return static_cast<int>(kernel_.neighbours().count(p)) - 1; }

double SpgParticles::mean_neighbours() const {
  return empty() ? 0.0 : static_cast<double>(kernel_.neighbours().index.size()) / static_cast<double>(size());
}

}  // namespace solver
