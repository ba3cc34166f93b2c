#pragma once
// Joint meshes written once per shape: the first joint with a given mesh (LocalMesh: the same
// hexahedra, every node within kSameNode) writes it in its own frame, ids from 1, as `mesh_K.k` in the joints folder; every
// joint with that mesh, the first included, reads it through *INCLUDE_TRANSFORM with its id
// offsets and a *DEFINE_TRANSFORMATION (its frame's rotation, then its origin). A thousand
// identical bolts then write one mesh and a thousand few-card files. Private to jointgen.
//
// Units: the deck's (mm). Ownership: the library keeps each distinct mesh (to compare the next
// joints with) and writes its file at once; not thread-safe.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "jointgen/joint_keywords.hpp"

namespace jointgen {

class MeshLibrary {
 public:
  /// Nodes this close (mm) are one. Two joints of one shape differ by the round-off of where
  /// their sheets were found, which follows the deck's own coordinates (8 or 9 digits in 16
  /// columns: 1e-5 mm a metre from the origin); a millionth of a mm is below that and two
  /// millionths of the finest particle spacing, so sharing moves no node by more than the
  /// user's deck can say.
  static constexpr double kSameNode = 1e-6;

  /// Writes the mesh files into `folder` (which must exist).
  explicit MeshLibrary(std::filesystem::path folder) : folder_(std::move(folder)) {}

  /// The file name (in the folder) holding `mesh`, written there the first time this mesh comes.
  /// Throws std::runtime_error when it cannot be written.
  const std::string& file_for(const LocalMesh& mesh);
  [[nodiscard]] std::size_t written() const { return meshes_.size(); }  ///< files written so far

 private:
  std::filesystem::path folder_;
  std::vector<LocalMesh> meshes_;
  std::vector<std::string> names_;
  std::unordered_multimap<std::size_t, std::size_t> by_hash_;  // hash of a mesh -> its index
};

/// A joint's mesh as an instance of `file` (a mesh file of the library, found beside the joint's
/// own file): *DEFINE_TRANSFORMATION `tranid` moving the mesh's axes to `frame` and
/// *INCLUDE_TRANSFORM of `file` with the ids offset to start at `first`.
std::string mesh_instance(const std::string& file, const JointFrame& frame, const FreeIds& first, std::int64_t tranid);

}  // namespace jointgen
