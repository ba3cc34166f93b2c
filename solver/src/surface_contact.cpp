#include "solver/surface_contact.hpp"

#include "solver/coulomb_friction.hpp"
#include "solver/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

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


// The faces of an eight-node solid (*ELEMENT_SOLID order), each ordered so that its normal (the
// cross product of its diagonals) points out of a solid of positive volume.
constexpr std::array<std::array<int, 4>, 6> solid_faces{{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

// A segment's normal from its diagonals (a triangle N3 = N4 gets its own normal), not normalised.
Vec3 segment_normal(const std::vector<Vec3>& x, const std::array<int, 4>& seg) {
  auto at = [&](int k) -> const Vec3& { return x[static_cast<std::size_t>(seg[static_cast<std::size_t>(k)])]; };
  return (at(2) - at(0)).cross(at(3) - at(1));
}

// A solid's exterior face: its corners (outward order; N3 = N4 where two corners coincide), the
// side it belongs to, and its reach behind it: half its element's depth along its normal.
struct SolidFace {
  std::array<int, 4> corners;
  int side;
  double depth;
};

// The faces of the solids of each side that no other solid of that side shares.
std::vector<SolidFace> exterior_solid_faces(const Model& model, const std::vector<int>& side_of_part) {
  struct Candidate {
    std::array<int, 4> key;  // sorted corners
    int side;
    std::size_t element, face;
  };
  std::vector<Candidate> all;
  for (std::size_t e = 0; e < model.n_solids(); ++e) {
    const int side = side_of_part[static_cast<std::size_t>(model.solid_part[e])];
    if (side < 0) continue;
    for (std::size_t f = 0; f < solid_faces.size(); ++f) {
      std::array<int, 4> key;
      for (std::size_t k = 0; k < 4; ++k) key[k] = model.solid_nodes[e][static_cast<std::size_t>(solid_faces[f][k])];
      std::sort(key.begin(), key.end());
      all.push_back({key, side, e, f});
    }
  }
  std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return std::tie(a.side, a.key) < std::tie(b.side, b.key); });
  std::vector<SolidFace> faces;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && all[j].side == all[i].side && all[j].key == all[i].key) ++j;
    if (j == i + 1) {  // exterior: no other solid of its side has it
      const auto& nodes = model.solid_nodes[all[i].element];
      std::array<int, 4> c;
      for (std::size_t k = 0; k < 4; ++k) c[k] = nodes[static_cast<std::size_t>(solid_faces[all[i].face][k])];
      // Coinciding corners (a degenerate solid): the distinct ones in their order, as a triangle.
      std::vector<int> distinct;
      for (std::size_t k = 0; k < 4; ++k)
        if (c[k] != c[(k + 1) % 4]) distinct.push_back(c[k]);
      if (distinct.size() >= 3) {
        if (distinct.size() == 3) c = {distinct[0], distinct[1], distinct[2], distinct[2]};
        Vec3 centre = Vec3::Zero(), face_centre = Vec3::Zero();
        for (int n : nodes) centre += model.position[static_cast<std::size_t>(n)] / 8.0;
        for (int n : c) face_centre += model.position[static_cast<std::size_t>(n)] / 4.0;
        const Vec3 normal = segment_normal(model.position, c).normalized();
        faces.push_back({c, all[i].side, std::abs((face_centre - centre).dot(normal))});
      }
    }
    i = j;
  }
  return faces;
}

}  // namespace

