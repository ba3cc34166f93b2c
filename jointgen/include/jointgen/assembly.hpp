#pragma once
// A user's shell deck with joints added: the connections asked for (one from add-bolt, thousands
// from import), each looked up in the joint database, placed by the flange search and realised as
// keywords (fastener_joint, weld_joint), identical shapes meshed once (MeshCache). What comes out:
//
//   OUT                      *INCLUDE of the user's deck (untouched), then one *INCLUDE per joint
//   <stem>.joints/joint_N.k  joint N's nodes, solids, parts, sections, materials, fastener,
//                            attachments, meso domain and couplings
//   <stem>.joints/mesh_K.k   with shared_meshes: each distinct joint mesh once, in its own frame;
//                            joint_N.k then holds, instead of its nodes and solids, a
//                            *DEFINE_TRANSFORMATION and an *INCLUDE_TRANSFORM of its mesh file,
//                            and OUT an *INCLUDE_PATH_RELATIVE of the joints folder (mesh_library.hpp)
//   <stem>.connections.csv   the report (connection_report.hpp), and its JSON twin
//
// The two layouts give the same model: the same ids, the nodes where they were to within the
// rounding of their columns.
//
// Each joint's file is written as it is realised, into a temporary folder beside OUT; write()
// renames it into place and writes OUT and the report last: nothing half-written, and an
// assembly that is never written leaves nothing behind. The same input gives the same bytes (ids
// in order, paths relative to OUT's folder).
//
// Units: the deck's (mm). Ownership: the assembly keeps references to the deck and the database,
// which must outlive it; it owns the joints' text until written.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "database/joint_database.hpp"
#include "jointgen/connection_file.hpp"
#include "jointgen/connection_report.hpp"
#include "jointgen/flange_search.hpp"
#include "jointgen/joint_keywords.hpp"
#include "jointgen/mesh_cache.hpp"
#include "keyword/deck.hpp"

namespace jointgen {

class MeshLibrary;

struct AssemblyOptions {
  database::Resolution resolution = database::Resolution::medium;
  double tolerance = 5.0;  ///< mm along the axis within which sheets are collected
  double angle = 15.0;     ///< degrees a sheet's normal may deviate from the axis
  /// Each distinct joint mesh written once, the joints as transformed includes of it (small files
  /// for a deck of many identical joints); off: every joint's file holds its own nodes and solids.
  bool shared_meshes = false;
  /// Sizes for connections that name none (xMCF diameter 0): the paper's M6 bolt and screw, a 6 mm weld.
  std::map<database::JointFamily, std::string> default_size{
      {database::JointFamily::bolt, "M6"}, {database::JointFamily::screw, "M6"}, {database::JointFamily::weld, "6"}};
};

class Assembly {
 public:
  /// `deck` was read from `deck_path` with its mesh; shells whose geometry is incomplete are left
  /// out of the flange search and named in `problems`.
  Assembly(const keyword::Deck& deck, const std::filesystem::path& deck_path, const database::JointDatabase& joints, AssemblyOptions options,
           const std::filesystem::path& out, std::vector<std::string>& problems);
  ~Assembly();
  Assembly(const Assembly&) = delete;
  Assembly& operator=(const Assembly&) = delete;

  /// Realises one connection, or records why it could not be (status "failed"). An id of 0 takes
  /// the next free one not reserved; an id already taken or outside 1-99,999,999 fails, and so
  /// does a joint whose patch would overlap one realised before (their solid radii together
  /// exceed the distance between them) or whose ids would not fit their columns. Throws only when
  /// its file cannot be written.
  const ConnectionRecord& add(const Connection& connection);
  /// Ids that connections to come ask for: an automatic id never takes one of them.
  void reserve(const std::vector<std::int64_t>& ids) { reserved_.insert(reserved_.end(), ids.begin(), ids.end()); }
  /// Records a connection of a kind jointgen does not realise.
  void add_unsupported(const UnsupportedConnection& connection);

  /// Writes OUT, its joints folder and the report (see above). Throws std::runtime_error when a
  /// file cannot be written; then nothing of OUT is replaced. Call once.
  void write();

  [[nodiscard]] const std::vector<ConnectionRecord>& records() const { return records_; }
  [[nodiscard]] const MeshCache& meshes() const { return meshes_; }
  /// Mesh files written (shared_meshes; 0 otherwise).
  [[nodiscard]] std::size_t mesh_files() const;

 private:
  const database::JointDatabase& joints_;
  AssemblyOptions options_;
  std::filesystem::path deck_path_, out_, staging_;
  std::unique_ptr<FlangeSearch> search_;
  std::unique_ptr<MeshLibrary> library_;  // with shared_meshes only
  std::map<std::int64_t, std::int64_t> material_of_part_;
  FreeIds free_;
  std::vector<std::int64_t> taken_domains_, reserved_;
  MeshCache meshes_;
  std::vector<ConnectionRecord> records_;
  struct Placed {
    Point centre;
    double radius;
    std::int64_t id;
    bool in_deck = false;  ///< a meso domain the input deck already has
  };
  std::vector<Placed> placed_;  ///< the input deck's meso domains and the patches realised so far
  bool written_ = false;
};

/// The master deck of a report: *INCLUDE of its deck and of every realized joint, in order (and
/// the joints folder as an include path, when the joints include shared meshes).
std::string master_deck(const ConnectionReport& report);

/// Writes `files` (path -> text) and then renames them into place, `out` last; on a failure
/// removes what it wrote and throws std::runtime_error. Paths are absolute or relative to the
/// working directory.
void write_all_or_nothing(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace jointgen
