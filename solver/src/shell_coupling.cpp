#include "solver/shell_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include <Eigen/Geometry>

#include "solver/domain.hpp"

namespace solver {
namespace {

// Bilinear shape functions of the shell's four nodes and their derivatives at (xi, eta).
std::array<double, 4> bilinear(double xi, double eta) {
  return {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta), 0.25 * (1 - xi) * (1 + eta)};
}

struct Projection {
  double xi = 0.0, eta = 0.0;
  Vec3 foot = Vec3::Zero();  // the mid-surface point
};

// Closest point of the bilinear patch to p: Newton on the stationarity of |x(xi, eta) - p|^2,
// with the twist term x_xi_eta kept (exact second derivatives of a bilinear map).
Projection project(const std::array<Vec3, 4>& x, const Vec3& p) {
  const Vec3 a = 0.25 * (x[0] + x[1] + x[2] + x[3]), b = 0.25 * (-x[0] + x[1] + x[2] - x[3]);
  const Vec3 c = 0.25 * (-x[0] - x[1] + x[2] + x[3]), d = 0.25 * (x[0] - x[1] + x[2] - x[3]);
  Projection r;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Vec3 f = a + r.xi * b + r.eta * c + r.xi * r.eta * d - p;
    const Vec3 f_xi = b + r.eta * d, f_eta = c + r.xi * d;
    const double g0 = f.dot(f_xi), g1 = f.dot(f_eta);
    const double h00 = f_xi.dot(f_xi), h11 = f_eta.dot(f_eta), h01 = f_xi.dot(f_eta) + f.dot(d);
    const double det = h00 * h11 - h01 * h01;
    if (!(std::fabs(det) > 0.0)) break;
    const double dxi = (h11 * g0 - h01 * g1) / det, deta = (h00 * g1 - h01 * g0) / det;
    r.xi = std::clamp(r.xi - dxi, -2.0, 2.0), r.eta = std::clamp(r.eta - deta, -2.0, 2.0);
    if (std::fabs(dxi) + std::fabs(deta) < 1e-13) break;
  }
  r.foot = a + r.xi * b + r.eta * c + r.xi * r.eta * d;
  return r;
}

Vec3 shell_normal(const std::array<Vec3, 4>& x) { return (x[2] - x[0]).cross(x[3] - x[1]).normalized(); }

// The normal of the host element with nodes `nodes` at positions `x` (the macro model's).
Vec3 host_normal(const std::vector<Vec3>& x, const std::array<int, 4>& nodes) {
  std::array<Vec3, 4> corners;
  for (std::size_t a = 0; a < 4; ++a) corners[a] = x[static_cast<std::size_t>(nodes[a])];
  return shell_normal(corners);
}

// A uniform grid over the hosts' boxes (inflated by their reach): the candidates for a point are
// the hosts listed in its cell.
class HostGrid {
 public:
  HostGrid(const std::vector<std::array<Vec3, 4>>& hosts, const std::vector<double>& reach) {
    for (std::size_t h = 0; h < hosts.size(); ++h) {
      Vec3 lo = hosts[h][0], hi = hosts[h][0];
      for (const Vec3& x : hosts[h]) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      lo.array() -= reach[h], hi.array() += reach[h];
      boxes_.push_back({lo, hi});
      cell_ = std::max(cell_, (hi - lo).maxCoeff());
    }
    if (!(cell_ > 0.0)) cell_ = 1.0;
    for (std::size_t h = 0; h < boxes_.size(); ++h) {
      const auto lo = cell_of(boxes_[h][0]), hi = cell_of(boxes_[h][1]);
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
        for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
          for (std::int64_t k = lo[2]; k <= hi[2]; ++k) cells_[key({i, j, k})].push_back(static_cast<int>(h));
    }
  }
  // Hosts whose box holds p.
  std::vector<int> candidates(const Vec3& p) const {
    std::vector<int> out;
    auto it = cells_.find(key(cell_of(p)));
    if (it == cells_.end()) return out;
    for (int h : it->second) {
      const auto& box = boxes_[static_cast<std::size_t>(h)];
      if ((p.array() >= box[0].array()).all() && (p.array() <= box[1].array()).all()) out.push_back(h);
    }
    return out;
  }

