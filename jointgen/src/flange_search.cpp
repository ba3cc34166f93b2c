#include "jointgen/flange_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

namespace jointgen {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Vector = Kernel::Vector_3;
using CgalPoint = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;

CgalPoint cgal(const Point& p) { return {p[0], p[1], p[2]}; }
Point plain(const CgalPoint& p) { return {p.x(), p.y(), p.z()}; }
Point plain(const Vector& v) { return {v.x(), v.y(), v.z()}; }
Vector unit(const Vector& v) { return v / std::sqrt(v.squared_length()); }

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace

struct FlangeSearch::Tree {
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
  using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  std::vector<Triangle> triangles;
  std::vector<int> element;  // per triangle
  AabbTree tree;
};

FlangeSearch::FlangeSearch(ShellSurface surface) : surface_(std::move(surface)), tree_(std::make_unique<Tree>()) {
  for (std::size_t e = 0; e < surface_.elements.size(); ++e) {
    const auto& n = surface_.elements[e];
    auto at = [&](int k) { return cgal(surface_.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(k)])]); };
    tree_->triangles.emplace_back(at(0), at(1), at(2)), tree_->element.push_back(static_cast<int>(e));
    if (n[2] != n[3]) tree_->triangles.emplace_back(at(0), at(2), at(3)), tree_->element.push_back(static_cast<int>(e));
  }
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.accelerate_distance_queries();
}

FlangeSearch::~FlangeSearch() = default;

FlangeResult FlangeSearch::find(const FlangeQuery& q) const {
  FlangeResult result;
  if (tree_->triangles.empty()) {
    result.error = "the deck has no shells to place a joint in";
    return result;
  }
  const CgalPoint at = cgal(q.at);
  auto element_normal = [&](int e) {
    const auto& n = surface_.elements[static_cast<std::size_t>(e)];
    auto x = [&](int k) { return cgal(surface_.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(k)])]); };
    return unit(CGAL::cross_product(x(2) - x(0), x(3) - x(1)));
  };
  auto allowed = [&](int e) {
    return q.parts.empty() || std::find(q.parts.begin(), q.parts.end(), surface_.part[static_cast<std::size_t>(e)]) != q.parts.end();
  };
  // The axis: given, or the normal of the nearest element.
  Vector axis;
  if (q.normal) {
    axis = Vector((*q.normal)[0], (*q.normal)[1], (*q.normal)[2]);
    if (!(axis.squared_length() > 0.0)) {
      result.error = "the normal given is zero";
      return result;
    }
    axis = unit(axis);
  } else {
    const auto nearest = tree_->tree.closest_point_and_primitive(at);
    axis = element_normal(tree_->element[static_cast<std::size_t>(nearest.second - tree_->triangles.cbegin())]);
  }
  result.axis = plain(axis);
  // Every element the axis crosses within the tolerance, once.
  const Kernel::Segment_3 segment(at - q.tolerance * axis, at + q.tolerance * axis);
  std::vector<Tree::AabbTree::Primitive_id> hits;
  tree_->tree.all_intersected_primitives(segment, std::back_inserter(hits));
  std::map<int, FlangeLayer> crossed;
  const double cos_limit = std::cos(q.angle * M_PI / 180.0);
  int skew = 0, other_parts = 0;
  for (const auto& hit : hits) {
    const int e = tree_->element[static_cast<std::size_t>(hit - tree_->triangles.cbegin())];
    if (crossed.count(e)) continue;
    if (!allowed(e)) {
      ++other_parts;
      continue;
    }
    Vector normal = element_normal(e);
    if (normal * axis < 0.0) normal = -normal;
    if (normal * axis < cos_limit) {
      ++skew;
      continue;
    }
    // Where the axis meets the triangle's plane (the normal is within the angle of the axis).
    const Vector face_normal = unit(CGAL::cross_product(hit->vertex(1) - hit->vertex(0), hit->vertex(2) - hit->vertex(0)));
    const double along = ((hit->vertex(0) - at) * face_normal) / (axis * face_normal);
    const CgalPoint p = at + along * axis;
    FlangeLayer layer;
    layer.element = e, layer.part = surface_.part[static_cast<std::size_t>(e)];
    layer.point = plain(p), layer.normal = plain(normal), layer.thickness = surface_.thickness[static_cast<std::size_t>(e)];
    layer.distance = along;
    crossed.emplace(e, layer);
  }
  // Elements of one layer crossed at their shared edge count once: one layer per part and depth.
  for (const auto& [e, layer] : crossed) {
    const bool same = std::any_of(result.layers.begin(), result.layers.end(), [&](const FlangeLayer& l) {
      return l.part == layer.part && std::fabs(l.distance - layer.distance) < 1e-6 * (1.0 + q.tolerance);
    });
    if (!same) result.layers.push_back(layer);
  }
  std::sort(result.layers.begin(), result.layers.end(), [](const FlangeLayer& a, const FlangeLayer& b) { return a.distance < b.distance; });
  auto describe = [&] {
    std::string s;
    if (skew) s += "; " + std::to_string(skew) + " crossed at more than " + number(q.angle) + " degrees, left out";
    if (other_parts) s += "; " + std::to_string(other_parts) + " of parts not asked for, left out";
    return s;
  };
  if (static_cast<int>(result.layers.size()) != q.layers) {
    result.error = "found " + std::to_string(result.layers.size()) + " shell layer" + (result.layers.size() == 1 ? "" : "s") +
                   " within " + number(q.tolerance) + " of the point along the axis, the joint needs " + std::to_string(q.layers) +
                   describe();
    return result;
  }
  // The patch must fit: eight points at its radius in each layer's plane still on that layer's part.
  if (q.patch_radius > 0.0)
    for (const FlangeLayer& layer : result.layers) {
      const Vector n(layer.normal[0], layer.normal[1], layer.normal[2]);
      const Vector u = unit(std::fabs(n.x()) < 0.9 ? CGAL::cross_product(n, Vector(1, 0, 0)) : CGAL::cross_product(n, Vector(0, 1, 0)));
      const Vector v = CGAL::cross_product(n, u);
      for (int k = 0; k < 8; ++k) {
        const double angle = k * M_PI / 4.0;
        const CgalPoint probe = cgal(layer.point) + q.patch_radius * (std::cos(angle) * u + std::sin(angle) * v);
        const double reach = 0.5 * layer.thickness + 0.25 * q.patch_radius;
        std::vector<Tree::AabbTree::Primitive_id> near;
        tree_->tree.all_intersected_primitives(Kernel::Segment_3(probe - reach * n, probe + reach * n), std::back_inserter(near));
        const bool on_part = std::any_of(near.begin(), near.end(), [&](const auto& h) {
          return surface_.part[static_cast<std::size_t>(tree_->element[static_cast<std::size_t>(h - tree_->triangles.cbegin())])] == layer.part;
        });
        if (!on_part) {
          result.error = "the joint's patch (radius " + number(q.patch_radius) + ") does not fit in part " +
                         std::to_string(layer.part) + ": a free edge or a hole lies within it";
          return result;
        }
      }
    }
  return result;
}

}  // namespace jointgen
