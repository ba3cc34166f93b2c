#pragma once
// A design study: the CASES file (TOML, schema in batch/README.md) read into the base inputs every
// case shares and the cases, each resolved (its own value, else the file's, else the default).
//
// Units: times in ms, speeds in mm/ms (the solver's consistent set with mm, g, N).
// Paths: absolute, resolved against the CASES file's folder. Ownership: plain values.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace batch {

/// A problem in an input file, reported as `file:line: field: what`.
struct InputProblem {
  std::string file;
  int line = 0;        ///< 1-based; 0: the file as a whole
  std::string field;   ///< the key's path ("case[2].joints.3"), or empty
  std::string what;

  [[nodiscard]] std::string to_string() const;
};

/// The axis of a crush: the crush force is minus the reaction's component along it.
enum class Axis { x, y, z };

/// A *PARAMETER value a case asks for, as the CASES file gives it (number or text).
struct ParameterValue {
  std::variant<std::int64_t, double, std::string> value;
  int line = 0;  ///< where the CASES file sets it
};

/// A joint's database entry as `jointgen database list` names it: family-size ("screw-M6").
struct JointEntryName {
  std::string family, size;  ///< "screw", "M6": the type and size columns of jointgen's CSV
  int line = 0;              ///< where the CASES file sets it
};

struct CaseDefinition {
  std::string name;                                  ///< the case's folder name: [A-Za-z0-9_-]+
  int line = 0;                                      ///< its [[case]] header in the CASES file
  std::map<std::int64_t, JointEntryName> joints;     ///< joint id -> the entry it takes instead
  std::map<std::string, ParameterValue> parameters;  ///< *PARAMETER name (as written) -> value
  std::string resolution = "coarse";                 ///< coarse, medium or fine (jointgen --resolution)
  std::optional<double> end_time;                    ///< ms; none: the deck's ENDTIM
  std::optional<double> speed;                       ///< mm/ms: crush displacement = speed * time
};

struct Study {
  std::filesystem::path cases_file;   ///< the CASES file itself
  std::filesystem::path deck;         ///< the base deck's main file
  std::filesystem::path connections;  ///< jointgen's connection file (CSV or xMCF)
  std::filesystem::path database;     ///< joint database folder (jointgen --folder); empty: jointgen's own
  std::optional<std::int64_t> crush_set;          ///< *BOUNDARY_PRESCRIBED_MOTION set of the crush
  Axis crush_direction = Axis::z;
  std::map<std::int64_t, std::string> joint_names;  ///< joint id -> its name in the reports
  std::vector<CaseDefinition> cases;                ///< in the order of the file

  /// The name a report gives joint `id`: its [joints] name, else the id.
  [[nodiscard]] std::string joint_name(std::int64_t id) const;
};

/// What the command line replaces in every case, whatever the CASES file says.
struct StudyOverrides {
  std::string resolution;         ///< every case's resolution when not empty
  std::optional<double> end_time; ///< every case's termination time (ms) when set; > 0
};

/// Reads and checks the CASES file: TOML syntax, known keys only, types and ranges, files that
/// exist, case names (unique, usable as folder names), then applies `overrides`. Appends every
/// problem found; the Study is only meaningful when none was.
Study read_study(const std::filesystem::path& cases_file, const StudyOverrides& overrides, std::vector<InputProblem>& problems);

[[nodiscard]] char axis_letter(Axis axis);

}  // namespace batch
