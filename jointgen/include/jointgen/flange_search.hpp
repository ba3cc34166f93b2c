#pragma once
// Finding the flanges a joint fastens: from a point and a direction, the shell layers the line
// through the point crosses within a tolerance, each with its element, part, mid-surface point,
// normal and thickness, ordered along the direction. A joint is realised only where the answer is
// unambiguous: the layers lie within an angle of the direction, the patch around the joint fits
// in every layer (no free edge within its radius), and there are as many layers as the joint
// needs; otherwise the search says why. CGAL's AABB tree over the shells' triangles answers the
// line and nearest-element queries.
//
// Units: the deck's lengths. Ownership: the search owns its tree and copies of the geometry.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace jointgen {

using Point = std::array<double, 3>;

/// The shells a joint may be placed in: nodes, quadrilaterals (N3 = N4 for a triangle) and per
/// element its id, part id and thickness.
struct ShellSurface {
  std::vector<Point> nodes;
  std::vector<std::array<int, 4>> elements;  ///< node indices
  std::vector<std::int64_t> element_id, part;
  std::vector<double> thickness;
};

struct FlangeLayer {
  int element = -1;          ///< index into ShellSurface::elements
  std::int64_t part = 0;
  Point point{};             ///< where the line crosses the mid-surface
  Point normal{};            ///< the element's unit normal, turned to the search direction
  double thickness = 0.0;
  double distance = 0.0;     ///< signed, from the query point along the direction
};

struct FlangeQuery {
  Point at{};
  std::optional<Point> normal;     ///< the joint's axis; default: the nearest element's normal
  double tolerance = 5.0;          ///< how far along the axis layers are collected, either side
  double angle = 15.0;             ///< degrees a layer's normal may deviate from the axis
  double patch_radius = 0.0;       ///< the patch that must fit in every layer (0: not checked)
  std::vector<std::int64_t> parts; ///< only these parts (empty: all)
  int layers = 2;                  ///< how many layers the joint needs
};

struct FlangeResult {
  std::vector<FlangeLayer> layers;  ///< ordered along the axis
  Point axis{};
  std::string error;                ///< empty when the joint can be placed; else why not
};

class FlangeSearch {
 public:
  explicit FlangeSearch(ShellSurface surface);
  ~FlangeSearch();
  FlangeSearch(const FlangeSearch&) = delete;
  FlangeSearch& operator=(const FlangeSearch&) = delete;

  [[nodiscard]] FlangeResult find(const FlangeQuery& query) const;
  [[nodiscard]] const ShellSurface& surface() const { return surface_; }

 private:
  struct Tree;
  ShellSurface surface_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace jointgen
