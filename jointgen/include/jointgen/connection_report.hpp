#pragma once
// The connection report jointgen writes beside its output deck OUT: `<stem>.connections.csv`
// (id,type,size,x,y,z,layers,status,detail: one row per connection asked for) and its JSON twin
// `<stem>.connections.json`, which also holds the user deck, each joint's include file and id
// ranges. `remove` and `check` read the JSON back; the master deck is rebuilt from it.
//
// Status: "realized" (its include is in the deck), "failed" (why in detail), "unsupported" (a kind
// jointgen does not realise). Units: mm. Ownership: plain values.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace jointgen {

struct ConnectionRecord {
  std::int64_t id = 0;
  std::string type, size;           ///< family (bolt, screw, weld, or the unsupported kind) and size
  std::array<double, 3> at{};
  std::array<double, 3> axis{};   ///< the joint's axis as placed (realized only)
  std::vector<std::int64_t> layers; ///< the shell parts of the sheets joined, along the axis
  std::string status, detail;
  std::string include;              ///< the joint's keyword file, relative to OUT's folder (realized only)
  std::string mesh;                 ///< the shared mesh file it includes, relative to OUT's folder (shared meshes only)
  std::string source, label;        ///< where it was asked for (file:line, or the command line) and its own name there
  std::int64_t first_node = 0, last_node = 0, first_element = 0, last_element = 0;  ///< its id ranges (realized only)
};

struct ConnectionReport {
  std::string deck;                      ///< the user's deck, relative to OUT's folder
  double tolerance = 5.0, angle = 15.0;  ///< the flange search's, mm and degrees (check repeats it with them)
  std::vector<ConnectionRecord> records; ///< the realisable ones in the order asked for, then the unsupported

  [[nodiscard]] std::size_t count(const std::string& status) const;
};

/// `<stem>.connections.csv` and `.json` beside `out`.
std::filesystem::path report_csv_path(const std::filesystem::path& out);
std::filesystem::path report_json_path(const std::filesystem::path& out);
/// `<stem>.joints` beside `out`: the folder of the joints' files (and their shared meshes).
std::filesystem::path joints_folder(const std::filesystem::path& out);

/// Writes the two files at the given paths. Throws std::runtime_error when a file cannot be written.
void write_report_csv(const ConnectionReport& report, const std::filesystem::path& file);
void write_report_json(const ConnectionReport& report, const std::filesystem::path& file);
/// Reads the JSON twin. Throws std::runtime_error naming the file and what is wrong.
ConnectionReport read_report_json(const std::filesystem::path& file);

}  // namespace jointgen
