#pragma once
// A CSV file read whole: a header row naming the columns, then rows of text fields. Fields may be
// quoted ("a, b" with "" for a quote), as jointgen's reports write them; the solver's histories
// are plain numbers. Ownership: plain values.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace batch {

class CsvTable {
 public:
  /// Reads `file`; nullopt when it cannot be read or has no header row.
  static std::optional<CsvTable> read(const std::filesystem::path& file);

  /// The fields of one line.
  static std::vector<std::string> split(std::string_view line);

  /// The index of the column named `name`, or -1.
  [[nodiscard]] int column(std::string_view name) const;
  [[nodiscard]] const std::vector<std::vector<std::string>>& rows() const { return rows_; }

  /// Field `column` of `row` as a number; nullopt when it is missing or not a number.
  [[nodiscard]] static std::optional<double> number(const std::vector<std::string>& row, int column);

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace batch
