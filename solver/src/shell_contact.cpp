#include "solver/shell_contact.hpp"

#include "solver/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace solver {
namespace {

// Closest point of p on triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5):
// returns the barycentric weights of the point.
std::array<double, 3> closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1.0 - v, v, 0.0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1.0 - w, 0.0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - w, w};
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return {1.0 - v - w, v, w};
}

// The closest point of p on a segment: the closer of its two triangles (1-2-3, 1-3-4), or its one
// triangle when N3 = N4, with the three corners and their weights.
struct SegmentPoint {
  Vec3 point;
  std::array<int, 3> corner;
  std::array<double, 3> weight;
};

SegmentPoint closest_on_segment(const Vec3& p, const std::vector<Vec3>& x, const std::array<int, 4>& seg) {
  auto at = [&](int n) -> const Vec3& { return x[static_cast<std::size_t>(n)]; };
  auto on = [&](int a, int b, int c) {
    const std::array<double, 3> w = closest_on_triangle(p, at(a), at(b), at(c));
    return SegmentPoint{w[0] * at(a) + w[1] * at(b) + w[2] * at(c), {a, b, c}, w};
  };
  SegmentPoint best = on(seg[0], seg[1], seg[2]);
  if (seg[2] != seg[3]) {
    SegmentPoint other = on(seg[0], seg[2], seg[3]);
    if ((p - other.point).squaredNorm() < (p - best.point).squaredNorm()) best = other;
  }
  return best;
}

}  // namespace

ShellContact::ShellContact(const Model& model, const ContactDefinition& definition,
                           const std::vector<double>& shell_thickness)
    : model_(model), definition_(definition) {
  std::vector<char> in_part(model.parts.size(), 0);
  for (int p : definition.parts) in_part[static_cast<std::size_t>(p)] = 1;
  std::vector<double> thickness_at(model.n_nodes(), -1.0);
  double largest = 0.0;
  for (std::size_t e = 0; e < model.n_shells(); ++e) {
    if (!in_part[static_cast<std::size_t>(model.shell_part[e])]) continue;
    const auto& c = model.shell_nodes[e];
    auto at = [&](int k) { return model.position[static_cast<std::size_t>(c[static_cast<std::size_t>(k)])]; };
    double shortest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k)
      if (c[static_cast<std::size_t>(k)] != c[static_cast<std::size_t>((k + 1) % 4)])
        shortest = std::min(shortest, (at((k + 1) % 4) - at(k)).norm());
    // The contact thickness stays below half the shortest edge: otherwise the offsets of segments
    // one element apart would overlap and push a flat mesh apart.
    double t = definition.thickness > 0.0 ? definition.thickness : definition.thickness_scale * shell_thickness[e];
    if (t > 0.5 * shortest) t = 0.5 * shortest, ++n_thinned_;
    segments_.push_back(c);
    segment_thickness_.push_back(t);
    for (int n : c) thickness_at[static_cast<std::size_t>(n)] = std::max(thickness_at[static_cast<std::size_t>(n)], t);
    largest = std::max({largest, (at(2) - at(0)).norm(), (at(3) - at(1)).norm()});
  }
  for (std::size_t n = 0; n < thickness_at.size(); ++n)
    if (thickness_at[n] >= 0.0) nodes_.push_back(static_cast<int>(n)), node_thickness_.push_back(thickness_at[n]);
  // The nodes each contact node shares an element with: a segment touching any of them is a
  // neighbour, whose closeness is the mesh's own shape, not contact.
  std::vector<std::vector<int>> around(model.n_nodes());
  for (const auto& seg : segments_)
    for (int a : seg)
      for (int b : seg) around[static_cast<std::size_t>(a)].push_back(b);
  neighbour_offset_.assign(nodes_.size() + 1, 0);
  for (std::size_t c = 0; c < nodes_.size(); ++c) {
    auto& list = around[static_cast<std::size_t>(nodes_[c])];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    neighbours_.insert(neighbours_.end(), list.begin(), list.end());
    neighbour_offset_[c + 1] = neighbours_.size();
  }
  // Pairs within the contact reach plus this margin at a search are candidates until the next
  // one: a quarter of a segment.
  margin_ = 0.25 * largest;
}