 private:
  std::array<std::int64_t, 3> cell_of(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_)),
            static_cast<std::int64_t>(std::floor(p.z() / cell_))};
  }
  static std::int64_t key(const std::array<std::int64_t, 3>& c) { return (c[0] * 73856093) ^ (c[1] * 19349663) ^ (c[2] * 83492791); }
  double cell_ = 0.0;
  std::vector<std::array<Vec3, 2>> boxes_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;  // hashed cells: a collision only adds candidates
};

// The boundary faces of the meso hexahedra (faces no other element of the domain shares): the
// candidates of an automatic coupling. Faces of SPG and rigid parts are not: coupling points are
// nodes of ordinary solids.
struct BoundaryFace {
  std::array<int, 4> nodes;
  Vec3 centre, normal;  // outward
  double size = 0.0;    // the square root of its area
};

std::vector<BoundaryFace> boundary_faces(const Model& meso) {
  static constexpr int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  // Faces are counted over every element of the domain, so that a hexahedron's face against an
  // SPG zone or a rigid part is inside, not a boundary; only hexahedra's faces are candidates.
  struct Use {
    int count = 0;
    bool hexahedron = false;
    std::array<int, 4> corners{};
  };
  std::map<std::array<int, 4>, Use> count;
  for (std::size_t e = 0; e < meso.n_solids(); ++e) {
    const Part& part = meso.parts[static_cast<std::size_t>(meso.solid_part[e])];
    const bool hexahedron = part.spg_section < 0 && !meso.material_rigid[static_cast<std::size_t>(part.material)];
    for (const auto& f : faces) {
      std::array<int, 4> corners, sorted;
      for (std::size_t c = 0; c < 4; ++c) corners[c] = meso.solid_nodes[e][static_cast<std::size_t>(f[c])];
      sorted = corners;
      std::sort(sorted.begin(), sorted.end());
      Use& use = count[sorted];
      ++use.count;
      if (hexahedron) use.hexahedron = true, use.corners = corners;
    }
  }
  std::vector<BoundaryFace> out;
  for (const auto& [key, use] : count) {
    if (use.count != 1 || !use.hexahedron) continue;
    const auto& entry = use;
    std::array<Vec3, 4> x;
    for (std::size_t c = 0; c < 4; ++c) x[c] = meso.position[static_cast<std::size_t>(entry.corners[c])];
    const Vec3 area = 0.5 * (x[2] - x[0]).cross(x[3] - x[1]);  // outward: the order above runs anticlockwise seen from outside
    out.push_back({entry.corners, 0.25 * (x[0] + x[1] + x[2] + x[3]), area.normalized(), std::sqrt(area.norm())});
  }
  return out;
}

// Rotation of v by the rotation vector theta (Rodrigues).
Vec3 rotate(const Vec3& v, const Vec3& theta) {
  const double angle = theta.norm();
  if (angle < 1e-300) return v;
  return Eigen::AngleAxisd(angle, theta / angle) * v;
}

}  // namespace