SurfaceContact::SurfaceContact(const Model& model, const ContactDefinition& definition,
                               const std::vector<double>& shell_thickness)
    : model_(model), definition_(definition), two_surface_(!definition.second_parts.empty()) {
  std::vector<int> side_of_part(model.parts.size(), -1);
  for (int p : definition.parts) side_of_part[static_cast<std::size_t>(p)] = 0;
  for (int p : definition.second_parts) side_of_part[static_cast<std::size_t>(p)] = 1;
  std::vector<double> thickness_at(model.n_nodes(), -1.0);
  std::vector<std::uint8_t> side_at(model.n_nodes(), 0);
  double largest = 0.0;
  auto add_segment = [&](const std::array<int, 4>& c, double thickness, double depth, int side) {
    auto at = [&](int k) { return model.position[static_cast<std::size_t>(c[static_cast<std::size_t>(k)])]; };
    segments_.push_back(c);
    segment_thickness_.push_back(thickness);
    segment_depth_.push_back(depth);
    segment_side_.push_back(static_cast<std::uint8_t>(side));
    for (int n : c) {
      thickness_at[static_cast<std::size_t>(n)] = std::max(thickness_at[static_cast<std::size_t>(n)], thickness);
      side_at[static_cast<std::size_t>(n)] = static_cast<std::uint8_t>(side);
    }
    largest = std::max({largest, (at(2) - at(0)).norm(), (at(3) - at(1)).norm()});
  };
  for (std::size_t e = 0; e < model.n_shells(); ++e) {
    const int side = side_of_part[static_cast<std::size_t>(model.shell_part[e])];
    if (side < 0) continue;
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
    add_segment(c, t, 0.0, side);
  }
  if (two_surface_)
    for (const SolidFace& face : exterior_solid_faces(model, side_of_part)) add_segment(face.corners, 0.0, face.depth, face.side);
  for (std::size_t n = 0; n < thickness_at.size(); ++n)
    if (thickness_at[n] >= 0.0)
      nodes_.push_back(static_cast<int>(n)), node_thickness_.push_back(thickness_at[n]), node_side_.push_back(side_at[n]);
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

void SurfaceContact::search(const std::vector<Vec3>& x) {
  ++n_searches_;
  candidates_.clear();
  x_at_search_ = x;
  if (segments_.empty()) return;
  double thickest = 0.0;
  for (std::size_t k = 0; k < segments_.size(); ++k) thickest = std::max({thickest, segment_thickness_[k], segment_depth_[k]});
  const double reach = thickest + margin_;  // half thicknesses of both sides (or a face's depth) plus the margin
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
      if (two_surface_ && node_side_[c] == segment_side_[s]) continue;  // surface to surface: across only
      bool neighbour = false;  // its own element, or one that shares a node with it
      for (int n : segments_[s]) neighbour |= std::binary_search(first, last, n);
      if (neighbour) continue;
      // Keep the pair only if the node is within reach plus margin of the segment itself.
      const double distance = (p - closest_on_segment(p, x, segments_[s]).point).norm();
      const double pair_reach = is_face(s) ? segment_depth_[s] : 0.5 * (node_thickness_[c] + segment_thickness_[s]);
      if (distance <= pair_reach + margin_) pairs.list.emplace_back(static_cast<int>(c), static_cast<int>(s));
    }
  });
  candidates_ = std::move(found.list);
}

