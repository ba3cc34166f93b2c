#pragma once
// jointgen's CSV connection file (`id,type,size,x,y,z[,parts]`, `#` comments, an optional header
// row) kept as its lines, so that a case can give some joints another database entry (their type
// and size columns) and leave every other byte as it was.
//
// Ownership: a table owns its text. Units: none of its own (the file's coordinates stay text).

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "batch/study.hpp"

namespace batch {

class ConnectionTable {
 public:
  /// Reads `file`. A file that cannot be read, or a row whose id is not an integer, goes to
  /// `problems` (jointgen itself checks the rest of each row).
  static ConnectionTable read(const std::filesystem::path& file, std::vector<InputProblem>& problems);

  /// Whether a row has joint id `id`.
  [[nodiscard]] bool has(std::int64_t id) const { return row_of_id_.contains(id); }

  /// The file's text with the type and size columns of each row in `entries` (by id) replaced.
  /// Precondition: every id in `entries` is one the table has.
  [[nodiscard]] std::string with_entries(const std::map<std::int64_t, JointEntryName>& entries) const;

 private:
  std::vector<std::string> lines_;                   // without their '\n'
  std::map<std::int64_t, std::size_t> row_of_id_;    // joint id -> index into lines_
};

/// Whether jointgen reads `file` as CSV (its extension is .csv, in any case).
[[nodiscard]] bool is_csv_file(const std::filesystem::path& file);

}  // namespace batch