ShellCoupling::ShellCoupling(const ShellCouplingDefinition& definition, const TwoScaleModel& split)
    : id_(definition.id), domain_(definition.domain), offsets_(definition.offsets), follow_thickness_(definition.follow_thickness) {
  const Model& macro = split.macro.model;
  const DomainModel& meso_domain = split.meso[static_cast<std::size_t>(definition.domain)];
  const Model& meso = meso_domain.model;
  // The hosts: the shells of the definition's parts, with their reach (half thickness plus tolerance).
  std::vector<int> hosts;
  std::vector<std::array<Vec3, 4>> host_x;
  std::vector<double> reach;
  for (std::size_t e = 0; e < macro.n_shells(); ++e) {
    if (std::find(definition.shell_parts.begin(), definition.shell_parts.end(), macro.shell_part[e]) == definition.shell_parts.end()) continue;
    std::array<Vec3, 4> x;
    for (std::size_t k = 0; k < 4; ++k) x[k] = macro.position[static_cast<std::size_t>(macro.shell_nodes[e][k])];
    const double t = macro.shell_thickness[e];
    hosts.push_back(static_cast<int>(e)), host_x.push_back(x);
    reach.push_back(0.5 * t + (definition.tolerance > 0.0 ? definition.tolerance : 0.1 * t));
  }
  const HostGrid grid(host_x, reach);
  constexpr double inside = 1e-6;  // how far past an element's edge a projection may fall (round-off)
  // The best host of a point: inside an element and within its reach, the nearest such.
  auto find_host = [&](const Vec3& p, CouplingPoint& point) {
    double best = std::numeric_limits<double>::infinity();
    for (int h : grid.candidates(p)) {
      const auto i = static_cast<std::size_t>(h);
      const Projection r = project(host_x[i], p);
      if (std::fabs(r.xi) > 1.0 + inside || std::fabs(r.eta) > 1.0 + inside) continue;
      const double distance = (p - r.foot).norm();
      if (distance > reach[i] || distance >= best) continue;
      best = distance;
      point.host = hosts[i];
      point.xi = std::clamp(r.xi, -1.0, 1.0), point.eta = std::clamp(r.eta, -1.0, 1.0);
      point.weight = bilinear(point.xi, point.eta);
      const Vec3 normal = shell_normal(host_x[i]), offset = p - r.foot;
      point.zeta = offset.dot(normal);
      point.director = offset.norm() > 1e-12 * reach[i] ? Vec3(offset.normalized()) : normal;
    }
    return point.host >= 0;
  };
  std::vector<std::string> missing;
  auto add = [&](int node, bool named) {
    CouplingPoint point;
    point.node = node;
    if (find_host(meso.position[static_cast<std::size_t>(node)], point)) points_.push_back(point);
    else if (named) missing.push_back(std::to_string(meso.node_id[static_cast<std::size_t>(node)]));
  };
  if (!definition.nodes.empty()) {
    for (int n : definition.nodes) add(split.local_node[static_cast<std::size_t>(n)], true);
  } else {
    // Automatic: the nodes of the boundary faces that stand across their host (|n_face . n_shell|
    // < 1/2) and face more shell (a point half a face out along the normal still has a host):
    // the rim of a patch in a sheet or the cut ends of a strip, not its top and bottom (in the
    // shell's faces) nor its sides along a free edge of the shells (free in both scales).
    std::vector<unsigned char> taken(meso.n_nodes(), 0);
    for (const BoundaryFace& face : boundary_faces(meso)) {
      CouplingPoint probe;
      if (!find_host(face.centre, probe)) continue;
      std::array<Vec3, 4> x;
      for (std::size_t k = 0; k < 4; ++k) x[k] = macro.position[static_cast<std::size_t>(macro.shell_nodes[static_cast<std::size_t>(probe.host)][k])];
      if (std::fabs(face.normal.dot(shell_normal(x))) >= 0.5) continue;
      CouplingPoint beyond;
      if (!find_host(face.centre + 0.5 * face.size * face.normal, beyond)) continue;
      for (int node : face.nodes) {
        CouplingPoint point;
        point.node = node;
        if (taken[static_cast<std::size_t>(node)] || meso.fixed[static_cast<std::size_t>(node)] != 0 ||
            !find_host(meso.position[static_cast<std::size_t>(node)], point))
          continue;
        taken[static_cast<std::size_t>(node)] = 1;
        points_.push_back(point);
      }
    }
    std::sort(points_.begin(), points_.end(), [](const CouplingPoint& a, const CouplingPoint& b) { return a.node < b.node; });
    if (points_.empty())
      throw CouplingSetupError(definition.where + ": *TWOSCALE_COUPLING_SHELL " + std::to_string(id_) +
                               ": no node of the meso domain's boundary lies within the thickness of a host shell (automatic search)");
  }
  if (!missing.empty()) {
    std::string list;
    for (std::size_t k = 0; k < missing.size() && k < 20; ++k) list += (k ? ", " : "") + missing[k];
    if (missing.size() > 20) list += " and " + std::to_string(missing.size() - 20) + " more";
    throw CouplingSetupError(definition.where + ": *TWOSCALE_COUPLING_SHELL nsid: coupling " + std::to_string(id_) + ": " +
                             std::to_string(missing.size()) +
                             " coupling points find no host shell within half its thickness plus the tolerance: nodes " + list);
  }
  for (const CouplingPoint& p : points_) {
    const auto h = static_cast<std::size_t>(p.host);
    host_nodes_.push_back(macro.shell_nodes[h]);
    host_thickness_.push_back(macro.shell_thickness[h]);
    offset_.push_back(std::fabs(p.zeta) * p.director);
  }
  last_thickness_ = host_thickness_;
  last_slope_.assign(points_.size(), 0.0);
  bow_.assign(points_.size(), Vec3::Zero());
  // Each point's stiffness from the hexahedra around it.
  std::vector<int> point_of_node(meso.n_nodes(), -1);
  for (std::size_t k = 0; k < points_.size(); ++k) point_of_node[static_cast<std::size_t>(points_[k].node)] = static_cast<int>(k);
  point_stiffness_.assign(points_.size(), 0.0);
  for (std::size_t e = 0; e < meso.n_solids(); ++e) {
    const Part& part = meso.parts[static_cast<std::size_t>(meso.solid_part[e])];
    if (part.spg_section >= 0 || meso.material_rigid[static_cast<std::size_t>(part.material)]) continue;
    std::array<Vec3, 8> x;
    for (std::size_t c = 0; c < 8; ++c) x[c] = meso.position[static_cast<std::size_t>(meso.solid_nodes[e][c])];
    const Material& material = meso.materials[static_cast<std::size_t>(part.material)];
    const double step = hex_time_step(x, material_law(material)), mass = solid_element_mass(meso, e);
    for (int n : meso.solid_nodes[e])
      if (const int k = point_of_node[static_cast<std::size_t>(n)]; k >= 0)
        point_stiffness_[static_cast<std::size_t>(k)] += mass / 8.0 * 4.0 / (step * step);
  }
}