void SurfaceContact::add_forces(double time, const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                                const std::vector<double>& mass, double dt, std::span<const std::uint8_t> cracked,
                                std::vector<Vec3>& force) {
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
  const std::size_t n = candidates_.size();
  pair_force_.resize(n);
  pair_corner_.resize(n);
  pair_weight_.resize(n);
  pair_active_.assign(n, 0);
  pair_distance_.assign(n, std::numeric_limits<double>::infinity());
  pair_overlap_.assign(n, 0.0);
  pair_normal_.resize(n);
  pair_normal_force_.assign(n, 0.0);
  pair_stiffness_dt_.resize(n);
  pair_segment_velocity_.resize(n);
  const auto n_pairs = static_cast<std::ptrdiff_t>(n);
  // Solid faces first: each pair's closest point, distance and how far the node lies behind the
  // face (kept for the forces below).
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n_pairs))
  for (std::ptrdiff_t i = 0; i < n_pairs; ++i) {
    const auto [c, s] = candidates_[static_cast<std::size_t>(i)];
    if (!is_face(static_cast<std::size_t>(s))) continue;
    const auto& seg = segments_[static_cast<std::size_t>(s)];
    // A face with a cracked corner (an MC-SPG particle that has lost a bond) is no surface: the
    // crack's faces are not tracked. Its particles still touch the other side's faces as nodes.
    if (!cracked.empty() && std::any_of(seg.begin(), seg.end(), [&](int k) { return cracked[static_cast<std::size_t>(k)] != 0; })) continue;
    const auto k = static_cast<std::size_t>(i);
    const Vec3& p = x[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(c)])];
    const auto [point, corner, w] = closest_on_segment(p, x, seg);
    const Vec3 d = p - point;
    pair_corner_[k] = corner, pair_weight_[k] = w;
    pair_normal_[k] = segment_normal(x, seg).normalized();
    pair_distance_[k] = d.norm();
    const double behind = -d.dot(pair_normal_[k]);
    if (behind > 0.0 && behind <= segment_depth_[static_cast<std::size_t>(s)]) pair_overlap_[k] = behind;
  }
  // A node behind solid faces is in contact with the face nearest to it only (its candidates are
  // consecutive): near a hole's edge it may lie behind the faces on both sides of the edge, but
  // it touches the one it is closest to (and none when that one is in front). Its force follows
  // its overlap beyond the one it had when it came into contact (which shrinks as it comes out):
  // surfaces that approach enter by a step's motion, but a node found deep behind a face at once
  // (a face turned as a torn sheet folds) would otherwise be thrown out with energy made.
  face_in_contact_.resize(nodes_.size(), 0);
  face_allowance_.resize(nodes_.size(), 0.0);
  std::vector<std::uint8_t>& touching = face_touching_;
  touching.assign(nodes_.size(), 0);
  for (std::size_t first = 0, last = 0; two_surface_ && first < n; first = last) {  // faces only in surface to surface
    last = first + 1;
    while (last < n && candidates_[last].first == candidates_[first].first) ++last;
    std::size_t nearest = first;
    for (std::size_t i = first; i < last; ++i)
      if (pair_distance_[i] < pair_distance_[nearest]) nearest = i;
    const auto c = static_cast<std::size_t>(candidates_[first].first);
    for (std::size_t i = first; i < last; ++i)
      if (i != nearest || !std::isfinite(pair_distance_[i])) pair_overlap_[i] = 0.0;
    const double overlap = pair_overlap_[nearest];
    if (!(overlap > 0.0)) continue;
    double& allowance = face_allowance_[c];
    allowance = face_in_contact_[c] ? std::min(allowance, overlap) : overlap;
    touching[c] = 1;
    pair_overlap_[nearest] = overlap - allowance;
  }
  face_in_contact_.swap(touching);
  node_friction_.resize(nodes_.size(), Vec3::Zero());
  for (std::size_t c = 0; c < nodes_.size(); ++c)
    if (!face_in_contact_[c]) node_friction_[c].setZero();  // out of contact: its spring unloaded
  // Forces: every shell pair in reach, and each node's face pair.
#pragma omp parallel for schedule(static) if (parallel_worthwhile(n_pairs))
  for (std::ptrdiff_t i = 0; i < n_pairs; ++i) {
    const auto [c, s] = candidates_[static_cast<std::size_t>(i)];
    const auto k_pair = static_cast<std::size_t>(i);
    const auto node = static_cast<std::size_t>(nodes_[static_cast<std::size_t>(c)]);
    const auto& seg = segments_[static_cast<std::size_t>(s)];
    const Vec3& p = x[node];
    Vec3 normal;
    double overlap = 0.0;
    if (is_face(static_cast<std::size_t>(s))) {  // its closest point and normal from above
      overlap = pair_overlap_[k_pair];
      if (!(overlap > 0.0)) continue;
      normal = pair_normal_[k_pair];  // pushed out along the face's normal
    } else {
      const auto [point, corner, w] = closest_on_segment(p, x, seg);
      pair_corner_[k_pair] = corner, pair_weight_[k_pair] = w;
      const Vec3 d = p - point;
      const double distance = d.norm();
      const double reach = 0.5 * (node_thickness_[static_cast<std::size_t>(c)] + segment_thickness_[static_cast<std::size_t>(s)]);
      if (distance >= reach) continue;
      if (distance > 1e-9 * reach) normal = d / distance;
      else normal = segment_normal(x, seg).normalized();  // on the mid-surface: push along the segment normal
      overlap = reach - distance;
    }
    const auto& corner = pair_corner_[k_pair];
    const auto& w = pair_weight_[k_pair];
    double segment_mass = 0.0;
    Vec3 segment_velocity = Vec3::Zero();
    for (std::size_t k = 0; k < 3; ++k) {
      segment_mass += w[k] * mass[static_cast<std::size_t>(corner[k])];
      segment_velocity += w[k] * v[static_cast<std::size_t>(corner[k])];
    }
    const double m_node = mass[node];
    // Massless: a node whose motion another model drives (a meso domain's coupled band, its mass
    // in the shells); the soft constraint puts no force on it.
    if (!(m_node > 0.0) || !(segment_mass > 0.0)) continue;
    const double m_pair = m_node * segment_mass / (m_node + segment_mass);
    const double k = stiffness_factor * m_pair;  // soft constraint: stable for any masses
    const double normal_force = k * overlap;
    Vec3 f = normal_force * normal;
    // Coulomb friction (FS, FD, DC: mu from the sliding speed), a tangential spring kept from
    // step to step (coulomb_friction.hpp). A node touches one solid face at a time, and its
    // spring is carried on as it slides from face to face. Against shells a node may be in reach
    // of several segments at once: their friction is one spring per node, below.
    if (is_face(static_cast<std::size_t>(s))) {
      if (has_friction()) {
        const Vec3 relative = v[node] - segment_velocity;
        const Vec3 tangential = relative - relative.dot(normal) * normal;
        Vec3& spring = node_friction_[static_cast<std::size_t>(c)];
        spring = coulomb_friction(spring, normal, tangential, k * dt, friction_coefficient(tangential.norm()) * normal_force);
        f += spring;
      }
    } else {
      pair_normal_[k_pair] = normal, pair_normal_force_[k_pair] = normal_force;
      pair_stiffness_dt_[k_pair] = k * dt, pair_segment_velocity_[k_pair] = segment_velocity;
    }
    pair_force_[k_pair] = f;
    pair_active_[k_pair] = 1;
  }
  if (has_friction()) add_shell_friction(v);
  for (std::size_t i = 0; i < n; ++i) {
    if (!pair_active_[i]) continue;
    ++n_active_;
    const Vec3& f = pair_force_[i];
    force[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(candidates_[i].first)])] += f;
    for (std::size_t j = 0; j < 3; ++j) force[static_cast<std::size_t>(pair_corner_[i][j])] -= pair_weight_[i][j] * f;
  }
}