void ShellContact::search(const std::vector<Vec3>& x) {
  ++n_searches_;
  candidates_.clear();
  x_at_search_ = x;
  if (segments_.empty()) return;
  double thickest = 0.0;
  for (double t : segment_thickness_) thickest = std::max(thickest, t);
  const double reach = thickest + margin_;  // half thicknesses of both sides plus the margin
  // Bounding boxes of the segments, grown by the reach; a uniform grid of cells at least as large.
  const std::size_t n_segments = segments_.size();
  low_.resize(n_segments), high_.resize(n_segments);
  struct Bounds {
    Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
    double extent = 0.0;
    Bounds& operator+=(const Bounds& o) {
      low = low.cwiseMin(o.low), high = high.cwiseMax(o.high), extent = std::max(extent, o.extent);
      return *this;
    }
  };
  const Bounds world = block_reduce<Bounds>(n_segments, [&](std::size_t s, Bounds& b) {
    Vec3 lo = x[static_cast<std::size_t>(segments_[s][0])], hi = lo;
    for (int n : segments_[s]) lo = lo.cwiseMin(x[static_cast<std::size_t>(n)]), hi = hi.cwiseMax(x[static_cast<std::size_t>(n)]);
    lo.array() -= reach;
    hi.array() += reach;
    low_[s] = lo, high_[s] = hi;
    b.low = b.low.cwiseMin(lo), b.high = b.high.cwiseMax(hi), b.extent = std::max(b.extent, (hi - lo).maxCoeff());
  });
  const double cell = world.extent;
  auto index = [&](const Vec3& p, int axis) { return static_cast<std::int64_t>(std::floor((p[axis] - world.low[axis]) / cell)); };
  const std::int64_t nx = index(world.high, 0) + 1, ny = index(world.high, 1) + 1, nz = index(world.high, 2) + 1;
  auto key = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return static_cast<std::size_t>((k * ny + j) * nx + i); };
  // The segments of each cell in compressed rows (a counting sort: one pass to count, one to fill).
  auto for_cells = [&](std::size_t s, auto&& visit) {
    for (std::int64_t k = index(low_[s], 2); k <= index(high_[s], 2); ++k)
      for (std::int64_t j = index(low_[s], 1); j <= index(high_[s], 1); ++j)
        for (std::int64_t i = index(low_[s], 0); i <= index(high_[s], 0); ++i) visit(key(i, j, k));
  };
  cell_offset_.assign(static_cast<std::size_t>(nx * ny * nz) + 1, 0);
  for (std::size_t s = 0; s < n_segments; ++s) for_cells(s, [&](std::size_t c) { ++cell_offset_[c + 1]; });
  for (std::size_t c = 0; c + 1 < cell_offset_.size(); ++c) cell_offset_[c + 1] += cell_offset_[c];
  cell_segments_.resize(cell_offset_.back());
  fill_ = cell_offset_;
  for (std::size_t s = 0; s < n_segments; ++s) for_cells(s, [&](std::size_t c) { cell_segments_[fill_[c]++] = static_cast<int>(s); });

  // Each node against the segments of its cell, in parallel; the blocks' pairs joined in block
  // order, so the candidate list is the same whatever the number of threads.
  struct Pairs {
    std::vector<std::pair<int, int>> list;
    Pairs& operator+=(const Pairs& o) {
      list.insert(list.end(), o.list.begin(), o.list.end());
      return *this;
    }
  };
  Pairs found = block_reduce<Pairs>(nodes_.size(), [&](std::size_t c, Pairs& pairs) {
    const Vec3& p = x[static_cast<std::size_t>(nodes_[c])];
    if ((p.array() < world.low.array()).any() || (p.array() > world.high.array()).any()) return;
    const std::size_t k0 = key(index(p, 0), index(p, 1), index(p, 2));
    const auto first = neighbours_.begin() + static_cast<std::ptrdiff_t>(neighbour_offset_[c]);
    const auto last = neighbours_.begin() + static_cast<std::ptrdiff_t>(neighbour_offset_[c + 1]);
    for (std::size_t at = cell_offset_[k0]; at < cell_offset_[k0 + 1]; ++at) {
      const auto s = static_cast<std::size_t>(cell_segments_[at]);
      if ((p.array() < low_[s].array()).any() || (p.array() > high_[s].array()).any()) continue;
      bool neighbour = false;  // its own element, or one that shares a node with it
      for (int n : segments_[s]) neighbour |= std::binary_search(first, last, n);
      if (neighbour) continue;
      // Keep the pair only if the node is within reach plus margin of the segment itself.
      const double distance = (p - closest_on_segment(p, x, segments_[s]).point).norm();
      const double pair_reach = 0.5 * (node_thickness_[c] + segment_thickness_[s]);
      if (distance <= pair_reach + margin_) pairs.list.emplace_back(static_cast<int>(c), static_cast<int>(s));
    }
  });
  candidates_ = std::move(found.list);
}