void ShellCoupling::add_host_stiffness(std::vector<double>& stiffness) const {
  for (std::size_t k = 0; k < points_.size(); ++k)
    for (std::size_t a = 0; a < 4; ++a) stiffness[static_cast<std::size_t>(host_nodes_[k][a])] += points_[k].weight[a] * point_stiffness_[k];
}

std::vector<int> ShellCoupling::meso_nodes() const {
  std::vector<int> nodes;
  for (const CouplingPoint& p : points_) nodes.push_back(p.node);
  return nodes;
}

void ShellCoupling::move_mass(std::span<const double> point_mass, Domain& macro) const {
  for (std::size_t k = 0; k < points_.size(); ++k)
    for (std::size_t a = 0; a < 4; ++a) {
      const double m = points_[k].weight[a] * point_mass[k];
      macro.add_nodal_mass(host_nodes_[k][a], m, offsets_ ? m * offset_[k].squaredNorm() : 0.0);
    }
}

void ShellCoupling::drive(const Domain& macro, double window, std::span<const Vec3> point_x, std::span<Vec3> velocity) {
  const std::vector<Vec3>& x = macro.positions();
  const std::vector<Vec3>& w = macro.angular_velocities();
  for (std::size_t k = 0; k < points_.size(); ++k) {
    CouplingPoint& p = points_[k];
    Vec3 foot = Vec3::Zero(), spin = Vec3::Zero();
    for (std::size_t a = 0; a < 4; ++a) {
      const auto n = static_cast<std::size_t>(host_nodes_[k][a]);
      foot += p.weight[a] * x[n], spin += p.weight[a] * w[n];
    }
    if (offsets_) {
      // The host's mid-surface bows between its nodes where their rotations differ: the flat
      // facet's chord misses it by kappa s (h - s) / 2 in bending (a transverse shear at the rim
      // as large as the bending strain when the shells are as long as the sheet is thick). Each
      // node's rotation carried to the point, u_a = w_a x (foot - x_a), blended with N_a and
      // halved, is that bow to second order (exact for a quadratic mid-surface, zero for a rigid
      // or twisted one); the bow turns with the point's spin. Only the nodes' bending rotations
      // bow the surface: their drilling part (about the normal) has no stiffness in the shells
      // and is left out, here and in the transpose.
      const Vec3 normal = host_normal(x, host_nodes_[k]);
      Vec3 bowing = Vec3::Zero();
      for (std::size_t a = 0; a < 4; ++a) {
        const auto n = static_cast<std::size_t>(host_nodes_[k][a]);
        const Vec3 bending = w[n] - w[n].dot(normal) * normal;
        bowing += 0.5 * p.weight[a] * bending.cross(foot - x[n]);
      }
      bow_[k] += window * (bowing + spin.cross(bow_[k]));
      foot += bow_[k];
      p.director = rotate(p.director, window * spin).normalized();
      double length = std::fabs(p.zeta);
      if (follow_thickness_) {
        // The normal update of Eq. 31 (the deformation along the thickness): the point's
        // distance from the mid-surface at its height zeta_hat = 2 zeta / t0 follows the
        // host's thickness strain there, e(zeta_hat) = e0 + e1 zeta_hat (linear through the
        // thickness of a plane-stress shell), integrated from the mid-surface:
        //   s = (t / 2) (zeta_hat + e1 zeta_hat^2 / 2),
        // so that the rim of a bent block thins on its stretched side and thickens on the other
        // as the shell's fibres do. The shells' values are those of their last force evaluation,
        // at the window's start: carried to its end at the rate of the last window, so that the
        // rim follows the shell instead of a window behind it.
        const auto host = static_cast<std::size_t>(p.host);
        const double now = macro.shell_thickness(host), slope_now = macro.element_states()[host].thickness_strain_slope;
        const double ahead = last_window_ > 0.0 ? now + (now - last_thickness_[k]) * window / last_window_ : now;
        const double slope = last_window_ > 0.0 ? slope_now + (slope_now - last_slope_[k]) * window / last_window_ : slope_now;
        last_thickness_[k] = now, last_slope_[k] = slope_now;
        const double zeta_hat = 2.0 * p.zeta / host_thickness_[k];
        length = 0.5 * ahead * std::fabs(zeta_hat + 0.5 * slope * zeta_hat * zeta_hat);
      }
      offset_[k] = length * p.director;
    }
    velocity[k] = (foot + offset_[k] - point_x[k]) / window;
  }
  last_window_ = window;
}

