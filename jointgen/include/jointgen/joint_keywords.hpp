#pragma once
// What realising one joint gives: its keyword text, its mesh in its own frame and that frame, a
// count of what it holds, and the free id ranges every joint takes its ids from. The mesh is kept
// apart from the text so that the assembly can write it either in place (the joint's nodes in the
// deck's coordinates) or once per shape, each joint including it through *INCLUDE_TRANSFORM.
//
// Ids: each joint takes contiguous blocks of node, element, part, section, material, set and
// transformation ids from the first free ones above the deck's largest, in the order the joints
// are realised, so the same input gives the same ids. Units: the deck's (mm). Ownership: plain
// values.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "jointgen/flange_search.hpp"

namespace jointgen {

using Vec = std::array<double, 3>;

/// The first free ids of the deck the joint goes into (each joint takes what it needs from here).
struct FreeIds {
  std::int64_t node = 1, element = 1, part = 1, section = 1, material = 1, set = 1, domain = 1, transformation = 1;
};

/// A joint's local frame: origin on the axis, u and v across it, `axis` along it (orthonormal,
/// right-handed: v = axis x u).
struct JointFrame {
  Vec origin{}, u{}, v{}, axis{};
  [[nodiscard]] Vec place(const Vec& local) const {
    Vec x;
    for (std::size_t k = 0; k < 3; ++k) x[k] = origin[k] + local[0] * u[k] + local[1] * v[k] + local[2] * axis[k];
    return x;
  }
  /// Frame about `axis` (any length > 0) at `origin`, u and v chosen deterministically.
  static JointFrame about(const Vec& origin, const Vec& axis);
  /// A joint's frame: at the first layer's point, about the mean of the layers' normals.
  static JointFrame of_layers(const std::vector<FlangeLayer>& layers);
  /// The deck's own axes at its origin (place() gives back what it is given).
  static JointFrame identity() { return {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}; }
};

/// A joint's nodes and hexahedra in its frame, numbered from 1 within the joint: node k (1-based)
/// is the joint's first node id + k - 1, hexahedron k its first element id + k - 1, part p its
/// first part id + p - 1. Two joints with equal meshes differ only by their frames and ids.
struct LocalMesh {
  struct Hexahedron {
    std::int64_t part = 0;               ///< 1: the joint's first part
    std::array<std::int64_t, 8> nodes{};  ///< 1: the joint's first node
    bool operator==(const Hexahedron&) const = default;
  };
  std::vector<Vec> nodes;  ///< in the joint's frame
  std::vector<Hexahedron> hexahedra;
};

struct JointKeywords {
  std::string keywords;  ///< the joint's keywords but its mesh, ready to follow it
  LocalMesh mesh;        ///< its nodes and hexahedra
  JointFrame frame;      ///< where the mesh goes in the deck
  std::size_t nodes = 0, hexahedra = 0, coupling_points = 0;
  FreeIds first;         ///< the ids it starts from (its ranges end where the next joint's start)
};

}  // namespace jointgen