void ShellContact::add_forces(double time, const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                              const std::vector<double>& mass, double dt, std::vector<Vec3>& force) {
  n_active_ = 0;
  if (time < definition_.birth || time > definition_.death || !(dt > 0.0)) return;
  // A new search every 25 calls, or sooner when a node has moved a fifth of the margin (pairs
  // then cannot be missed: two surfaces approach by at most twice that between searches).
  bool moved = x_at_search_.size() != x.size();
  for (std::size_t c = 0; !moved && c < nodes_.size(); ++c) {
    const auto n = static_cast<std::size_t>(nodes_[c]);
    moved = (x[n] - x_at_search_[n]).squaredNorm() > 0.04 * margin_ * margin_;
  }
  if (moved || calls_++ % 25 == 0) search(x);
  const double stiffness_factor = 0.1 * definition_.penalty_scale / (dt * dt);
  // Pairs are evaluated in parallel into per-pair results, then added to the nodes in pair order:
  // the same forces whatever the number of threads.
  pair_force_.resize(candidates_.size());
  pair_corner_.resize(candidates_.size());
  pair_weight_.resize(candidates_.size());
  pair_active_.assign(candidates_.size(), 0);
  const auto n_pairs = static_cast<std::ptrdiff_t>(candidates_.size());
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n_pairs))
  for (std::ptrdiff_t i = 0; i < n_pairs; ++i) {
    const auto [c, s] = candidates_[static_cast<std::size_t>(i)];
    const auto node = static_cast<std::size_t>(nodes_[static_cast<std::size_t>(c)]);
    const auto& seg = segments_[static_cast<std::size_t>(s)];
    const Vec3& p = x[node];
    const auto [point, corner, w] = closest_on_segment(p, x, seg);
    const double reach = 0.5 * (node_thickness_[static_cast<std::size_t>(c)] + segment_thickness_[static_cast<std::size_t>(s)]);
    const Vec3 d = p - point;
    const double distance = d.norm();
    if (distance >= reach) continue;
    Vec3 normal;
    if (distance > 1e-9 * reach) {
      normal = d / distance;
    } else {  // on the mid-surface: push along the segment normal
      normal = (x[static_cast<std::size_t>(seg[2])] - x[static_cast<std::size_t>(seg[0])])
                   .cross(x[static_cast<std::size_t>(seg[3])] - x[static_cast<std::size_t>(seg[1])])
                   .normalized();
    }
    double segment_mass = 0.0;
    Vec3 segment_velocity = Vec3::Zero();
    for (std::size_t k = 0; k < 3; ++k) {
      segment_mass += w[k] * mass[static_cast<std::size_t>(corner[k])];
      segment_velocity += w[k] * v[static_cast<std::size_t>(corner[k])];
    }
    const double m_node = mass[node];
    const double m_pair = m_node * segment_mass / (m_node + segment_mass);
    const double k = stiffness_factor * m_pair;  // soft constraint: stable for any masses
    const double normal_force = k * (reach - distance);
    Vec3 f = normal_force * normal;
    // Coulomb friction, regularised: never more than what would stop the sliding within a step.
    const Vec3 relative = v[node] - segment_velocity;
    const Vec3 tangential = relative - relative.dot(normal) * normal;
    const double slip = tangential.norm();
    if (slip > 0.0 && (definition_.static_friction > 0.0 || definition_.dynamic_friction > 0.0)) {
      const double mu = definition_.dynamic_friction +
                        (definition_.static_friction - definition_.dynamic_friction) * std::exp(-definition_.decay * slip);
      const double friction = std::min(mu * normal_force, k * slip * dt);
      f -= (friction / slip) * tangential;
    }
    pair_force_[static_cast<std::size_t>(i)] = f;
    pair_corner_[static_cast<std::size_t>(i)] = corner;
    pair_weight_[static_cast<std::size_t>(i)] = w;
    pair_active_[static_cast<std::size_t>(i)] = 1;
  }
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (!pair_active_[i]) continue;
    ++n_active_;
    const Vec3& f = pair_force_[i];
    force[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(candidates_[i].first)])] += f;
    for (std::size_t j = 0; j < 3; ++j) force[static_cast<std::size_t>(pair_corner_[i][j])] -= pair_weight_[i][j] * f;
  }
}

}  // namespace solver