void ShellCoupling::gather(std::span<const Vec3> point_impulse, Domain& macro) const {
  const std::vector<Vec3>& x = macro.positions();
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Vec3& J = point_impulse[k];
    if (!offsets_) {
      for (std::size_t a = 0; a < 4; ++a) macro.add_impulse(host_nodes_[k][a], points_[k].weight[a] * J, Vec3::Zero());
      continue;
    }
    // The transpose of drive(): v_p = sum_a N_a (v_a + w_a x (bow + d_p) + P w_a x (chord - x_a) / 2),
    // P the projection onto the host's plane.
    Vec3 chord = Vec3::Zero();
    for (std::size_t a = 0; a < 4; ++a) chord += points_[k].weight[a] * x[static_cast<std::size_t>(host_nodes_[k][a])];
    const Vec3 normal = host_normal(x, host_nodes_[k]);
    const Vec3 moment = (bow_[k] + offset_[k]).cross(J);
    for (std::size_t a = 0; a < 4; ++a) {
      const double N = points_[k].weight[a];
      Vec3 bending = 0.5 * (chord - x[static_cast<std::size_t>(host_nodes_[k][a])]).cross(J);
      bending -= bending.dot(normal) * normal;
      macro.add_impulse(host_nodes_[k][a], N * J, N * (moment + bending));
    }
  }
}

}  // namespace solver