// One spring per node for all the shell segments it touches: it slides against their mean
// motion (weighted by their normal forces), in the tangent plane of their mean normal (the
// strongest pair's where the node is squeezed between segments facing each other), is capped at
// mu times their total normal force, and is shared among them in proportion to their normal
// forces, so that the friction is what one surface would give however the segments are cut.
void SurfaceContact::add_shell_friction(const std::vector<Vec3>& v) {
  shell_friction_.resize(nodes_.size(), Vec3::Zero());
  shell_touching_.assign(nodes_.size(), 0);
  const std::size_t n = candidates_.size();
  for (std::size_t first = 0, last = 0; first < n; first = last) {
    last = first + 1;
    while (last < n && candidates_[last].first == candidates_[first].first) ++last;
    const auto c = static_cast<std::size_t>(candidates_[first].first);
    double normal_force = 0.0, stiffness_dt = 0.0, strongest = 0.0;
    Vec3 normal = Vec3::Zero(), segment_velocity = Vec3::Zero(), strongest_normal = Vec3::Zero();
    for (std::size_t i = first; i < last; ++i) {
      const double f = pair_normal_force_[i];
      if (!(f > 0.0)) continue;
      normal_force += f, stiffness_dt += pair_stiffness_dt_[i];
      normal += f * pair_normal_[i], segment_velocity += f * pair_segment_velocity_[i];
      if (f > strongest) strongest = f, strongest_normal = pair_normal_[i];
    }
    if (!(normal_force > 0.0)) continue;
    shell_touching_[c] = 1;
    normal = normal.norm() > 0.5 * normal_force ? Vec3(normal.normalized()) : strongest_normal;
    const Vec3 relative = v[static_cast<std::size_t>(nodes_[c])] - segment_velocity / normal_force;
    const Vec3 tangential = relative - relative.dot(normal) * normal;
    Vec3& spring = shell_friction_[c];
    spring = coulomb_friction(spring, normal, tangential, stiffness_dt, friction_coefficient(tangential.norm()) * normal_force);
    for (std::size_t i = first; i < last; ++i)
      if (pair_normal_force_[i] > 0.0) pair_force_[i] += (pair_normal_force_[i] / normal_force) * spring;
  }
  for (std::size_t c = 0; c < nodes_.size(); ++c)
    if (!shell_touching_[c]) shell_friction_[c].setZero();  // out of contact with shells: its spring unloaded
}

double SurfaceContact::friction_coefficient(double slip) const {
  return definition_.dynamic_friction + (definition_.static_friction - definition_.dynamic_friction) * std::exp(-definition_.decay * slip);
}

}  // namespace solver
