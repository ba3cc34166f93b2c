#pragma once
// Joint meshes made once per shape: identical joint types at identical sheet thicknesses share one
// gmsh mesh, which every instance then places in its own frame. A deck with a thousand bolts of
// three sizes calls gmsh a handful of times.
//
// Units: mm, as the sizes given. Ownership: the cache owns its meshes; references stay valid
// while it lives (std::map nodes do not move). Not thread-safe.

#include <cstddef>
#include <map>
#include <tuple>
#include <vector>

#include "jointgen/ring_mesh.hpp"

namespace jointgen {

class MeshCache {
 public:
  /// The mesh of `sizes`, made by mesh_disc the first time these exact sizes are asked for.
  const RingMesh& disc(const DiscSizes& sizes);
  [[nodiscard]] std::size_t meshed() const { return meshes_.size(); }  ///< gmsh calls so far
  [[nodiscard]] std::size_t reused() const { return reused_; }          ///< requests answered from the cache

 private:
  using Key = std::tuple<std::vector<double>, bool, double, double, double>;
  std::map<Key, RingMesh> meshes_;
  std::size_t reused_ = 0;
};

}  // namespace jointgen
