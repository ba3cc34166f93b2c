#include "jointgen/mesh_cache.hpp"

namespace jointgen {

const RingMesh& MeshCache::disc(const DiscSizes& s) {
  Key key{s.radii, s.core, s.thickness, s.spacing, s.round_radius};
  auto it = meshes_.find(key);
  if (it != meshes_.end()) {
    ++reused_;
    return it->second;
  }
  return meshes_.emplace(std::move(key), mesh_disc(s)).first->second;
}

}  // namespace jointgen
